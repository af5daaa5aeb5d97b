// Point-in-closed-caster tests (enclosure.hpp): the watertight ray against the solid-angle
// reference, rays exactly through edges and vertices, which meshes count as closed, and what a
// light inside a closed caster does to the LI: dark outside, against the brute-force reference.
#include "helpers.hpp"

#include "penumbra/shadow/enclosure.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstdio>

namespace penumbra::shadow::test {
namespace {

TEST(ShadowEnclosure, ClosedMeansWatertightAndConsistentlyWound) {
    EXPECT_TRUE(is_closed(Caster(box(glm::vec3(-1), glm::vec3(1))).adjacency));
    EXPECT_TRUE(is_closed(Caster(uv_sphere(glm::vec3(0), 1.0f, 16, 8)).adjacency));
    EXPECT_TRUE(is_closed(Caster(torus(glm::vec3(0), 1.0f, 0.3f, 24, 8)).adjacency));
    EXPECT_FALSE(is_closed(Caster(quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0})).adjacency));
    TestMesh flipped_face = box(glm::vec3(-1), glm::vec3(1));
    std::swap(flipped_face.indices[0], flipped_face.indices[1]); // one triangle wound backwards
    EXPECT_FALSE(is_closed(Caster(std::move(flipped_face)).adjacency));
    EXPECT_FALSE(is_closed(MeshAdjacency{}));
}

TEST(ShadowEnclosure, FastWindingEqualsTheSolidAngleReference) {
    struct Case {
        const char* name;
        TestMesh mesh;
    };
    std::vector<Case> cases;
    cases.push_back({"box", grid_box(glm::vec3(-1), glm::vec3(1), 3)});
    cases.push_back({"sphere", uv_sphere(glm::vec3(0.1f), 1.0f, 24, 12)});
    cases.push_back({"torus", torus(glm::vec3(0), 1.0f, 0.35f, 32, 12)});
    cases.push_back({"noisy sphere", noisy_sphere(glm::vec3(0), 1.0f, 32, 16, 0.35f, 4)});
    cases.push_back({"humanoid blob", humanoid_blob(glm::vec3(0, -1, 0), 2.0f)});
    TestMesh two = box(glm::vec3(0), glm::vec3(1));
    append(two, box(glm::vec3(1), glm::vec3(2))); // touching at a corner
    cases.push_back({"boxes touching at a corner", std::move(two)});
    for (const Case& c : cases) {
        Caster caster(c.mesh);
        ASSERT_TRUE(is_closed(caster.adjacency)) << c.name;
        // Points in the mesh's bounding box grown by a quarter of its size on every side.
        glm::vec3 lo(1e30f), hi(-1e30f);
        for (const glm::vec3& v : c.mesh.positions)
            lo = glm::min(lo, v), hi = glm::max(hi, v);
        const glm::vec3 margin = 0.25f * (hi - lo);
        TrianglePlanes planes;
        compute_triangle_planes(caster.adjacency, caster.mesh.positions, planes);
        Rng rng(11);
        int inside = 0, mismatches = 0;
        const int n = 3000;
        for (int i = 0; i < n; ++i) {
            const glm::vec3 p = rng.in_box(lo - margin, hi + margin);
            const int fast = winding_number(caster.adjacency, caster.mesh.positions, p);
            const int ref = winding_number_reference(caster.adjacency, caster.mesh.positions, p);
            mismatches += fast != ref;
            // The planes' bounds give the same answer as a pass over the positions.
            EXPECT_EQ(light_inside_closed(caster.adjacency, caster.mesh.positions, p),
                      light_inside_closed(caster.adjacency, caster.mesh.positions, planes, p));
            inside += ref != 0;
            EXPECT_GE(ref, 0) << c.name; // outward winding (+2 where the blob's parts overlap)
        }
        std::printf("[ enclosure ] %-28s %d of %d points inside, %d mismatches\n", c.name, inside,
                    n, mismatches);
        EXPECT_EQ(mismatches, 0) << c.name;
        EXPECT_GT(inside, 100) << c.name;
    }
}

TEST(ShadowEnclosure, RaysThroughEdgesAndVerticesCountOnce) {
    // Each face of the box is two triangles split along a diagonal: from every point with
    // |y| = |z| the +x ray hits a diagonal edge, from (y, z) on the grid lines an edge shared
    // across faces, from the grid's corners a vertex shared by up to six triangles.
    Caster c(grid_box(glm::vec3(-1), glm::vec3(1), 2));
    int checked = 0;
    for (float x : {-0.9f, 0.0f, 0.5f})
        for (float y : {-0.5f, 0.0f, 0.5f})
            for (float z : {-0.5f, 0.0f, 0.5f}) {
                EXPECT_EQ(winding_number(c.adjacency, c.mesh.positions, {x, y, z}), 1)
                    << x << " " << y << " " << z;
                EXPECT_EQ(winding_number(c.adjacency, c.mesh.positions, {x - 3.0f, y, z}), 0);
                ++checked;
            }
    // Along a box edge line from outside: the ray grazes the box (y = z = 1).
    EXPECT_EQ(winding_number(c.adjacency, c.mesh.positions, {-3.0f, 1.0f, 1.0f}), 0);
    EXPECT_EQ(checked, 27);
    // Reversed winding (an inside-out caster: a room with inward normals, a mirrored instance)
    // winds -1 around a point in it, which is outside the oriented solid: its light-facing caps
    // stay, and they already darken everything outside (every face turns to the light).
    TestMesh inv = grid_box(glm::vec3(-1), glm::vec3(1), 2);
    for (size_t t = 0; t + 2 < inv.indices.size(); t += 3)
        std::swap(inv.indices[t], inv.indices[t + 1]);
    Caster ci(std::move(inv));
    const glm::vec3 light(0.3f, 0.1f, -0.2f);
    EXPECT_EQ(winding_number(ci.adjacency, ci.mesh.positions, light), -1);
    EXPECT_FALSE(light_inside_closed(ci.adjacency, ci.mesh.positions, light));
    LightRun run;
    run.run({&ci}, ShadowLight{light, 0.2f});
    for (glm::vec3 p : {glm::vec3(5, 0, 0), glm::vec3(0, -6, 1), glm::vec3(-3, 4, 2)})
        EXPECT_EQ(point_visibility(run.out, run.casters, p, false), 0.0f) << p.x << " " << p.y;
}

TEST(ShadowEnclosure, OpenCastersHaveNoInside) {
    // A box without its top: a point in it is not enclosed, its light-facing caps stay.
    TestMesh open = box(glm::vec3(-1), glm::vec3(1));
    const auto& pos = open.positions;
    std::vector<uint32_t> kept;
    for (size_t t = 0; t + 2 < open.indices.size(); t += 3) {
        bool top = true;
        for (int k = 0; k < 3; ++k)
            top = top && pos[open.indices[t + size_t(k)]].y == 1.0f;
        if (!top)
            kept.insert(kept.end(), open.indices.begin() + long(t),
                        open.indices.begin() + long(t) + 3);
    }
    open.indices = kept;
    Caster c(std::move(open));
    EXPECT_FALSE(is_closed(c.adjacency));
    EXPECT_FALSE(light_inside_closed(c.adjacency, c.mesh.positions, glm::vec3(0)));
}

// A light sphere inside a closed box: every point outside is dark, every point inside lit, as
// the brute-force reference says. Before enclosure.hpp the wedges counted no caps here and
// lit the whole world.
TEST(ShadowEnclosure, LightInsideAClosedCasterDarkensEverythingOutside) {
    Caster box_c(box(glm::vec3(-1), glm::vec3(1)));
    Caster torus_c(torus(glm::vec3(0), 1.0f, 0.35f, 32, 12));
    struct Case {
        const char* name;
        const Caster* caster;
        ShadowLight light;
    };
    const Case cases[] = {{"box", &box_c, {glm::vec3(0.2f, -0.1f, 0.3f), 0.3f}},
                          {"torus tube", &torus_c, {glm::vec3(0.0f, 1.0f, 0.05f), 0.1f}}};
    for (const Case& c : cases) {
        LightRun run;
        run.run({c.caster}, c.light);
        ASSERT_TRUE(run.out.casters[0].light_inside) << c.name;
        const RayOccluders occ = occluders_of({c.caster});
        ReferenceOptions ro;
        ro.samples_per_axis = 12;
        Rng rng(5);
        int outside = 0, worst_outside = 0;
        double err = 0.0, worst = 0.0;
        for (int i = 0; i < 400; ++i) {
            const glm::vec3 p = rng.in_box(glm::vec3(-4.0f), glm::vec3(4.0f));
            if (winding_number_reference(c.caster->adjacency, c.caster->mesh.positions, p) != 0)
                continue;
            const float v = point_visibility(run.out, run.casters, p, false);
            const float ref = reference_visibility(occ, c.light, p, ro);
            ASSERT_EQ(ref, 0.0f) << c.name; // the light is wholly inside
            err += std::abs(v - ref);
            worst_outside += v > 0.01f;
            worst = std::max(worst, double(v));
            ++outside;
        }
        std::printf("[ enclosure ] light inside the %-10s %d points outside, mean LI %.4f, "
                    "max %.4f, %d above 0.01\n",
                    c.name, outside, err / outside, worst, worst_outside);
        EXPECT_GT(outside, 300) << c.name;
        EXPECT_EQ(worst_outside, 0) << c.name;
    }
}

} // namespace
} // namespace penumbra::shadow::test
