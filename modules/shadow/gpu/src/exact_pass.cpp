#include "penumbra/shadow/exact_pass.hpp"

#include "penumbra/core/clock.hpp"
#include "penumbra/core/limits.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/gpu/gl.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>

namespace penumbra::shadow {

namespace {

template <class T>
void upload_to(gpu::Buffer& buffer, const std::vector<T>& data) {
    if (data.empty()) return;
    buffer.ensure_capacity(data.size() * sizeof(T));
    buffer.update(0, std::span<const T>(data));
}

int sample_count(const LiSettings& li) {
    return std::clamp(li.exact_samples / 32 * 32, kExactMinSamples, kExactMaxSamples);
}

void draw_indices(uint32_t first, uint32_t count) {
    glDrawElements(GL_TRIANGLES, GLsizei(count), GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(size_t(first) * sizeof(uint32_t)));
}

// The sample pattern compiled into the resolve as constants: on llvmpipe a buffer load is one per
// lane even where every lane reads the same sample, and the loads cost more than the tests.
// Nine significant digits give back the same floats, so the GPU and the CPU model share samples.
std::string pattern_define(int n) {
    std::string s = "EXACT_PATTERN ";
    for (int k = 0; k < n; ++k) {
        const glm::vec2 g = exact_disk_sample(k, n);
        s += fmt::format("{}vec2({:.9g}, {:.9g})", k ? ", " : "", g.x, g.y);
    }
    return s;
}

// The list store as the shaders lay it out (std430): count, capacity and a pad word, then
// ExactNode (edge, link; 8 bytes) each.
constexpr size_t kNodesHeader = 12;
constexpr size_t kNodeBytes = 8;
constexpr uint32_t kMaxNodes = 0x7ffffffe; // far below the lists' end marker, ~0u

} // namespace

ExactLiPass::ExactLiPass(const FrameShadows& frame, const LiSettings& li, ExactPassOptions options)
    : frame_(frame), li_(li), options_(options) {}

render::VisibilityMode ExactLiPass::mode() const {
    return li_.mode == LiMode::Mix ? render::VisibilityMode::Mix : render::VisibilityMode::PerLight;
}

Status ExactLiPass::ensure_programs(gpu::ShaderLibrary& shaders) {
    if (options_.stages == ExactStages::HullRaster && !raster_program_.valid()) {
        // The diagnostic's empty list shader, built only when asked for.
        auto e =
            shaders.load("exact_list_empty", {"shadow/exact_hull.vert", "shadow/exact_list.frag"},
                         {"EXACT_LIST_EMPTY 1"});
        if (!e) return e.error();
        raster_program_ = *e;
    }
    const int words = sample_count(li_) / 32;
    if (resolve_program_.valid() && program_words_ == words) return {};
    auto q = shaders.load("wedge_quads", {"shadow/volume.vert", "shadow/quad_li.frag"});
    if (!q) return q.error();
    auto l = shaders.load("exact_list", {"shadow/exact_hull.vert", "shadow/exact_list.frag"});
    if (!l) return l.error();
    auto r = shaders.load(fmt::format("exact_resolve_{}", words),
                          {"fullscreen.vert", "shadow/exact_resolve.frag"},
                          {fmt::format("EXACT_WORDS {}", words), pattern_define(words * 32)});
    if (!r) return r.error();
    auto b = shaders.load("exact_base", {"fullscreen.vert", "shadow/exact_base.frag"});
    if (!b) return b.error();
    auto m = shaders.load("exact_mark", {"fullscreen.vert", "shadow/exact_mark.frag"});
    if (!m) return m.error();
    quad_program_ = *q, list_program_ = *l, resolve_program_ = *r, base_program_ = *b;
    mark_program_ = *m;
    program_words_ = words;
    return {};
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
    if (!f.exact_vertices.empty()) {
        bool fresh =
            hull_vertices_.ensure_capacity(f.exact_vertices.size() * sizeof(GpuWedgeVertex));
        hull_vertices_.update(0, std::span<const GpuWedgeVertex>(f.exact_vertices));
        if (!f.exact_indices.empty()) {
            fresh |= hull_indices_.ensure_capacity(f.exact_indices.size() * sizeof(uint32_t));
            hull_indices_.update(0, std::span<const uint32_t>(f.exact_indices));
        }
        if (fresh || !hull_vao_) {
            hull_vao_ = gpu::VertexArray::create();
            hull_vao_.attribute(0, 0, 4, GL_FLOAT, offsetof(GpuWedgeVertex, position));
            hull_vao_.attribute_int(1, 0, 1, GL_UNSIGNED_INT, offsetof(GpuWedgeVertex, wedge));
            hull_vao_.attribute_int(2, 0, 1, GL_UNSIGNED_INT, offsetof(GpuWedgeVertex, facing));
            hull_vao_.vertex_buffer(0, hull_vertices_, 0, sizeof(GpuWedgeVertex));
            if (hull_indices_) hull_vao_.index_buffer(hull_indices_);
        }
    }
    if (!empty_vao_) empty_vao_ = gpu::VertexArray::create();
    if (!unbounded_) upload_to(unbounded_, std::vector<uint32_t>{0}); // bound, never read
}

void ExactLiPass::ensure_targets(render::FrameContext& ctx) {
    const int w = ctx.depth.width(), h = ctx.depth.height();
    if (!hard_ || hard_.width() != w || hard_.height() != h) {
        hard_ = gpu::Texture::create_2d(GL_R32F, w, h);
        hard_.set_filter(GL_NEAREST, GL_NEAREST);
        hard_fbo_ = gpu::Framebuffer::create();
        hard_fbo_.attach_color(0, hard_);
        hard_fbo_.attach_depth(ctx.depth);
        heads_ = gpu::Texture::create_2d(GL_R32UI, w, h);
    }
    // check_list_overflow grows the store after a frame that overflowed it.
    const uint32_t initial =
        options_.initial_nodes ? options_.initial_nodes : uint32_t(w) * uint32_t(h) * 8u;
    const uint32_t want = std::max(node_capacity_, initial);
    if (!nodes_ || want > allocated_nodes_) {
        node_capacity_ = allocated_nodes_ = want;
        nodes_ = gpu::Buffer::create(kNodesHeader + size_t(want) * kNodeBytes);
        nodes_.clear_zero();
    }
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
    glDisable(GL_BLEND);
}

// Per-pixel lists of the edges that matter there: heads cleared, the store's count reset, the
// influence hulls rasterized against the scene depth (far ones by the faces far_faces_back
// picks, near ones by their back faces).
void ExactLiPass::build_lists(render::FrameContext& ctx, const LightShadowRange& r, size_t k) {
    const uint32_t empty = ~0u;
    heads_.clear(&empty, GL_RED_INTEGER, GL_UNSIGNED_INT);
    const uint32_t header[2] = {0u, node_capacity_};
    nodes_.update(0, std::span<const uint32_t>(header, 2));
    // Edges without a hull: their region's screen rectangle, drawn like near hulls; edges no box
    // bounds go to every pixel's visit in the resolve.
    rect_vertices_.clear();
    everywhere_.clear();
    const glm::mat4 inv = ctx.camera.inv_view_proj;
    auto add_rect = [&](uint32_t e) {
        const glm::vec4 lo = frame_.exact_boxes[2 * (r.exact_first + e)];
        const glm::vec4 hi = frame_.exact_boxes[2 * (r.exact_first + e) + 1];
        if (lo.w != 0.0f) {
            everywhere_.push_back(e);
            return;
        }
        if (!glm::all(glm::lessThanEqual(glm::vec3(lo), glm::vec3(hi)))) return;
        glm::vec2 nlo, nhi;
        exact_box_ndc(lo, hi, ctx.camera.view_proj, nlo, nhi);
        nlo = glm::max(nlo, glm::vec2(-1.0f)), nhi = glm::min(nhi, glm::vec2(1.0f));
        if (!(nlo.x < nhi.x && nlo.y < nhi.y)) return;
        // At the box's farthest depth (a hair beyond), depth-tested: a point behind the box
        // cannot be in it. (Its nearest depth culled nothing measurable on grid_spheres.)
        float znear = 1.0f, zfar = 0.0f;
        exact_box_depth(lo, hi, ctx.camera.view_proj, znear, zfar);
        const float z = 0.999f * zfar;
        auto corner = [&](float x, float y) {
            return GpuWedgeVertex{.position = inv * glm::vec4(x, y, z, 1.0f), .wedge = e};
        };
        rect_vertices_.insert(rect_vertices_.end(),
                              {corner(nlo.x, nlo.y), corner(nhi.x, nlo.y), corner(nhi.x, nhi.y),
                               corner(nlo.x, nlo.y), corner(nhi.x, nhi.y), corner(nlo.x, nhi.y)});
    };
    for (uint32_t i = 0; i < r.exact_unbounded_count; ++i)
        add_rect(frame_.exact_unbounded[r.exact_unbounded_first + i]);
    everywhere_count_ = uint32_t(everywhere_.size());
    if (everywhere_.empty()) everywhere_.push_back(0); // bound, never read (count 0)
    upload_to(unbounded_, everywhere_);
    const uint32_t hull_indices = r.exact_far_count + r.exact_near_count;
    if (hull_indices == 0 && rect_vertices_.empty()) return;
    const gpu::Program& lp = ctx.shaders.get(
        options_.stages == ExactStages::HullRaster ? raster_program_ : list_program_);
    lp.use();
    lp.set("u_light", glm::vec4(r.light.centre, r.light.radius));
    lp.set("u_edge_first", unsigned(r.exact_first));
    heads_.bind_image(0, GL_READ_WRITE);
    nodes_.bind_base(GL_SHADER_STORAGE_BUFFER, 8);
    depth_copy_.texture().bind(2);
    if (edges_) edges_.bind_base(GL_SHADER_STORAGE_BUFFER, 1);
    hard_fbo_.bind_and_viewport();
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glEnable(GL_DEPTH_CLAMP);
    glEnable(GL_CULL_FACE);
    if (hull_indices) hull_vao_.bind();
    // An edge matters only at points inside its hull: far hulls' front faces must lie in front
    // of the scene point or their back faces behind it (the same fragments inside the hull, other
    // ones outside it: hull_faces.hpp); near hulls' back faces (the eye may be inside) behind it.
    glEnable(GL_DEPTH_TEST);
    if (r.exact_far_count) {
        const bool back = far_faces_back(k);
        FaceProbe* probe =
            k < faces_.size() && options_.far_faces == HullFaces::Adaptive && !faces_[k].pending
                ? &faces_[k]
                : nullptr;
        if (probe) {
            if (!probe->samples) probe->samples = gpu::Query::create(GL_SAMPLES_PASSED);
            probe->samples.begin();
            probe->back = back, probe->pending = true;
        }
        glDepthFunc(back ? GL_LESS : GL_GREATER); // reversed-Z: LESS is farther
        glCullFace(back ? GL_FRONT : GL_BACK);
        draw_indices(r.exact_far_first, r.exact_far_count);
        if (probe) probe->samples.end();
        if (back && k < 32) stats_.back_faces |= 1u << k;
    }
    if (r.exact_near_count) {
        glDepthFunc(GL_LESS);
        glCullFace(GL_FRONT);
        draw_indices(r.exact_near_first, r.exact_near_count);
    }
    glDisable(GL_CULL_FACE);
    if (!rect_vertices_.empty()) {
        if (rects_.ensure_capacity(rect_vertices_.size() * sizeof(GpuWedgeVertex)) || !rect_vao_) {
            rect_vao_ = gpu::VertexArray::create();
            rect_vao_.attribute(0, 0, 4, GL_FLOAT, offsetof(GpuWedgeVertex, position));
            rect_vao_.attribute_int(1, 0, 1, GL_UNSIGNED_INT, offsetof(GpuWedgeVertex, wedge));
            rect_vao_.attribute_int(2, 0, 1, GL_UNSIGNED_INT, offsetof(GpuWedgeVertex, facing));
            rect_vao_.vertex_buffer(0, rects_, 0, sizeof(GpuWedgeVertex));
        }
        rects_.update(0, std::span<const GpuWedgeVertex>(rect_vertices_));
        glDepthFunc(GL_LESS);
        rect_vao_.bind();
        glDrawArrays(GL_TRIANGLES, 0, GLsizei(rect_vertices_.size()));
    }
    glDisable(GL_DEPTH_CLAMP);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
}

void ExactLiPass::resolve(render::FrameContext& ctx, const LightShadowRange& r,
                          gpu::Framebuffer& target, float scale, float mix_scale) {
    target.bind_and_viewport();
    depth_copy_.texture().bind(2);
    hard_.bind(3);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND); // layers cleared to 0: each light adds its own V
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE);
    empty_vao_.bind();
    const gpu::Program& base = ctx.shaders.get(base_program_);
    base.use();
    base.set("u_scale", scale);
    base.set("u_mix_scale", mix_scale);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    // The pixels with a list, marked in the scene's stencil (edges every pixel visits: all).
    const bool gate = everywhere_count_ == 0;
    if (gate) {
        heads_.bind_image(0, GL_READ_ONLY);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glEnable(GL_STENCIL_TEST);
        glStencilMask(0xFF);
        glClear(GL_STENCIL_BUFFER_BIT);
        glStencilFunc(GL_ALWAYS, 1, 0xFF);
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
        ctx.shaders.get(mark_program_).use();
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glStencilMask(0);
        glStencilFunc(GL_EQUAL, 1, 0xFF);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    }
    const gpu::Program& p = ctx.shaders.get(resolve_program_);
    p.use();
    p.set("u_light", glm::vec4(r.light.centre, r.light.radius));
    p.set("u_edge_first", unsigned(r.exact_first));
    p.set("u_unbounded_first", 0u);
    p.set("u_unbounded_count", everywhere_count_);
    p.set("u_closed_form", li_.exact_closed_form);
    p.set("u_scale", scale);
    p.set("u_mix_scale", mix_scale);
    heads_.bind_image(0, GL_READ_ONLY);
    nodes_.bind_base(GL_SHADER_STORAGE_BUFFER, 8);
    if (edges_) edges_.bind_base(GL_SHADER_STORAGE_BUFFER, 1);
    unbounded_.bind_base(GL_SHADER_STORAGE_BUFFER, 6);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisable(GL_BLEND);
    if (gate) {
        glDisable(GL_STENCIL_TEST);
        glStencilMask(0xFF);
    }
}

// Light k's far hull faces this frame: the option, or the adaptive choice after reading the
// last measured draw's fragment count (never waiting for it).
bool ExactLiPass::far_faces_back(size_t k) {
    if (options_.far_faces != HullFaces::Adaptive) return options_.far_faces == HullFaces::Back;
    if (k >= faces_.size()) return false;
    FaceProbe& f = faces_[k];
    if (f.pending) {
        if (auto n = f.samples.try_result()) {
            f.chooser.measured(f.back, *n);
            f.pending = false;
        }
    }
    return f.chooser.next_back();
}

// The lists' node count of the light just drawn: past the store's capacity, the lists lost
// edges this frame (said once) and the store grows for the next.
void ExactLiPass::check_list_overflow() {
    if (!nodes_ || counted_lights_ == 0) return;
    std::array<uint32_t, penumbra::limits::kMaxLights> counts{};
    light_counts_.read(0, std::as_writable_bytes(std::span(counts.data(), counted_lights_)));
    const uint32_t peak = *std::max_element(counts.begin(), counts.begin() + counted_lights_);
    stats_.list_nodes = peak;
    if (peak > node_capacity_) {
        log::warn("shadow",
                  "exact: {} list entries for a store of {}: the last frame lost edges; "
                  "growing the store",
                  peak, node_capacity_);
        // ensure_targets makes the bigger store
        node_capacity_ = uint32_t(std::min<uint64_t>(uint64_t(peak) + peak / 4, kMaxNodes));
    }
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
    depth_copy_.update(ctx, false);
    check_list_overflow(); // the last frame's peak: long finished, so no stall to speak of
    ensure_targets(ctx);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_STENCIL_TEST);
    const size_t n = frame_.lights.size();
    const float mix_scale = n > 0 ? 255.0f / float(n) : 0.0f; // §7: 255/n
    const bool per_light = li_.mode != LiMode::Mix, mix = li_.mode != LiMode::PerLight;
    if (mix) {
        ctx.li_fbos[render::kMixLayer].bind_and_viewport();
        ctx.li_fbos[render::kMixLayer].clear_color(0, glm::vec4(n > 0 ? 0.0f : 255.0f));
    }
    both_fbos_.resize(n);
    if (!light_counts_)
        light_counts_ = gpu::Buffer::create(penumbra::limits::kMaxLights * sizeof(uint32_t));
    const ExactStages stages = options_.stages;
    // Without a list pass there is no node count to copy out (ExactStages::HardCount).
    counted_lights_ =
        stages == ExactStages::HardCount ? 0 : std::min(n, size_t(penumbra::limits::kMaxLights));
    for (size_t k = 0; k < n; ++k) {
        const LightShadowRange& r = frame_.lights[k];
        ctx.timer.begin(fmt::format("li_light{}", k));
        hard_count(ctx, r);
        if (stages != ExactStages::HardCount) build_lists(ctx, r, k);
        if (k < counted_lights_)
            glCopyNamedBufferSubData(nodes_.id(), light_counts_.id(), 0,
                                     GLintptr(k * sizeof(uint32_t)), sizeof(uint32_t));
        gpu::Framebuffer* target = &ctx.li_fbos[render::kMixLayer];
        if (per_light && mix) {
            // One resolve into two targets. Rebuilt each frame: never stale when the renderer
            // recreates its targets.
            both_fbos_[k] = gpu::Framebuffer::create();
            both_fbos_[k].attach_color_layer(0, ctx.li, int(k));
            both_fbos_[k].attach_color_layer(1, ctx.li, render::kMixLayer);
            both_fbos_[k].attach_depth(ctx.depth); // the stencil the resolve is gated by
            target = &both_fbos_[k];
        } else if (per_light) {
            target = &ctx.li_fbos[k];
        }
        if (per_light) {
            ctx.li_fbos[k].bind_and_viewport();
            ctx.li_fbos[k].clear_color(0, glm::vec4(0.0f));
        }
        if (stages == ExactStages::All)
            resolve(ctx, r, *target, per_light ? 255.0f : mix_scale,
                    per_light && mix ? mix_scale : 0.0f);
        ctx.timer.end();
    }
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_TRUE);
}

} // namespace penumbra::shadow
