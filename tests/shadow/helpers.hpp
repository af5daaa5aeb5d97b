// Shared helpers of the shadow tests: build a caster from a test mesh, run one light.
#pragma once

#include "meshes.hpp"

#include "penumbra/shadow/adjacency.hpp"
#include "penumbra/shadow/frame.hpp"
#include "penumbra/shadow/reference.hpp"
#include "penumbra/shadow/visibility.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

namespace penumbra::shadow::test {

// A mesh with its adjacency, usable as a ShadowCaster.
struct Caster {
    TestMesh mesh;
    MeshAdjacency adjacency;
    explicit Caster(TestMesh m, const AdjacencyOptions& opt = {}) : mesh(std::move(m)) {
        auto r = build_adjacency(mesh.positions, mesh.indices, opt);
        EXPECT_TRUE(r.has_value()) << (r ? "" : r.error().message);
        if (r) adjacency = std::move(*r);
    }
    ShadowCaster view() const { return ShadowCaster{&adjacency, mesh.positions}; }
};

// One light over a set of casters, through the frame pipeline (build_shadow_frame), inline.
// `wedges` is the light's output of every caster, concatenated in caster order, as the frame's
// GPU arrays are.
struct LightRun {
    std::vector<ShadowCaster> casters;
    ShadowFrame frame;
    BuildSettings options;
    WedgeOutput wedges;
    LightShadow out;

    void run(const std::vector<const Caster*>& cs, const ShadowLight& light,
             glm::vec3 eye = glm::vec3(0.0f)) {
        casters.clear();
        for (const Caster* c : cs)
            casters.push_back(c->view());
        JobSystem inline_jobs(0);
        build_shadow_frame(inline_jobs, casters, {&light, 1}, {eye, 0.0f}, options, frame);
        out = frame.lights[0];
        wedges.clear();
        for (const CasterShadow& c : out.casters) {
            const WedgeOutput& w = c.wedges;
            const uint32_t wedge_base = uint32_t(wedges.gpu_wedges.size());
            const uint32_t vertex_base = uint32_t(wedges.hull_vertices.size());
            wedges.wedges.insert(wedges.wedges.end(), w.wedges.begin(), w.wedges.end());
            wedges.gpu_wedges.insert(wedges.gpu_wedges.end(), w.gpu_wedges.begin(),
                                     w.gpu_wedges.end());
            for (GpuWedgeVertex v : w.hull_vertices) {
                v.wedge += wedge_base;
                wedges.hull_vertices.push_back(v);
            }
            for (uint32_t i : w.hull_indices)
                wedges.hull_indices.push_back(i + vertex_base);
            wedges.hull_faces.insert(wedges.hull_faces.end(), w.hull_faces.begin(),
                                     w.hull_faces.end());
            wedges.stats += w.stats;
            wedges.loop_count += w.loop_count;
        }
    }
    const std::vector<GpuWedge>& gpu() const { return wedges.gpu_wedges; }
    bool inside_any_wedge(glm::vec3 p) const {
        for (const GpuWedge& w : gpu())
            if (li::wedge_contains(w, p)) return true;
        return false;
    }
    // LI at p from the light centre (caps counted), unclamped.
    float li_from_light(glm::vec3 p, bool falloff = false) const {
        return eye_visibility(out, casters, p, falloff);
    }
    // LI at p reached from e (whose LI comes from the light centre), unclamped.
    float li_via(glm::vec3 e, glm::vec3 p, bool falloff = false) const {
        return path_visibility(out, casters, li_from_light(e, falloff), e, p, falloff);
    }
};

inline RayOccluders occluders_of(const std::vector<const Caster*>& cs) {
    RayOccluders occ;
    for (const Caster* c : cs)
        occ.add(c->mesh.positions, c->mesh.indices);
    return occ;
}

} // namespace penumbra::shadow::test
