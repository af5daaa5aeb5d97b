#include "penumbra/shadow/wedge_pass.hpp"

#include "penumbra/core/clock.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/gpu/gl.hpp"

#include <fmt/format.h>

namespace penumbra::shadow {

render::VisibilityMode WedgeLiPass::mode() const {
    return li_.mode == LiMode::Mix ? render::VisibilityMode::Mix
                                                     : render::VisibilityMode::PerLight;
}

Status WedgeLiPass::ensure_program(gpu::ShaderLibrary& shaders) {
    if (program_.valid()) return {};
    auto p = shaders.load("wedge_li", {"shadow/wedge.vert", "shadow/wedge_li.frag"});
    if (!p) return p.error();
    program_ = *p;
    return {};
}

void WedgeLiPass::draw_light(render::FrameContext& ctx, const LightShadowRange& r, float scale,
                             float mix_scale) {
    const gpu::Program& prog = ctx.shaders.get(program_);
    prog.set("u_scale", scale);
    prog.set("u_mix_scale", mix_scale);
    if (r.far_count) {
        // Front faces against the pre-pass depth (reversed-Z: GREATER is nearer).
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_GREATER);
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
        glDrawElements(GL_TRIANGLES, GLsizei(r.far_count), GL_UNSIGNED_INT,
                       reinterpret_cast<const void*>(size_t(r.far_first) * sizeof(uint32_t)));
    }
    if (r.near_count) {
        // Back faces, no depth test: one fragment per pixel whose ray leaves the hull.
        glDisable(GL_DEPTH_TEST);
        glEnable(GL_CULL_FACE);
        glCullFace(GL_FRONT);
        glDrawElements(GL_TRIANGLES, GLsizei(r.near_count), GL_UNSIGNED_INT,
                       reinterpret_cast<const void*>(size_t(r.near_first) * sizeof(uint32_t)));
    }
}

void WedgeLiPass::upload() {
    const FrameShadows& f = frame_;
    Stopwatch upload;
    if (!f.wedges.empty()) {
        wedges_.ensure_capacity(f.wedges.size() * sizeof(GpuWedge));
        wedges_.update(0, std::span<const GpuWedge>(f.wedges));
    }
    bool new_store = false;
    if (!f.vertices.empty()) {
        new_store = vertices_.ensure_capacity(f.vertices.size() * sizeof(GpuWedgeVertex));
        vertices_.update(0, std::span<const GpuWedgeVertex>(f.vertices));
    }
    if (!f.indices.empty()) {
        new_store |= indices_.ensure_capacity(f.indices.size() * sizeof(uint32_t));
        indices_.update(0, std::span<const uint32_t>(f.indices));
    }
    if (!vao_ || new_store) {
        vao_ = gpu::VertexArray::create();
        vao_.attribute(0, 0, 4, GL_FLOAT, offsetof(GpuWedgeVertex, position));
        vao_.attribute_int(1, 0, 1, GL_UNSIGNED_INT, offsetof(GpuWedgeVertex, wedge));
        if (vertices_) vao_.vertex_buffer(0, vertices_, 0, sizeof(GpuWedgeVertex));
        if (indices_) vao_.index_buffer(indices_);
    }
    upload_ms_ = upload.elapsed_ms();
}

void WedgeLiPass::copy_depth(render::FrameContext& ctx) {
    // The fragment shader reads the scene depth while the same depth buffer depth-tests the
    // wedges: sample a copy, not the attachment (no feedback loop). A depth blit, since
    // glCopyImageSubData of depth-stencil images is not dependable on every driver.
    if (!depth_copy_ || depth_copy_.width() != ctx.depth.width() ||
        depth_copy_.height() != ctx.depth.height()) {
        depth_copy_ = gpu::Texture::create_2d(ctx.depth.internal_format(), ctx.depth.width(),
                                              ctx.depth.height());
        depth_copy_.set_filter(GL_NEAREST, GL_NEAREST);
        // A depth-stencil texture samples its depth only when asked to.
        glTextureParameteri(depth_copy_.id(), GL_DEPTH_STENCIL_TEXTURE_MODE, GL_DEPTH_COMPONENT);
        copy_fbo_ = gpu::Framebuffer::create();
        copy_fbo_.attach_depth(depth_copy_);
    }
    glBlitNamedFramebuffer(ctx.li_fbos[0].id(), copy_fbo_.id(), 0, 0, ctx.depth.width(),
                           ctx.depth.height(), 0, 0, ctx.depth.width(), ctx.depth.height(),
                           GL_DEPTH_BUFFER_BIT, GL_NEAREST);
}

void WedgeLiPass::draw_layers(render::FrameContext& ctx) {
    const FrameShadows& f = frame_;
    const size_t n = f.lights.size();
    const float mix_scale = n > 0 ? 255.0f / float(n) : 0.0f; // §7: 255/n
    float mix_clear = 0.0f;
    for (const auto& r : f.lights)
        mix_clear += r.eye_li;
    mix_clear = n > 0 ? 255.0f * mix_clear / float(n) : 255.0f;
    if (li_.mode == LiMode::Both && n > 0) {
        // One rasterization per light into two targets. Rebuilt each frame: cheap next to the
        // pass, and never stale when the renderer recreates its targets.
        ctx.li_fbos[render::kMixLayer].bind_and_viewport();
        ctx.li_fbos[render::kMixLayer].clear_color(0, glm::vec4(mix_clear));
        both_fbos_.resize(n);
        for (size_t k = 0; k < n; ++k) {
            const LightShadowRange& r = f.lights[k];
            ctx.timer.begin(fmt::format("li_light{}", k));
            gpu::Framebuffer& fbo = both_fbos_[k];
            fbo = gpu::Framebuffer::create();
            fbo.attach_color_layer(0, ctx.li, int(k));
            fbo.attach_color_layer(1, ctx.li, render::kMixLayer);
            fbo.attach_depth(ctx.depth);
            fbo.bind_and_viewport();
            fbo.clear_color(0, glm::vec4(255.0f * r.eye_li));
            draw_light(ctx, r, 255.0f, mix_scale);
            ctx.timer.end();
        }
    } else if (li_.mode == LiMode::PerLight) {
        for (size_t k = 0; k < n; ++k) {
            const LightShadowRange& r = f.lights[k];
            ctx.timer.begin(fmt::format("li_light{}", k));
            ctx.li_fbos[k].bind_and_viewport();
            ctx.li_fbos[k].clear_color(0, glm::vec4(255.0f * r.eye_li));
            draw_light(ctx, r, 255.0f, 0.0f);
            ctx.timer.end();
        }
    } else if (n > 0) {
        ctx.timer.begin("li_mix");
        gpu::Framebuffer& fbo = ctx.li_fbos[render::kMixLayer];
        fbo.bind_and_viewport();
        fbo.clear_color(0, glm::vec4(mix_clear));
        for (const auto& r : f.lights)
            draw_light(ctx, r, mix_scale, 0.0f);
        ctx.timer.end();
    }
}

void WedgeLiPass::execute(render::FrameContext& ctx) {
    if (program_failed_) return;
    if (auto s = ensure_program(ctx.shaders); !s) {
        log::error("shadow", "{}", s.error().message);
        program_failed_ = true;
        return;
    }
    upload();
    copy_depth(ctx);
    const gpu::Program& prog = ctx.shaders.get(program_);
    prog.use();
    prog.set("u_falloff", li_.falloff);
    prog.set("u_round", li_.round);
    if (wedges_) wedges_.bind_base(GL_SHADER_STORAGE_BUFFER, 1);
    depth_copy_.bind(2);
    vao_.bind();
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE);
    glDisable(GL_FRAMEBUFFER_SRGB);
    // Hull faces at infinity lie on the far clip plane, and faces between the eye and the near
    // plane would be clipped: depth clamp keeps both (the shader clips the segment exactly).
    glEnable(GL_DEPTH_CLAMP);
    draw_layers(ctx);
    glDisable(GL_DEPTH_CLAMP);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_TRUE);
}

} // namespace penumbra::shadow
