#include "gpu/gl_fixture.hpp"
#include "scene_fixture.hpp"

#include "penumbra/core/log.hpp"
#include "penumbra/ecs/registry.hpp"
#include "penumbra/render/renderer.hpp"
#include "penumbra/scene/instantiate.hpp"
#include "testing/golden.hpp"
#include "testing/paths.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

using namespace penumbra;

namespace {

class RendererTest : public test::GlTest {
protected:
    std::unique_ptr<render::Renderer> make(int w, int h) { return test::fixture_renderer(w, h); }
    scene::CameraView camera(ecs::Registry& reg, int w, int h) {
        return test::fixture_view(reg, w, h);
    }
};

TEST_F(RendererTest, GoldenLitScene) {
    ecs::Registry reg;
    scene::instantiate(reg, test::make_test_scene());
    auto r = make(160, 120);
    ASSERT_TRUE(r);
    auto view = camera(reg, 160, 120);
    r->render(reg, view);
    Image8 img = r->read_color();
    ASSERT_EQ(img.width, 160);
    EXPECT_TRUE(test::matches_golden(img, "tests/render/golden/lit_scene.png"));
}

TEST_F(RendererTest, DepthPrepassSwitchGivesTheSameImage) {
    ecs::Registry reg;
    scene::instantiate(reg, test::make_test_scene());
    auto r = make(96, 72);
    ASSERT_TRUE(r);
    auto view = camera(reg, 96, 72);
    r->render(reg, view);
    Image8 with = r->read_color();
    r->options().depth_prepass = false;
    r->render(reg, view);
    Image8 without = r->read_color();
    size_t differ = 0;
    for (size_t i = 0; i < with.pixels.size(); ++i)
        differ += std::abs(int(with.pixels[i]) - int(without.pixels[i])) > 2;
    EXPECT_LT(double(differ) / double(with.pixels.size()), 0.001);
}

TEST_F(RendererTest, LightsChangeTheImageAndOutputIsSrgb) {
    ecs::Registry dark, lit;
    scene::instantiate(dark, test::make_test_scene({0.3f, 0, true}));
    scene::instantiate(lit, test::make_test_scene({0.3f, 2, true}));
    auto r = make(64, 48);
    ASSERT_TRUE(r);
    r->render(dark, camera(dark, 64, 48));
    Image8 a = r->read_color();
    r->render(lit, camera(lit, 64, 48));
    Image8 b = r->read_color();
    auto dir = test::scratch_dir();
    (void)write_png(dir / "dark.png", a);
    (void)write_png(dir / "lit.png", b);
    double sa = 0, sb = 0;
    for (size_t i = 0; i < a.pixels.size(); i += 4)
        sa += a.pixels[i], sb += b.pixels[i];
    EXPECT_GT(sb, sa * 2.0); // lit is much brighter than ambient only
    // Ambient-only ground: linear 0.03 * albedo ~0.02 → sRGB ~ 40/255, far above linear 5/255.
    int mid = (a.height * 7 / 8) * a.width + a.width / 2;
    EXPECT_GT(a.pixels[size_t(mid) * 4 + 1], 15);
}

TEST_F(RendererTest, MaskAndDepthReadBack) {
    ecs::Registry reg;
    scene::instantiate(reg, test::make_test_scene());
    auto r = make(64, 48);
    ASSERT_TRUE(r);
    r->render(reg, camera(reg, 64, 48));
    auto depth = r->read_depth();
    ASSERT_EQ(depth.size(), 64u * 48u);
    EXPECT_EQ(depth[0], 0.0f);                    // top-left corner: sky (reversed-Z clear 0)
    EXPECT_GT(depth[size_t(47) * 64 + 32], 0.0f); // bottom middle: ground
}

TEST_F(RendererTest, MissingShaderDirIsAnErrorNamingTheFile) {
    render::RendererOptions o;
    o.width = o.height = 16;
    o.shader_dirs = {"/nonexistent/shaders"};
    o.hot_reload = false;
    auto r = render::Renderer::create(o);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("mesh.vert"), std::string::npos) << r.error().message;
}

// content/shaders/frame.glsl mirrors frame_uniforms.hpp by hand: its constants must be the C++
// ones (a GLSL array shorter than kMaxLights would read past the block's end).
TEST(RendererShaders, FrameGlslConstantsMatchTheCpp) {
    std::ifstream f(test::content_dir() / "shaders" / "frame.glsl");
    ASSERT_TRUE(f) << "frame.glsl not found";
    std::stringstream ss;
    ss << f.rdbuf();
    const std::string text = ss.str();
    auto define = [&](const std::string& name) {
        std::smatch m;
        const std::regex re("#define " + name + " ([0-9]+)");
        EXPECT_TRUE(std::regex_search(text, m, re)) << name << " not defined in frame.glsl";
        return m.empty() ? -1 : std::stoi(m[1]);
    };
    EXPECT_EQ(define("PENUMBRA_MAX_LIGHTS"), int(limits::kMaxLights));
    EXPECT_EQ(define("VIS_NONE"), int(render::VisibilityMode::None));
    EXPECT_EQ(define("VIS_MIX"), int(render::VisibilityMode::Mix));
    EXPECT_EQ(define("VIS_PER_LIGHT"), int(render::VisibilityMode::PerLight));
}

} // namespace
