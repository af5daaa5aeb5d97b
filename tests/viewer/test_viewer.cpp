// penumbra-view headless (EGL, llvmpipe): a shared sample on the ground the viewer adds, with a
// shadow under it that method none does not have; a broken file keeps the model on show and
// says why; default lights and the ground switch; the method list comes from the parser.
#include "viewer.hpp"

#include "penumbra/assets/gltf.hpp"
#include "penumbra/core/file.hpp"
#include "penumbra/core/limits.hpp"
#include "penumbra/debug_ui/frame_panels.hpp"
#include "penumbra/scene/components.hpp"
#include "penumbra/scene/ground.hpp"
#include "penumbra/scene/instantiate.hpp"
#include "penumbra/shadow/method.hpp"
#include "testing/paths.hpp"
#include "testing/requirement.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

using namespace penumbra;
namespace fs = std::filesystem;

namespace {

constexpr int kW = 160, kH = 120;

// A closed box standing on y = 0, no lights, no ground: what a user's model often is.
fs::path write_box(const fs::path& dir) {
    assets::Model m;
    assets::Primitive p;
    for (int i = 0; i < 8; ++i) {
        glm::vec3 c((i & 1) ? 0.5f : -0.5f, (i & 2) ? 1.0f : 0.0f, (i & 4) ? 0.5f : -0.5f);
        p.positions.push_back(c);
        p.normals.push_back(glm::normalize(c - glm::vec3(0, 0.5f, 0)));
    }
    const uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                  {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (auto& f : faces)
        for (uint32_t i : {f[0], f[1], f[2], f[0], f[2], f[3]})
            p.indices.push_back(i);
    m.meshes.push_back({"box", {p}, {}});
    assets::Node n;
    n.name = "box";
    n.mesh = 0;
    m.nodes.push_back(n);
    m.roots = {0};
    const fs::path file = dir / "box.glb";
    EXPECT_TRUE(assets::save_gltf(m, file));
    return file;
}

class ViewerTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        viewer::ViewerOptions o;
        o.headless = true;
        o.width = kW, o.height = kH;
        o.shader_dir = test::content_dir() / "shaders";
        auto v = viewer::Viewer::create(o);
        if (v)
            viewer_ = std::move(*v).release();
        else
            error_ = v.error().message;
    }
    static void TearDownTestSuite() {
        delete viewer_;
        viewer_ = nullptr;
    }
    void SetUp() override { PENUMBRA_REQUIRE(viewer_, "a headless GL context", error_); }
    static void set_method(const char* m) {
        viewer_->controls().method = m;
        ASSERT_TRUE(viewer_->apply_controls());
    }
    static Image8 render(int frames = 2) {
        for (int i = 0; i < frames; ++i)
            viewer_->frame();
        return viewer_->renderer().read_color();
    }
    static viewer::Viewer* viewer_;
    static std::string error_;
};
viewer::Viewer* ViewerTest::viewer_ = nullptr;
std::string ViewerTest::error_;

// A shared skinned sample, framed on the ground the viewer adds: the wedges darken ground pixels
// (found from the depth buffer: their world point lies on the ground plane) that method none
// leaves lit.
TEST_F(ViewerTest, SharedSampleCastsAShadowOnTheAddedGround) {
    PENUMBRA_REQUIRE_SHARED();
    const fs::path file = test::shared_gltf("CesiumMan/CesiumMan.glb");
    ASSERT_TRUE(fs::exists(file)) << file;
    ASSERT_TRUE(viewer_->open(file));
    ASSERT_TRUE(viewer_->ground());
    EXPECT_EQ(viewer_->lights().lights().size(), 2u); // the file has none: two defaults
    set_method("wedges");
    const Image8 shadowed = render();
    const auto depth = viewer_->renderer().read_depth();
    const scene::CameraView view = viewer_->view();
    set_method("none");
    const Image8 lit = render();
    const fs::path out = test::scratch_dir();
    (void)write_png(out / "wedges.png", shadowed);
    (void)write_png(out / "none.png", lit);

    const float ground_y = viewer_->model_bounds().min.y;
    const float tol = viewer_->model_bounds().radius() * 0.01f;
    size_t ground = 0, darker = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const float d = depth[size_t(y) * kW + x];
            if (d <= 0.0f) continue; // backdrop
            glm::vec4 ndc((x + 0.5f) / kW * 2.0f - 1.0f, 1.0f - (y + 0.5f) / kH * 2.0f, d, 1.0f);
            glm::vec4 w = view.inv_view_proj * ndc;
            if (std::abs(w.y / w.w - ground_y) > tol) continue; // the model, not the ground
            ++ground;
            darker += lit.at(x, y, 1) - shadowed.at(x, y, 1) > 20;
        }
    EXPECT_GT(ground, size_t(kW * kH / 4)) << "the ground fills the lower part of the frame";
    EXPECT_GT(darker, 40u) << "no shadow on the ground under the model";
}

// A file that does not load changes nothing on screen, and the message names it.
TEST_F(ViewerTest, BrokenFileKeepsTheModelAndSaysWhy) {
    const fs::path dir = test::scratch_dir();
    const fs::path good = write_box(dir);
    ASSERT_TRUE(viewer_->open(good));
    set_method("wedges");
    const Image8 before = render();
    const fs::path broken = dir / "broken.gltf";
    ASSERT_TRUE(file::write_atomic(broken, "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": ["));
    EXPECT_FALSE(viewer_->open(broken));
    EXPECT_NE(viewer_->message().find("broken.gltf"), std::string::npos) << viewer_->message();
    EXPECT_EQ(viewer_->file(), good);
    const Image8 after = render();
    EXPECT_EQ(before.pixels, after.pixels) << "the old model is no longer drawn the same";
    EXPECT_FALSE(viewer_->open(dir / "missing.glb"));
    EXPECT_NE(viewer_->message().find("missing.glb"), std::string::npos) << viewer_->message();
    ASSERT_TRUE(viewer_->open(good)); // a good load clears the message
    EXPECT_TRUE(viewer_->message().empty());
}

TEST_F(ViewerTest, GroundUnderTheModelAndItsSwitch) {
    ASSERT_TRUE(viewer_->open(write_box(test::scratch_dir())));
    auto& reg = viewer_->registry();
    ASSERT_TRUE(viewer_->ground());
    EXPECT_TRUE(scene::has_ground(reg));
    const scene::Aabb all = scene::scene_bounds(reg);
    EXPECT_LT(all.min.y, viewer_->model_bounds().min.y); // just below the box
    EXPECT_GT(all.extent().x, viewer_->model_bounds().extent().x * 3.0f);
    viewer_->set_ground(false);
    EXPECT_FALSE(scene::has_ground(reg));
    viewer_->set_ground(true);
    EXPECT_TRUE(scene::has_ground(reg));
}

TEST_F(ViewerTest, LightsAddUpToTheEngineMaximumAndRemove) {
    ASSERT_TRUE(viewer_->open(write_box(test::scratch_dir())));
    auto& reg = viewer_->registry();
    auto& lights = viewer_->lights();
    while (lights.lights().size() < limits::kMaxLights)
        ASSERT_TRUE(lights.add(reg, viewer_->model_bounds()));
    EXPECT_FALSE(lights.add(reg, viewer_->model_bounds()));
    render(1);
    EXPECT_EQ(viewer_->pipeline().lights().size(), limits::kMaxLights);
    lights.remove(reg, 0);
    render(1);
    EXPECT_EQ(viewer_->pipeline().lights().size(), limits::kMaxLights - 1);
}

// A light picked at its centre on screen follows the mouse in its view plane.
TEST_F(ViewerTest, PickAndDragALight) {
    ASSERT_TRUE(viewer_->open(write_box(test::scratch_dir())));
    render(1);
    auto& reg = viewer_->registry();
    auto& lights = viewer_->lights();
    const scene::CameraView v = viewer_->view();
    const glm::vec2 size(kW, kH);
    ecs::Entity e = lights.lights()[1];
    const glm::vec3 p(reg.get<scene::WorldTransform>(e).value[3]);
    const glm::vec4 c = v.view_proj * glm::vec4(p, 1.0f);
    const glm::vec2 px((c.x / c.w * 0.5f + 0.5f) * kW, (0.5f - c.y / c.w * 0.5f) * kH);
    ASSERT_EQ(lights.pick(reg, v, px, size), 1);
    EXPECT_EQ(lights.pick(reg, v, px + glm::vec2(60, 60), size), -1);
    lights.drag(reg, 1, v, px + glm::vec2(20, 0), size);
    const glm::vec3 q(reg.get<scene::WorldTransform>(e).value[3]);
    EXPECT_NEAR(glm::dot(q - v.position, v.forward), glm::dot(p - v.position, v.forward), 1e-3f);
    const glm::vec4 c2 = v.view_proj * glm::vec4(q, 1.0f);
    EXPECT_NEAR((c2.x / c2.w * 0.5f + 0.5f) * kW, px.x + 20.0f, 0.05f);
}

TEST(ViewerMethods, EveryMethodTheParserListsIsOffered) {
    const auto m = debug_ui::shadow_method_choices();
    for (const char* want : {"wedges", "wedges:falloff", "exact", "hard", "hh:64", "pcss", "none"})
        EXPECT_NE(std::find(m.begin(), m.end(), want), m.end()) << want;
    for (const auto& name : m)
        EXPECT_TRUE(shadow::parse_shadow_method(name)) << name;
}

} // namespace
