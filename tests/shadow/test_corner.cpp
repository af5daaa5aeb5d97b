// Extra wedges around acute vertices (Fig. 7): against a brute-force area-light integration
// (reference_visibility), a triangle's corner shadow is closer to the truth with the corner fan
// than without, for corners the fan is meant for (interior angles of about 30-140 degrees;
// sharper tips are folds, see wedge.hpp).
#include "helpers.hpp"

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>

namespace penumbra::shadow::test {
namespace {

// Mean |light_visibility - reference| over a grid on the receiver z = 0 around the shadow of the
// apex of an isosceles triangle (apex at the origin, height 5, pointing to -x).
double corner_error(float apex_deg, float radius, bool corners, double* max_err, size_t* wedges) {
    float a = apex_deg * 3.14159265f / 180.0f;
    Caster c(triangle({0, 0, 5}, {6, -6 * std::tan(a / 2), 5}, {6, 6 * std::tan(a / 2), 5}));
    RayOccluders occ = occluders_of({&c});
    ShadowLight light{{2.0f, 0.0f, 10.0f}, radius};
    LightRun run;
    run.options.wedges.corner_wedges = corners;
    run.run({&c}, light);
    *wedges = run.gpu().size();
    double sum = 0.0;
    *max_err = 0.0;
    const int n = 32;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            glm::vec3 p(-4.5f + 5.0f * i / (n - 1), -2.5f + 5.0f * j / (n - 1),
                        0.0f); // apex shadow at x = -2
            double e = std::abs(double(point_visibility(run.out, run.casters, p, false)) -
                                reference_visibility(occ, light, p, {24, 7}));
            sum += e;
            *max_err = std::max(*max_err, e);
        }
    return sum / (n * n);
}

TEST(ShadowCorner, ExtraWedgesReduceTheErrorAtAcuteCorners) {
    for (float apex : {30.0f, 40.0f, 60.0f}) {
        double max_off, max_on;
        size_t w_off, w_on;
        double off = corner_error(apex, 0.5f, false, &max_off, &w_off);
        double on = corner_error(apex, 0.5f, true, &max_on, &w_on);
        std::printf("[ corners ] apex %2.0f deg: mean error %.4f with %zu wedges, %.4f with %zu "
                    "(corner fans); max %.3f / %.3f\n",
                    apex, off, w_off, on, w_on, max_off, max_on);
        EXPECT_GT(w_on, w_off);
        EXPECT_LT(on, 0.97 * off) << "apex " << apex; // measured 6-15 % lower
    }
}

TEST(ShadowCorner, ThinSpikesAreFoldsAndStayAccurate) {
    double max_off, max_on;
    size_t w_off, w_on;
    double off = corner_error(20.0f, 0.5f, false, &max_off, &w_off);
    double on = corner_error(20.0f, 0.5f, true, &max_on, &w_on);
    std::printf("[ corners ] apex 20 deg (a fold): mean error %.4f / %.4f\n", off, on);
    EXPECT_LT(on, 0.012);
    EXPECT_LT(off, 0.012);
}

} // namespace
} // namespace penumbra::shadow::test
