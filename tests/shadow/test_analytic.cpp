// Analytic check [§4.2, Fig. 8-9]: a large flat occluder with a straight edge above a receiver
// plane. Seen from a receiver point the occluder's edge line cuts the light's disk, and the
// visible part is a circular segment: with d the signed distance (in radii) of the disk centre
// from the cutting line, towards the occluded side,
//     fraction = (acos(d) - d * sqrt(1 - d^2)) / pi
// light_visibility along a row of receiver points across the penumbra is compared with it.
//
// The bound. The wedge model interpolates s linearly across the penumbra (Eq. 2-3 along a fixed
// direction; exactly linear here, up to the side directions' slight tilt), while the truth is
// the circular-segment curve, so even a perfect wedge is off by max |F(d) - (1 - d)/2| = 0.058
// (at d ~ 0.62), and by max |F(d) - smoothstep((1 - d)/2)| = 0.040 with the falloff of §4.2.
// The test computes these intrinsic errors from the same closed forms and allows 0.015 on top:
// Eq. 3 measures t_f, t_b along side directions shared with the neighbours at the edge's far
// ends, where this 120-unit occluder is seen almost edge-on from the light, so they are tilted
// a few degrees and shift s by up to 0.016 mid-penumbra (measured; the paper's construction
// shares this); the paper's f = c - r n planes sit at atan(r/D) instead of the tangent's
// asin(r/D); the disk model is not exactly the solid angle (checked separately below: 0.001).
#include "analytic_edge.hpp"
#include "helpers.hpp"

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>

namespace penumbra::shadow::test {
namespace {

using penumbra::test::disk_offset;
using penumbra::test::segment_fraction;

double smoothstep01(double s) {
    return s * s * (3.0 - 2.0 * s);
}

struct RowStats {
    double mean = 0.0, max = 0.0, intrinsic = 0.0, ref_mean = 0.0;
};

RowStats row(const ShadowLight& light, bool falloff) {
    // Occluder: z = 5, x in [-60, 0], y in [-60, 60], facing the light; edge along y at x = 0.
    Caster occ(quad({-60, -60, 5}, {0, -60, 5}, {0, 60, 5}, {-60, 60, 5}));
    LightRun run;
    run.run({&occ}, light);
    RayOccluders rays = occluders_of({&occ});
    const glm::dvec3 c(light.centre);
    const double r = light.radius;
    // The edge's shadow on z = 0: from the light centre through (0, 0, 5).
    const double x_shadow = c.x + (0.0 - c.x) * (c.z / (c.z - 5.0));
    const double half = r * 5.0 / (c.z - 5.0) * 1.4; // a little beyond the penumbra
    RowStats st;
    const int n = 81;
    for (int i = 0; i < n; ++i) {
        glm::dvec3 p(x_shadow - half + 2.0 * half * i / (n - 1), 0.0, 0.0);
        double d =
            disk_offset(p, c, r, glm::dvec3(0, 0, 5), glm::dvec3(0, 1, 0), glm::dvec3(-1, 0, 5));
        double truth = segment_fraction(d);
        double model = li::clamp01(run.li_from_light(glm::vec3(p), falloff));
        double ramp = std::clamp((1.0 - d) / 2.0, 0.0, 1.0);
        if (falloff) ramp = smoothstep01(ramp);
        double err = std::abs(model - truth);
        st.mean += err / n;
        st.max = std::max(st.max, err);
        st.intrinsic = std::max(st.intrinsic, std::abs(ramp - truth));
        st.ref_mean +=
            std::abs(truth - reference_visibility(rays, light, glm::vec3(p), {48, 2})) / n;
    }
    return st;
}

TEST(ShadowAnalytic, StraightEdgePenumbraFollowsTheCircularSegment) {
    for (const ShadowLight light :
         {ShadowLight{{0.0f, 0.0f, 10.0f}, 1.0f}, ShadowLight{{1.5f, 0.0f, 10.0f}, 0.5f},
          ShadowLight{{-2.0f, 0.0f, 12.0f}, 1.5f}})
        for (bool falloff : {false, true}) {
            RowStats st = row(light, falloff);
            std::printf("[ analytic ] light (%.1f, 0, %.0f) r %.1f %-10s mean %.4f max %.4f "
                        "(intrinsic %.4f; disk model vs brute-force solid angle %.4f)\n",
                        light.centre.x, light.centre.z, light.radius,
                        falloff ? "falloff" : "linear", st.mean, st.max, st.intrinsic, st.ref_mean);
            EXPECT_LE(st.max, st.intrinsic + 0.015);
            EXPECT_LE(st.mean, falloff ? 0.025 : 0.03);
            EXPECT_LT(st.intrinsic, falloff ? 0.045 : 0.065); // the closed forms themselves
            EXPECT_LT(st.ref_mean, 0.01); // the brute-force reference agrees with the closed form
        }
}

TEST(ShadowAnalytic, LitUmbraAndHalfwayPoints) {
    ShadowLight light{{0.0f, 0.0f, 10.0f}, 1.0f};
    Caster occ(quad({-60, -60, 5}, {0, -60, 5}, {0, 60, 5}, {-60, 60, 5}));
    LightRun run;
    run.run({&occ}, light);
    EXPECT_EQ(point_visibility(run.out, run.casters, glm::vec3(3, 0, 0), false), 1.0f);  // lit
    EXPECT_EQ(point_visibility(run.out, run.casters, glm::vec3(-3, 0, 0), false), 0.0f); // umbra
    // Half way (0.5 by symmetry, up to the side directions' tilt described above).
    EXPECT_NEAR(point_visibility(run.out, run.casters, glm::vec3(0, 0, 0), false), 0.5f, 0.03f);
    EXPECT_NEAR(point_visibility(run.out, run.casters, glm::vec3(0, 0, 0), true), 0.5f, 0.03f);
}

} // namespace
} // namespace penumbra::shadow::test
