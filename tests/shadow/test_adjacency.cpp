// Welding, edge classification, and data errors of build_adjacency.
#include "helpers.hpp"

#include <glm/geometric.hpp>

#include <cmath>

namespace penumbra::shadow::test {
namespace {

TEST(ShadowAdjacency, WeldsASplitBoxIntoAClosedManifold) {
    TestMesh m = box(glm::vec3(0), glm::vec3(1));
    ASSERT_EQ(m.positions.size(), 24u);
    auto adj = build_adjacency(m.positions, m.indices);
    ASSERT_TRUE(adj);
    EXPECT_EQ(adj->welded_count, 8u);
    EXPECT_EQ(adj->triangle_count, 12u);
    EXPECT_EQ(adj->stats.edges, 18u); // Euler: V - E + F = 2
    EXPECT_EQ(adj->stats.open_edges, 0u);
    EXPECT_EQ(adj->stats.non_manifold_edges, 0u);
    EXPECT_EQ(adj->stats.inconsistent_edges, 0u);
    EXPECT_TRUE(adj->general_edges.empty());
    // Every manifold edge's triangles traverse it in opposite directions.
    for (size_t e = 0; e < adj->edge_v0.size(); ++e) {
        auto traverses = [&](uint32_t t, uint32_t a, uint32_t b) {
            for (int k = 0; k < 3; ++k)
                if (adj->weld[adj->triangles[3 * t + k]] == a &&
                    adj->weld[adj->triangles[3 * t + (k + 1) % 3]] == b)
                    return true;
            return false;
        };
        EXPECT_TRUE(traverses(adj->edge_tri_fwd[e], adj->edge_v0[e], adj->edge_v1[e]));
        EXPECT_TRUE(traverses(adj->edge_tri_back[e], adj->edge_v1[e], adj->edge_v0[e]));
    }
}

TEST(ShadowAdjacency, SphereSeamWeldsAndClosesTheSurface) {
    const uint32_t slices = 12, stacks = 7;
    TestMesh m = uv_sphere(glm::vec3(0), 1.0f, slices, stacks);
    auto adj = build_adjacency(m.positions, m.indices);
    ASSERT_TRUE(adj);
    EXPECT_EQ(adj->welded_count, slices * (stacks - 1) + 2);
    EXPECT_EQ(adj->stats.open_edges, 0u);
    EXPECT_EQ(adj->stats.non_manifold_edges, 0u);
    EXPECT_EQ(int(adj->welded_count) - int(adj->stats.edges) + int(adj->triangle_count), 2);
    // Representatives: a welded vertex reads one input vertex with the same position.
    for (uint32_t v = 0; v < m.positions.size(); ++v)
        EXPECT_EQ(m.positions[adj->position_index(adj->weld[v])], m.positions[v]);
}

TEST(ShadowAdjacency, OpenQuadHasFourOpenEdgesWithSentinelNeighbours) {
    TestMesh m = quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
    auto adj = build_adjacency(m.positions, m.indices);
    ASSERT_TRUE(adj);
    EXPECT_EQ(adj->stats.edges, 5u);
    EXPECT_EQ(adj->stats.open_edges, 4u);
    size_t sentinels = 0;
    for (uint32_t t : adj->edge_tri_back)
        sentinels += t == adj->triangle_count;
    EXPECT_EQ(sentinels, 4u);
}

TEST(ShadowAdjacency, BoxesTouchingAlongAnEdgeMakeANonManifoldEdge) {
    TestMesh m = box(glm::vec3(0), glm::vec3(1));
    append(m, box(glm::vec3(1, 1, 0), glm::vec3(2, 2, 1)));
    auto adj = build_adjacency(m.positions, m.indices);
    ASSERT_TRUE(adj);
    EXPECT_EQ(adj->welded_count, 14u); // 16 corners, 2 shared
    EXPECT_EQ(adj->stats.non_manifold_edges, 1u);
    ASSERT_EQ(adj->general_edges.size(), 1u);
    EXPECT_EQ(adj->general_edges[0].count, 4u);
}

TEST(ShadowAdjacency, BoxesTouchingAtACornerShareOnlyAVertex) {
    TestMesh m = box(glm::vec3(0), glm::vec3(1));
    append(m, box(glm::vec3(1), glm::vec3(2)));
    auto adj = build_adjacency(m.positions, m.indices);
    ASSERT_TRUE(adj);
    EXPECT_EQ(adj->welded_count, 15u);
    EXPECT_EQ(adj->stats.non_manifold_edges, 0u);
    EXPECT_EQ(adj->stats.open_edges, 0u);
}

TEST(ShadowAdjacency, CountsDegenerateAndDropsCollapsedTriangles) {
    TestMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {0, 0, 0}};
    m.indices = {0, 1, 3,  // fine
                 0, 1, 2,  // collinear: zero area, kept
                 0, 4, 1}; // corners 0 and 4 weld: collapsed, dropped
    auto adj = build_adjacency(m.positions, m.indices);
    ASSERT_TRUE(adj);
    EXPECT_EQ(adj->triangle_count, 2u);
    EXPECT_EQ(adj->stats.collapsed_triangles, 1u);
    EXPECT_EQ(adj->stats.degenerate_triangles, 2u);
    ASSERT_EQ(adj->source_triangle.size(), 2u);
    EXPECT_EQ(adj->source_triangle[1], 1u);
}

TEST(ShadowAdjacency, InconsistentWindingIsAGeneralEdge) {
    TestMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
    m.indices = {0, 1, 2, 0, 1, 3}; // both run 0 -> 1
    auto adj = build_adjacency(m.positions, m.indices);
    ASSERT_TRUE(adj);
    EXPECT_EQ(adj->stats.inconsistent_edges, 1u);
    EXPECT_EQ(adj->general_edges.size(), 1u);
}

TEST(ShadowAdjacency, EpsilonWeldJoinsNearlyEqualSeamCopies) {
    TestMesh m = box(glm::vec3(0), glm::vec3(1));
    Rng rng(7);
    for (glm::vec3& p : m.positions)
        p += rng.in_box(glm::vec3(-1e-5f), glm::vec3(1e-5f));
    auto exact = build_adjacency(m.positions, m.indices);
    ASSERT_TRUE(exact);
    EXPECT_EQ(exact->welded_count, 24u);
    EXPECT_EQ(exact->stats.open_edges, 24u);
    AdjacencyOptions opt;
    opt.weld_epsilon = 1e-4f;
    auto welded = build_adjacency(m.positions, m.indices, opt);
    ASSERT_TRUE(welded);
    EXPECT_EQ(welded->welded_count, 8u);
    EXPECT_EQ(welded->stats.open_edges, 0u);
    // Neighbouring triangles read their shared corners from the same input vertex.
    for (uint32_t v : welded->triangles)
        EXPECT_EQ(welded->position_index(welded->weld[v]), v);
}

TEST(ShadowAdjacency, DataErrorsAreReportedNotCrashed) {
    TestMesh m = box(glm::vec3(0), glm::vec3(1));
    {
        std::vector<uint32_t> idx = m.indices;
        idx[7] = 99;
        auto r = build_adjacency(m.positions, idx);
        ASSERT_FALSE(r);
        EXPECT_EQ(r.error().code, Errc::OutOfBounds);
        EXPECT_NE(r.error().message.find("99"), std::string::npos);
    }
    {
        std::vector<uint32_t> idx = m.indices;
        idx.pop_back();
        auto r = build_adjacency(m.positions, idx);
        ASSERT_FALSE(r);
        EXPECT_EQ(r.error().code, Errc::InvalidData);
    }
    {
        std::vector<glm::vec3> pos = m.positions;
        pos[3].y = std::nanf("");
        auto r = build_adjacency(pos, m.indices);
        ASSERT_FALSE(r);
        EXPECT_EQ(r.error().code, Errc::InvalidData);
        EXPECT_NE(r.error().message.find("vertex 3"), std::string::npos);
    }
    {
        AdjacencyOptions opt;
        opt.weld_epsilon = -1.0f;
        auto r = build_adjacency(m.positions, m.indices, opt);
        ASSERT_FALSE(r);
        EXPECT_EQ(r.error().code, Errc::InvalidArgument);
    }
    auto empty = build_adjacency({}, {});
    ASSERT_TRUE(empty);
    EXPECT_EQ(empty->triangle_count, 0u);
}

} // namespace
} // namespace penumbra::shadow::test
