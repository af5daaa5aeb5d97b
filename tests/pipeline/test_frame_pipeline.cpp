// FramePipeline: the frame's light list (radius scale applied) reaches every shadow method, the
// caller's hook runs after the transforms and before the lights are read, and a shader edited
// on disk shows in the next frames without anyone but the pipeline polling.
#include "../render/scene_fixture.hpp"
#include "gpu/gl_fixture.hpp"

#include "penumbra/core/clock.hpp"
#include "penumbra/core/file.hpp"
#include "penumbra/pipeline/frame_pipeline.hpp"
#include "penumbra/scene/components.hpp"
#include "penumbra/scene/instantiate.hpp"
#include "testing/paths.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

using namespace penumbra;
namespace fs = std::filesystem;

namespace {

class FramePipelineTest : public test::GlTest {
protected:
    std::unique_ptr<render::Renderer> make_renderer(int w, int h, const fs::path& shaders,
                                                    bool hot_reload) {
        render::RendererOptions o;
        o.width = w, o.height = h;
        o.shader_dirs = {shaders};
        o.hot_reload = hot_reload;
        auto r = render::Renderer::create(o);
        EXPECT_TRUE(r) << (r ? "" : r.error().message);
        return r ? std::move(*r) : nullptr;
    }
    scene::CameraView camera(ecs::Registry& reg, int w, int h) {
        return test::fixture_view(reg, w, h);
    }
    JobSystem jobs_{1};
};

// Pixels of light 0's LI layer strictly between umbra and lit, among surface pixels.
double penumbra_fraction(render::Renderer& r) {
    const auto li = r.read_li(0);
    const auto depth = r.read_depth();
    size_t surface = 0, partial = 0;
    for (size_t i = 0; i < li.size(); ++i) {
        if (depth[i] <= 0.0f) continue;
        ++surface;
        partial += li[i] > 2.0f && li[i] < 253.0f;
    }
    return surface ? double(partial) / double(surface) : 0.0;
}

TEST_F(FramePipelineTest, RadiusScaleReachesEveryMethod) {
    ecs::Registry reg;
    scene::instantiate(reg, test::make_test_scene({0.4f, 1, true}));
    auto r = make_renderer(96, 72, test::content_dir() / "shaders", false);
    ASSERT_TRUE(r);
    pipeline::FramePipeline frame(*r);
    frame.li().mode = shadow::LiMode::PerLight;
    const auto view = camera(reg, 96, 72);
    for (const char* name : {"wedges", "hh:16", "pcss"}) {
        auto method = shadow::parse_shadow_method(name);
        ASSERT_TRUE(method);
        ASSERT_TRUE(frame.set_method(*method));
        frame.set_radius_scale(1.0f);
        frame.run(reg, jobs_, view);
        const double soft = penumbra_fraction(*r);
        EXPECT_FLOAT_EQ(r->lights()[0].radius, 0.4f) << name;
        frame.set_radius_scale(0.0f);
        frame.run(reg, jobs_, view);
        const double hard = penumbra_fraction(*r);
        EXPECT_EQ(r->lights()[0].radius, 0.0f) << name;
        // A point light casts hard shadows in every method; the fixture's light 0.4 does not.
        EXPECT_GT(soft, 0.02) << name;
        EXPECT_LT(hard, 0.25 * soft) << name;
        std::printf("[ pipeline ] %-7s penumbra pixels: radius x1 %.3f, x0 %.4f\n", name, soft,
                    hard);
    }
}

TEST_F(FramePipelineTest, FillSwitchesKeepTheLiLayers) {
    // split_hard counts the quads by rasterization instead of per wedge fragment, and the gate
    // skips fragments whose wedge cannot hold the scene point: the per-light LI is the same up to
    // pixels where a quad's raster coverage and the analytic crossing test disagree (grazing
    // views), and the mix up to the rounding of a quad's ±255/n apart from its wedge's correction.
    ecs::Registry reg;
    scene::instantiate(reg, test::make_test_scene({0.4f, 2, true}));
    auto r = make_renderer(128, 96, test::content_dir() / "shaders", false);
    ASSERT_TRUE(r);
    pipeline::FramePipeline frame(*r);
    frame.li().mode = shadow::LiMode::Both;
    const auto view = camera(reg, 128, 96);
    auto layers = [&](shadow::WedgePassOptions o) {
        EXPECT_TRUE(frame.set_method({.kind = shadow::MethodKind::Wedges}, {.wedge_pass = o}));
        frame.run(reg, jobs_, view);
        return std::vector{r->read_li(0), r->read_li(1), r->read_li(render::kMixLayer)};
    };
    const auto plain = layers({});
    for (auto o : {shadow::WedgePassOptions{.split_hard = true},
                   shadow::WedgePassOptions{.split_hard = true, .gate = true}}) {
        const auto got = layers(o);
        for (size_t l = 0; l < plain.size(); ++l) {
            const bool mix = l == 2;
            size_t off = 0, partial = 0;
            for (size_t i = 0; i < plain[l].size(); ++i) {
                const float d = std::abs(got[l][i] - plain[l][i]);
                off += d > (mix ? 2.01f : 0.01f); // mix: 0.5 per quad, up to four crossed
                partial += plain[l][i] > 2.0f && plain[l][i] < 253.0f;
            }
            EXPECT_GT(partial, 100u) << "layer " << l << ": no penumbra in view";
            EXPECT_LE(off, plain[l].size() / 1000) << "layer " << l << " gate " << o.gate;
            std::printf("[ pipeline ] split%s layer %zu: %zu of %zu pixels off\n",
                        o.gate ? "+gate" : "", l, off, plain[l].size());
        }
    }
}

TEST_F(FramePipelineTest, HalfResolutionVisibilityStaysCloseToFullForEveryMethod) {
    // RendererOptions::half_res_visibility: any pass runs against a half-size depth and its LI
    // is upsampled by nearest depth. Away from silhouettes and self-shadow terminators (a few
    // pixels wide) it follows the full-resolution LI; it never leaves [0, 255], and the shading
    // layers are all written (nothing stale from the last full-size frame).
    ecs::Registry reg;
    scene::instantiate(reg, test::make_test_scene({0.4f, 2, true}));
    auto r = make_renderer(160, 120, test::content_dir() / "shaders", false);
    ASSERT_TRUE(r);
    pipeline::FramePipeline frame(*r);
    frame.li().mode = shadow::LiMode::PerLight;
    const auto view = camera(reg, 160, 120);
    for (const char* name : {"wedges", "hard", "exact:64", "pcss"}) {
        auto method = shadow::parse_shadow_method(name);
        ASSERT_TRUE(method);
        ASSERT_TRUE(frame.set_method(*method));
        auto layers = [&](bool half) {
            r->options().half_res_visibility = half;
            frame.run(reg, jobs_, view);
            return std::vector{r->read_li(0), r->read_li(1)};
        };
        const auto full = layers(false), half = layers(true);
        const auto depth = r->read_depth();
        for (size_t l = 0; l < full.size(); ++l) {
            double sum = 0.0;
            size_t n = 0, far_off = 0;
            for (size_t i = 0; i < full[l].size(); ++i) {
                EXPECT_TRUE(half[l][i] >= 0.0f && half[l][i] <= 255.0f) << name;
                if (depth[i] <= 0.0f) continue;
                const double d = std::abs(double(half[l][i]) - full[l][i]) / 255.0;
                sum += d;
                far_off += d > 0.25;
                ++n;
            }
            ASSERT_GT(n, 1000u);
            std::printf("[ pipeline ] half-resolution %-8s layer %zu: MAE %.4f, %.2f%% off by "
                        "more than 0.25\n",
                        name, l, sum / double(n), 100.0 * double(far_off) / double(n));
            EXPECT_LT(sum / double(n), 0.03) << name << " layer " << l;
            EXPECT_LT(double(far_off) / double(n), 0.04) << name << " layer " << l;
        }
    }
}

TEST_F(FramePipelineTest, HookRunsAfterTransformsAndBeforeTheLightList) {
    ecs::Registry reg;
    scene::instantiate(reg, test::make_test_scene({0.3f, 2, true}));
    auto r = make_renderer(32, 24, test::content_dir() / "shaders", false);
    ASSERT_TRUE(r);
    pipeline::FramePipeline frame(*r);
    ASSERT_TRUE(frame.set_method({.kind = shadow::MethodKind::Wedges}));
    const auto lights = scene::lights_in_order(reg);
    ASSERT_EQ(lights.size(), 2u);
    const glm::vec3 moved(0.25f, 5.0f, -0.5f);
    bool camera_after_hook = false, hooked = false;
    frame.run(
        reg, jobs_,
        [&] {
            camera_after_hook = hooked;
            return camera(reg, 32, 24);
        },
        [&](ecs::Registry& rg) {
            hooked = true;
            // The transforms already ran: overriding the world matrix sticks for this frame.
            rg.get<scene::WorldTransform>(lights[0]).value[3] = glm::vec4(moved, 1.0f);
        });
    EXPECT_TRUE(camera_after_hook);
    ASSERT_EQ(frame.lights().size(), 2u);
    EXPECT_EQ(frame.lights()[0].position, moved);
    EXPECT_EQ(r->lights()[0].position, moved);
    EXPECT_EQ(frame.shadows().frame().lights[0].light.centre, moved);
    EXPECT_GT(frame.shadows().frame().wedges.size(), 0u);
}

std::string read_all(const fs::path& p) {
    std::ifstream f(p);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

TEST_F(FramePipelineTest, EditedShaderShowsWithinAFewFramesAndABrokenOneKeepsTheLastGood) {
    // A copy of the shaders, watched (hot_reload); nothing but the pipeline polls.
    const fs::path dir = test::scratch_dir() / "shaders";
    fs::copy(test::content_dir() / "shaders", dir, fs::copy_options::recursive);
    ecs::Registry reg;
    scene::instantiate(reg, test::make_test_scene());
    auto r = make_renderer(32, 24, dir, true);
    ASSERT_TRUE(r);
    pipeline::FramePipeline frame(*r);
    const auto view = camera(reg, 32, 24);
    frame.run(reg, jobs_, view);
    auto centre_red = [&] {
        const Image8 img = r->read_color();
        return img.at(16, 12, 0) == 255 && img.at(16, 12, 1) == 0 && img.at(16, 12, 2) == 0;
    };
    ASSERT_FALSE(centre_red());

    // Write the edit to a new file and move it over the old one, as editors do.
    const fs::path frag = dir / "forward.frag";
    const std::string original = read_all(frag);
    const size_t main_at = original.find("void main()");
    ASSERT_NE(main_at, std::string::npos);
    std::string red = original;
    const size_t body = red.find('{', main_at);
    red.insert(body + 1, "\n    o_color = vec4(1.0, 0.0, 0.0, 1.0); return;\n");
    ASSERT_TRUE(file::write_atomic(frag, red));
    Stopwatch sw;
    int frames = 0;
    while (!centre_red() && sw.elapsed_ms() < 5000.0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        frame.run(reg, jobs_, view);
        ++frames;
    }
    EXPECT_TRUE(centre_red()) << "no new pixels after " << frames << " frames";
    std::printf("[ pipeline ] edit -> new pixels: %d frames, %.0f ms\n", frames, sw.elapsed_ms());

    // A broken edit: the last good program keeps drawing, the error names the file and line.
    ASSERT_TRUE(file::write_atomic(frag, red + "\nthis is not glsl;\n"));
    sw = Stopwatch();
    while (r->shaders().errors().empty() && sw.elapsed_ms() < 5000.0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        frame.run(reg, jobs_, view);
    }
    expect_gl_errors(); // the failed compile reports through KHR_debug on some drivers
    const auto errors = r->shaders().errors();
    ASSERT_FALSE(errors.empty());
    EXPECT_NE(errors.front().find("forward.frag:"), std::string::npos) << errors.front();
    frame.run(reg, jobs_, view);
    EXPECT_TRUE(centre_red());
}

} // namespace
