#include "scene_fixture.hpp"

#include "penumbra/scene/components.hpp"
#include "penumbra/scene/instantiate.hpp"
#include "testing/paths.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace penumbra::test {

void add_quad(assets::Primitive& p, glm::vec3 o, glm::vec3 u, glm::vec3 v) {
    const glm::vec3 n = glm::normalize(glm::cross(u, v));
    const uint32_t base = uint32_t(p.positions.size());
    const glm::vec3 corners[4] = {o, o + u, o + u + v, o + v};
    const glm::vec2 uv[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int i = 0; i < 4; ++i) {
        p.positions.push_back(corners[i]);
        p.normals.push_back(n);
        p.uvs.push_back(uv[i]);
    }
    for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u})
        p.indices.push_back(base + i);
}

namespace {

assets::Primitive make_box(glm::vec3 half) {
    // Closed and welded: 8 corners, 12 triangles, outward winding (normals are per corner).
    assets::Primitive p;
    for (int i = 0; i < 8; ++i) {
        glm::vec3 c((i & 1) ? half.x : -half.x, (i & 2) ? half.y : -half.y,
                    (i & 4) ? half.z : -half.z);
        p.positions.push_back(c);
        p.normals.push_back(glm::normalize(c));
    }
    const uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                  {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (auto& f : faces)
        for (uint32_t i : {f[0], f[1], f[2], f[0], f[2], f[3]})
            p.indices.push_back(i);
    return p;
}

assets::Primitive make_sphere(float r, int stacks, int slices) {
    assets::Primitive p;
    p.positions.push_back({0, r, 0});
    p.normals.push_back({0, 1, 0});
    for (int i = 1; i < stacks; ++i) {
        float phi = glm::pi<float>() * float(i) / float(stacks);
        for (int j = 0; j < slices; ++j) {
            float th = 2.0f * glm::pi<float>() * float(j) / float(slices);
            glm::vec3 n(std::sin(phi) * std::cos(th), std::cos(phi), std::sin(phi) * std::sin(th));
            p.positions.push_back(n * r);
            p.normals.push_back(n);
        }
    }
    uint32_t bottom = uint32_t(p.positions.size());
    p.positions.push_back({0, -r, 0});
    p.normals.push_back({0, -1, 0});
    auto ring = [&](int i, int j) { return uint32_t(1 + (i - 1) * slices + (j % slices)); };
    for (int j = 0; j < slices; ++j) {
        p.indices.insert(p.indices.end(), {0u, ring(1, j + 1), ring(1, j)});
        p.indices.insert(p.indices.end(), {bottom, ring(stacks - 1, j), ring(stacks - 1, j + 1)});
    }
    for (int i = 1; i < stacks - 1; ++i)
        for (int j = 0; j < slices; ++j) {
            uint32_t a = ring(i, j), b = ring(i, j + 1), c = ring(i + 1, j), d = ring(i + 1, j + 1);
            p.indices.insert(p.indices.end(), {a, b, d, a, d, c});
        }
    return p;
}

} // namespace

std::shared_ptr<assets::Model> make_test_scene(const FixtureOptions& opt) {
    auto m = std::make_shared<assets::Model>();
    m->source = "test-scene";
    // Materials: ground (checker texture), box (red, shiny), sphere (blue, rough).
    assets::Material ground;
    ground.name = "ground";
    ground.base_color = {0.8f, 0.8f, 0.8f, 1.0f};
    ground.metallic = 0.0f;
    ground.roughness = 0.8f;
    if (opt.textured_ground) {
        assets::Image img;
        img.width = img.height = 8;
        img.rgba8.resize(8 * 8 * 4);
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x) {
                uint8_t v = ((x + y) & 1) ? 230 : 150;
                for (int c = 0; c < 3; ++c)
                    img.rgba8[size_t(y * 8 + x) * 4 + c] = v;
                img.rgba8[size_t(y * 8 + x) * 4 + 3] = 255;
            }
        m->images.push_back(img);
        m->textures.push_back({0, true});
        ground.base_color_texture = 0;
    }
    assets::Material red{"red", {0.8f, 0.1f, 0.08f, 1.0f}, 0.0f, 0.3f, {}, -1, -1, false};
    assets::Material blue{"blue", {0.1f, 0.25f, 0.8f, 1.0f}, 0.0f, 0.7f, {}, -1, -1, false};
    m->materials = {ground, red, blue};

    assets::Primitive plane;
    add_quad(plane, {-4, 0, 4}, {8, 0, 0}, {0, 0, -8});
    plane.material = 0;
    assets::Primitive box = make_box({0.5f, 0.5f, 0.5f});
    box.material = 1;
    assets::Primitive sphere = make_sphere(0.6f, 16, 24);
    sphere.material = 2;
    m->meshes = {{"ground", {plane}, {}}, {"box", {box}, {}}, {"sphere", {sphere}, {}}};

    auto node = [&](std::string name, glm::vec3 t) {
        assets::Node n;
        n.name = std::move(name);
        n.local.translation = t;
        m->nodes.push_back(n);
        m->roots.push_back(int(m->nodes.size() - 1));
        return int(m->nodes.size() - 1);
    };
    m->nodes.reserve(8);
    int g = node("ground", {0, 0, 0});
    m->nodes[size_t(g)].mesh = 0;
    int b = node("box", {-1.0f, 0.9f, 0.2f});
    m->nodes[size_t(b)].mesh = 1;
    m->nodes[size_t(b)].local.rotation = glm::angleAxis(0.6f, glm::vec3(0, 1, 0));
    int s = node("sphere", {1.1f, 1.0f, -0.3f});
    m->nodes[size_t(s)].mesh = 2;

    glm::vec3 light_pos[2] = {{-1.5f, 4.0f, 2.0f}, {2.5f, 3.5f, 1.0f}};
    glm::vec3 light_col[2] = {{1.0f, 0.92f, 0.8f}, {0.7f, 0.8f, 1.0f}};
    for (int i = 0; i < opt.lights && i < 2; ++i) {
        m->lights.push_back(
            {"light" + std::to_string(i), light_col[i], 60.0f, 0.0f, opt.light_radius});
        int l = node("light" + std::to_string(i), light_pos[i]);
        m->nodes[size_t(l)].light = i;
    }
    assets::Camera cam;
    cam.name = "main";
    cam.yfov = 0.9f;
    cam.znear = 0.1f;
    m->cameras.push_back(cam);
    int c = node("main", {0.0f, 3.2f, 6.0f});
    m->nodes[size_t(c)].camera = 0;
    m->nodes[size_t(c)].local.rotation = glm::angleAxis(-0.45f, glm::vec3(1, 0, 0));
    return m;
}

std::shared_ptr<assets::Model> make_edge_scene(glm::vec3 light, float radius, float intensity,
                                               const assets::Material& material,
                                               float occluder_height) {
    auto m = std::make_shared<assets::Model>();
    m->source = "analytic-edge";
    m->materials = {material};
    assets::Primitive ground, occluder;
    add_quad(ground, {-80, 0, 80}, {160, 0, 0}, {0, 0, -160});
    add_quad(occluder, {-60, occluder_height, 4}, {60, 0, 0}, {0, 0, -64});
    ground.material = occluder.material = 0;
    m->meshes = {{"ground", {ground}, {}}, {"occluder", {occluder}, {}}};
    for (int i = 0; i < 2; ++i) {
        assets::Node n;
        n.name = m->meshes[size_t(i)].name;
        n.mesh = i;
        m->nodes.push_back(n);
        m->roots.push_back(i);
    }
    m->lights.push_back({"light", glm::vec3(1.0f), intensity, 0.0f, radius});
    assets::Node l;
    l.name = "light";
    l.light = 0;
    l.local.translation = light;
    m->nodes.push_back(l);
    m->roots.push_back(2);
    return m;
}

std::unique_ptr<render::Renderer> fixture_renderer(int w, int h, render::RendererOptions o) {
    o.width = w, o.height = h;
    o.shader_dirs = {content_dir() / "shaders"};
    o.hot_reload = false;
    auto r = render::Renderer::create(o);
    EXPECT_TRUE(r) << (r ? "" : r.error().message);
    return r ? std::move(*r) : nullptr;
}

std::optional<glm::vec3> pixel_world(const scene::CameraView& view, const std::vector<float>& depth,
                                     size_t i) {
    if (depth[i] <= 0.0f) return std::nullopt;
    const int w = view.width, h = view.height;
    const int x = int(i % size_t(w)), y = int(i / size_t(w));
    const glm::vec4 ndc((float(x) + 0.5f) / float(w) * 2 - 1,
                        (float(h - 1 - y) + 0.5f) / float(h) * 2 - 1, depth[i], 1);
    const glm::vec4 wp = view.inv_view_proj * ndc;
    return glm::vec3(wp) / wp.w;
}

scene::CameraView fixture_view(ecs::Registry& reg, int w, int h) {
    auto cam = scene::find_camera(reg, "main");
    EXPECT_TRUE(cam.has_value()) << "no camera 'main'";
    if (!cam) return scene::look_at({0, 3, 6}, {0, 0, 0}, {0.8f, 0.1f}, w, h);
    scene::CameraParams p{reg.get<scene::CameraComponent>(*cam).camera.yfov, 0.1f};
    return scene::make_view(reg.get<scene::WorldTransform>(*cam).value, p, w, h);
}

} // namespace penumbra::test
