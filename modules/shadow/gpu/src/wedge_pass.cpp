#include "penumbra/shadow/wedge_pass.hpp"

#include "penumbra/core/clock.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/gpu/gl.hpp"

#include <fmt/format.h>

namespace penumbra::shadow {

render::VisibilityMode WedgeLiPass::mode() const {
    return li_.mode == LiMode::Mix ? render::VisibilityMode::Mix : render::VisibilityMode::PerLight;
}

Status WedgeLiPass::ensure_programs(gpu::ShaderLibrary& shaders) {
    // The fragment shader's switches are compiled in (wedge_li.frag): one program per set.
    const bool split = split_hard();
    // The gate saves work only with early stencil tests, which a depth-fetching shader cannot
    // have: with the gate, the copy.
    fetch_ = depth_copy_.fetch(options_.depth_fetch && !(split && options_.gate));
    auto variant = [&] {
        return int(li_.falloff) | int(li_.round) << 1 | int(split) << 2 | int(fetch_) << 3 |
               int(options_.raster_only) << 4;
    };
    if (!programs_[variant()].valid()) {
        auto load = [&] {
            return shaders.load(fmt::format("wedge_li_{}", variant()),
                                {"shadow/wedge.vert", "shadow/wedge_li.frag"},
                                {fmt::format("WEDGE_FALLOFF {}", int(li_.falloff)),
                                 fmt::format("WEDGE_ROUND {}", int(li_.round)),
                                 fmt::format("WEDGE_CORRECTION_ONLY {}", int(split)),
                                 fmt::format("WEDGE_RASTER_ONLY {}", int(options_.raster_only)),
                                 scene_depth_define(fetch_)});
        };
        auto p = load();
        if (!p && fetch_) {
            // A driver may list the extension and still refuse the shader: the copy, for good.
            log::warn("shadow", "wedges: the depth-fetching shader failed, using a depth copy: {}",
                      p.error().message);
            depth_copy_.refuse_fetch();
            fetch_ = false;
            if (programs_[variant()].valid())
                p = programs_[variant()];
            else
                p = load();
        }
        if (!p) return p.error();
        programs_[variant()] = *p;
    }
    program_ = programs_[variant()];
    if (quad_program_.valid()) return {};
    auto q = shaders.load("wedge_quads", {"shadow/volume.vert", "shadow/quad_li.frag"});
    if (!q) return q.error();
    auto g = shaders.load("shadow_volume", {"shadow/volume.vert", "shadow/volume.frag"});
    if (!g) return g.error();
    quad_program_ = *q, gate_program_ = *g;
    return {};
}

namespace {

void draw_indices(uint32_t first, uint32_t count) {
    glDrawElements(GL_TRIANGLES, GLsizei(count), GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(size_t(first) * sizeof(uint32_t)));
}

} // namespace

void WedgeLiPass::draw_light(render::FrameContext& ctx, const LightShadowRange& r, float scale,
                             float mix_scale) {
    const bool split = split_hard(), gate = split && options_.gate;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER); // reversed-Z: GREATER is nearer
    if (split && r.quad_count) {
        // The hard count: every quad in front of the scene point, -k into the volume, +k out.
        const gpu::Program& qp = ctx.shaders.get(quad_program_);
        qp.use();
        qp.set("u_scale", scale);
        qp.set("u_mix_scale", mix_scale);
        glDisable(GL_CULL_FACE);
        quad_vao_.bind();
        glDrawArrays(GL_TRIANGLES, GLint(r.quad_first), GLsizei(r.quad_count));
        vao_.bind();
    }
    if (gate && r.far_count) {
        // Mark where a hull's back face lies behind the scene point (its depth test fails).
        ctx.shaders.get(gate_program_).use();
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glStencilMask(0xFF);
        glClear(GL_STENCIL_BUFFER_BIT);
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_ALWAYS, 1, 0xFF);
        glStencilOp(GL_KEEP, GL_REPLACE, GL_KEEP);
        glEnable(GL_CULL_FACE);
        glCullFace(GL_FRONT);
        draw_indices(r.far_first, r.far_count);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glStencilFunc(GL_EQUAL, 1, 0xFF);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    }
    const gpu::Program& prog = ctx.shaders.get(program_);
    prog.use();
    prog.set("u_scale", scale);
    prog.set("u_mix_scale", mix_scale);
    if (r.far_count) {
        // Front faces against the pre-pass depth.
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
        draw_indices(r.far_first, r.far_count);
    }
    glDisable(GL_STENCIL_TEST);
    if (r.near_count) {
        // Back faces, no depth test: one fragment per pixel whose ray leaves the hull. ALWAYS
        // rather than disabled: llvmpipe hands gl_LastFragDepthARM garbage without a depth test.
        glDepthFunc(GL_ALWAYS);
        glEnable(GL_CULL_FACE);
        glCullFace(GL_FRONT);
        draw_indices(r.near_first, r.near_count);
        glDepthFunc(GL_GREATER);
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
    if (!f.quad_vertices.empty() && split_hard()) {
        if (quads_.ensure_capacity(f.quad_vertices.size() * sizeof(glm::vec4)) || !quad_vao_) {
            quad_vao_ = gpu::VertexArray::create();
            quad_vao_.attribute(0, 0, 4, GL_FLOAT);
            quad_vao_.vertex_buffer(0, quads_, 0, sizeof(glm::vec4));
        }
        quads_.update(0, std::span<const glm::vec4>(f.quad_vertices));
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
    if (auto s = ensure_programs(ctx.shaders); !s) {
        log::error("shadow", "{}", s.error().message);
        program_failed_ = true;
        return;
    }
    upload();
    depth_copy_.update(ctx, fetch_);
    if (wedges_) wedges_.bind_base(GL_SHADER_STORAGE_BUFFER, 1);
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
