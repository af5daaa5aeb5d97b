// The closedness checker must catch each way a mesh can fail the shadow module.
#include "penumbra/meshgen/primitives.hpp"
#include "penumbra/meshgen/topology.hpp"

#include <gtest/gtest.h>

using namespace penumbra::meshgen;

TEST(ToolsTopology, BoxIsWatertight) {
    auto r = analyse(box({1, 1, 1}, 0.0f));
    EXPECT_TRUE(r.watertight());
    EXPECT_EQ(r.triangles, 12u);
    EXPECT_EQ(r.edges, 18u); // Euler: V - E + F = 8 - 18 + 12 = 2
    EXPECT_EQ(r.components, 1u);
    EXPECT_NEAR(r.signed_volume, 8.0, 1e-9);
}

TEST(ToolsTopology, MissingTriangleIsOpen) {
    Mesh m = box({1, 1, 1}, 0.0f);
    m.indices.resize(m.indices.size() - 3);
    auto r = analyse(m);
    EXPECT_EQ(r.open_edges, 3u);
    EXPECT_FALSE(r.closed_manifold());
}

TEST(ToolsTopology, FlippedTriangleIsMisoriented) {
    Mesh m = box({1, 1, 1}, 0.0f);
    std::swap(m.indices[1], m.indices[2]);
    auto r = analyse(m);
    EXPECT_EQ(r.misoriented_edges, 3u);
    EXPECT_EQ(r.open_edges, 0u);
    EXPECT_FALSE(r.closed_manifold());
}

TEST(ToolsTopology, InsideOutHasNegativeVolume) {
    Mesh m = box({1, 2, 3}, 0.0f);
    flip(m);
    auto r = analyse(m);
    EXPECT_TRUE(r.closed_manifold());
    EXPECT_FALSE(r.watertight());
    EXPECT_NEAR(r.signed_volume, -48.0, 1e-6);
}

TEST(ToolsTopology, UnweldedSeamIsCaught) {
    // Split one vertex the way a UV seam would: a copy at the same position.
    Mesh m = box({1, 1, 1}, 0.0f);
    m.positions.push_back(m.positions[m.indices[0]]);
    m.normals.push_back(m.normals[m.indices[0]]);
    m.indices[0] = uint32_t(m.positions.size() - 1);
    auto r = analyse(m);
    EXPECT_EQ(r.duplicate_positions, 1u);
    EXPECT_GT(r.open_edges, 0u);
    weld_exact(m);
    EXPECT_TRUE(analyse(m).watertight());
}

TEST(ToolsTopology, SharedEdgeBetweenTwoClosedMeshesIsNonManifold) {
    // Two tetrahedra sharing the edge (0,1): that edge has four triangles.
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, -1, 0}, {0, 0, -1}};
    auto tet = [&](uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
        m.indices.insert(m.indices.end(), {a, c, b, a, b, d, a, d, c, b, c, d});
    };
    tet(0, 1, 2, 3);
    tet(0, 1, 4, 5);
    compute_normals(m);
    auto r = analyse(m);
    EXPECT_EQ(r.nonmanifold_edges, 1u);
    EXPECT_FALSE(r.closed_manifold());
}

TEST(ToolsTopology, DegenerateTriangleIsCaught) {
    Mesh m = box({1, 1, 1}, 0.0f);
    m.indices.insert(m.indices.end(), {0, 0, 1});
    EXPECT_EQ(analyse(m).degenerate_triangles, 1u);
}

TEST(ToolsTopology, NearDuplicatesWithinToleranceCount) {
    Mesh m = uv_sphere(1.0f, 8, 4);
    m.positions.push_back(m.positions[3] + glm::vec3(1e-7f, 0, 0));
    m.normals.push_back(m.normals[3]);
    EXPECT_EQ(analyse(m, 1e-6f).duplicate_positions, 1u);
    EXPECT_EQ(analyse(m, 1e-9f).duplicate_positions, 0u);
}
