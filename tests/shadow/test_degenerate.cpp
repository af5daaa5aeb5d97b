// Robustness: randomized and degenerate input must give finite wedges and hulls, and an
// unclamped LI that is finite and within what its terms allow, which the clamp then brings into
// [0, 1]: zero-area triangles, collinear silhouette edges, edges along the light direction, a
// light inside a caster, a light larger than (or containing) the caster, a light at a vertex,
// open random soups, non-finite deformed positions.
#include "helpers.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace penumbra::shadow::test {
namespace {

bool finite4(glm::vec4 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

// `outside` (when given) counts the points whose LI was outside [0, 1] before the clamp.
void expect_sane(const char* name, const std::vector<const Caster*>& cs, const ShadowLight& light,
                 uint64_t seed, int* outside = nullptr) {
    LightRun run;
    run.run(cs, light);
    for (const GpuWedge& w : run.gpu()) {
        for (glm::vec4 v : {w.front, w.back, w.left, w.right, w.quad, w.edge, w.cut_left,
                            w.cut_right, w.left_dir, w.right_dir, w.edge_dir, w.recip})
            ASSERT_TRUE(finite4(v)) << name;
    }
    for (const GpuWedgeVertex& v : run.wedges.hull_vertices)
        ASSERT_TRUE(finite4(v.position)) << name;
    const auto& g = run.gpu();
    const glm::vec3 e = light.centre + glm::vec3(0, 0, 0.01f);
    Rng rng(seed);
    for (int i = 0; i < 300; ++i) {
        const glm::vec3 p = light.centre + rng.in_box(glm::vec3(-6), glm::vec3(6));
        const bool falloff = i % 2 == 0;
        SCOPED_TRACE(testing::Message() << name << ", point " << i);
        // LI(p) = 1 - caps + sum of the wedges' corrections s - h (li_eval.hpp), with s in
        // [0, 1] and h in {0, 1}: a wedge on the lit side of its quad (h = 1) can take at most
        // 1 off, one on the shadow side (h = 0) add at most 1, the rest add nothing.
        const int caps = cap_crossings(run.out, run.casters, light.centre, p);
        int lit_side = 0, shadow_side = 0;
        for (const GpuWedge& w : g)
            if (li::wedge_corrects(w, p)) ++(li::quad_side(w, p) > 0.0f ? lit_side : shadow_side);
        const float hard = 1.0f - float(caps);
        const float slack = 1e-5f * float(1 + lit_side + shadow_side); // float sums
        const float li = eye_visibility(run.out, run.casters, p, falloff);
        ASSERT_TRUE(std::isfinite(li));
        ASSERT_GE(li, hard - float(lit_side) - slack) << caps << " caps, " << lit_side << " lit";
        ASSERT_LE(li, hard + float(shadow_side) + slack)
            << caps << " caps, " << shadow_side << " shadowed";
        if (outside) *outside += li < 0.0f || li > 1.0f;
        // The game's query is exactly that value clamped.
        EXPECT_EQ(point_visibility(run.out, run.casters, p, falloff), std::clamp(li, 0.0f, 1.0f));
        // One pixel of the LI pass (camera near the light centre, clear value 1), unclamped:
        // each wedge adds its quad crossing (-1, 0 or 1) and its correction (at most 1 off 0).
        float pixel = 1.0f, reach = 0.0f;
        for (const GpuWedge& w : g) {
            pixel += li::pixel_contribution(w, e, p, falloff);
            reach +=
                std::abs(li::quad_crossing(w, e, p)) + (li::wedge_corrects(w, p) ? 1.0f : 0.0f);
        }
        ASSERT_TRUE(std::isfinite(pixel));
        ASSERT_LE(std::abs(pixel - 1.0f), reach + 1e-5f * (1.0f + reach));
        EXPECT_EQ(li::segment_visibility(g.data(), uint32_t(g.size()), 1.0f, e, p, falloff),
                  std::clamp(pixel, 0.0f, 1.0f));
    }
}

TEST(ShadowDegenerate, ZeroAreaTrianglesAndDuplicates) {
    TestMesh m = box(glm::vec3(-1), glm::vec3(1));
    // Zero-area slivers glued along an edge, and a duplicated triangle.
    m.positions.push_back({-1, -1, 1});
    m.positions.push_back({0, -1, 1});
    m.positions.push_back({1, -1, 1});
    uint32_t b = uint32_t(m.positions.size()) - 3;
    m.indices.insert(m.indices.end(), {b, b + 1, b + 2, b + 2, b + 1, b});
    m.indices.insert(m.indices.end(), {m.indices[0], m.indices[1], m.indices[2]});
    Caster c(m);
    EXPECT_GE(c.adjacency.stats.degenerate_triangles, 2u);
    int outside = 0;
    for (float r : {0.0f, 0.3f, 2.0f})
        expect_sane("zero-area", {&c}, ShadowLight{{0.3f, 0.2f, 4.0f}, r}, 1, &outside);
    EXPECT_GT(outside, 0); // behind the doubled cap LI is -1: only the clamp makes it 0
}

TEST(ShadowDegenerate, CollinearSilhouetteEdges) {
    Caster c(grid_box(glm::vec3(-1), glm::vec3(1), 6)); // every box edge split into 6
    for (float r : {0.0f, 0.2f, 1.5f}) {
        LightRun run;
        run.run({&c}, ShadowLight{{0.2f, 0.1f, 5.0f}, r});
        EXPECT_GT(run.wedges.stats.side_fallbacks, 0u); // collinear joints take the fallback
        expect_sane("collinear", {&c}, ShadowLight{{0.2f, 0.1f, 5.0f}, r}, 2);
    }
}

TEST(ShadowDegenerate, EdgesAlongTheLightDirection) {
    Caster c(box(glm::vec3(-1), glm::vec3(1)));
    // The light on the extension of the vertical edge x = y = 1: it projects to a point.
    for (float r : {0.0f, 0.2f, 1.0f}) {
        ShadowLight l{{1.0f, 1.0f, 6.0f}, r};
        LightRun run;
        run.run({&c}, l);
        expect_sane("parallel", {&c}, l, 3);
    }
    // A light at a vertex of the caster.
    expect_sane("light at a vertex", {&c}, ShadowLight{{1.0f, 1.0f, 1.0f}, 0.3f}, 4);
}

TEST(ShadowDegenerate, LightInsideOrLargerThanTheCaster) {
    Caster c(uv_sphere(glm::vec3(0), 1.0f, 16, 8));
    // Inside: every triangle faces away, so no silhouette (documented: the caster then casts
    // nothing, as with stencil shadow volumes).
    LightRun inside;
    inside.run({&c}, ShadowLight{{0.1f, 0.2f, 0.0f}, 0.3f});
    EXPECT_EQ(inside.frame.merged.lights[0].silhouette_edges, 0u);
    expect_sane("inside", {&c}, ShadowLight{{0.1f, 0.2f, 0.0f}, 0.3f}, 5);
    // Much larger than the caster, and containing it.
    expect_sane("huge light", {&c}, ShadowLight{{0.0f, 0.5f, 4.0f}, 3.5f}, 6);
    expect_sane("containing", {&c}, ShadowLight{{0.0f, 0.5f, 2.0f}, 6.0f}, 7);
}

TEST(ShadowDegenerate, RandomOpenSoups) {
    int outside = 0;
    for (uint64_t seed = 1; seed <= 6; ++seed) {
        Rng rng(seed);
        TestMesh soup;
        for (int t = 0; t < 80; ++t) {
            glm::vec3 base = rng.in_box(glm::vec3(-1), glm::vec3(1));
            append(soup,
                   triangle(base, base + 0.6f * rng.on_sphere(), base + 0.6f * rng.on_sphere()));
        }
        for (glm::vec3& p : soup.positions)
            p = glm::round(p * 3.0f) / 3.0f; // shared, collapsed
        Caster c(soup);
        expect_sane("soup", {&c}, ShadowLight{rng.on_sphere() * 5.0f, rng.uniform(0.0f, 2.0f)},
                    seed, &outside);
    }
    EXPECT_GT(outside, 0); // overlapping shadows take LI below 0 before the clamp
}

TEST(ShadowDegenerate, NonFiniteDeformedPositionsAreDroppedNotPropagated) {
    Caster c(uv_sphere(glm::vec3(0), 1.0f, 16, 8));
    std::vector<glm::vec3> bad = c.mesh.positions;
    for (size_t i = 0; i < bad.size(); i += 7)
        bad[i].x = std::nanf("");
    ShadowCaster caster{&c.adjacency, bad};
    TrianglePlanes planes;
    compute_triangle_planes(c.adjacency, bad, planes);
    PairScratch scratch;
    CasterShadow out;
    BuildSettings opt;
    PairShadowJob job{&caster,  &planes, ShadowLight{{0, 0, 5}, 0.5f}, glm::vec3(0.0f), &opt,
                      &scratch, &out};
    run_pair_shadow_job(job);
    // A triangle with a non-finite corner has a non-finite plane, never faces the light, and so
    // never reaches the silhouette: the rest of the mesh still casts, with finite wedges.
    EXPECT_GT(out.wedges.gpu_wedges.size(), 0u);
    for (const GpuWedge& w : out.wedges.gpu_wedges)
        ASSERT_TRUE(finite4(w.front) && finite4(w.recip));
    for (const SilhouetteEdge& e : out.silhouette) {
        ASSERT_TRUE(std::isfinite(bad[c.adjacency.position_index(e.v0)].x));
        ASSERT_TRUE(std::isfinite(bad[c.adjacency.position_index(e.v1)].x));
    }
    // A non-finite light: nothing faces it, nothing is built.
    job.light = ShadowLight{{std::nanf(""), 0, 5}, 0.5f};
    run_pair_shadow_job(job);
    EXPECT_EQ(out.wedges.gpu_wedges.size(), 0u);
    // Non-finite loop points handed to the wedge builder directly are dropped and counted.
    WedgeScratch ws;
    WedgeOutput wo;
    build_loop_wedges(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {std::nanf(""), 1, 0}},
                      ShadowLight{{0, 0, 5}, 0.5f}, WedgeOptions{}, ws, wo);
    EXPECT_EQ(wo.wedges.size(), 0u);
    EXPECT_EQ(wo.stats.loops_dropped, 1u);
}

TEST(ShadowDegenerate, WedgeBudgetIsEnforcedAndCounted) {
    Caster c(uv_sphere(glm::vec3(0), 1.0f, 64, 32));
    LightRun run;
    run.options.wedges.max_wedges = 10;
    run.run({&c}, ShadowLight{{0.3f, 0.2f, 5.0f}, 0.5f});
    EXPECT_EQ(run.wedges.wedges.size(), 10u);
    EXPECT_GT(run.wedges.stats.dropped_over_budget, 0u);
}

} // namespace
} // namespace penumbra::shadow::test
