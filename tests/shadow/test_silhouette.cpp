// Silhouette edges (fast vs reference) and loop chaining, including > 2 edges at a vertex.
#include "helpers.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <map>

namespace penumbra::shadow::test {
namespace {

std::vector<SilhouetteEdge> fast_edges(const Caster& c, glm::vec3 light) {
    TrianglePlanes planes;
    compute_triangle_planes(c.adjacency, c.mesh.positions, planes);
    std::vector<uint8_t> lit;
    compute_facing(planes, light, lit);
    std::vector<SilhouetteEdge> edges;
    find_silhouette_edges(c.adjacency, lit, edges);
    return edges;
}

// Every loop is closed and the loops use every silhouette edge exactly once.
void expect_loops_cover_edges(const Caster& c, glm::vec3 light,
                              const std::vector<SilhouetteEdge>& edges,
                              SilhouetteLoops* out = nullptr) {
    LoopScratch scratch;
    SilhouetteLoops loops;
    chain_loops(c.adjacency, c.mesh.positions, light, edges, scratch, loops);
    std::vector<SilhouetteEdge> from_loops;
    for (const SilhouetteLoop& l : loops.loops) {
        ASSERT_GE(l.count, 2u);
        for (uint32_t i = 0; i < l.count; ++i)
            from_loops.push_back(
                {loops.vertices[l.first + i], loops.vertices[l.first + (i + 1) % l.count]});
    }
    std::vector<SilhouetteEdge> sorted = edges;
    std::sort(sorted.begin(), sorted.end());
    std::sort(from_loops.begin(), from_loops.end());
    EXPECT_EQ(from_loops, sorted);
    // The scratch's per-vertex heads are reset for the next frame.
    for (int32_t h : scratch.out_head)
        ASSERT_EQ(h, -1);
    for (int32_t h : scratch.in_head)
        ASSERT_EQ(h, -1);
    if (out) *out = loops;
}

TEST(ShadowSilhouette, FastMatchesReferenceOnManyMeshesAndLights) {
    std::vector<Caster> casters;
    casters.emplace_back(uv_sphere(glm::vec3(0), 1.0f, 24, 12));
    casters.emplace_back(box(glm::vec3(-1), glm::vec3(1)));
    casters.emplace_back(torus(glm::vec3(0), 1.0f, 0.35f, 24, 12));
    casters.emplace_back(humanoid_blob(glm::vec3(0), 2.0f));
    casters.emplace_back(noisy_sphere(glm::vec3(0), 1.0f, 32, 16, 0.3f, 3));
    {
        TestMesh m = box(glm::vec3(0), glm::vec3(1));
        append(m, box(glm::vec3(1), glm::vec3(2)));
        append(m, box(glm::vec3(1, 1, -1), glm::vec3(2, 2, 0)));
        casters.emplace_back(std::move(m));
    }
    casters.emplace_back(bow_tie(glm::vec3(0), 1.0f));
    {
        TestMesh soup; // random open soup, random winding
        Rng rng(11);
        for (int t = 0; t < 60; ++t) {
            glm::vec3 base = rng.in_box(glm::vec3(-1), glm::vec3(1));
            append(soup,
                   triangle(base, base + 0.5f * rng.on_sphere(), base + 0.5f * rng.on_sphere()));
        }
        // Shared vertices between some triangles: snap to a coarse grid.
        for (glm::vec3& p : soup.positions)
            p = glm::round(p * 4.0f) / 4.0f;
        casters.emplace_back(std::move(soup));
    }
    Rng rng(5);
    size_t total = 0;
    for (const Caster& c : casters)
        for (int i = 0; i < 12; ++i) {
            glm::vec3 light = rng.on_sphere() * rng.uniform(1.5f, 20.0f);
            if (i == 0) light = glm::vec3(0.3f, 0.2f, 0.4f); // inside some casters
            std::vector<SilhouetteEdge> fast = fast_edges(c, light);
            std::vector<SilhouetteEdge> ref =
                find_silhouette_edges_reference(c.adjacency, c.mesh.positions, light);
            std::sort(fast.begin(), fast.end());
            EXPECT_EQ(fast, ref) << "caster with " << c.mesh.triangle_count() << " triangles";
            expect_loops_cover_edges(c, light, fast);
            total += fast.size();
        }
    EXPECT_GT(total, 500u); // the comparison saw real silhouettes
}

TEST(ShadowSilhouette, EdgesRunCounterClockwiseSeenFromTheLight) {
    Caster c(uv_sphere(glm::vec3(0), 1.0f, 32, 16));
    glm::vec3 light(0.3f, -0.2f, 6.0f);
    std::vector<SilhouetteEdge> edges = fast_edges(c, light);
    ASSERT_FALSE(edges.empty());
    // n = cross(p0 - c, p1 - p0) points out of the shadow volume: away from the sphere's axis
    // towards the light (the centre of the shadow).
    glm::vec3 axis = glm::normalize(-light);
    for (const SilhouetteEdge& e : edges) {
        glm::vec3 p0 = c.mesh.positions[c.adjacency.position_index(e.v0)];
        glm::vec3 p1 = c.mesh.positions[c.adjacency.position_index(e.v1)];
        glm::vec3 n = glm::cross(p0 - light, p1 - p0);
        glm::vec3 mid = 0.5f * (p0 + p1);
        glm::vec3 radial = mid - glm::dot(mid, axis) * axis; // from the shadow axis outwards
        EXPECT_GT(glm::dot(n, radial), 0.0f);
    }
}

TEST(ShadowSilhouette, SphereFromAfarIsOneLoopAndABoxCornerViewAHexagon) {
    {
        Caster c(uv_sphere(glm::vec3(0), 1.0f, 32, 16));
        glm::vec3 light(5.0f, 3.0f, 7.0f);
        SilhouetteLoops loops;
        expect_loops_cover_edges(c, light, fast_edges(c, light), &loops);
        EXPECT_EQ(loops.loops.size(), 1u);
        EXPECT_EQ(loops.branch_vertices, 0u);
    }
    {
        Caster c(box(glm::vec3(-1), glm::vec3(1)));
        glm::vec3 light(5.0f, 6.0f, 7.0f); // sees three faces
        SilhouetteLoops loops;
        expect_loops_cover_edges(c, light, fast_edges(c, light), &loops);
        ASSERT_EQ(loops.loops.size(), 1u);
        EXPECT_EQ(loops.loops[0].count, 6u);
    }
}

TEST(ShadowSilhouette, OpenEdgesCountAsBackFacingNeighbours) {
    Caster c(quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}));
    // Facing the light: the whole boundary is the silhouette, one loop of four.
    auto lit_edges = fast_edges(c, glm::vec3(0.5f, 0.5f, 3.0f));
    EXPECT_EQ(lit_edges.size(), 4u);
    SilhouetteLoops loops;
    expect_loops_cover_edges(c, glm::vec3(0.5f, 0.5f, 3.0f), lit_edges, &loops);
    EXPECT_EQ(loops.loops.size(), 1u);
    // Facing away: nothing is light-facing, so no silhouette (single-sided geometry).
    EXPECT_TRUE(fast_edges(c, glm::vec3(0.5f, 0.5f, -3.0f)).empty());
}

TEST(ShadowSilhouette, BowTieSplitsIntoTwoTrianglesAtTheSharedVertex) {
    Caster c(bow_tie(glm::vec3(0), 1.0f));
    glm::vec3 light(0.2f, 0.1f, 5.0f);
    auto edges = fast_edges(c, light);
    ASSERT_EQ(edges.size(), 6u);
    SilhouetteLoops loops;
    expect_loops_cover_edges(c, light, edges, &loops);
    EXPECT_EQ(loops.branch_vertices, 1u);
    ASSERT_EQ(loops.loops.size(), 2u);
    EXPECT_EQ(loops.loops[0].count, 3u);
    EXPECT_EQ(loops.loops[1].count, 3u);
    // Each loop is one triangle's outline: its three vertices belong to one input triangle.
    for (const SilhouetteLoop& l : loops.loops) {
        std::vector<uint32_t> v(loops.vertices.begin() + l.first,
                                loops.vertices.begin() + l.first + l.count);
        std::sort(v.begin(), v.end());
        bool matches = false;
        for (uint32_t t = 0; t < c.adjacency.triangle_count; ++t) {
            std::vector<uint32_t> tv;
            for (int k = 0; k < 3; ++k)
                tv.push_back(c.adjacency.weld[c.adjacency.triangles[3 * t + k]]);
            std::sort(tv.begin(), tv.end());
            matches |= tv == v;
        }
        EXPECT_TRUE(matches);
    }
}

TEST(ShadowSilhouette, BoxesTouchingAtACornerSplitAtTheBranchVertex) {
    TestMesh m = box(glm::vec3(0), glm::vec3(1));
    append(m, box(glm::vec3(1), glm::vec3(2)));
    Caster c(std::move(m));
    // From here box 1 shows its -x and +y faces and box 2 its -x and -z faces: both outlines
    // pass through the shared corner (1, 1, 1), which gets two arriving and two leaving edges.
    glm::vec3 light(-5.0f, 1.5f, 0.5f);
    auto edges = fast_edges(c, light);
    SilhouetteLoops loops;
    expect_loops_cover_edges(c, light, edges, &loops);
    EXPECT_EQ(loops.branch_vertices, 1u);
    EXPECT_EQ(loops.loops.size(), 2u); // one outline per box, not a figure eight
}

TEST(ShadowSilhouette, NonManifoldEdgeKeepsMultiplicityAndClosesLoops) {
    TestMesh m = box(glm::vec3(0), glm::vec3(1));
    append(m, box(glm::vec3(1, 1, 0), glm::vec3(2, 2, 1)));
    Caster c(std::move(m));
    Rng rng(2);
    for (int i = 0; i < 40; ++i) {
        glm::vec3 light = glm::vec3(1, 1, 0.5f) + rng.on_sphere() * rng.uniform(2.0f, 10.0f);
        auto edges = fast_edges(c, light);
        auto ref = find_silhouette_edges_reference(c.adjacency, c.mesh.positions, light);
        std::sort(edges.begin(), edges.end());
        EXPECT_EQ(edges, ref);
        expect_loops_cover_edges(c, light, edges);
    }
}

} // namespace
} // namespace penumbra::shadow::test
