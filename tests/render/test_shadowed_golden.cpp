// A golden frame with soft shadows whose numbers are checked independently of the renderer: a
// large flat occluder with two straight edges (along z at x = 0 and along x at z = 4) over a
// grey ground, one spherical light, drawn through the whole frame (FramePipeline, wedges, the
// forward pass). Seen from a ground point a straight edge cuts the light's disk and the visible
// part is a circular segment (tests/shadow/analytic_edge.hpp); the forward pass makes a pixel
// ambient + LI × direct, so with the same frame rendered unshadowed (method none: LI = 1) and
// without the light's direct term (intensity 0: ambient only) every ground pixel's effective LI,
// (shadowed - ambient) / (unshadowed - ambient) in linear colour, must follow the closed form
// through the whole frame: umbra, both penumbrae, lit ground. The golden is checked the same way,
// so its numbers are justified by the closed form, not by a first run; a change in the forward
// path that misuses the LI (ignores it, squares it, darkens the ambient with it, reads the wrong
// pixel or layer) fails here before the golden comparison does.
#include "../shadow/analytic_edge.hpp"
#include "gpu/gl_fixture.hpp"
#include "scene_fixture.hpp"

#include "penumbra/core/image.hpp"
#include "penumbra/core/jobs.hpp"
#include "penumbra/ecs/registry.hpp"
#include "penumbra/pipeline/frame_pipeline.hpp"
#include "penumbra/render/renderer.hpp"
#include "penumbra/scene/instantiate.hpp"
#include "testing/golden.hpp"
#include "testing/paths.hpp"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

using namespace penumbra;

namespace {

constexpr int kW = 160, kH = 120;
constexpr float kOccluderHeight = 5.0f;
constexpr float kEdgeZ = 4.0f; // the occluder's second edge, along x
const glm::vec3 kLight(1.5f, 10.0f, 0.0f);
constexpr float kRadius = 1.0f;
const char* const kGolden = "tests/render/golden/shadowed_edges.png";

assets::Material grey_material() {
    assets::Material grey;
    grey.name = "grey";
    grey.base_color = {0.8f, 0.8f, 0.8f, 1.0f};
    grey.metallic = 0.0f;
    grey.roughness = 1.0f;
    return grey;
}

// The visible fraction of the light from ground point p, from the two edges' circular segments;
// nullopt near the corner, where both edges cut the disk and no one-edge closed form holds.
std::optional<double> closed_form(glm::dvec3 p) {
    const glm::dvec3 c(kLight);
    const double a = test::disk_offset(p, c, kRadius, {0, kOccluderHeight, 0}, {0, 0, 1},
                                       {-1, kOccluderHeight, 0});
    const double b = test::disk_offset(p, c, kRadius, {0, kOccluderHeight, kEdgeZ}, {1, 0, 0},
                                       {0, kOccluderHeight, kEdgeZ - 1});
    // The occluder covers the part of the disk behind both lines.
    if (a <= -1.0 || b <= -1.0) return 1.0;
    if (b >= 1.0) return test::segment_fraction(a);
    if (a >= 1.0) return test::segment_fraction(b);
    return std::nullopt;
}

double srgb_to_linear(double v) {
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

// An 8-bit sRGB value as linear colour, and half the width of the linear interval it stands for.
struct Linear {
    double value, half_step;
};
Linear decode(uint8_t v) {
    const double lo = srgb_to_linear(std::max(0.0, (v - 0.5) / 255.0));
    const double hi = srgb_to_linear(std::min(1.0, (v + 0.5) / 255.0));
    return {srgb_to_linear(v / 255.0), 0.5 * (hi - lo)};
}

struct Frames {
    Image8 shadowed, mix, unshadowed, ambient;
    std::vector<float> depth;
    scene::CameraView view;
};

struct Agreement {
    int ground = 0, penumbra = 0, umbra = 0, lit = 0, outside_bound = 0;
    double mean = 0.0, intrinsic_mean = 0.0; // over the penumbra
    double worst = 0.0, worst_excess = -1.0;
};

class ShadowedGoldenTest : public test::GlTest {
protected:
    std::unique_ptr<render::Renderer> make() {
        render::RendererOptions o;
        // A strong ambient term, so LI wrongly applied to it shows in the umbra.
        o.ambient = glm::vec3(0.2f);
        return test::fixture_renderer(kW, kH, o);
    }

    Image8 render(float intensity, shadow::MethodKind method, shadow::LiMode mode,
                  std::vector<float>* depth = nullptr) {
        auto r = make();
        if (!r) return {};
        ecs::Registry reg;
        scene::instantiate(reg, test::make_edge_scene(kLight, kRadius, intensity, grey_material(),
                                                      kOccluderHeight));
        pipeline::FramePipeline frame(*r);
        frame.li().mode = mode;
        EXPECT_TRUE(frame.set_method({.kind = method}));
        frame.run(reg, jobs_, view_);
        if (depth) *depth = r->read_depth();
        return r->read_color();
    }

    Frames frames() {
        Frames f;
        f.view = view_;
        f.shadowed = render(300.0f, shadow::MethodKind::Wedges, shadow::LiMode::PerLight, &f.depth);
        f.mix = render(300.0f, shadow::MethodKind::Wedges, shadow::LiMode::Mix);
        f.unshadowed = render(300.0f, shadow::MethodKind::None, shadow::LiMode::PerLight);
        f.ambient = render(0.0f, shadow::MethodKind::None, shadow::LiMode::PerLight);
        return f;
    }

    // Every ground pixel of `img` against the closed form. The bound per pixel is the wedges'
    // largest error on a straight edge (0.067, modules/shadow/README.md "Accuracy") plus one
    // 8-bit step of LI rounding, plus what the three images' 8-bit sRGB quantisation allows in
    // the ratio; the mean may exceed a perfect linear ramp's own error (the paper's
    // interpolation, test_analytic_row.cpp) by 0.01 over the penumbra.
    static Agreement compare(const Image8& img, const Frames& f) {
        Agreement a;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                const size_t i = size_t(y) * kW + x;
                const float d = f.depth[i];
                if (d <= 0.0f) continue;
                const glm::vec4 ndc(2.0f * (x + 0.5f) / kW - 1.0f, 1.0f - 2.0f * (y + 0.5f) / kH, d,
                                    1.0f);
                const glm::vec4 wp = f.view.inv_view_proj * ndc;
                const glm::dvec3 p = glm::dvec3(glm::vec3(wp) / wp.w);
                if (std::abs(p.y) > 1e-2) continue; // the ground only
                const auto truth = closed_form(p);
                if (!truth) continue;
                const Linear s = decode(img.at(x, y, 1)), u = decode(f.unshadowed.at(x, y, 1)),
                             amb = decode(f.ambient.at(x, y, 1));
                const double direct = u.value - amb.value;
                if (direct < 0.05) continue; // too dim to read an LI from
                const double li = (s.value - amb.value) / direct;
                const double quant =
                    (s.half_step + amb.half_step + std::abs(li) * (u.half_step + amb.half_step)) /
                    direct;
                const double err = std::abs(li - *truth);
                const double bound = 0.067 + 1.0 / 255.0 + quant;
                ++a.ground;
                a.penumbra += *truth > 0.0 && *truth < 1.0;
                a.umbra += *truth == 0.0;
                a.lit += *truth == 1.0;
                a.outside_bound += err > bound;
                a.worst = std::max(a.worst, err);
                a.worst_excess = std::max(a.worst_excess, err - bound);
                if (*truth > 0.0 && *truth < 1.0) {
                    a.mean += err;
                    // The disk offset of the cutting edge, recovered from the fraction.
                    double lo = -1.0, hi = 1.0;
                    for (int k = 0; k < 50; ++k) {
                        const double mid = 0.5 * (lo + hi);
                        (test::segment_fraction(mid) > *truth ? lo : hi) = mid;
                    }
                    a.intrinsic_mean += std::abs((1.0 - lo) / 2.0 - *truth);
                }
            }
        if (a.penumbra) a.mean /= a.penumbra, a.intrinsic_mean /= a.penumbra;
        return a;
    }

    static void expect_agrees(const char* what, const Agreement& a) {
        std::printf(
            "[ shadowed golden ] %-9s %d ground px (%d umbra, %d penumbra, %d lit): "
            "penumbra mean |LI - closed form| %.4f (a perfect ramp %.4f), worst %.3f, %d past "
            "the bound (worst excess %+.3f)\n",
            what, a.ground, a.umbra, a.penumbra, a.lit, a.mean, a.intrinsic_mean, a.worst,
            a.outside_bound, a.worst_excess);
        SCOPED_TRACE(what);
        // The view holds the umbra, both penumbrae and lit ground.
        EXPECT_GT(a.umbra, 500);
        EXPECT_GT(a.penumbra, 1500);
        EXPECT_GT(a.lit, 500);
        EXPECT_EQ(a.outside_bound, 0);
        EXPECT_LT(a.mean, a.intrinsic_mean + 0.01);
    }

    // Above and beside the occluder's shadow corner, looking down across both penumbrae.
    scene::CameraView view_ =
        scene::look_at({2.5f, 4.0f, 12.5f}, {-1.5f, 0.0f, 6.0f}, {0.9f, 0.1f}, kW, kH);
    JobSystem jobs_{1};
};

TEST_F(ShadowedGoldenTest, SoftShadowsFollowTheClosedFormAndMatchTheGolden) {
    const Frames f = frames();
    ASSERT_EQ(f.shadowed.width, kW);
    ASSERT_EQ(f.unshadowed.width, kW);
    ASSERT_EQ(f.ambient.width, kW);
    expect_agrees("per-light", compare(f.shadowed, f));
    expect_agrees("mix", compare(f.mix, f));
    EXPECT_TRUE(test::matches_golden(f.shadowed, kGolden));
    // The golden itself (as accepted, or as it stands) against the closed form.
    auto golden = read_png(test::source_dir() / kGolden, f.shadowed.channels);
    ASSERT_TRUE(golden) << golden.error().message;
    ASSERT_EQ(golden->width, kW);
    expect_agrees("golden", compare(*golden, f));
}

} // namespace
