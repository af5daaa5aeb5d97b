// Every primitive is closed, manifold, outward-facing and welded, with the volume it should have.
#include "penumbra/contentgen/props.hpp"
#include "penumbra/core/check.hpp"
#include "penumbra/meshgen/glyphs.hpp"
#include "penumbra/meshgen/primitives.hpp"
#include "penumbra/meshgen/topology.hpp"

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include <functional>

using namespace penumbra::meshgen;
namespace cg = penumbra::contentgen;

namespace {

struct Case {
    const char* name;
    std::function<Mesh()> make;
    size_t components;
    double volume; // expected, 0 = do not check
    double tolerance;
};

constexpr double kPi = glm::pi<double>();

Mesh must(penumbra::Result<Mesh> r) {
    EXPECT_TRUE(r.has_value()) << (r ? "" : r.error().message);
    return r ? std::move(r).value() : Mesh{};
}

std::vector<float> bumpy_heights(int nx, int nz) {
    std::vector<float> h;
    for (int j = 0; j <= nz; ++j)
        for (int i = 0; i <= nx; ++i)
            h.push_back(0.3f * std::sin(0.7f * float(i)) * std::cos(0.5f * float(j)));
    return h;
}

const Case kCases[] = {
    {"sphere", [] { return uv_sphere(1.0f, 64, 32); }, 1, 4.0 / 3.0 * kPi, 0.01},
    {"sphere_coarse", [] { return uv_sphere(0.5f, 3, 2); }, 1, 0, 0},
    {"capsule", [] { return capsule(0.5f, 1.0f, 48, 12); }, 1,
     kPi * 0.25 * 2.0 + 4.0 / 3.0 * kPi * 0.125, 0.01},
    {"capsule_as_sphere", [] { return capsule(0.5f, 0.0f, 16, 4); }, 1, 0, 0},
    {"cylinder", [] { return cylinder(0.5f, 2.0f, 96); }, 1, kPi * 0.25 * 2.0, 0.01},
    {"cylinder_plain", [] { return cylinder(0.5f, 2.0f, 8, 0.0f); }, 1, 0, 0},
    {"cone", [] { return cone(1.0f, 0.0f, 1.0f, 128); }, 1, kPi / 3.0, 0.01},
    {"frustum", [] { return cone(1.0f, 0.5f, 1.0f, 32); }, 1, 0, 0},
    {"torus", [] { return torus(1.0f, 0.25f, 96, 48); }, 1, 2.0 * kPi* kPi * 0.0625, 0.01},
    {"box",
     [] {
         return box({0.5f, 1.0f, 1.5f});
     },
     1, 6.0, 1e-6},
    {"box_plain",
     [] {
         return box({0.5f, 1.0f, 1.5f}, 0.0f);
     },
     1, 6.0, 1e-6},
    {"extruded_square",
     [] {
         return must(extrude({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 2.0f));
     },
     1, 2.0, 1e-6},
    {"extruded_clockwise_L",
     [] {
         return must(extrude({{0, 0}, {0, 2}, {1, 2}, {1, 1}, {2, 1}, {2, 0}}, 1.0f));
     },
     1, 3.0, 1e-6},
    {"text_EG", [] { return must(extrude_text("EG", 1.0f, 0.2f)); }, 2, 0, 0},
    {"text_CELTU", [] { return must(extrude_text("CELTU", 1.0f, 0.2f)); }, 5, 0, 0},
    {"heightfield",
     [] {
         return heightfield(12, 9, {3.0f, 2.0f}, bumpy_heights(12, 9), -1.0f);
     },
     1, 0, 0},
    {"heightfield_flat",
     [] {
         return heightfield(4, 4, {2.0f, 2.0f}, std::vector<float>(25, 0.5f), 0.0f);
     },
     1, 2.0, 1e-6},
    {"lathe",
     [] {
         return lathe({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 64);
     },
     1, kPi, 0.01},
    {"teapot", [] { return cg::teapot(32); }, 3, 0, 0},
    {"at_sign", [] { return cg::at_sign(32); }, 3, 0, 0},
    {"eg_logo", [] { return must(cg::eg_logo()); }, 2, 0, 0},
};

class ToolsPrimitive : public ::testing::TestWithParam<Case> {};

} // namespace

TEST_P(ToolsPrimitive, IsWatertightAndWelded) {
    const Case& c = GetParam();
    Mesh m = c.make();
    auto r = analyse(m);
    EXPECT_EQ(r.open_edges, 0u);
    EXPECT_EQ(r.nonmanifold_edges, 0u);
    EXPECT_EQ(r.misoriented_edges, 0u);
    EXPECT_EQ(r.degenerate_triangles, 0u);
    EXPECT_EQ(r.duplicate_positions, 0u);
    EXPECT_GT(r.signed_volume, 0.0);
    EXPECT_EQ(r.components, c.components);
    EXPECT_EQ(m.normals.size(), m.positions.size());
    for (const auto& n : m.normals)
        ASSERT_NEAR(glm::length(n), 1.0f, 1e-4f);
    if (c.volume > 0.0) {
        EXPECT_NEAR(r.signed_volume, c.volume, c.tolerance * c.volume);
    }
}

TEST_P(ToolsPrimitive, AreaVectorsCancel) {
    // A closed surface's area-weighted face normals sum to zero (divergence theorem).
    Mesh m = GetParam().make();
    glm::dvec3 sum(0.0);
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        glm::dvec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                   c = m.positions[m.indices[t + 2]];
        sum += glm::cross(b - a, c - a);
    }
    auto bb = bounds(m);
    double scale = glm::length(glm::dvec3(bb.max - bb.min));
    EXPECT_LT(glm::length(sum), 1e-4 * scale * scale);
}

INSTANTIATE_TEST_SUITE_P(All, ToolsPrimitive, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(ToolsPrimitives, SphereVerticesLieOnTheSphere) {
    Mesh m = uv_sphere(2.0f, 20, 10);
    for (const auto& p : m.positions)
        EXPECT_NEAR(glm::length(p), 2.0f, 1e-5f);
    for (size_t i = 0; i < m.positions.size(); ++i)
        EXPECT_GT(glm::dot(m.normals[i], m.positions[i]), 0.0f);
    EXPECT_EQ(m.vertex_count(), size_t(20 * 9 + 2)); // poles are single vertices
}

TEST(ToolsPrimitives, BoxFacesStayFlatWithSupportStrips) {
    // With support strips the face-centre vertices have exactly the face normal.
    Mesh m = box({1, 1, 1}, 0.05f);
    int flat = 0;
    for (size_t i = 0; i < m.positions.size(); ++i) {
        glm::vec3 p = m.positions[i];
        bool face_interior =
            (std::abs(p.y) == 1.0f && std::abs(p.x) < 0.99f && std::abs(p.z) < 0.99f);
        if (face_interior) {
            EXPECT_NEAR(m.normals[i].y, p.y, 1e-5f);
            ++flat;
        }
    }
    EXPECT_EQ(flat, 8); // four interior vertices on each of the two y faces
}

TEST(ToolsPrimitives, HeightfieldKeepsItsHeights) {
    auto h = bumpy_heights(6, 5);
    Mesh m = heightfield(6, 5, {6.0f, 5.0f}, h, -2.0f);
    for (int j = 0; j <= 5; ++j)
        for (int i = 0; i <= 6; ++i) {
            glm::vec3 p = m.positions[size_t(j * 7 + i)];
            EXPECT_FLOAT_EQ(p.y, h[size_t(j * 7 + i)]);
            EXPECT_FLOAT_EQ(p.x, float(i) - 3.0f);
            EXPECT_FLOAT_EQ(p.z, float(j) - 2.5f);
        }
    EXPECT_FLOAT_EQ(bounds(m).min.y, -2.0f);
    // Top 2*6*5, skirt 2 per boundary edge (22 edges), bottom fan 1 per boundary edge.
    EXPECT_EQ(m.triangle_count(), size_t(60 + 44 + 22));
}

TEST(ToolsPrimitives, TransformWithMirrorKeepsOutwardWinding) {
    Mesh m = transformed(torus(1.0f, 0.3f, 16, 8), trs({1, 2, 3}, {1, 0, 0, 0}, {-1, 2, 1}));
    auto r = analyse(m);
    EXPECT_TRUE(r.watertight());
}

TEST(ToolsPrimitives, ExtrudeRejectsDegenerateOutlines) {
    auto two = extrude({{0, 0}, {1, 0}}, 1.0f);
    ASSERT_FALSE(two);
    EXPECT_EQ(two.error().code, penumbra::Errc::InvalidArgument);
    auto bowtie = extrude({{0, 0}, {1, 1}, {1, 0}, {0, 1}}, 1.0f); // zero signed area
    ASSERT_FALSE(bowtie);
    EXPECT_EQ(bowtie.error().code, penumbra::Errc::InvalidArgument);
    EXPECT_FALSE(extrude({{0, 0}, {1, 0}, {0, 1}}, 0.0f));
}

TEST(ToolsPrimitives, UnknownGlyphIsUnsupported) {
    auto g = extrude_text("EQ", 1.0f, 0.1f);
    ASSERT_FALSE(g);
    EXPECT_EQ(g.error().code, penumbra::Errc::Unsupported);
    EXPECT_NE(g.error().message.find("'Q'"), std::string::npos);
}

TEST(ToolsPrimitives, BadParametersAreContractViolations) {
    EXPECT_THROW(uv_sphere(-1.0f), penumbra::ContractViolation);
    EXPECT_THROW(torus(0.2f, 0.5f), penumbra::ContractViolation);
    EXPECT_THROW(heightfield(2, 2, {1, 1}, std::vector<float>(4, 0.0f), -1.0f),
                 penumbra::ContractViolation);
    EXPECT_THROW(lathe({{0, 0}, {0, 1}, {1, 2}, {0, 3}}, 8), penumbra::ContractViolation);
}
