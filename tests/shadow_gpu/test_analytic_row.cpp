// The rendered analytic check [§4.2, Fig. 8-9]: a large flat occluder with a straight edge above
// a receiver plane, rendered through the whole pipeline (depth pre-pass, wedge LI pass), and a
// row of pixels across the edge's penumbra compared with the closed form. Seen from a receiver
// point the occluder's edge cuts the light's disk and the visible part is a circular segment:
// with d the signed distance (in radii) of the disk centre from the cutting line, towards the
// occluded side, fraction = (acos(d) - d sqrt(1 - d^2)) / pi. tests/shadow/test_analytic.cpp
// checks the CPU model the same way and explains the intrinsic error of the paper's linear
// interpolation (0.058 at most against a perfect linear ramp, 0.040 with the falloff).
#include "../render/scene_fixture.hpp"
#include "../shadow/analytic_edge.hpp"
#include "gpu/gl_fixture.hpp"

#include "penumbra/core/jobs.hpp"
#include "penumbra/ecs/registry.hpp"
#include "penumbra/pipeline/frame_pipeline.hpp"
#include "penumbra/render/renderer.hpp"
#include "penumbra/scene/instantiate.hpp"
#include "testing/paths.hpp"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace penumbra;

namespace {

using test::disk_offset;
using test::segment_fraction;

constexpr float kOccluderHeight = 5.0f;

struct RowResult {
    double mean = 0.0, max = 0.0;
    double intrinsic_mean = 0.0; // a perfect linear ramp (or its falloff) on the same pixels
    int samples = 0;
};

class AnalyticRowTest : public test::GlTest {
protected:
    RowResult render_row(glm::vec3 light, float radius, bool falloff, int size,
                         shadow::ShadowMethod method = {.kind = shadow::MethodKind::Wedges}) {
        ecs::Registry reg;
        scene::instantiate(
            reg, test::make_edge_scene(light, radius, 100.0f, assets::Material{}, kOccluderHeight));
        auto r = test::fixture_renderer(size, size);
        if (!r) return {};
        pipeline::FramePipeline frame(*r);
        frame.li().mode = shadow::LiMode::PerLight;
        frame.li().falloff = falloff;
        EXPECT_TRUE(frame.set_method(method));
        // The edge's shadow on the ground, and a camera beside the occluder looking at it (its
        // row of pixels through the image centre runs across the penumbra).
        const glm::dvec3 c(light);
        const double x_shadow = c.x * (1.0 - c.y / (c.y - kOccluderHeight));
        const glm::vec3 target(float(x_shadow), 0.0f, 0.0f);
        const glm::vec3 eye = target + glm::vec3(0.0f, 2.0f, 8.0f);
        const scene::CameraView view = scene::look_at(eye, target, {0.5f, 0.1f}, size, size);
        frame.run(reg, jobs_, view);
        const auto li = r->read_li(0);
        const auto depth = r->read_depth();
        RowResult res;
        const int y = size / 2;
        for (int x = 0; x < size; ++x) {
            const float d = depth[size_t(y) * size + x];
            if (d <= 0.0f) continue;
            const glm::vec4 ndc((x + 0.5f) / size * 2 - 1, (size - 1 - y + 0.5f) / size * 2 - 1, d,
                                1);
            const glm::vec4 wp = view.inv_view_proj * ndc;
            const glm::dvec3 p = glm::dvec3(glm::vec3(wp) / wp.w);
            if (std::abs(p.y) > 1e-2) continue; // the ground only
            const double off = disk_offset(p, c, radius, {0, kOccluderHeight, 0}, {0, 0, 1},
                                           {-1, kOccluderHeight, 0});
            if (off <= -1.0 || off >= 1.0) continue; // the penumbra only
            const double truth = segment_fraction(off);
            const double err = std::abs(li[size_t(y) * size + x] / 255.0 - truth);
            double ramp = (1.0 - off) / 2.0;
            if (falloff) ramp = ramp * ramp * (3.0 - 2.0 * ramp);
            res.intrinsic_mean += std::abs(ramp - truth);
            res.mean += err;
            res.max = std::max(res.max, err);
            ++res.samples;
        }
        if (res.samples) res.mean /= res.samples, res.intrinsic_mean /= res.samples;
        return res;
    }

    JobSystem jobs_{1};
};

TEST_F(AnalyticRowTest, RenderedPenumbraFollowsTheCircularSegment) {
    struct Case {
        glm::vec3 light;
        float radius;
    };
    for (const Case& k : {Case{{1.5f, 10.0f, 0.0f}, 1.0f}, Case{{-1.0f, 12.0f, 0.0f}, 0.5f},
                          Case{{2.0f, 11.0f, 0.0f}, 1.5f}})
        for (bool falloff : {false, true}) {
            const RowResult r = render_row(k.light, k.radius, falloff, 256);
            std::printf("[ analytic row ] light (%.1f, %.0f, 0) r %.1f %-8s %3d px  mean %.4f "
                        "max %.4f (a perfect ramp: mean %.4f)\n",
                        k.light.x, k.light.y, k.radius, falloff ? "falloff" : "linear", r.samples,
                        r.mean, r.max, r.intrinsic_mean);
            SCOPED_TRACE(testing::Message() << "light x " << k.light.x << " falloff " << falloff);
            EXPECT_GT(r.samples, 40); // the row crosses the penumbra
            // The CPU model's bound (test_analytic.cpp) plus one 8-bit step of rounding.
            EXPECT_LT(r.max, (falloff ? 0.040 : 0.058) + 0.015 + 1.0 / 255.0);
            EXPECT_LT(r.mean, r.intrinsic_mean + 0.01);
        }
}

// The exact method on the same rows: one edge fully across the light has its closed form, the
// cap's segment beyond the plane through the point (the planar circular segment of the truth here
// differs from it by well under 0.1 % for these lights).
TEST_F(AnalyticRowTest, ExactFollowsTheCircularSegment) {
    for (glm::vec3 light : {glm::vec3(1.5f, 10.0f, 0.0f), glm::vec3(2.0f, 11.0f, 0.0f)}) {
        const RowResult r =
            render_row(light, 1.0f, false, 256, {.kind = shadow::MethodKind::Exact, .samples = 64});
        std::printf("[ analytic row ] exact, light (%.1f, %.0f, 0) r 1.0: %3d px  mean %.4f max "
                    "%.4f\n",
                    light.x, light.y, r.samples, r.mean, r.max);
        EXPECT_GT(r.samples, 40);
        EXPECT_LT(r.mean, 0.005); // the bound for the straight edge
        EXPECT_LT(r.max, 0.02);
    }
}

} // namespace
