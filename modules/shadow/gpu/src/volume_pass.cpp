#include "penumbra/shadow/volume_pass.hpp"

#include "stencil_volume.hpp"

#include "penumbra/core/log.hpp"
#include "penumbra/gpu/gl.hpp"

#include <fmt/format.h>

namespace penumbra::shadow {

render::VisibilityMode VolumeLiPass::mode() const {
    return li_.mode == LiMode::Mix ? render::VisibilityMode::Mix : render::VisibilityMode::PerLight;
}

void VolumeLiPass::execute(render::FrameContext& ctx) {
    if (failed_) return;
    if (!volume_program_.valid()) {
        auto v = ctx.shaders.load("shadow_volume", {"shadow/volume.vert", "shadow/volume.frag"});
        auto c = ctx.shaders.load("li_constant", {"fullscreen.vert", "shadow/constant.frag"});
        if (!v || !c) {
            log::error("shadow", "{}", (!v ? v.error() : c.error()).message);
            failed_ = true;
            return;
        }
        volume_program_ = *v;
        constant_program_ = *c;
        empty_vao_ = gpu::VertexArray::create();
    }
    const FrameShadows& f = frame_;
    bool new_store = false;
    if (!f.volume_vertices.empty()) {
        // ShadowSystem's volumes are closed and wound outwards (its build_volume; a test checks
        // them with orient_volume_sides, which must find nothing to flip).
        new_store = vertices_.ensure_capacity(f.volume_vertices.size() * sizeof(glm::vec4));
        vertices_.update(0, std::span<const glm::vec4>(f.volume_vertices));
    }
    if (!vao_ || new_store) {
        vao_ = gpu::VertexArray::create();
        vao_.attribute(0, 0, 4, GL_FLOAT);
        if (vertices_) vao_.vertex_buffer(0, vertices_, 0, sizeof(glm::vec4));
    }
    size_t n = f.lights.size();
    bool per_light = li_.mode != LiMode::Mix;
    bool mix = li_.mode != LiMode::PerLight;
    const gpu::Program& vp = ctx.shaders.get(volume_program_);
    const gpu::Program& cp = ctx.shaders.get(constant_program_);
    glDisable(GL_FRAMEBUFFER_SRGB);
    if (mix && n > 0) ctx.li_fbos[render::kMixLayer].clear_color(0, glm::vec4(0.0f));
    for (size_t k = 0; k < n; ++k) {
        const LightShadowRange& r = f.lights[k];
        ctx.timer.begin(fmt::format("sv_light{}", k));
        gpu::Framebuffer& fbo = ctx.li_fbos[per_light ? k : size_t(render::kMixLayer)];
        fbo.bind_and_viewport();
        glClearNamedFramebufferiv(fbo.id(), GL_STENCIL, 0, std::array<GLint, 1>{0}.data());
        // z-fail with both caps: right wherever the camera is (in an umbra too).
        vp.use();
        vao_.bind();
        detail::count_volume_stencil(GLint(r.volume_first), GLsizei(r.volume_count), true);
        // Resolve: lit where the count is 0.
        detail::stencil_select_lit();
        cp.use();
        empty_vao_.bind();
        if (per_light) {
            fbo.clear_color(0, glm::vec4(0.0f));
            cp.set("u_value", 255.0f);
            glDrawArrays(GL_TRIANGLES, 0, 3);
        }
        if (mix) {
            gpu::Framebuffer& mfbo = ctx.li_fbos[render::kMixLayer];
            if (per_light) {
                // The count lives in the per-light FBO's stencil (shared depth-stencil texture),
                // so the mix FBO sees the same stencil values.
                mfbo.bind_and_viewport();
            }
            glEnable(GL_BLEND);
            glBlendFunc(GL_ONE, GL_ONE);
            cp.set("u_value", 255.0f / float(n)); // §7: 255/n per light
            glDrawArrays(GL_TRIANGLES, 0, 3);
            glDisable(GL_BLEND);
        }
        glDisable(GL_STENCIL_TEST);
        ctx.timer.end();
    }
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
}

} // namespace penumbra::shadow
