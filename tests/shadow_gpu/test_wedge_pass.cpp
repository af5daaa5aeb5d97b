// The GPU LI pass against its CPU specification (li_eval.hpp), on the render fixture scene.
#include "../render/scene_fixture.hpp"
#include "gpu/gl_fixture.hpp"

#include "penumbra/core/file.hpp"
#include "penumbra/core/jobs.hpp"
#include "penumbra/ecs/registry.hpp"
#include "penumbra/gpu/caps.hpp"
#include "penumbra/pipeline/frame_pipeline.hpp"
#include "penumbra/render/renderer.hpp"
#include "penumbra/scene/instantiate.hpp"
#include "penumbra/shadow/li_eval.hpp"
#include "penumbra/shadow/point_volume.hpp"
#include "penumbra/shadow/volume_pass.hpp"
#include "penumbra/shadow/wedge_pass.hpp"
#include "testing/golden.hpp"
#include "testing/paths.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <filesystem>

using namespace penumbra;

namespace {

class WedgePassTest : public test::GlTest {
protected:
    struct Rig {
        ecs::Registry reg;
        std::unique_ptr<render::Renderer> renderer;
        std::unique_ptr<pipeline::FramePipeline> frame;
        render::VisibilityPass* pass = nullptr; // the wedges' pass
        shadow::ShadowSystem& shadows() { return frame->shadows(); }
        scene::CameraView view;
    };

    std::unique_ptr<Rig> make(test::FixtureOptions fo, int w, int h) {
        auto rig = std::make_unique<Rig>();
        scene::instantiate(rig->reg, test::make_test_scene(fo));
        rig->renderer = test::fixture_renderer(w, h);
        if (!rig->renderer) return nullptr;
        rig->frame = std::make_unique<pipeline::FramePipeline>(*rig->renderer);
        EXPECT_TRUE(rig->frame->set_method({.kind = shadow::MethodKind::Wedges}));
        rig->pass = rig->renderer->visibility_pass();
        auto cam = scene::find_camera(rig->reg, "main");
        scene::CameraParams p{rig->reg.get<scene::CameraComponent>(*cam).camera.yfov, 0.1f};
        rig->view = scene::make_view(rig->reg.get<scene::WorldTransform>(*cam).value, p, w, h);
        return rig;
    }

    void frame(Rig& rig) { rig.frame->run(rig.reg, jobs_, rig.view); }

    JobSystem jobs_{1};
};

TEST_F(WedgePassTest, GpuMatchesCpuSpecificationPerPixel) {
    auto rig = make({0.3f, 2, true}, 128, 96);
    ASSERT_TRUE(rig);
    rig->shadows().li().mode = shadow::LiMode::Both;
    rig->shadows().li().round = false; // compare the exact sums
    frame(*rig);
    const auto& f = rig->shadows().frame();
    ASSERT_EQ(f.lights.size(), 2u);
    auto depth = rig->renderer->read_depth();
    int w = 128, h = 96;
    for (int k = 0; k < 2; ++k) {
        auto li = rig->renderer->read_li(k);
        const auto& r = f.lights[size_t(k)];
        ASSERT_GT(r.wedge_count, 0u);
        double max_err = 0.0, sum_err = 0.0;
        int n = 0, umbra = 0, penumbra = 0, lit = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                float d = depth[size_t(y) * w + x];
                if (d <= 0.0f) continue;
                // Top-row-first image: GL row is h-1-y; pixel centre.
                glm::vec4 ndc((x + 0.5f) / w * 2 - 1, (h - 1 - y + 0.5f) / h * 2 - 1, d, 1);
                glm::vec4 wp = rig->view.inv_view_proj * ndc;
                glm::vec3 p = glm::vec3(wp) / wp.w;
                float cpu =
                    shadow::li::segment_visibility(f.wedges.data() + r.wedge_first, r.wedge_count,
                                                   r.eye_li, rig->view.position, p, false);
                float gpu = li[size_t(y) * w + x] / 255.0f;
                double err = std::abs(double(cpu) - gpu);
                max_err = std::max(max_err, err);
                sum_err += err;
                ++n;
                umbra += gpu < 0.02f;
                lit += gpu > 0.98f;
                penumbra += gpu >= 0.02f && gpu <= 0.98f;
            }
        ASSERT_GT(n, 1000);
        std::printf("light %d: %u wedges, mean |gpu-cpu| %.2e, max %.2e; umbra %d penumbra %d "
                    "lit %d px\n",
                    k, r.wedge_count, sum_err / n, max_err, umbra, penumbra, lit);
        // Reconstructed P differs from the GPU's by float rounding; a pixel on a wedge boundary
        // may flip, so a few large errors are allowed, the mean must be tiny.
        EXPECT_LT(sum_err / n, 2e-3);
        EXPECT_GT(umbra, 20);
        EXPECT_GT(penumbra, 50);
        EXPECT_GT(lit, 1000);
    }
    auto color = rig->renderer->read_color();
    (void)write_png(test::scratch_dir() / "wedge_scene.png", color);
}

constexpr const char* kDepthFetch = shadow::kDepthFetchExtension;

TEST_F(WedgePassTest, DepthFetchFollowsTheDriverAndTheSwitches) {
    auto rig = make({0.3f, 2, true}, 96, 72);
    ASSERT_TRUE(rig);
    const bool offered = gpu::has_extension(kDepthFetch);
    std::printf("[ wedges ] %s %s\n", kDepthFetch, offered ? "offered" : "not offered");
    auto fetches = [&](shadow::WedgePassOptions o) {
        EXPECT_TRUE(
            rig->frame->set_method({.kind = shadow::MethodKind::Wedges}, {.wedge_pass = o}));
        frame(*rig);
        auto* pass = dynamic_cast<shadow::WedgeLiPass*>(rig->renderer->visibility_pass());
        EXPECT_NE(pass, nullptr);
        return pass && pass->depth_fetch();
    };
    EXPECT_EQ(fetches({}), offered);
    EXPECT_FALSE(fetches({.depth_fetch = false}));
    EXPECT_EQ(fetches({.split_hard = true}), offered);
    EXPECT_FALSE(fetches({.split_hard = true, .gate = true})); // the gate needs early tests
}

// The raster-only diagnostic draws the hulls and adds nothing, with the split's quads or without:
// every light's layer keeps its clear value, the eye's LI, while the pass proper shadows the same
// frame.
TEST_F(WedgePassTest, RasterOnlyAddsNothing) {
    auto rig = make({0.3f, 2, true}, 96, 72);
    ASSERT_TRUE(rig);
    for (shadow::WedgePassOptions o :
         {shadow::WedgePassOptions{}, shadow::WedgePassOptions{.raster_only = true},
          shadow::WedgePassOptions{.split_hard = true, .gate = true, .raster_only = true}}) {
        const bool raster_only = o.raster_only;
        ASSERT_TRUE(
            rig->frame->set_method({.kind = shadow::MethodKind::Wedges}, {.wedge_pass = o}));
        frame(*rig);
        const auto& f = rig->shadows().frame();
        ASSERT_EQ(f.lights.size(), 2u);
        for (int k = 0; k < 2; ++k) {
            const float clear = 255.0f * f.lights[size_t(k)].eye_li;
            ASSERT_GT(f.lights[size_t(k)].wedge_count, 0u);
            int differ = 0;
            for (float v : rig->renderer->read_li(k))
                differ += v != clear;
            if (raster_only)
                EXPECT_EQ(differ, 0) << "light " << k;
            else
                EXPECT_GT(differ, 100) << "light " << k;
        }
    }
}

TEST_F(WedgePassTest, ADepthFetchingShaderTheDriverRefusesFallsBackToTheCopy) {
    if (!gpu::has_extension(kDepthFetch)) GTEST_SKIP() << kDepthFetch << " not offered";
    // The shaders as shipped, but wedge_li.frag fails to compile when it fetches the depth.
    namespace fs = std::filesystem;
    const fs::path dir = test::scratch_dir() / "shaders_no_depth_fetch";
    fs::remove_all(dir);
    fs::copy(test::content_dir() / "shaders", dir, fs::copy_options::recursive);
    auto text = file::read_text(dir / "shadow" / "wedge_li.frag");
    ASSERT_TRUE(text);
    const size_t eol = text->find('\n');
    ASSERT_NE(eol, std::string::npos);
    text->insert(eol + 1, "#if SCENE_DEPTH_FETCH\n#error this driver refuses the fetch\n#endif\n");
    ASSERT_TRUE(file::write_text(dir / "shadow" / "wedge_li.frag", *text));

    auto li_of = [&](const fs::path& shaders, bool* fetched) {
        ecs::Registry reg;
        scene::instantiate(reg, test::make_test_scene({0.3f, 2, true}));
        render::RendererOptions o;
        o.width = 96, o.height = 72;
        o.shader_dirs = {shaders};
        o.hot_reload = false;
        auto r = render::Renderer::create(o);
        EXPECT_TRUE(r) << (r ? "" : r.error().message);
        std::vector<std::vector<float>> out;
        if (!r) return out;
        pipeline::FramePipeline frame(**r);
        frame.li().mode = shadow::LiMode::PerLight;
        EXPECT_TRUE(frame.set_method({.kind = shadow::MethodKind::Wedges}));
        frame.run(reg, jobs_, test::fixture_view(reg, 96, 72));
        auto* pass = dynamic_cast<shadow::WedgeLiPass*>((*r)->visibility_pass());
        *fetched = pass && pass->depth_fetch();
        for (int k = 0; k < 2; ++k)
            out.push_back((*r)->read_li(k));
        return out;
    };
    bool fetched = true, shipped_fetched = false;
    const auto refused = li_of(dir, &fetched);
    const auto shipped = li_of(test::content_dir() / "shaders", &shipped_fetched);
    EXPECT_FALSE(fetched);
    EXPECT_TRUE(shipped_fetched);
    ASSERT_EQ(refused.size(), shipped.size());
    for (size_t k = 0; k < shipped.size(); ++k) {
        size_t differ = 0;
        for (size_t i = 0; i < shipped[k].size(); ++i)
            differ +=
                std::bit_cast<uint32_t>(refused[k][i]) != std::bit_cast<uint32_t>(shipped[k][i]);
        EXPECT_EQ(differ, 0u) << "light " << k;
    }
}

TEST_F(WedgePassTest, MixLayerIsTheMeanOfTheLightsWhereTheyAgree) {
    auto rig = make({0.8f, 2, true}, 128, 96);
    ASSERT_TRUE(rig);
    // Large lights, light 1 moved beside light 0, so their penumbrae overlap widely: the pixels
    // where neither light clamps.
    const auto lights = scene::lights_in_order(rig->reg);
    ASSERT_EQ(lights.size(), 2u);
    rig->reg.get<scene::LocalTransform>(lights[1]).value.translation = {-1.1f, 4.1f, 1.7f};
    rig->shadows().li().mode = shadow::LiMode::Both;
    rig->shadows().li().round = false;
    frame(*rig);
    auto l0 = rig->renderer->read_li(0), l1 = rig->renderer->read_li(1);
    auto mix = rig->renderer->read_li(render::kMixLayer);
    auto depth = rig->renderer->read_depth();
    double max_err = 0.0;
    size_t compared = 0, surface = 0;
    for (size_t i = 0; i < mix.size(); ++i) {
        if (depth[i] <= 0.0f) continue;
        ++surface;
        // Before clamping, mix = (l0 + l1) / 2 exactly; with clamping it differs only where one
        // light's unclamped sum left [0,255].
        if (l0[i] <= 0.0f || l0[i] >= 255.0f || l1[i] <= 0.0f || l1[i] >= 255.0f) continue;
        max_err = std::max(max_err, double(std::abs(mix[i] - 0.5f * (l0[i] + l1[i]))));
        ++compared;
    }
    std::printf("[ wedge pass ] mix vs mean of the lights: %zu of %zu surface px, max %.4f\n",
                compared, surface, max_err);
    EXPECT_GT(compared, 250u); // both lights' penumbrae overlap here: measured 392 pixels
    EXPECT_LT(max_err, 0.01);  // the same terms summed in another order (measured 0)
}

// LiMode::Both rasterizes each light once into its layer and the mix (two targets): the result
// must be exactly what the single-target modes write, rounding included.
TEST_F(WedgePassTest, BothModeEqualsThePerLightAndMixModes) {
    auto rig = make({0.3f, 2, true}, 96, 72);
    ASSERT_TRUE(rig);
    rig->shadows().li().mode = shadow::LiMode::Both;
    frame(*rig);
    auto b0 = rig->renderer->read_li(0), b1 = rig->renderer->read_li(1);
    auto bmix = rig->renderer->read_li(render::kMixLayer);
    rig->shadows().li().mode = shadow::LiMode::PerLight;
    frame(*rig);
    auto p0 = rig->renderer->read_li(0), p1 = rig->renderer->read_li(1);
    rig->shadows().li().mode = shadow::LiMode::Mix;
    frame(*rig);
    auto mix = rig->renderer->read_li(render::kMixLayer);
    ASSERT_EQ(b0.size(), p0.size());
    size_t differ = 0, shadowed = 0;
    for (size_t i = 0; i < b0.size(); ++i) {
        differ += b0[i] != p0[i] || b1[i] != p1[i] || bmix[i] != mix[i];
        shadowed += mix[i] < 254.5f;
    }
    EXPECT_EQ(differ, 0u);
    EXPECT_GT(shadowed, 200u); // the comparison covers shadowed pixels
}

TEST_F(WedgePassTest, ShadowsDarkenTheImageOnlyWhereLIIsLow) {
    auto rig = make({0.3f, 1, true}, 96, 72);
    ASSERT_TRUE(rig);
    rig->renderer->set_visibility_pass(nullptr);
    frame(*rig);
    Image8 no_shadow = rig->renderer->read_color();
    rig->renderer->set_visibility_pass(rig->pass);
    frame(*rig);
    Image8 shadowed = rig->renderer->read_color();
    auto li = rig->renderer->read_li(0);
    int darker_in_umbra = 0, umbra = 0, changed_when_lit = 0;
    for (size_t i = 0; i < li.size(); ++i) {
        int d = int(no_shadow.pixels[i * 4 + 1]) - int(shadowed.pixels[i * 4 + 1]);
        if (li[i] < 5.0f) umbra++, darker_in_umbra += d > 10;
        if (li[i] >= 254.5f) changed_when_lit += std::abs(d) > 1;
    }
    EXPECT_GT(umbra, 10);
    EXPECT_GT(darker_in_umbra, umbra / 2);
    EXPECT_EQ(changed_when_lit, 0);
}

} // namespace

namespace {

// Fraction of ground pixels (y = 0, the receiver) where two LI images disagree about lit vs
// shadowed. The casters' own faces turned from the light are left out: they are inside their
// stencil volume but on the wedges' boundary, and unlit either way (N·L < 0).
double differing_fraction(const std::vector<float>& a, const std::vector<float>& b,
                          const std::vector<float>& depth, const scene::CameraView& view) {
    size_t n = 0, differ = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        if (depth[i] <= 0.0f) continue;
        int x = int(i % size_t(view.width)), y = int(i / size_t(view.width));
        glm::vec4 ndc((x + 0.5f) / view.width * 2 - 1,
                      (view.height - 1 - y + 0.5f) / view.height * 2 - 1, depth[i], 1);
        glm::vec4 wp = view.inv_view_proj * ndc;
        if (std::abs(wp.y / wp.w) > 1e-3f) continue;
        ++n;
        differ += std::abs(a[i] - b[i]) > 127.0f;
    }
    return n ? double(differ) / double(n) : 1.0;
}

class HardShadowTest : public WedgePassTest {
protected:
    // LI of light 0 from radius-0 wedges and from stencil shadow volumes, same view.
    std::pair<std::vector<float>, std::vector<float>> both(Rig& rig) {
        // Stencil shadow volumes need closed casters (Everitt & Kilgard): the open ground
        // plane receives but does not cast here.
        rig.reg.view<scene::WorldGeometry>().each([](scene::WorldGeometry& g) {
            if (g.indices.size() == 6) g.casts_shadows = false;
        });
        rig.shadows().li().mode = shadow::LiMode::PerLight;
        rig.shadows().settings().build_volumes = true;
        shadow::VolumeLiPass volumes(rig.shadows().frame(), rig.shadows().li());
        frame(rig);
        auto wedges = rig.renderer->read_li(0);
        rig.renderer->set_visibility_pass(&volumes);
        frame(rig);
        auto stencil = rig.renderer->read_li(0);
        rig.renderer->set_visibility_pass(rig.pass);
        return {wedges, stencil};
    }
};

// The stencil volumes once disagreed here on 3.7 % of ground pixels: their side quads were wound
// like the caps, which only a ray entering through a side and leaving through the far cap (the
// bottom of this view) reveals. VolumeLiPass now orients them (point_volume.hpp).
TEST_F(HardShadowTest, RadiusZeroWedgesEqualStencilShadowVolumes) {
    auto rig = make({0.0f, 1, true}, 160, 120);
    ASSERT_TRUE(rig);
    auto [wedges, stencil] = both(*rig);
    auto depth = rig->renderer->read_depth();
    double diff = differing_fraction(wedges, stencil, depth, rig->view);
    {
        Image8 a(160, 120, 1), b(160, 120, 1);
        for (size_t i = 0; i < wedges.size(); ++i)
            a.pixels[i] = uint8_t(wedges[i]), b.pixels[i] = uint8_t(stencil[i]);
        auto dir = test::scratch_dir();
        (void)write_png(dir / "wedges.png", a);
        (void)write_png(dir / "stencil.png", b);
    }
    size_t shadowed = 0;
    for (size_t i = 0; i < stencil.size(); ++i)
        shadowed += depth[i] > 0 && stencil[i] < 127.0f;
    std::printf("radius 0: %.4f%% of receiver pixels differ, %zu shadowed, eye LI %.2f, %u volume "
                "verts, %u sil edges\n",
                diff * 100.0, shadowed, rig->shadows().frame().lights[0].eye_li,
                rig->shadows().frame().lights[0].volume_count,
                rig->shadows().frame().lights[0].silhouette_edges);
    EXPECT_GT(shadowed, 200u);
    EXPECT_LE(diff, 0.001);
}

TEST_F(HardShadowTest, CameraInsideTheUmbraRadiusZeroStillEqualsStencil) {
    auto rig = make({0.0f, 1, true}, 160, 120);
    ASSERT_TRUE(rig);
    // Under the box, below its shadow volume's top, looking across the ground.
    rig->view = scene::look_at({-1.2f, 0.15f, 0.3f}, {2.0f, 0.0f, -1.0f}, {1.0f, 0.05f}, 160, 120);
    auto [wedges, stencil] = both(*rig);
    auto depth = rig->renderer->read_depth();
    const auto& r = rig->shadows().frame().lights[0];
    EXPECT_LT(r.eye_li, 0.5f) << "the camera should be in the umbra";
    double diff = differing_fraction(wedges, stencil, depth, rig->view);
    std::printf("camera in umbra, radius 0: %.4f%% differ (eye LI %.2f, %u near hull vertices)\n",
                diff * 100.0, r.eye_li, r.near_count);
    EXPECT_LE(diff, 0.002);
}

} // namespace

namespace {

TEST(ShadowSystem, HardVolumesAreClosedAndWoundOutwards) {
    // Regression: the side quads once wound like the near cap (a -> b), which the stencil's
    // "count == 0" hid except behind receivers. orient_volume_sides finds nothing to flip in a
    // soup that is already consistent with its caps.
    ecs::Registry reg;
    scene::instantiate(reg, test::make_test_scene({0.0f, 2, true}));
    shadow::ShadowSystem shadows;
    shadows.settings().build_wedges = false;
    shadows.settings().build_volumes = true;
    JobSystem jobs(1);
    shadows.update(reg, jobs, scene::frame_lights(reg), {0.0f, 3.0f, 6.0f}, 0.1f);
    std::vector<glm::vec4> tris = shadows.frame().volume_vertices;
    ASSERT_GT(tris.size(), 300u);
    for (const auto& r : shadows.frame().lights)
        EXPECT_EQ(
            shadow::orient_volume_sides(std::span(tris).subspan(r.volume_first, r.volume_count)),
            0u);
}

TEST(ShadowSystem, RepeatedFramesGiveTheSameWedges) {
    // Per-pair buffers live across frames: nothing may accumulate from one frame to the next.
    ecs::Registry reg;
    scene::instantiate(reg, test::make_test_scene({0.3f, 2, true}));
    shadow::ShadowSystem shadows;
    JobSystem jobs(1);
    shadows.update(reg, jobs, scene::frame_lights(reg), {0.0f, 3.0f, 6.0f}, 0.1f);
    auto first = shadows.timings();
    auto wedges = shadows.frame().wedges.size();
    ASSERT_GT(first.silhouette_edges, 0u);
    for (int i = 0; i < 3; ++i)
        shadows.update(reg, jobs, scene::frame_lights(reg), {0.0f, 3.0f, 6.0f}, 0.1f);
    EXPECT_EQ(shadows.timings().silhouette_edges, first.silhouette_edges);
    EXPECT_EQ(shadows.timings().wedges, first.wedges);
    EXPECT_EQ(shadows.frame().wedges.size(), wedges);
}

} // namespace
