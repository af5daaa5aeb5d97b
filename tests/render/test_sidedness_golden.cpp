// glTF's doubleSided through the renderer, in the way Khronos' NegativeScaleTest checks it: a row
// of upright quads on a ground, seen from the front. Green quads face the camera (one plain, one
// under a mirrored node, authored the same way); red quads face away (one plain, one mirrored):
// single-sided, they must be culled, so no red pixel may show. The blue quad faces away too but
// is double-sided: it shows, lit on the side seen. A golden image keeps the whole frame.
#include "gpu/gl_fixture.hpp"
#include "scene_fixture.hpp"

#include "penumbra/ecs/registry.hpp"
#include "penumbra/render/renderer.hpp"
#include "penumbra/scene/instantiate.hpp"
#include "testing/golden.hpp"
#include "testing/paths.hpp"

#include <gtest/gtest.h>

using namespace penumbra;

namespace {

constexpr int kW = 200, kH = 80;

enum Mat { kGreen, kRed, kBlue, kGrey };

std::shared_ptr<assets::Model> make_sidedness_scene() {
    auto m = std::make_shared<assets::Model>();
    m->source = "sidedness";
    auto mat = [](const char* name, glm::vec3 c, bool double_sided) {
        assets::Material x;
        x.name = name;
        x.base_color = glm::vec4(c, 1.0f);
        x.metallic = 0.0f;
        x.roughness = 0.9f;
        x.double_sided = double_sided;
        return x;
    };
    m->materials = {
        mat("front", {0.1f, 0.8f, 0.1f}, false), mat("back", {0.9f, 0.05f, 0.05f}, false),
        mat("two_sided", {0.1f, 0.2f, 0.9f}, true), mat("ground", {0.6f, 0.6f, 0.6f}, false)};
    auto quad_mesh = [&](const char* name, bool facing_camera, int material) {
        assets::Primitive p;
        if (facing_camera)
            test::add_quad(p, {-0.5f, 0, 0}, {1, 0, 0}, {0, 1, 0});
        else
            test::add_quad(p, {0.5f, 0, 0}, {-1, 0, 0}, {0, 1, 0});
        p.material = material;
        m->meshes.push_back({name, {p}, {}});
        return int(m->meshes.size() - 1);
    };
    auto node = [&](const char* name, int mesh, glm::vec3 at, float scale_x) {
        assets::Node n;
        n.name = name;
        n.mesh = mesh;
        n.local.translation = at;
        n.local.scale.x = scale_x; // -1: a mirrored node (negative determinant)
        m->nodes.push_back(n);
        m->roots.push_back(int(m->nodes.size() - 1));
    };
    const int front = quad_mesh("front", true, kGreen);
    const int back = quad_mesh("back", false, kRed);
    const int two_sided = quad_mesh("two_sided_back", false, kBlue);
    assets::Primitive ground;
    test::add_quad(ground, {-4, 0, 2}, {8, 0, 0}, {0, 0, -4});
    ground.material = kGrey;
    m->meshes.push_back({"ground", {ground}, {}});
    node("front", front, {-2.4f, 0, 0}, 1.0f);
    node("back", back, {-1.2f, 0, 0}, 1.0f);
    node("mirrored_front", front, {0.0f, 0, 0}, -1.0f);
    node("mirrored_back", back, {1.2f, 0, 0}, -1.0f);
    node("two_sided_back", two_sided, {2.4f, 0, 0}, 1.0f);
    node("ground", int(m->meshes.size() - 1), {0, 0, 0}, 1.0f);
    m->lights.push_back({"light", glm::vec3(1.0f), 40.0f, 0.0f, 0.0f});
    assets::Node l;
    l.name = "light";
    l.light = 0;
    l.local.translation = {0.0f, 3.0f, 4.0f};
    m->nodes.push_back(l);
    m->roots.push_back(int(m->nodes.size() - 1));
    return m;
}

// The pixel at the centre of the quad at x (world), 0.5 above the ground.
glm::ivec3 quad_centre(const Image8& img, const scene::CameraView& v, float x) {
    glm::vec4 c = v.view_proj * glm::vec4(x, 0.5f, 0.0f, 1.0f);
    int px = int((c.x / c.w * 0.5f + 0.5f) * float(img.width));
    int py = int((0.5f - c.y / c.w * 0.5f) * float(img.height)); // top row first
    return {img.at(px, py, 0), img.at(px, py, 1), img.at(px, py, 2)};
}

size_t red_pixels(const Image8& img) {
    size_t n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            int r = img.at(x, y, 0), g = img.at(x, y, 1), b = img.at(x, y, 2);
            n += r > 60 && r > 2 * g && r > 2 * b;
        }
    return n;
}

class SidednessTest : public test::GlTest {
protected:
    std::unique_ptr<render::Renderer> make() {
        render::RendererOptions o;
        o.ambient = glm::vec3(0.05f);
        return test::fixture_renderer(kW, kH, o);
    }
    scene::CameraView view() const {
        return scene::look_at({0.0f, 1.4f, 5.0f}, {0.0f, 0.5f, 0.0f}, {0.6f, 0.1f}, kW, kH);
    }
};

TEST_F(SidednessTest, SingleSidedBackFacesAreCulledAndMirroredNodesKeepTheirFront) {
    ecs::Registry reg;
    scene::instantiate(reg, make_sidedness_scene());
    auto r = make();
    ASSERT_TRUE(r);
    const auto v = view();
    r->render(reg, v);
    Image8 img = r->read_color();
    EXPECT_EQ(red_pixels(img), 0u) << "a single-sided back face was drawn";
    for (float x : {-2.4f, 0.0f}) { // front, mirrored front: green and lit
        glm::ivec3 c = quad_centre(img, v, x);
        EXPECT_GT(c.g, 120) << "x " << x;
        EXPECT_GT(c.g, 2 * c.r) << "x " << x;
    }
    glm::ivec3 blue = quad_centre(img, v, 2.4f); // double-sided, seen from behind, lit
    EXPECT_GT(blue.b, 120);
    EXPECT_GT(blue.b, 2 * blue.r);
    EXPECT_TRUE(test::matches_golden(img, "tests/render/golden/sidedness.png"));
}

// The switch off draws every face: the red backs show (the check above can fail).
TEST_F(SidednessTest, CullingOffDrawsTheBackFaces) {
    ecs::Registry reg;
    scene::instantiate(reg, make_sidedness_scene());
    auto r = make();
    ASSERT_TRUE(r);
    r->options().cull_single_sided = false;
    r->render(reg, view());
    EXPECT_GT(red_pixels(r->read_color()), 200u);
}

// A single-sided front lit from behind stays dark: only its front side takes light.
TEST_F(SidednessTest, SingleSidedFaceIsLitOnlyFromItsFront) {
    ecs::Registry reg;
    auto model = make_sidedness_scene();
    model->nodes.back().local.translation = {0.0f, 3.0f, -4.0f}; // the light behind the row
    scene::instantiate(reg, model);
    auto r = make();
    ASSERT_TRUE(r);
    const auto v = view();
    r->render(reg, v);
    glm::ivec3 front = quad_centre(r->read_color(), v, -2.4f);
    EXPECT_LT(front.g, 90) << "lit from behind";
}

} // namespace
