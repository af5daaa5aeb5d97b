// ShadowSystem: adjacency cache per caster, then per (light, caster) pair the silhouette, the
// loops, the wedges and the cap crossings of the segment light → eye, in parallel; then a serial
// merge into the frame arrays (light order, global wedge indices, far/near hull split).
#include "penumbra/shadow/shadow_system.hpp"

#include "penumbra/core/clock.hpp"
#include "penumbra/core/limits.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/scene/components.hpp"
#include "penumbra/scene/instantiate.hpp"
#include "penumbra/shadow/frame.hpp"
#include "penumbra/shadow/li_eval.hpp"
#include "penumbra/shadow/point_volume.hpp"
#include "penumbra/shadow/visibility.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace penumbra::shadow {

struct ShadowSystem::Caster {
    uint64_t topology_version = 0;
    MeshAdjacency adjacency;
    bool valid = false;
    std::vector<glm::vec3> positions; // this frame's deformed positions (a copy: jobs read it)
    TrianglePlanes planes;
    scene::Aabb bounds;
    bool seen = false;
};

struct ShadowSystem::PairWork {
    size_t light = 0;
    Caster* caster = nullptr;
    std::vector<uint8_t> lit;
    bool light_inside = false; // the light centre is inside this closed caster
    std::vector<SilhouetteEdge> edges;
    LoopScratch loop_scratch;
    SilhouetteLoops loops;
    WedgeScratch wedge_scratch;
    WedgeOutput out;
    int eye_caps = 0;
    std::vector<glm::vec4> volume;
    double silhouette_ms = 0.0, wedge_ms = 0.0;
};

namespace {

bool segment_hits_box(glm::vec3 a, glm::vec3 b, const scene::Aabb& box) {
    if (box.empty()) return false;
    glm::vec3 d = b - a;
    float t0 = 0.0f, t1 = 1.0f;
    for (int i = 0; i < 3; ++i) {
        if (std::abs(d[i]) < 1e-30f) {
            if (a[i] < box.min[i] || a[i] > box.max[i]) return false;
            continue;
        }
        float ta = (box.min[i] - a[i]) / d[i], tb = (box.max[i] - a[i]) / d[i];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) return false;
    }
    return true;
}

// Caps of one caster that the segment a→b crosses: each is a crossing of the shadow volume's
// cap, where LI drops by one without a wedge (li_eval.hpp). The shadow module's cap_crossings
// does the counting; the bounds test skips casters the segment cannot reach.
int count_caps(const MeshAdjacency& adj, const std::vector<glm::vec3>& pos,
               const std::vector<uint8_t>& lit, bool light_inside, const scene::Aabb& bounds,
               glm::vec3 a, glm::vec3 b) {
    if (!segment_hits_box(a, b, bounds)) return 0;
    return cap_crossings(ShadowCaster{&adj, pos}, lit, light_inside, a, b);
}

// Where the LI integration of a point query starts: just off the light centre towards the point.
// The light's centre is lit and outside every wedge for radius > 0 (it lies in the sector
// opposite the penumbra), but with radius 0 every wedge plane passes through it, so a segment
// starting exactly there is degenerate. Nudged along the segment it crosses no wedge plane when
// radius = 0 (planes through c meet the line c→x only at c) and stays inside the light sphere
// otherwise.
glm::vec3 query_start(const ShadowLight& light, glm::vec3 x) {
    glm::vec3 d = x - light.centre;
    float len = glm::length(d);
    if (len <= 0.0f) return light.centre;
    float step = light.radius > 0.0f ? 0.25f * light.radius : 1e-5f * len;
    return light.centre + d * (std::min(step, 0.5f * len) / len);
}

bool near_eye(const GpuWedge& w, glm::vec3 eye, float radius) {
    return li::plane_distance(w.front, eye) <= radius &&
           li::plane_distance(w.back, eye) <= radius && li::plane_distance(w.left, eye) <= radius &&
           li::plane_distance(w.right, eye) <= radius;
}

} // namespace

ShadowSystem::ShadowSystem() = default;
ShadowSystem::~ShadowSystem() = default;

void ShadowSystem::update(ecs::Registry& reg, JobSystem& jobs, glm::vec3 eye, float near_radius) {
    Stopwatch wall;
    timings_ = {};
    frame_.wedges.clear();
    frame_.vertices.clear();
    frame_.indices.clear();
    frame_.lights.clear();
    frame_.volume_vertices.clear();
    frame_.silhouette_lines.clear();
    frame_.eye = eye;

    // Lights in file order.
    std::vector<ShadowLight> lights;
    for (ecs::Entity e : scene::lights_in_order(reg)) {
        const auto& l = reg.get<scene::SphereLight>(e);
        if (!l.enabled || lights.size() == ::penumbra::limits::kMaxLights) continue;
        lights.push_back({glm::vec3(reg.get<scene::WorldTransform>(e).value[3]),
                          std::max(0.0f, l.radius * settings_.radius_scale)});
    }

    // Casters: refresh adjacency when the topology changed, copy this frame's positions.
    for (auto& [e, c] : casters_)
        c->seen = false;
    std::vector<Caster*> active;
    Stopwatch adj_clock;
    bool rebuilt = false;
    reg.view<scene::WorldGeometry>().each([&](ecs::Entity e, scene::WorldGeometry& g) {
        if (!g.casts_shadows || g.positions.empty() || g.indices.size() < 3) return;
        auto& slot = casters_[e];
        if (!slot) slot = std::make_unique<Caster>();
        Caster& c = *slot;
        c.seen = true;
        if (c.topology_version != g.topology_version ||
            c.adjacency.vertex_count != g.positions.size()) {
            auto adj = build_adjacency(g.positions, g.indices, settings_.adjacency);
            c.topology_version = g.topology_version;
            c.valid = bool(adj);
            rebuilt = true;
            if (adj) {
                c.adjacency = std::move(*adj);
                const auto& st = c.adjacency.stats;
                log::debug("shadow",
                           "caster: {} vertices welded to {}, {} triangles, {} edges ({} open, "
                           "{} non-manifold)",
                           st.input_vertices, st.welded_vertices, st.triangles, st.edges,
                           st.open_edges, st.non_manifold_edges);
            } else {
                log::warn("shadow", "caster skipped: {}", adj.error().message);
            }
        }
        if (!c.valid) return;
        c.positions = g.positions;
        c.bounds = g.bounds;
        active.push_back(&c);
    });
    std::erase_if(casters_, [](const auto& kv) { return !kv.second->seen; });
    // Where a scene point can be this frame: every receiver and the eye (the hulls are cut
    // beyond it; see WedgeOptions::clip_hulls).
    scene::Aabb receivers;
    reg.view<scene::WorldGeometry>().each([&](const scene::WorldGeometry& g) {
        if (!g.positions.empty()) receivers.grow(g.bounds);
    });
    receivers.grow(eye);
    WedgeOptions wedge_options = settings_.wedges;
    wedge_options.receivers_min = receivers.min;
    wedge_options.receivers_max = receivers.max;
    if (rebuilt) timings_.adjacency_ms = adj_clock.elapsed_ms();
    timings_.casters = uint32_t(active.size());

    pair_casters_ = 0; // no pair of this frame yet (visibility() reads only this frame's)
    if (!settings_.enabled || lights.empty()) {
        for (const auto& l : lights)
            frame_.lights.emplace_back().light = l;
        timings_.wall_ms = wall.elapsed_ms();
        return;
    }

    // Triangle planes once per caster (shared by every light).
    size_t grain = settings_.parallel ? 1 : active.size() + 1;
    jobs.parallel_for(active.size(), grain, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i)
            compute_triangle_planes(active[i]->adjacency, active[i]->positions, active[i]->planes);
    });
    for (Caster* c : active)
        timings_.triangles += c->adjacency.triangle_count;

    // One work item per (light, caster); work items keep their buffers between frames.
    size_t npairs = lights.size() * active.size();
    while (pairs_.size() < npairs)
        pairs_.push_back(std::make_unique<PairWork>());
    for (size_t l = 0; l < lights.size(); ++l)
        for (size_t c = 0; c < active.size(); ++c) {
            PairWork& w = *pairs_[l * active.size() + c];
            w.light = l;
            w.caster = active[c];
        }
    grain = settings_.parallel ? 1 : npairs + 1;
    jobs.parallel_for(npairs, grain, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) {
            PairWork& w = *pairs_[i];
            const ShadowLight& light = lights[w.light];
            const Caster& c = *w.caster;
            Stopwatch sil;
            caster_silhouette(c.adjacency, c.positions, c.planes, light.centre, false,
                              w.loop_scratch, w.lit, w.light_inside, w.edges, w.loops);
            w.silhouette_ms = sil.elapsed_ms();
            Stopwatch wed;
            w.out.clear();
            if (settings_.build_wedges) {
                build_wedges(c.adjacency, c.positions, w.loops, light, wedge_options,
                             w.wedge_scratch, w.out);
                w.eye_caps = count_caps(c.adjacency, c.positions, w.lit, w.light_inside, c.bounds,
                                        query_start(light, eye), eye);
            }
            w.volume.clear();
            if (settings_.build_volumes)
                append_shadow_volume(c.adjacency, c.positions, w.lit, w.light_inside, w.edges,
                                     light.centre, w.volume);
            w.wedge_ms = wed.elapsed_ms();
        }
    });

    pair_casters_ = active.size();

    // Merge per light, in light order; split hull triangles into far (front faces, z-tested)
    // and near (back faces, no depth test: the camera may be inside).
    Stopwatch merge;
    std::vector<uint8_t>& near_flags = near_flags_;
    for (size_t l = 0; l < lights.size(); ++l) {
        LightShadowRange range;
        range.light = lights[l];
        range.wedge_first = uint32_t(frame_.wedges.size());
        int caps = 0;
        range.volume_first = uint32_t(frame_.volume_vertices.size());
        for (size_t c = 0; c < active.size(); ++c) {
            const PairWork& w = *pairs_[l * active.size() + c];
            frame_.volume_vertices.insert(frame_.volume_vertices.end(), w.volume.begin(),
                                          w.volume.end());
            timings_.silhouette_ms += w.silhouette_ms;
            timings_.wedge_ms += w.wedge_ms;
            range.silhouette_edges += uint32_t(w.edges.size());
            range.stats += w.out.stats;
            caps += w.eye_caps;
            frame_.wedges.insert(frame_.wedges.end(), w.out.gpu_wedges.begin(),
                                 w.out.gpu_wedges.end());
            for (const Wedge& wd : w.out.wedges)
                if (wd.kind == WedgeKind::Edge)
                    frame_.silhouette_lines.insert(frame_.silhouette_lines.end(), {wd.a, wd.b});
        }
        range.wedge_count = uint32_t(frame_.wedges.size()) - range.wedge_first;
        range.volume_count = uint32_t(frame_.volume_vertices.size()) - range.volume_first;
        const GpuWedge* lw = frame_.wedges.data() + range.wedge_first;
        near_flags.assign(range.wedge_count, 0);
        for (uint32_t i = 0; i < range.wedge_count; ++i)
            near_flags[i] = near_eye(lw[i], eye, near_radius);
        // The clear value: the camera's hard shadow-volume count (li_eval.hpp); each pixel adds
        // its wedges' quad crossings and corrections.
        range.eye_li = li::li_clear_value(caps);
        // Every hull vertex once, its wedge index made global; then the triangles, far hulls
        // first, then near ones.
        std::vector<uint32_t>& vertex_base = vertex_base_;
        vertex_base.assign(active.size(), 0);
        {
            uint32_t base = range.wedge_first;
            for (size_t c = 0; c < active.size(); ++c) {
                const PairWork& w = *pairs_[l * active.size() + c];
                vertex_base[c] = uint32_t(frame_.vertices.size());
                for (GpuWedgeVertex g : w.out.hull_vertices) {
                    g.wedge += base;
                    frame_.vertices.push_back(g);
                }
                base += uint32_t(w.out.gpu_wedges.size());
            }
        }
        for (int pass = 0; pass < 2; ++pass) {
            const uint32_t first = uint32_t(frame_.indices.size());
            for (size_t c = 0; c < active.size(); ++c) {
                const PairWork& w = *pairs_[l * active.size() + c];
                const auto& hi = w.out.hull_indices;
                const uint32_t vb = vertex_base[c];
                for (size_t t = 0; t + 2 < hi.size(); t += 3) {
                    const uint32_t wedge = frame_.vertices[vb + hi[t]].wedge; // global
                    if (near_flags[wedge - range.wedge_first] != pass) continue;
                    frame_.indices.insert(frame_.indices.end(),
                                          {vb + hi[t], vb + hi[t + 1], vb + hi[t + 2]});
                }
            }
            const uint32_t count = uint32_t(frame_.indices.size()) - first;
            (pass == 0 ? range.far_first : range.near_first) = first;
            (pass == 0 ? range.far_count : range.near_count) = count;
        }
        timings_.silhouette_edges += range.silhouette_edges;
        timings_.wedges += range.wedge_count;
        frame_.lights.push_back(range);
    }
    timings_.merge_ms = merge.elapsed_ms();
    timings_.wall_ms = wall.elapsed_ms();
}

float ShadowSystem::visibility(size_t light, glm::vec3 p) const {
    if (light >= frame_.lights.size()) return 1.0f;
    const LightShadowRange& r = frame_.lights[light];
    glm::vec3 start = query_start(r.light, p);
    // The caps along light -> p, from the facing each (light, caster) pair found this frame.
    int caps = 0;
    for (size_t i = 0; i < pair_casters_; ++i) {
        const PairWork& w = *pairs_[light * pair_casters_ + i];
        const Caster& c = *w.caster;
        caps += count_caps(c.adjacency, c.positions, w.lit, w.light_inside, c.bounds, start, p);
    }
    return li::light_visibility(frame_.wedges.data() + r.wedge_first, r.wedge_count, start, p, caps,
                                settings_.falloff);
}

} // namespace penumbra::shadow
