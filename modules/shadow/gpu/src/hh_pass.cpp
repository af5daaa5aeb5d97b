// Heckbert/Herf accumulation over stencil shadow volumes from sample points on each light.
#include "penumbra/shadow/hh_pass.hpp"

#include "stencil_volume.hpp"

#include "penumbra/core/clock.hpp"
#include "penumbra/core/limits.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/shadow/light_samples.hpp"
#include "penumbra/shadow/point_volume.hpp"
#include "penumbra/shadow/visibility.hpp"

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <algorithm>

namespace penumbra::shadow {

struct HeckbertHerfPass::Caster {
    uint64_t topology_version = 0, version = 0;
    MeshAdjacency adjacency;
    bool valid = false;
    std::vector<glm::vec3> positions;
    std::vector<uint32_t> indices;
    PointVolumeScratch scratch;
    bool seen = false;
};

HeckbertHerfPass::HeckbertHerfPass(HhOptions options) : options_(options) {}
HeckbertHerfPass::~HeckbertHerfPass() = default;

render::VisibilityMode HeckbertHerfPass::mode() const {
    return options_.li_mode == LiMode::Mix ? render::VisibilityMode::Mix
                                           : render::VisibilityMode::PerLight;
}

// The casters are read back from the renderer's own buffers (what casts is exactly what is
// drawn), only when their version changed: a stall per change, acceptable for a reference.
void HeckbertHerfPass::sync_casters(const render::GpuScene& scene) {
    for (auto& [e, c] : casters_)
        c->seen = false;
    bounds_ = {};
    for (const auto& [e, m] : scene.meshes()) {
        if (m.index_count == 0 || m.vertex_count == 0) continue;
        auto& slot = casters_[e];
        if (!slot) slot = std::make_unique<Caster>();
        Caster& c = *slot;
        c.seen = true;
        if (c.version != m.version || c.positions.size() != m.vertex_count) {
            c.positions.resize(m.vertex_count);
            m.positions.read(0, std::as_writable_bytes(std::span(c.positions)));
        }
        for (glm::vec3 p : c.positions)
            bounds_.grow(p);
        if (!m.casts_shadows) {
            c.valid = false;
            continue;
        }
        if (c.topology_version != m.topology_version || c.indices.size() != m.index_count) {
            c.indices.resize(m.index_count);
            m.indices.read(0, std::as_writable_bytes(std::span(c.indices)));
            auto adj = build_adjacency(c.positions, c.indices);
            c.valid = bool(adj);
            if (!adj) {
                log::warn("shadow", "hh: caster skipped: {}", adj.error().message);
                continue;
            }
            c.adjacency = std::move(*adj);
            c.topology_version = m.topology_version;
            c.version = 0;
        }
        if (c.version != m.version) {
            compute_triangle_planes(c.adjacency, c.positions, c.scratch.planes);
            c.version = m.version;
        }
    }
    std::erase_if(casters_, [](const auto& kv) { return !kv.second->seen; });
}

bool HeckbertHerfPass::ensure_resources(render::FrameContext& ctx) {
    if (failed_) return false;
    if (!volume_program_.valid()) {
        auto v = ctx.shaders.load("shadow_volume", {"shadow/volume.vert", "shadow/volume.frag"});
        auto a =
            ctx.shaders.load("hh_accumulate", {"fullscreen.vert", "shadow/hh_accumulate.frag"});
        auto r = ctx.shaders.load("hh_resolve", {"fullscreen.vert", "shadow/hh_resolve.frag"});
        if (!v || !a || !r) {
            log::error("shadow", "{}", (!v ? v.error() : !a ? a.error() : r.error()).message);
            failed_ = true;
            return false;
        }
        volume_program_ = *v, accumulate_program_ = *a, resolve_program_ = *r;
        empty_vao_ = gpu::VertexArray::create();
        samples_ = gpu::Buffer::create(sizeof(glm::vec4) * 2 * HhOptions::kMaxSamples *
                                       penumbra::limits::kMaxLights);
    }
    int w = ctx.depth.width(), h = ctx.depth.height();
    if (!accum_ || accum_.width() != w || accum_.height() != h) {
        accum_ = gpu::Texture::create_2d_array(GL_R32F, w, h, int(penumbra::limits::kMaxLights));
        accum_.set_filter(GL_NEAREST, GL_NEAREST);
        for (size_t k = 0; k < accum_fbos_.size(); ++k) {
            accum_fbos_[k] = gpu::Framebuffer::create();
            accum_fbos_[k].attach_color_layer(0, accum_, int(k));
            accum_fbos_[k].attach_depth(ctx.depth); // the scene depth and its stencil
        }
        if (auto s = accum_fbos_[0].check(); !s) {
            log::error("shadow", "hh: {}", s.error().message);
            failed_ = true;
            return false;
        }
    }
    return true;
}

bool HeckbertHerfPass::upload_sample_volumes(glm::vec3 x, glm::vec3 eye) {
    Stopwatch sw;
    soup_.clear();
    int eye_caps = 0;
    for (auto& [e, c] : casters_) {
        if (!c->valid) continue;
        build_point_volume(c->adjacency, c->positions, x, c->scratch, soup_, true);
        if (options_.zpass_when_outside)
            eye_caps += cap_crossings(ShadowCaster{&c->adjacency, c->positions}, c->scratch.lit,
                                      c->scratch.point_inside, x, eye);
    }
    const bool zfail = !options_.zpass_when_outside || eye_caps != 0;
    stats_.cpu_volume_ms += sw.elapsed_ms();
    stats_.samples++, stats_.zfail_samples += zfail;
    stats_.volume_vertices += soup_.size();
    if (!soup_.empty()) {
        if (vertices_.ensure_capacity(soup_.size() * sizeof(glm::vec4)) || !vao_) {
            vao_ = gpu::VertexArray::create();
            vao_.attribute(0, 0, 4, GL_FLOAT);
            vao_.vertex_buffer(0, vertices_, 0, sizeof(glm::vec4));
        }
        vertices_.update(0, std::span<const glm::vec4>(soup_));
    }
    return zfail;
}

void HeckbertHerfPass::accumulate_light(render::FrameContext& ctx, size_t k,
                                        std::vector<glm::vec4>& packed) {
    // Receivers' bounds: which part of each light sphere can matter.
    const glm::vec3 bc = bounds_.empty() ? glm::vec3(0.0f) : 0.5f * (bounds_.min + bounds_.max);
    const float br = bounds_.empty() ? 0.0f : 0.5f * glm::length(bounds_.max - bounds_.min);
    const scene::FrameLight& light = ctx.lights[k];
    LightSamples samples;
    if (light.radius > 0.0f) {
        glm::vec3 axis;
        const float cap = visible_cap(light.position, bc, br, axis);
        const uint32_t want = std::clamp<uint32_t>(options_.samples, 1, HhOptions::kMaxSamples);
        samples = fibonacci_cap_samples(light.position, light.radius, axis, cap, want);
    } else {
        samples.centre = light.position;
        samples.normals = {glm::vec3(0.0f)}; // one sample, weight 1 (the shaders' convention)
    }
    for (size_t i = 0; i < samples.normals.size(); ++i)
        packed.push_back(glm::vec4(samples.position(i), 1.0f)),
            packed.push_back(glm::vec4(samples.normals[i], 0.0f));

    const gpu::Program& vp = ctx.shaders.get(volume_program_);
    const gpu::Program& ap = ctx.shaders.get(accumulate_program_);
    gpu::Framebuffer& accum_fbo = accum_fbos_[k];
    accum_fbo.bind_and_viewport();
    accum_fbo.clear_color(0, glm::vec4(0.0f));
    for (size_t i = 0; i < samples.normals.size(); ++i) {
        const glm::vec3 x = samples.position(i);
        const bool zfail = upload_sample_volumes(x, ctx.camera.position);
        // Count, then add this sample's weight where lit.
        glClearNamedFramebufferiv(accum_fbo.id(), GL_STENCIL, 0, std::array<GLint, 1>{0}.data());
        vp.use();
        if (vao_) vao_.bind();
        detail::count_volume_stencil(0, GLsizei(soup_.size()), zfail);
        detail::stencil_select_lit();
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE);
        ap.use();
        ap.set("u_sample_pos", x);
        ap.set("u_sample_normal", samples.normals[i]);
        depth_copy_.texture().bind(2);
        empty_vao_.bind();
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glDisable(GL_BLEND);
        glDisable(GL_STENCIL_TEST);
    }
}

void HeckbertHerfPass::resolve(render::FrameContext& ctx, std::span<const int> first,
                               std::span<const int> count) {
    const size_t n = ctx.lights.size();
    const bool per_light = options_.li_mode != LiMode::Mix;
    const bool mix = options_.li_mode != LiMode::PerLight;
    const gpu::Program& rp = ctx.shaders.get(resolve_program_);
    rp.use();
    depth_copy_.texture().bind(2);
    accum_.bind(3);
    samples_.bind_base(GL_SHADER_STORAGE_BUFFER, 4);
    empty_vao_.bind();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    // Every light's own layer, then the mix (the wedge pass's order).
    for (int pass = 0; pass < 2; ++pass) {
        if ((pass == 0 && !per_light) || (pass == 1 && !mix)) continue;
        if (pass == 1) {
            ctx.li_fbos[render::kMixLayer].bind_and_viewport();
            glEnable(GL_BLEND);
            glBlendFunc(GL_ONE, GL_ONE);
        }
        for (size_t k = 0; k < n; ++k) {
            if (pass == 0) ctx.li_fbos[k].bind_and_viewport();
            rp.set("u_layer", int(k));
            rp.set("u_first", first[k]);
            rp.set("u_count", count[k]);
            rp.set("u_scale", pass == 0 ? 255.0f : 255.0f / float(n)); // §7: 255/n
            glDrawArrays(GL_TRIANGLES, 0, 3);
        }
        glDisable(GL_BLEND);
    }
}

void HeckbertHerfPass::execute(render::FrameContext& ctx) {
    stats_ = {};
    if (!ensure_resources(ctx)) return;
    sync_casters(ctx.scene);
    // The shaders read the scene depth while the volumes depth-test against it: sample a copy.
    depth_copy_.update(ctx, false);
    const size_t n = ctx.lights.size();
    glDisable(GL_FRAMEBUFFER_SRGB);
    if (options_.li_mode != LiMode::PerLight && n > 0)
        ctx.li_fbos[render::kMixLayer].clear_color(0, glm::vec4(0.0f));
    std::vector<glm::vec4> packed;
    std::vector<int> first(n, 0), count(n, 0);
    for (size_t k = 0; k < n; ++k) {
        ctx.timer.begin(fmt::format("hh_light{}", k));
        first[k] = int(packed.size() / 2);
        accumulate_light(ctx, k, packed);
        count[k] = int(packed.size() / 2) - first[k];
        ctx.timer.end();
    }
    samples_.update(0, std::span<const glm::vec4>(packed));
    resolve(ctx, first, count);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
}

} // namespace penumbra::shadow
