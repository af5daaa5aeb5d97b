// Radius 0: the wedges are exactly the hard shadow volume. What the LI pass computes for a
// camera E and a visible point P (clear value from E's hard count, plus every wedge's pixel
// contribution) must equal the answer of a ray cast from P to the light, except within a tiny
// distance of a shadow boundary.
#include "helpers.hpp"

#include <glm/geometric.hpp>

#include <cstdio>

namespace penumbra::shadow::test {
namespace {

// True when the hard answer is the same at p and at small offsets around it.
bool away_from_boundaries(const RayOccluders& occ, glm::vec3 light, glm::vec3 p, Rng& rng) {
    float v = hard_visibility(occ, light, p);
    for (int k = 0; k < 8; ++k)
        if (hard_visibility(occ, light, p + 2e-3f * rng.on_sphere()) != v) return false;
    return true;
}

void check_hard(const char* name, const std::vector<const Caster*>& cs, glm::vec3 light,
                glm::vec3 lo, glm::vec3 hi, uint64_t seed, int min_quads = 100) {
    LightRun run;
    run.run(cs, ShadowLight{light, 0.0f});
    const RayOccluders occ = occluders_of(cs);
    const auto& g = run.gpu();
    Rng rng(seed);
    int checked = 0, wrong = 0, crossing_quads = 0;
    for (int i = 0; i < 20000 && checked < 600; ++i) {
        glm::vec3 e = rng.in_box(lo, hi), p = rng.in_box(lo, hi);
        // As in the renderer: P is seen from E (no caster in between).
        if (occ.segment_blocked(glm::dvec3(e), glm::dvec3(p))) continue;
        if (!away_from_boundaries(occ, light, p, rng) || !away_from_boundaries(occ, light, e, rng))
            continue;
        const int caps_to_eye = cap_crossings(run.out, run.casters, light, e);
        const float clear = li::li_clear_value(caps_to_eye);
        EXPECT_EQ(li::clamp01(clear), hard_visibility(occ, light, e)); // the eye's own count
        float li_p = li::segment_visibility(g.data(), uint32_t(g.size()), clear, e, p, false);
        float expect = hard_visibility(occ, light, p);
        wrong += li_p != expect;
        for (const GpuWedge& w : g)
            crossing_quads += li::quad_crossing(w, e, p) != 0.0f;
        ++checked;
    }
    std::printf("[ radius 0 ] %-26s %d segments camera -> point, %d quad crossings, %d wrong\n",
                name, checked, crossing_quads, wrong);
    EXPECT_EQ(checked, 600) << name;
    EXPECT_EQ(wrong, 0) << name;
    EXPECT_GE(crossing_quads, min_quads) << name; // the segments went through shadow volumes
}

TEST(ShadowHardShadow, RadiusZeroEqualsARayCastForClosedCasters) {
    Caster sphere(uv_sphere(glm::vec3(0), 1.0f, 24, 12));
    Caster box_c(box(glm::vec3(-1), glm::vec3(1)));
    Caster torus_c(torus(glm::vec3(0), 1.0f, 0.35f, 32, 12));
    Caster blob(humanoid_blob(glm::vec3(0, 0, -1), 2.0f));
    Caster noisy(noisy_sphere(glm::vec3(0), 1.0f, 32, 16, 0.35f, 4));
    const glm::vec3 lo(-4, -4, -6), hi(4, 4, 1.5f);
    check_hard("sphere", {&sphere}, glm::vec3(0.7f, 0.4f, 5.0f), lo, hi, 1);
    check_hard("box", {&box_c}, glm::vec3(-1.5f, 1.0f, 4.0f), lo, hi, 2);
    check_hard("torus", {&torus_c}, glm::vec3(0.3f, -0.2f, 4.0f), lo, hi, 3);
    check_hard("humanoid blob", {&blob}, glm::vec3(2.0f, -1.0f, 3.0f), lo, hi, 4);
    check_hard("noisy sphere", {&noisy}, glm::vec3(0.2f, 0.3f, 3.0f), lo, hi, 5);
}

TEST(ShadowHardShadow, RadiusZeroWithSeveralCastersAndBranchVertices) {
    Caster a(uv_sphere(glm::vec3(-0.6f, 0, 0.5f), 0.6f, 20, 10));
    TestMesh touching = box(glm::vec3(0), glm::vec3(1));
    append(touching, box(glm::vec3(1), glm::vec3(2)));
    Caster b(std::move(touching));
    check_hard("sphere + touching boxes", {&a, &b}, glm::vec3(-3.0f, 1.5f, 6.0f),
               glm::vec3(-4, -4, -6), glm::vec3(4, 4, 1.5f), 6);
}

// A light inside a closed caster: everything outside is dark and the inner surface that faces the
// light casts the silhouette (enclosure.hpp). The count starts from the caps facing away.
TEST(ShadowHardShadow, RadiusZeroWithTheLightInsideAClosedCaster) {
    Caster box_c(box(glm::vec3(-1), glm::vec3(1)));
    Caster torus_c(torus(glm::vec3(0), 1.0f, 0.35f, 32, 12));
    Caster noisy(noisy_sphere(glm::vec3(0), 1.0f, 32, 16, 0.35f, 4));
    const glm::vec3 lo(-4, -4, -6), hi(4, 4, 1.5f);
    // A convex caster has no silhouette from inside: only the caps say "dark".
    check_hard("inside a box", {&box_c}, glm::vec3(0.3f, -0.2f, 0.1f), lo, hi, 7, 0);
    // In the torus' tube the inner wall faces the light: silhouettes, wedges and caps together.
    check_hard("inside a torus' tube", {&torus_c}, glm::vec3(1.0f, 0.05f, 0.02f), lo, hi, 8, 10);
    // Star-shaped about the light: no face turns to it, caps only (like the box).
    check_hard("inside a noisy sphere", {&noisy}, glm::vec3(0.1f, -0.1f, 0.2f), lo, hi, 9, 0);
}

} // namespace
} // namespace penumbra::shadow::test
