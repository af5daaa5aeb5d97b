// The LI evaluation of li_eval.hpp [§4, Eq. 2-3, §5]: s inside a wedge, the contribution in
// every entry/exit case (against the paper's entry/exit form), radius 0, falloff, agreement
// with the paper's form where it is consistent, and the unclamped clear value.
#include "helpers.hpp"

#include <glm/geometric.hpp>

#include <cmath>

namespace penumbra::shadow::test {
namespace {

// A large square occluder at z = 5 covering x < 0 (straight edge along y at x = 0), under a
// light at height 10: the edge's wedge is a clean ramp from x = -r (umbra) to x = +r (lit) on
// the plane z = 0.
struct StraightEdge {
    ShadowLight light;
    WedgeOutput out;
    const GpuWedge* edge = nullptr;
    explicit StraightEdge(float r, glm::vec3 centre = {0, 0, 10}) : light{centre, r} {
        std::vector<glm::vec3> loop = {{-50, -50, 5}, {0, -50, 5}, {0, 50, 5}, {-50, 50, 5}};
        WedgeScratch s;
        build_loop_wedges(loop, light, WedgeOptions{}, s, out);
        for (size_t i = 0; i < out.wedges.size(); ++i)
            if (out.wedges[i].kind == WedgeKind::Edge && out.wedges[i].a == glm::vec3(0, -50, 5))
                edge = &out.gpu_wedges[i];
    }
};

TEST(ShadowLi, SIsARampAcrossAStraightEdgesPenumbra) {
    StraightEdge se(1.0f);
    ASSERT_NE(se.edge, nullptr);
    float prev = -1.0f;
    for (int i = 0; i <= 40; ++i) {
        float x = -0.99f + 1.98f * float(i) / 40.0f;
        glm::vec3 p(x, 0.0f, 0.0f);
        ASSERT_TRUE(li::wedge_contains(*se.edge, p)) << x;
        float s = li::wedge_s(*se.edge, p);
        EXPECT_GT(s, prev); // strictly increasing towards the lit side
        // Light directly above the edge: s is close to the linear ramp (x + r) / 2r on the
        // receiver plane (not exactly: the side directions, averaged with the corner wedges'
        // quad normals at the far ends, are tilted slightly out of the horizontal).
        EXPECT_NEAR(s, (x + 1.0f) / 2.0f, 0.02f);
        prev = s;
    }
    EXPECT_FALSE(li::wedge_contains(*se.edge, glm::vec3(1.05f, 0, 0)));
    EXPECT_FALSE(li::wedge_contains(*se.edge, glm::vec3(-1.05f, 0, 0)));
    EXPECT_FALSE(li::wedge_contains(*se.edge, glm::vec3(0, 0, 7))); // above the edge
}

TEST(ShadowLi, ContributionInEveryEntryAndExitCase) {
    StraightEdge se(1.0f);
    const GpuWedge& w = *se.edge;
    const glm::vec3 lit(3, 0, 0), umbra(-3, 0, 0), inside_a(0.5f, 0, 0), inside_b(-0.4f, 0, -1);
    const float sa = li::wedge_s(w, inside_a), sb = li::wedge_s(w, inside_b);
    // Misses the wedge entirely.
    EXPECT_EQ(li::wedge_contribution(w, lit, glm::vec3(3, 5, 0), false), 0.0f);
    EXPECT_EQ(li::wedge_contribution(w, glm::vec3(0, 0, 8), glm::vec3(-3, 0, 8), false), 0.0f);
    // Through it: in by the front plane (s = 1), out by the back plane (s = 0), exactly.
    EXPECT_EQ(li::wedge_contribution(w, lit, umbra, false), -1.0f);
    EXPECT_EQ(li::wedge_contribution(w, umbra, lit, false), 1.0f);
    // Ending inside: s(P) - 1 from the lit side, s(P) - 0 from the umbra side.
    EXPECT_NEAR(li::wedge_contribution(w, lit, inside_a, false), sa - 1.0f, 1e-6f);
    EXPECT_NEAR(li::wedge_contribution(w, umbra, inside_a, false), sa, 1e-6f);
    // Starting inside (the camera in a penumbra).
    EXPECT_NEAR(li::wedge_contribution(w, inside_a, inside_b, false), sb - sa, 1e-6f);
    EXPECT_NEAR(li::wedge_contribution(w, inside_a, umbra, false), -sa, 1e-6f);
    EXPECT_NEAR(li::wedge_contribution(w, inside_b, lit, false), 1.0f - sb, 1e-6f);
    // A degenerate segment.
    EXPECT_EQ(li::wedge_contribution(w, inside_a, inside_a, false), 0.0f);
    // In all of the above the paper's entry/exit form gives the same (one wedge, no neighbour
    // needed to cancel anything).
    for (glm::vec3 e : {lit, umbra, inside_a, inside_b})
        for (glm::vec3 p : {lit, umbra, inside_a, inside_b})
            EXPECT_NEAR(li::wedge_contribution(w, e, p, false),
                        li::wedge_contribution_paper(w, e, p, false, false), 1e-5f);
    // Leaving sideways past the end of the edge (into the corner fan's territory): this wedge
    // alone gives back its own correction, and the quad is not crossed.
    glm::vec3 beyond_end(0.5f, 120.0f, 0.0f); // the edge's end at y = 50 casts to y = 100 here
    EXPECT_FALSE(li::wedge_corrects(w, beyond_end));
    EXPECT_EQ(li::quad_crossing(w, inside_a, beyond_end), 0.0f);
    EXPECT_NEAR(li::wedge_contribution(w, inside_a, beyond_end, false), 1.0f - sa, 1e-6f);
    // The correction is s - h: s - 1 on the lit side of the quad plane, s on the other.
    EXPECT_NEAR(li::wedge_correction(w, inside_a, false), sa - 1.0f, 1e-6f);
    EXPECT_NEAR(li::wedge_correction(w, inside_b, false), sb, 1e-6f);
    EXPECT_EQ(li::wedge_correction(w, lit, false), 0.0f);
}

TEST(ShadowLi, RadiusZeroCrossingsCountExactlyOne) {
    StraightEdge se(0.0f);
    const GpuWedge& w = *se.edge;
    EXPECT_EQ(w.back, -w.front);
    Rng rng(1);
    for (int i = 0; i < 200; ++i) {
        glm::vec3 a = rng.in_box(glm::vec3(0.2f, -40, -20), glm::vec3(20, 40, 4)); // lit side
        glm::vec3 b = rng.in_box(glm::vec3(-20, -40, -20), glm::vec3(-0.2f, 40, 4));
        // Crosses the quad plane through the light centre and the edge (x = 0 below z = 5).
        glm::vec3 hit = a + (b - a) * (a.x / (a.x - b.x));
        float expect = hit.z < 5.0f ? -1.0f : 0.0f;
        EXPECT_EQ(li::wedge_contribution(w, a, b, false), expect);
        EXPECT_EQ(li::wedge_contribution(w, b, a, false), -expect);
    }
}

TEST(ShadowLi, FalloffKeepsTheConstantsAndTelescopes) {
    EXPECT_EQ(li::falloff(0.0f), 0.0f);
    EXPECT_EQ(li::falloff(1.0f), 1.0f);
    EXPECT_EQ(li::falloff(0.5f), 0.5f);
    for (int i = 1; i < 100; ++i)
        EXPECT_GT(li::falloff(i / 100.0f), li::falloff((i - 1) / 100.0f));
    StraightEdge se(1.0f);
    const GpuWedge& w = *se.edge;
    EXPECT_EQ(li::wedge_contribution(w, glm::vec3(3, 0, 0), glm::vec3(-3, 0, 0), true), -1.0f);
    glm::vec3 p(0.5f, 0, 0);
    EXPECT_NEAR(li::wedge_contribution(w, glm::vec3(3, 0, 0), p, true),
                li::falloff(li::wedge_s(w, p)) - 1.0f, 1e-6f);
}

TEST(ShadowLi, PaperFormAgreesWhereItsSideValuesCancel) {
    // Under a small light a convex caster's wedges tile cleanly, and the paper's entry/exit sums
    // (with shared side crossings evaluated, or skipped as in §5) agree with the path-independent
    // form for segments that pass no caster.
    Caster c(uv_sphere(glm::vec3(0), 1.0f, 24, 12));
    LightRun run;
    run.run({&c}, ShadowLight{{0.5f, 0.3f, 5.0f}, 0.2f});
    const auto& g = run.gpu();
    Rng rng(6);
    int compared = 0, eval_off = 0, skip_off = 0;
    for (int i = 0; i < 4000 && compared < 800; ++i) {
        glm::vec3 e = rng.in_box(glm::vec3(-3, -3, -4), glm::vec3(3, 3, 1.5f));
        glm::vec3 p = rng.in_box(glm::vec3(-3, -3, -4), glm::vec3(3, 3, 1.5f));
        if (cap_crossings(run.out, run.casters, e, p) != 0) continue;
        ++compared;
        float ours = run.li_from_light(p);
        float li_e = run.li_from_light(e);
        float eval =
            li_e + li::sum_contributions_paper(g.data(), uint32_t(g.size()), e, p, false, false);
        float skip =
            li_e + li::sum_contributions_paper(g.data(), uint32_t(g.size()), e, p, false, true);
        eval_off += std::abs(eval - ours) > 0.02f;
        skip_off += std::abs(skip - ours) > 1e-3f;
    }
    EXPECT_EQ(compared, 800);
    EXPECT_LE(eval_off, 8); // the paper's evaluated side values match up to the seams' C0 error
    EXPECT_LE(skip_off, 2); // skipping is the same sum, up to float at the seams
}

TEST(ShadowLi, PixelContributionFoldsTheCameraTermIntoTheClearValue) {
    Caster c(torus(glm::vec3(0), 1.0f, 0.35f, 32, 12));
    LightRun run;
    run.run({&c}, ShadowLight{{0.5f, 0.3f, 4.0f}, 0.8f});
    const auto& g = run.gpu();
    Rng rng(9);
    int checked = 0;
    for (int i = 0; i < 2000 && checked < 300; ++i) {
        glm::vec3 e = rng.in_box(glm::vec3(-3, -3, -4), glm::vec3(3, 3, 1.5f));
        glm::vec3 p = rng.in_box(glm::vec3(-3, -3, -4), glm::vec3(3, 3, 1.5f));
        if (cap_crossings(run.out, run.casters, e, p) != 0) continue;
        // What the GPU does: clear to the eye's hard count, add pixel contributions, clamp.
        float clear =
            li::li_clear_value(cap_crossings(run.out, run.casters, run.out.light.centre, e));
        float gpu = li::segment_visibility(g.data(), uint32_t(g.size()), clear, e, p, false);
        EXPECT_NEAR(gpu, li::clamp01(run.li_from_light(p)), 1e-4f);
        ++checked;
    }
    EXPECT_EQ(checked, 300);
}

TEST(ShadowLi, ClearValueIsUnclampedAndThePixelValueClamped) {
    // Two coincident occluders: a camera behind both has the hard count -1; a pixel that leaves
    // one of the umbras must still read 0, not 1.
    StraightEdge se(0.5f);
    std::vector<GpuWedge> twice = {*se.edge, *se.edge};
    const glm::vec3 eye(-3, 0, 0); // behind the occluder: 2 caps crossed from the light
    float clear = li::li_clear_value(2);
    EXPECT_EQ(clear, -1.0f);
    EXPECT_EQ(li::eye_visibility(twice.data(), 2, eye, 2, false), -1.0f);
    EXPECT_EQ(li::clamp01(li::eye_visibility(twice.data(), 2, eye, 2, false)), 0.0f);
    // A lit pixel: both quads crossed back out, +2.
    EXPECT_EQ(li::segment_visibility(twice.data(), 2, clear, eye, glm::vec3(3, 0, 0), false), 1.0f);
    // Leaving only one of two distinct umbras reads 0; a clamped clear value would read 1.
    std::vector<GpuWedge> one = {*se.edge};
    EXPECT_EQ(li::segment_visibility(one.data(), 1, clear, eye, glm::vec3(3, 0, 0), false), 0.0f);
    EXPECT_EQ(li::segment_visibility(one.data(), 1, 0.0f, eye, glm::vec3(3, 0, 0), false), 1.0f);
}

} // namespace
} // namespace penumbra::shadow::test
