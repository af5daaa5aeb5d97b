// PCSS with cube distance maps: render six faces per light, then one filtering pass per light.
#include "penumbra/shadow/pcss_pass.hpp"

#include "penumbra/core/log.hpp"
#include "penumbra/gpu/gl.hpp"

#include <fmt/format.h>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>

namespace penumbra::shadow {

glm::mat4 cube_face_view_proj(glm::vec3 c, int face, float near, float far) {
    static const glm::vec3 dirs[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                      {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    static const glm::vec3 ups[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1},
                                     {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
    // Clip control is [0,1] here (the renderer's); a standard (not reversed) depth range.
    glm::mat4 proj = glm::perspectiveRH_ZO(glm::radians(90.0f), 1.0f, near, far);
    return proj * glm::lookAt(c, c + dirs[face], ups[face]);
}

render::VisibilityMode PcssLiPass::mode() const {
    return options_.li_mode == LiMode::Mix ? render::VisibilityMode::Mix
                                           : render::VisibilityMode::PerLight;
}

bool PcssLiPass::ensure_resources(render::FrameContext& ctx) {
    if (failed_) return false;
    if (!cube_program_.valid()) {
        auto c = ctx.shaders.load("pcss_cube", {"shadow/pcss_cube.vert", "shadow/pcss_cube.frag"});
        auto f = ctx.shaders.load("pcss", {"fullscreen.vert", "shadow/pcss.frag"});
        if (!c || !f) {
            log::error("shadow", "{}", (!c ? c.error() : f.error()).message);
            failed_ = true;
            return false;
        }
        cube_program_ = *c, filter_program_ = *f;
        empty_vao_ = gpu::VertexArray::create();
    }
    if (size_ != options_.map_size) {
        size_ = std::max(16, options_.map_size);
        distance_ = gpu::Texture::create_2d_array(GL_R32F, size_, size_, 6);
        distance_.set_filter(GL_NEAREST, GL_NEAREST);
        depth_ = gpu::Texture::create_2d_array(GL_DEPTH_COMPONENT32F, size_, size_, 6);
        for (int f = 0; f < 6; ++f) {
            face_fbos_[size_t(f)] = gpu::Framebuffer::create();
            face_fbos_[size_t(f)].attach_color_layer(0, distance_, f);
            face_fbos_[size_t(f)].attach_depth_layer(depth_, f);
        }
    }
    return true;
}

void PcssLiPass::execute(render::FrameContext& ctx) {
    if (!ensure_resources(ctx)) return;
    depth_copy_.update(ctx, false);
    size_t n = ctx.lights.size();
    bool per_light = options_.li_mode != LiMode::Mix;
    bool mix = options_.li_mode != LiMode::PerLight;
    const gpu::Program& cp = ctx.shaders.get(cube_program_);
    const gpu::Program& fp = ctx.shaders.get(filter_program_);
    glDisable(GL_FRAMEBUFFER_SRGB);
    if (mix && n > 0) ctx.li_fbos[render::kMixLayer].clear_color(0, glm::vec4(0.0f));
    for (size_t k = 0; k < n; ++k) {
        const scene::FrameLight& light = ctx.lights[k];
        ctx.timer.begin(fmt::format("pcss_light{}", k));
        float far = std::max(1000.0f, light.range); // distances are stored linearly: only a bound
        glm::mat4 vps[6];
        cp.use();
        cp.set("u_light", light.position);
        glEnable(GL_DEPTH_TEST);
        glDepthMask(GL_TRUE);
        glDepthFunc(GL_LESS);
        glDisable(GL_CULL_FACE);
        glDisable(GL_BLEND);
        for (int f = 0; f < 6; ++f) {
            vps[f] = cube_face_view_proj(light.position, f, options_.near, far);
            gpu::Framebuffer& fbo = face_fbos_[size_t(f)];
            fbo.bind_and_viewport();
            fbo.clear_color(0, glm::vec4(1e30f));
            fbo.clear_depth(1.0f);
            cp.set("u_face_view_proj", vps[f]);
            for (const auto& [e, m] : ctx.scene.meshes()) {
                if (m.index_count == 0 || !m.casts_shadows) continue;
                m.vao.bind();
                glDrawElements(GL_TRIANGLES, GLsizei(m.index_count), GL_UNSIGNED_INT, nullptr);
            }
        }
        glDisable(GL_DEPTH_TEST);
        glDepthMask(GL_FALSE);
        fp.use();
        glProgramUniformMatrix4fv(fp.id(), glGetUniformLocation(fp.id(), "u_face_vp"), 6, GL_FALSE,
                                  &vps[0][0][0]);
        fp.set("u_light", light.position);
        fp.set("u_radius", light.radius);
        fp.set("u_blocker_samples", options_.blocker_samples);
        fp.set("u_pcf_samples", options_.pcf_samples);
        fp.set("u_search_scale", options_.search_scale);
        fp.set("u_filter_scale", options_.filter_scale);
        fp.set("u_bias", options_.bias);
        fp.set("u_rotate", options_.rotate);
        depth_copy_.texture().bind(2);
        distance_.bind(3);
        empty_vao_.bind();
        if (per_light) {
            ctx.li_fbos[k].bind_and_viewport();
            fp.set("u_scale", 255.0f);
            glDrawArrays(GL_TRIANGLES, 0, 3);
        }
        if (mix) {
            ctx.li_fbos[render::kMixLayer].bind_and_viewport();
            glEnable(GL_BLEND);
            glBlendFunc(GL_ONE, GL_ONE);
            fp.set("u_scale", 255.0f / float(n)); // §7
            glDrawArrays(GL_TRIANGLES, 0, 3);
            glDisable(GL_BLEND);
        }
        ctx.timer.end();
    }
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
}

} // namespace penumbra::shadow
