// Geometry helpers: triangulation, normal generation and TRS decomposition, each against a
// plain reference computed another way.
#include "penumbra/assets/geometry.hpp"
#include "penumbra/assets/gltf.hpp"
#include "penumbra/core/check.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <functional>

using namespace penumbra;
using namespace penumbra::assets;

namespace {

TEST(AssetsGeometry, StripAlternatesWindingSoAllTrianglesFaceTheSameWay) {
    std::vector<glm::vec3> pos;
    std::vector<uint32_t> strip;
    for (uint32_t i = 0; i < 8; ++i) {
        pos.push_back({float(i / 2), float(i % 2), 0.0f});
        strip.push_back(i);
    }
    auto tris = triangulate_strip(strip);
    ASSERT_EQ(tris.size(), 6u * 3u);
    for (size_t t = 0; t < tris.size(); t += 3) {
        glm::vec3 n = glm::cross(pos[tris[t + 1]] - pos[tris[t]], pos[tris[t + 2]] - pos[tris[t]]);
        EXPECT_LT(n.z, 0.0f) << "triangle " << t / 3; // this strip winds clockwise seen from +z
    }
    EXPECT_TRUE(triangulate_strip(std::vector<uint32_t>{0, 1}).empty());
}

TEST(AssetsGeometry, FanSharesTheFirstVertex) {
    auto tris = triangulate_fan(std::vector<uint32_t>{7, 1, 2, 3, 4});
    EXPECT_EQ(tris, (std::vector<uint32_t>{7, 1, 2, 7, 2, 3, 7, 3, 4}));
}

TEST(AssetsGeometry, AreaWeightedNormalsMatchAPerTriangleReference) {
    // A bent quad strip: vertex 1 and 2 are shared by two triangles of different areas.
    std::vector<glm::vec3> pos = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {3, 0, 2}};
    std::vector<uint32_t> idx = {0, 1, 2, 2, 1, 3};
    auto normals = area_weighted_normals(pos, idx);
    // Reference: sum of unit face normals times face area.
    std::vector<glm::vec3> ref(pos.size(), glm::vec3(0));
    for (size_t t = 0; t < idx.size(); t += 3) {
        glm::vec3 c = glm::cross(pos[idx[t + 1]] - pos[idx[t]], pos[idx[t + 2]] - pos[idx[t]]);
        float area = 0.5f * glm::length(c);
        for (int k = 0; k < 3; ++k)
            ref[idx[t + k]] += glm::normalize(c) * area;
    }
    for (size_t v = 0; v < pos.size(); ++v) {
        glm::vec3 r = glm::normalize(ref[v]);
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(normals[v][k], r[k], 1e-6f) << "vertex " << v;
    }
    EXPECT_THROW(area_weighted_normals(pos, std::vector<uint32_t>{0, 1, 9}), ContractViolation);
    // An unused vertex gets a valid unit normal.
    auto lone = area_weighted_normals(std::vector<glm::vec3>{{0, 0, 0}}, {});
    EXPECT_EQ(lone[0], glm::vec3(0, 0, 1));
}

TEST(AssetsGeometry, DecomposeRecoversRandomTrs) {
    uint32_t state = 99;
    auto rnd = [&] {
        state = state * 1664525u + 1013904223u;
        return float(state >> 8) / float(1u << 24) * 2.0f - 1.0f;
    };
    for (int trial = 0; trial < 200; ++trial) {
        Transform t;
        t.translation = {rnd() * 10, rnd() * 10, rnd() * 10};
        t.rotation = glm::normalize(glm::quat(rnd(), rnd(), rnd(), rnd()));
        t.scale = {0.1f + std::abs(rnd()) * 3, 0.1f + std::abs(rnd()) * 3,
                   0.1f + std::abs(rnd()) * 3};
        if (trial % 5 == 0) t.scale.y = -t.scale.y; // mirrors too
        glm::mat4 m = t.matrix();
        auto d = decompose_trs(m);
        ASSERT_TRUE(d) << "trial " << trial;
        glm::mat4 back = d->matrix();
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                ASSERT_NEAR(back[c][r], m[c][r], 1e-4f);
    }
}

TEST(AssetsGeometry, DecomposeHandlesZeroScaleAndRejectsShear) {
    Transform hidden;
    hidden.scale = {0, 0, 0};
    hidden.translation = {1, 2, 3};
    auto d = decompose_trs(hidden.matrix());
    ASSERT_TRUE(d);
    EXPECT_EQ(d->scale, glm::vec3(0));
    EXPECT_EQ(d->translation, glm::vec3(1, 2, 3));

    Transform flat;
    flat.rotation = glm::angleAxis(0.3f, glm::vec3(0, 0, 1));
    flat.scale = {2, 3, 0}; // flattened in z
    auto f = decompose_trs(flat.matrix());
    ASSERT_TRUE(f);
    glm::mat4 back = f->matrix(), want = flat.matrix();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            EXPECT_NEAR(back[c][r], want[c][r], 1e-5f);

    glm::mat4 shear(1.0f);
    shear[1][0] = 0.5f;
    EXPECT_FALSE(decompose_trs(shear));
    EXPECT_TRUE(decompose_trs(shear, INFINITY)); // nearest TRS on request
    glm::mat4 projective(1.0f);
    projective[2][3] = -1.0f;
    EXPECT_FALSE(decompose_trs(projective));
    glm::mat4 nan(1.0f);
    nan[3][0] = NAN;
    EXPECT_FALSE(decompose_trs(nan, INFINITY));
}

TEST(AssetsGeometry, WorldMatricesMatchARecursiveReference) {
    Model m;
    // A small forest: 0 -> {1, 2}, 2 -> {3}, and a second root 4 -> {5}; listed out of order.
    m.nodes.resize(6);
    auto link = [&](int p, int c) {
        m.nodes[p].children.push_back(c);
        m.nodes[c].parent = p;
    };
    link(0, 2);
    link(0, 1);
    link(2, 3);
    link(4, 5);
    m.roots = {4, 0};
    for (int i = 0; i < 6; ++i) {
        m.nodes[i].local.translation = {float(i), float(i * i) * 0.1f, -1.0f};
        m.nodes[i].local.rotation = glm::angleAxis(0.2f * float(i), glm::vec3(1, 0, 0));
        m.nodes[i].local.scale = glm::vec3(1.0f + 0.1f * float(i));
    }
    std::function<glm::mat4(int)> reference = [&](int i) {
        glm::mat4 local = m.nodes[i].local.matrix();
        return m.nodes[i].parent < 0 ? local : reference(m.nodes[i].parent) * local;
    };
    auto world = world_matrices(m);
    for (int i = 0; i < 6; ++i)
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                EXPECT_NEAR(world[i][c][r], reference(i)[c][r], 1e-5f) << "node " << i;
    auto order = parents_first_order(m);
    ASSERT_EQ(order.size(), 6u);
    std::vector<int> position(6);
    for (int k = 0; k < 6; ++k)
        position[order[k]] = k;
    for (int i = 0; i < 6; ++i)
        if (m.nodes[i].parent >= 0) {
            EXPECT_LT(position[m.nodes[i].parent], position[i]);
        }
    EXPECT_EQ(order.front(), 4); // the default scene's roots come first, in scene order
}

TEST(AssetsGeometry, TransformMatrixIsTranslateRotateScale) {
    Transform t;
    t.translation = {1, 2, 3};
    t.rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));
    t.scale = {2, 1, 1};
    glm::vec4 p = t.matrix() * glm::vec4(1, 0, 0, 1); // scale to (2,0,0), rotate to (0,2,0)
    EXPECT_NEAR(p.x, 1.0f, 1e-6f);
    EXPECT_NEAR(p.y, 4.0f, 1e-6f);
    EXPECT_NEAR(p.z, 3.0f, 1e-6f);
}

} // namespace
