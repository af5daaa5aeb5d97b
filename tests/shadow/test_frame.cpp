// The per-frame pipeline: several lights and casters on the job system give exactly what the
// inline run gives, a steady frame reuses every buffer (no heap growth), and the reference
// silhouette switch builds the same wedges.
#include "helpers.hpp"

#include <glm/geometric.hpp>

#include "penumbra/core/check.hpp"

#include <algorithm>
#include <cstring>
#include <tuple>

namespace penumbra::shadow::test {
namespace {

struct Scene {
    std::vector<std::unique_ptr<Caster>> owned;
    std::vector<ShadowCaster> casters;
    std::vector<ShadowLight> lights;
    Scene() {
        owned.push_back(std::make_unique<Caster>(humanoid_blob(glm::vec3(0, 0, -1), 2.0f)));
        owned.push_back(std::make_unique<Caster>(torus(glm::vec3(2, 0, 0), 0.8f, 0.3f, 32, 12)));
        owned.push_back(std::make_unique<Caster>(box(glm::vec3(-3, -1, -1), glm::vec3(-2, 1, 0))));
        for (const auto& c : owned)
            casters.push_back(c->view());
        lights = {{{0, 0, 6}, 0.5f}, {{4, 2, 5}, 1.0f}, {{-3, -2, 4}, 0.2f}, {{1, 4, 3}, 0.0f}};
    }
};

bool same_bytes(const void* a, const void* b, size_t n) {
    return n == 0 || std::memcmp(a, b, n) == 0;
}

TEST(ShadowFrame, ParallelLightsMatchTheInlineRun) {
    Scene s;
    ShadowOptions opt;
    JobSystem inline_jobs(0), pool(1);
    ShadowFrame a, b;
    build_shadow_frame(inline_jobs, s.casters, s.lights, opt, a);
    build_shadow_frame(pool, s.casters, s.lights, opt, b);
    ASSERT_EQ(a.lights.size(), s.lights.size());
    ASSERT_EQ(b.lights.size(), s.lights.size());
    for (size_t l = 0; l < s.lights.size(); ++l) {
        const WedgeOutput& x = a.lights[l].wedges;
        const WedgeOutput& y = b.lights[l].wedges;
        EXPECT_GT(x.gpu_wedges.size(), 0u);
        ASSERT_EQ(x.gpu_wedges.size(), y.gpu_wedges.size());
        EXPECT_TRUE(same_bytes(x.gpu_wedges.data(), y.gpu_wedges.data(),
                               x.gpu_wedges.size() * sizeof(GpuWedge)));
        ASSERT_EQ(x.hull_vertices.size(), y.hull_vertices.size());
        EXPECT_TRUE(same_bytes(x.hull_vertices.data(), y.hull_vertices.data(),
                               x.hull_vertices.size() * sizeof(GpuWedgeVertex)));
        EXPECT_EQ(x.hull_indices, y.hull_indices);
        // Per-caster bookkeeping covers the light's wedges exactly once.
        uint32_t total = 0;
        for (const CasterShadow& cs : a.lights[l].casters) {
            EXPECT_EQ(cs.first_wedge, total);
            total += cs.wedge_count;
        }
        EXPECT_EQ(total, x.wedges.size());
        EXPECT_GE(a.lights[l].timings.silhouette_ms, 0.0);
    }
}

TEST(ShadowFrame, SteadyFramesReuseEveryBuffer) {
    Scene s;
    ShadowOptions opt;
    JobSystem pool(1);
    ShadowFrame f;
    build_shadow_frame(pool, s.casters, s.lights, opt, f);
    build_shadow_frame(pool, s.casters, s.lights, opt, f);
    struct Seen {
        const void* p;
        size_t cap;
    };
    auto snapshot = [&] {
        std::vector<Seen> v;
        for (const TrianglePlanes& p : f.planes)
            v.push_back({p.d.data(), p.d.capacity()});
        for (const LightShadow& l : f.lights) {
            v.push_back({l.wedges.wedges.data(), l.wedges.wedges.capacity()});
            v.push_back({l.wedges.gpu_wedges.data(), l.wedges.gpu_wedges.capacity()});
            v.push_back({l.wedges.hull_vertices.data(), l.wedges.hull_vertices.capacity()});
            v.push_back({l.wedges.hull_indices.data(), l.wedges.hull_indices.capacity()});
            for (const CasterShadow& c : l.casters) {
                v.push_back({c.lit.data(), c.lit.capacity()});
                v.push_back({c.silhouette.data(), c.silhouette.capacity()});
                v.push_back({c.loops.vertices.data(), c.loops.vertices.capacity()});
            }
        }
        for (const LightScratch& sc : f.scratch) {
            v.push_back({sc.loops.out_head.data(), sc.loops.out_head.capacity()});
            v.push_back({sc.wedges.elements.data(), sc.wedges.elements.capacity()});
            v.push_back({sc.wedges.joints.data(), sc.wedges.joints.capacity()});
        }
        return v;
    };
    auto before = snapshot();
    build_shadow_frame(pool, s.casters, s.lights, opt, f);
    auto after = snapshot();
    ASSERT_EQ(before.size(), after.size());
    for (size_t i = 0; i < before.size(); ++i) {
        EXPECT_EQ(before[i].p, after[i].p) << "buffer " << i << " moved";
        EXPECT_EQ(before[i].cap, after[i].cap) << "buffer " << i << " grew";
    }
}

TEST(ShadowFrame, ReferenceSilhouettesBuildTheSameWedges) {
    Scene s;
    JobSystem pool(1);
    ShadowOptions fast, ref;
    ref.reference_silhouettes = true;
    ShadowFrame a, b;
    build_shadow_frame(pool, s.casters, s.lights, fast, a);
    build_shadow_frame(pool, s.casters, s.lights, ref, b);
    for (size_t l = 0; l < s.lights.size(); ++l) {
        const auto& x = a.lights[l];
        const auto& y = b.lights[l];
        EXPECT_EQ(x.silhouette_edges, y.silhouette_edges);
        ASSERT_EQ(x.wedges.gpu_wedges.size(), y.wedges.gpu_wedges.size());
        // Edge order differs between the two paths, so loops may start elsewhere: compare the
        // sets of wedges through their planes.
        auto key = [](const GpuWedge& w) {
            return std::tuple(w.front.x, w.front.y, w.front.z, w.front.w, w.left.x, w.left.w);
        };
        std::vector<std::tuple<float, float, float, float, float, float>> kx, ky;
        for (const GpuWedge& w : x.wedges.gpu_wedges)
            kx.push_back(key(w));
        for (const GpuWedge& w : y.wedges.gpu_wedges)
            ky.push_back(key(w));
        std::sort(kx.begin(), kx.end());
        std::sort(ky.begin(), ky.end());
        EXPECT_EQ(kx, ky);
    }
}

TEST(ShadowFrame, ContractViolationsThrowInTests) {
    Scene s;
    std::vector<glm::vec3> short_positions(3);
    std::vector<ShadowCaster> bad = {ShadowCaster{s.casters[0].adjacency, short_positions}};
    JobSystem inline_jobs(0);
    ShadowFrame f;
    EXPECT_THROW(build_shadow_frame(inline_jobs, bad, s.lights, ShadowOptions{}, f),
                 ContractViolation);
}

} // namespace
} // namespace penumbra::shadow::test
