// The reference methods' GPU passes: Heckbert/Herf against the hard volumes (radius 0) and against
// the brute-force CPU solid-angle reference (radius > 0); PCSS sanity on the same scene.
#include "../render/scene_fixture.hpp"
#include "gpu/gl_fixture.hpp"

#include "penumbra/core/jobs.hpp"
#include "penumbra/ecs/registry.hpp"
#include "penumbra/pipeline/frame_pipeline.hpp"
#include "penumbra/render/renderer.hpp"
#include "penumbra/scene/instantiate.hpp"
#include "penumbra/shadow/hh_pass.hpp"
#include "penumbra/shadow/pcss_pass.hpp"
#include "penumbra/shadow/reference.hpp"
#include "penumbra/shadow/volume_pass.hpp"
#include "testing/paths.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace penumbra;

namespace {

class ReferencePassTest : public test::GlTest {
protected:
    struct Rig {
        ecs::Registry reg;
        std::unique_ptr<render::Renderer> renderer;
        std::unique_ptr<pipeline::FramePipeline> frame;
        scene::CameraView view;
        shadow::ShadowSystem& shadows() { return frame->shadows(); }
        int w = 0, h = 0;
    };

    std::unique_ptr<Rig> make(test::FixtureOptions fo, int w, int h) {
        auto rig = std::make_unique<Rig>();
        scene::instantiate(rig->reg, test::make_test_scene(fo));
        rig->renderer = test::fixture_renderer(w, h);
        if (!rig->renderer) return nullptr;
        rig->frame = std::make_unique<pipeline::FramePipeline>(*rig->renderer);
        // Wedges keep the shadow system updating; each test plugs its own pass in.
        EXPECT_TRUE(rig->frame->set_method({.kind = shadow::MethodKind::Wedges}));
        auto cam = scene::find_camera(rig->reg, "main");
        scene::CameraParams p{rig->reg.get<scene::CameraComponent>(*cam).camera.yfov, 0.1f};
        rig->view = scene::make_view(rig->reg.get<scene::WorldTransform>(*cam).value, p, w, h);
        rig->w = w, rig->h = h;
        return rig;
    }
    void frame(Rig& rig, render::VisibilityPass* pass) {
        rig.renderer->set_visibility_pass(pass);
        rig.frame->run(rig.reg, jobs_, rig.view);
    }
    std::optional<glm::vec3> world(const Rig& rig, const std::vector<float>& depth, size_t i) {
        return test::pixel_world(rig.view, depth, i);
    }
    JobSystem jobs_{1};
};

TEST_F(ReferencePassTest, HhWithRadiusZeroEqualsTheHardVolumes) {
    auto rig = make({0.0f, 1, true}, 160, 120);
    ASSERT_TRUE(rig);
    rig->reg.view<scene::WorldGeometry>().each([](scene::WorldGeometry& g) {
        if (g.indices.size() == 6) g.casts_shadows = false; // closed casters only
    });
    rig->shadows().settings().build_volumes = true;
    shadow::VolumeLiPass hard(rig->shadows().frame(), rig->shadows().li());
    shadow::HeckbertHerfPass hh({.samples = 64});
    frame(*rig, &hard);
    auto a = rig->renderer->read_li(0);
    frame(*rig, &hh);
    auto b = rig->renderer->read_li(0);
    EXPECT_EQ(hh.stats().samples, 1u);
    size_t differ = 0, shadowed = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        differ += std::abs(a[i] - b[i]) > 127.0f;
        shadowed += b[i] < 127.0f;
    }
    EXPECT_GT(shadowed, 200u);
    EXPECT_LE(double(differ) / double(a.size()), 0.001);
}

// HH with 256 samples against 48² stratified rays per pixel (reference.hpp) on a grid of pixels.
TEST_F(ReferencePassTest, HhMatchesTheBruteForceSolidAngleReference) {
    auto rig = make({0.4f, 2, true}, 96, 72);
    ASSERT_TRUE(rig);
    shadow::HeckbertHerfPass hh({.samples = 256});
    frame(*rig, &hh);
    auto depth = rig->renderer->read_depth();
    shadow::RayOccluders occ;
    rig->reg.view<scene::WorldGeometry>().each([&](scene::WorldGeometry& g) {
        if (g.casts_shadows) occ.add(g.positions, g.indices);
    });
    const auto& lights = rig->renderer->lights();
    ASSERT_EQ(lights.size(), 2u);
    for (int k = 0; k < 2; ++k) {
        auto li = rig->renderer->read_li(k);
        shadow::ShadowLight light{lights[size_t(k)].position, lights[size_t(k)].radius};
        double sum = 0, max = 0;
        int n = 0, penumbra = 0;
        for (size_t i = 0; i < li.size(); i += 3) {
            auto p = world(*rig, depth, i);
            if (!p) continue;
            // Off the surface a hair towards the camera, as the depth sample is.
            glm::vec3 q = *p + glm::normalize(rig->view.position - *p) * 1e-3f;
            double ref = shadow::reference_visibility(occ, light, q, {48, 5});
            double e = std::abs(li[i] / 255.0 - ref);
            if (ref > 0.02 && ref < 0.98) ++penumbra;
            sum += e, max = std::max(max, e), ++n;
        }
        std::printf("light %d: HH-256 vs 48^2 rays over %d px (%d penumbra): mean %.4f max %.4f\n",
                    k, n, penumbra, sum / n, max);
        EXPECT_GT(penumbra, 20);
        EXPECT_LT(sum / n, 0.01);
    }
}

TEST_F(ReferencePassTest, HhMixIsTheMeanOfTheLights) {
    auto rig = make({0.3f, 2, true}, 64, 48);
    ASSERT_TRUE(rig);
    shadow::HeckbertHerfPass hh({.samples = 32});
    frame(*rig, &hh);
    auto l0 = rig->renderer->read_li(0), l1 = rig->renderer->read_li(1);
    auto mix = rig->renderer->read_li(render::kMixLayer);
    double max_err = 0;
    for (size_t i = 0; i < mix.size(); ++i)
        max_err = std::max(max_err, double(std::abs(mix[i] - 0.5f * (l0[i] + l1[i]))));
    EXPECT_LT(max_err, 0.01);
}

// PCSS with a point light is a plain cube shadow map: it must agree with the hard volumes away
// from shadow edges (a map texel's worth of pixels may differ at them).
TEST_F(ReferencePassTest, PcssWithRadiusZeroIsTheHardShadow) {
    auto rig = make({0.0f, 1, true}, 160, 120);
    ASSERT_TRUE(rig);
    rig->reg.view<scene::WorldGeometry>().each([](scene::WorldGeometry& g) {
        if (g.indices.size() == 6) g.casts_shadows = false;
    });
    shadow::HeckbertHerfPass hh({.samples = 1});
    shadow::PcssLiPass pcss({.map_size = 1024});
    frame(*rig, &hh);
    auto a = rig->renderer->read_li(0);
    frame(*rig, &pcss);
    auto b = rig->renderer->read_li(0);
    size_t differ = 0, shadowed = 0;
    for (size_t i = 0; i < a.size(); ++i)
        differ += std::abs(a[i] - b[i]) > 127.0f, shadowed += a[i] < 127.0f;
    std::printf("pcss radius 0 vs hard: %.3f%% of pixels differ, %zu shadowed\n",
                100.0 * double(differ) / double(a.size()), shadowed);
    EXPECT_GT(shadowed, 200u);
    EXPECT_LT(double(differ) / double(a.size()), 0.01);
}

// With a real light PCSS has a penumbra and stays near the reference (a loose bound: PCSS is an
// approximation; the comparison command measures how near).
TEST_F(ReferencePassTest, PcssIsSoftAndNearTheReference) {
    auto rig = make({0.4f, 1, true}, 96, 72);
    ASSERT_TRUE(rig);
    shadow::HeckbertHerfPass hh({.samples = 256});
    shadow::PcssLiPass pcss;
    frame(*rig, &hh);
    auto ref = rig->renderer->read_li(0);
    frame(*rig, &pcss);
    auto li = rig->renderer->read_li(0);
    auto depth = rig->renderer->read_depth();
    double sum = 0;
    int n = 0, soft = 0;
    for (size_t i = 0; i < li.size(); ++i) {
        if (depth[i] <= 0.0f) continue;
        sum += std::abs(li[i] - ref[i]) / 255.0, ++n;
        soft += li[i] > 10.0f && li[i] < 245.0f;
    }
    std::printf("pcss vs hh-256: mean %.4f over %d px, %d soft px\n", sum / n, n, soft);
    EXPECT_GT(soft, 50);
    EXPECT_LT(sum / n, 0.05);
}

} // namespace
