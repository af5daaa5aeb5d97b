// The per-frame pipeline: several lights and casters on the job system give exactly what the
// inline run gives, split by pairs or by lights; the merged arrays cover every pair's output
// exactly once; a steady frame reuses every buffer (no heap growth); the reference silhouette
// switch builds the same wedges.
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

const ShadowView kView{glm::vec3(0.5f, 0.3f, 9.0f), 0.1f};

// The frames' GPU arrays and ranges are the same bytes.
void expect_same_frames(const ShadowFrame& a, const ShadowFrame& b) {
    const FrameShadows& x = a.merged;
    const FrameShadows& y = b.merged;
    ASSERT_EQ(x.wedges.size(), y.wedges.size());
    EXPECT_TRUE(same_bytes(x.wedges.data(), y.wedges.data(), x.wedges.size() * sizeof(GpuWedge)));
    ASSERT_EQ(x.vertices.size(), y.vertices.size());
    EXPECT_TRUE(same_bytes(x.vertices.data(), y.vertices.data(),
                           x.vertices.size() * sizeof(GpuWedgeVertex)));
    EXPECT_EQ(x.indices, y.indices);
    EXPECT_EQ(x.volume_vertices, y.volume_vertices);
    ASSERT_EQ(x.lights.size(), y.lights.size());
    for (size_t l = 0; l < x.lights.size(); ++l) {
        EXPECT_EQ(x.lights[l].wedge_first, y.lights[l].wedge_first);
        EXPECT_EQ(x.lights[l].far_count, y.lights[l].far_count);
        EXPECT_EQ(x.lights[l].near_count, y.lights[l].near_count);
        EXPECT_EQ(x.lights[l].eye_li, y.lights[l].eye_li);
    }
}

TEST(ShadowFrame, ParallelPairsMatchTheInlineRun) {
    Scene s;
    BuildSettings opt;
    opt.build_volumes = true;
    JobSystem inline_jobs(0), pool(1);
    ShadowFrame a, b;
    build_shadow_frame(inline_jobs, s.casters, s.lights, kView, opt, a);
    build_shadow_frame(pool, s.casters, s.lights, kView, opt, b);
    ASSERT_EQ(a.merged.lights.size(), s.lights.size());
    expect_same_frames(a, b);
    // The ranges cover the frame's wedges, hull triangles and volumes exactly once, in light
    // order, each light's the concatenation of its pairs'.
    uint32_t wedges = 0, volume = 0, triangles = 0;
    for (size_t l = 0; l < s.lights.size(); ++l) {
        const LightShadowRange& r = a.merged.lights[l];
        EXPECT_GT(r.wedge_count, 0u);
        EXPECT_EQ(r.wedge_first, wedges);
        EXPECT_EQ(r.volume_first, volume);
        EXPECT_EQ(r.far_first, triangles * 3);
        EXPECT_EQ(r.near_first, r.far_first + r.far_count);
        uint32_t pair_wedges = 0, pair_triangles = 0;
        for (const CasterShadow& cs : a.lights[l].casters) {
            pair_wedges += uint32_t(cs.wedges.gpu_wedges.size());
            pair_triangles += uint32_t(cs.wedges.hull_indices.size() / 3);
        }
        EXPECT_EQ(r.wedge_count, pair_wedges);
        EXPECT_EQ(r.far_count + r.near_count, pair_triangles * 3);
        wedges += r.wedge_count;
        volume += r.volume_count;
        triangles += pair_triangles;
    }
    EXPECT_EQ(wedges, a.merged.wedges.size());
    EXPECT_EQ(volume, a.merged.volume_vertices.size());
    EXPECT_EQ(triangles * 3, a.merged.indices.size());
    EXPECT_EQ(a.timings.wedges, wedges);
    // Every stage was timed (four lights, three casters: each stage does real work).
    for (double ms : {a.timings.planes_ms, a.timings.silhouette_ms, a.timings.wedge_ms,
                      a.timings.merge_ms, a.timings.wall_ms})
        EXPECT_GT(ms, 0.0);
    EXPECT_GE(a.timings.wall_ms, a.timings.planes_ms + a.timings.merge_ms);
    // Every hull vertex names a wedge of its own light.
    for (const LightShadowRange& r : a.merged.lights)
        for (uint32_t i = r.far_first; i < r.near_first + r.near_count; ++i) {
            const uint32_t w = a.merged.vertices[a.merged.indices[i]].wedge;
            ASSERT_GE(w, r.wedge_first);
            ASSERT_LT(w, r.wedge_first + r.wedge_count);
        }
}

TEST(ShadowFrame, SplittingByLightsGivesTheSameFrame) {
    Scene s;
    BuildSettings pairs, lights;
    lights.split = JobSplit::Lights;
    JobSystem pool(1);
    ShadowFrame a, b;
    build_shadow_frame(pool, s.casters, s.lights, kView, pairs, a);
    build_shadow_frame(pool, s.casters, s.lights, kView, lights, b);
    expect_same_frames(a, b);
}

TEST(ShadowFrame, SteadyFramesReuseEveryBuffer) {
    Scene s;
    BuildSettings opt;
    JobSystem pool(1);
    ShadowFrame f;
    build_shadow_frame(pool, s.casters, s.lights, kView, opt, f);
    build_shadow_frame(pool, s.casters, s.lights, kView, opt, f);
    struct Seen {
        const void* p;
        size_t cap;
    };
    auto snapshot = [&] {
        std::vector<Seen> v;
        for (const TrianglePlanes& p : f.planes)
            v.push_back({p.d.data(), p.d.capacity()});
        for (const LightShadow& l : f.lights)
            for (const CasterShadow& c : l.casters) {
                v.push_back({c.lit.data(), c.lit.capacity()});
                v.push_back({c.silhouette.data(), c.silhouette.capacity()});
                v.push_back({c.loops.vertices.data(), c.loops.vertices.capacity()});
                v.push_back({c.wedges.wedges.data(), c.wedges.wedges.capacity()});
                v.push_back({c.wedges.gpu_wedges.data(), c.wedges.gpu_wedges.capacity()});
                v.push_back({c.wedges.hull_vertices.data(), c.wedges.hull_vertices.capacity()});
                v.push_back({c.wedges.hull_indices.data(), c.wedges.hull_indices.capacity()});
            }
        for (const PairScratch& sc : f.scratch) {
            v.push_back({sc.loops.out_head.data(), sc.loops.out_head.capacity()});
            v.push_back({sc.wedges.points.data(), sc.wedges.points.capacity()});
            v.push_back({sc.wedges.joined.data(), sc.wedges.joined.capacity()});
        }
        const FrameShadows& m = f.merged;
        v.push_back({m.wedges.data(), m.wedges.capacity()});
        v.push_back({m.vertices.data(), m.vertices.capacity()});
        v.push_back({m.indices.data(), m.indices.capacity()});
        v.push_back({m.lights.data(), m.lights.capacity()});
        v.push_back({m.silhouette_lines.data(), m.silhouette_lines.capacity()});
        return v;
    };
    auto before = snapshot();
    build_shadow_frame(pool, s.casters, s.lights, kView, opt, f);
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
    BuildSettings fast, ref;
    ref.reference_silhouettes = true;
    ShadowFrame a, b;
    build_shadow_frame(pool, s.casters, s.lights, kView, fast, a);
    build_shadow_frame(pool, s.casters, s.lights, kView, ref, b);
    for (size_t l = 0; l < s.lights.size(); ++l) {
        const auto& x = a.merged.lights[l];
        const auto& y = b.merged.lights[l];
        EXPECT_EQ(x.silhouette_edges, y.silhouette_edges);
        ASSERT_EQ(x.wedge_count, y.wedge_count);
        // Edge order differs between the two paths, so loops may start elsewhere: compare the
        // sets of wedges through their planes.
        auto key = [](const GpuWedge& w) {
            return std::tuple(w.front.x, w.front.y, w.front.z, w.front.w, w.left.x, w.left.w);
        };
        std::vector<std::tuple<float, float, float, float, float, float>> kx, ky;
        for (uint32_t i = 0; i < x.wedge_count; ++i)
            kx.push_back(key(a.merged.wedges[x.wedge_first + i]));
        for (uint32_t i = 0; i < y.wedge_count; ++i)
            ky.push_back(key(b.merged.wedges[y.wedge_first + i]));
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
    EXPECT_THROW(build_shadow_frame(inline_jobs, bad, s.lights, kView, BuildSettings{}, f),
                 ContractViolation);
}

} // namespace
} // namespace penumbra::shadow::test
