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

// One light over a set of casters, run inline.
struct LightRun {
    std::vector<ShadowCaster> casters;
    std::vector<TrianglePlanes> planes;
    LightScratch scratch;
    LightShadow out;
    ShadowOptions options;

    void run(const std::vector<const Caster*>& cs, const ShadowLight& light) {
        casters.clear();
        for (const Caster* c : cs)
            casters.push_back(c->view());
        planes.resize(casters.size());
        for (size_t i = 0; i < casters.size(); ++i)
            compute_triangle_planes(*casters[i].adjacency, casters[i].positions, planes[i]);
        LightShadowJob job;
        job.casters = casters;
        job.planes = planes;
        job.light = light;
        job.options = &options;
        job.scratch = &scratch;
        job.output = &out;
        run_light_shadow_job(job);
    }
    const std::vector<GpuWedge>& gpu() const { return out.wedges.gpu_wedges; }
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
