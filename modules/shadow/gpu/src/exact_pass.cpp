#include "penumbra/shadow/exact_pass.hpp"

#include "penumbra/core/clock.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/gpu/gl.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace penumbra::shadow {

ExactLiPass::ExactLiPass(const FrameShadows& frame, const LiSettings& li, ExactPassOptions options)
    : frame_(frame), li_(li), options_(options) {}

render::VisibilityMode ExactLiPass::mode() const {
    return li_.mode == LiMode::Mix ? render::VisibilityMode::Mix : render::VisibilityMode::PerLight;
}

Status ExactLiPass::ensure_programs(gpu::ShaderLibrary& shaders) {
    if (resolve_program_.valid()) return {};
    auto q = shaders.load("wedge_quads", {"shadow/volume.vert", "shadow/quad_li.frag"});
    if (!q) return q.error();
    auto r = shaders.load("exact_resolve", {"fullscreen.vert", "shadow/exact_resolve.frag"});
    if (!r) return r.error();
    quad_program_ = *q, resolve_program_ = *r;
    return {};
}

template <class T>
void upload_to(gpu::Buffer& buffer, const std::vector<T>& data) {
    if (data.empty()) return;
    buffer.ensure_capacity(data.size() * sizeof(T));
    buffer.update(0, std::span<const T>(data));
}

void ExactLiPass::upload() {
    const FrameShadows& f = frame_;
    upload_to(edges_, f.exact_edges);
    if (!f.quad_vertices.empty()) {
        if (quads_.ensure_capacity(f.quad_vertices.size() * sizeof(glm::vec4)) || !quad_vao_) {
            quad_vao_ = gpu::VertexArray::create();
            quad_vao_.attribute(0, 0, 4, GL_FLOAT);
            quad_vao_.vertex_buffer(0, quads_, 0, sizeof(glm::vec4));
        }
        quads_.update(0, std::span<const glm::vec4>(f.quad_vertices));
    }
    const int n = std::clamp(li_.exact_samples / 32 * 32, kExactMinSamples, kExactMaxSamples);
    if (pattern_samples_ != n) {
        std::vector<glm::vec2> pattern(static_cast<size_t>(n));
        for (int k = 0; k < n; ++k)
            pattern[size_t(k)] = exact_disk_sample(k, n);
        upload_to(pattern_, pattern);
        pattern_samples_ = n;
    }
    if (!empty_vao_) empty_vao_ = gpu::VertexArray::create();
}

// The light's hard count from its centre into hard_: the camera's count (eye_li = 1 - caps) plus
// ±1 per quad in front of the scene point, z-pass against the scene depth.
void ExactLiPass::hard_count(render::FrameContext& ctx, const LightShadowRange& r) {
    hard_fbo_.bind_and_viewport();
    hard_fbo_.clear_color(0, glm::vec4(r.eye_li));
    if (r.quad_count == 0) return;
    const gpu::Program& qp = ctx.shaders.get(quad_program_);
    qp.use();
    qp.set("u_scale", 1.0f);
    qp.set("u_mix_scale", 0.0f);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER); // reversed-Z: GREATER is nearer
    glDepthMask(GL_FALSE);
    glDisable(GL_CULL_FACE);
    // Quads reach infinity (w = 0) and may pass behind the near plane: depth clamp keeps both.
    glEnable(GL_DEPTH_CLAMP);
    quad_vao_.bind();
    glDrawArrays(GL_TRIANGLES, GLint(r.quad_first), GLsizei(r.quad_count));
    glDisable(GL_DEPTH_CLAMP);
}

void ExactLiPass::resolve(render::FrameContext& ctx, const LightShadowRange& r,
                          gpu::Framebuffer& target, float scale, float mix_scale) {
    Stopwatch bin;
    const std::span<const GpuExactEdge> edges(frame_.exact_edges.data() + r.exact_first,
                                              r.exact_count);
    bin_exact_edges(edges, r.light, frame_.receivers_min, frame_.receivers_max,
                    ctx.camera.view_proj, ctx.depth.width(), ctx.depth.height(), options_.tile,
                    tiles_);
    stats_.bin_ms += bin.elapsed_ms();
    stats_.bin_entries += tiles_.items.size();
    Stopwatch up;
    upload_to(tile_first_, tiles_.offsets);
    if (tiles_.items.empty()) tiles_.items.push_back(0); // never read: offsets are all 0
    upload_to(tile_items_, tiles_.items);
    stats_.upload_ms += up.elapsed_ms();

    target.bind_and_viewport();
    const gpu::Program& p = ctx.shaders.get(resolve_program_);
    p.use();
    p.set("u_light", glm::vec4(r.light.centre, r.light.radius));
    p.set("u_edge_first", unsigned(r.exact_first));
    p.set("u_tile", tiles_.tile);
    p.set("u_tiles_x", tiles_.tiles_x);
    p.set("u_words", pattern_samples_ / 32);
    p.set("u_closed_form", li_.exact_closed_form);
    p.set("u_scale", scale);
    p.set("u_mix_scale", mix_scale);
    if (edges_) edges_.bind_base(GL_SHADER_STORAGE_BUFFER, 1);
    tile_first_.bind_base(GL_SHADER_STORAGE_BUFFER, 5);
    tile_items_.bind_base(GL_SHADER_STORAGE_BUFFER, 6);
    pattern_.bind_base(GL_SHADER_STORAGE_BUFFER, 7);
    depth_copy_.texture().bind(2);
    hard_.bind(3);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND); // layers cleared to 0: each light adds its own V
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE);
    empty_vao_.bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

void ExactLiPass::execute(render::FrameContext& ctx) {
    if (program_failed_) return;
    if (auto s = ensure_programs(ctx.shaders); !s) {
        log::error("shadow", "{}", s.error().message);
        program_failed_ = true;
        return;
    }
    stats_ = {};
    stats_.edges = frame_.exact_edges.size();
    Stopwatch up;
    upload();
    stats_.upload_ms = up.elapsed_ms();
    depth_copy_.update(ctx);
    const int w = ctx.depth.width(), h = ctx.depth.height();
    if (!hard_ || hard_.width() != w || hard_.height() != h) {
        hard_ = gpu::Texture::create_2d(GL_R32F, w, h);
        hard_.set_filter(GL_NEAREST, GL_NEAREST);
        hard_fbo_ = gpu::Framebuffer::create();
        hard_fbo_.attach_color(0, hard_);
        hard_fbo_.attach_depth(ctx.depth);
    }
    glDisable(GL_FRAMEBUFFER_SRGB);
    const size_t n = frame_.lights.size();
    const float mix_scale = n > 0 ? 255.0f / float(n) : 0.0f; // §7: 255/n
    const bool per_light = li_.mode != LiMode::Mix, mix = li_.mode != LiMode::PerLight;
    if (mix) {
        ctx.li_fbos[render::kMixLayer].bind_and_viewport();
        ctx.li_fbos[render::kMixLayer].clear_color(0, glm::vec4(n > 0 ? 0.0f : 255.0f));
    }
    both_fbos_.resize(n);
    for (size_t k = 0; k < n; ++k) {
        const LightShadowRange& r = frame_.lights[k];
        ctx.timer.begin(fmt::format("li_light{}", k));
        hard_count(ctx, r);
        gpu::Framebuffer* target = &ctx.li_fbos[render::kMixLayer];
        if (per_light && mix) {
            // One resolve into two targets. Rebuilt each frame: never stale when the renderer
            // recreates its targets.
            both_fbos_[k] = gpu::Framebuffer::create();
            both_fbos_[k].attach_color_layer(0, ctx.li, int(k));
            both_fbos_[k].attach_color_layer(1, ctx.li, render::kMixLayer);
            target = &both_fbos_[k];
        } else if (per_light) {
            target = &ctx.li_fbos[k];
        }
        if (per_light) {
            ctx.li_fbos[k].bind_and_viewport();
            ctx.li_fbos[k].clear_color(0, glm::vec4(0.0f));
        }
        resolve(ctx, r, *target, per_light ? 255.0f : mix_scale, per_light && mix ? mix_scale : 0.0f);
        ctx.timer.end();
    }
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_TRUE);
}

} // namespace penumbra::shadow
