// ShadowSystem: the adjacency cache per caster, this frame's positions and bounds, the
// receivers' box, then the shadow module's frame pipeline.
#include "penumbra/shadow/shadow_system.hpp"

#include "penumbra/core/clock.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/scene/components.hpp"
#include "penumbra/shadow/visibility.hpp"

#include <algorithm>

namespace penumbra::shadow {

struct ShadowSystem::Caster {
    uint64_t topology_version = 0;
    MeshAdjacency adjacency;
    bool valid = false;
    // This frame's deformed positions, a copy: visibility() reads them after the registry has
    // moved on (the game's rules run before the next skinning).
    std::vector<glm::vec3> positions;
    scene::Aabb bounds;
    bool seen = false;
};

namespace {

// Adjacency for a new topology; logs what it found, or why the caster is skipped.
bool rebuild_adjacency(const scene::WorldGeometry& g, const AdjacencyOptions& options,
                       MeshAdjacency& out) {
    auto adj = build_adjacency(g.positions, g.indices, options);
    if (!adj) {
        log::warn("shadow", "caster skipped: {}", adj.error().message);
        return false;
    }
    out = std::move(*adj);
    const auto& st = out.stats;
    log::debug("shadow",
               "caster: {} vertices welded to {}, {} triangles, {} edges ({} open, {} "
               "non-manifold)",
               st.input_vertices, st.welded_vertices, st.triangles, st.edges, st.open_edges,
               st.non_manifold_edges);
    return true;
}

} // namespace

ShadowSystem::ShadowSystem() = default;
ShadowSystem::~ShadowSystem() = default;

void ShadowSystem::gather_casters(ecs::Registry& reg, glm::vec3 eye) {
    for (auto& [e, c] : casters_)
        c->seen = false;
    active_.clear();
    Stopwatch adjacency_clock;
    bool rebuilt = false;
    reg.view<scene::WorldGeometry>().each([&](ecs::Entity e, scene::WorldGeometry& g) {
        if (!g.casts_shadows || g.positions.empty() || g.indices.size() < 3) return;
        auto& slot = casters_[e];
        if (!slot) slot = std::make_unique<Caster>();
        Caster& c = *slot;
        c.seen = true;
        if (c.topology_version != g.topology_version ||
            c.adjacency.vertex_count != g.positions.size()) {
            c.topology_version = g.topology_version;
            c.valid = rebuild_adjacency(g, settings_.adjacency, c.adjacency);
            rebuilt = true;
        }
        if (!c.valid) return;
        c.positions = g.positions;
        c.bounds = g.bounds;
        active_.push_back({&c.adjacency, c.positions, c.bounds.min, c.bounds.max});
    });
    std::erase_if(casters_, [](const auto& kv) { return !kv.second->seen; });
    frame_.timings.adjacency_ms = rebuilt ? adjacency_clock.elapsed_ms() : 0.0;

    // Where a scene point can be this frame: every receiver and the eye (the hulls are cut
    // beyond it; WedgeOptions::clip_hulls).
    scene::Aabb receivers;
    reg.view<scene::WorldGeometry>().each([&](const scene::WorldGeometry& g) {
        if (!g.positions.empty()) receivers.grow(g.bounds);
    });
    receivers.grow(eye);
    frame_settings_ = settings_;
    frame_settings_.wedges.receivers_min = receivers.min;
    frame_settings_.wedges.receivers_max = receivers.max;
}

void ShadowSystem::update(ecs::Registry& reg, JobSystem& jobs,
                          std::span<const scene::FrameLight> lights, glm::vec3 eye,
                          float near_radius) {
    Stopwatch wall;
    lights_.clear();
    for (const scene::FrameLight& l : lights)
        lights_.push_back({l.position, l.radius});
    gather_casters(reg, eye);
    const double adjacency_ms = frame_.timings.adjacency_ms;
    build_shadow_frame(jobs, active_, lights_, {eye, near_radius}, frame_settings_, frame_);
    frame_.timings.adjacency_ms = adjacency_ms;
    frame_.timings.wall_ms = wall.elapsed_ms();
}

float ShadowSystem::visibility(size_t light, glm::vec3 p) const {
    if (light >= frame_.lights.size()) return 1.0f;
    if (settings_.build_exact) {
        const LightShadow& ls = frame_.lights[light];
        const LightShadowRange& r = frame_.merged.lights[light];
        const int h = cap_crossings(ls, active_, ls.light.centre, p);
        return exact_visibility(
            p, ls.light, std::span(frame_.merged.exact_edges).subspan(r.exact_first, r.exact_count),
            h, {.samples = li_.exact_samples, .closed_form = li_.exact_closed_form});
    }
    return point_visibility(frame_.lights[light], active_, p, li_.falloff);
}

} // namespace penumbra::shadow
