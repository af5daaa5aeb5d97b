// The scenes. Units are metres; lights are spheres of radius 0.1-1.0 whose intensity (candela)
// is chosen so the irradiance at the scene's centre is around 1-2.
#include "penumbra/contentgen/scenes.hpp"

#include "penumbra/contentgen/humanoid_gltf.hpp"
#include "penumbra/contentgen/props.hpp"
#include "penumbra/meshgen/noise.hpp"
#include "penumbra/meshgen/primitives.hpp"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>

namespace penumbra::contentgen {
namespace gltf = meshgen::gltf;
using meshgen::Mesh;

namespace {

const glm::vec3 kUp{0, 1, 0};

// A thin wrapper over the writer for scene code: every placed node is a scene root.
class Stage {
public:
    explicit Stage(std::string name) : name_(std::move(name)) {
        w.set_scene_extras({{"title", name_}});
    }
    gltf::Writer w{"Penumbra penumbra-gen-scenes"};

    int material(const std::string& name, glm::vec3 color, float roughness = 0.7f) {
        return w.add_material({name, glm::vec4(color, 1.0f), 0.0f, roughness, glm::vec3(0.0f)});
    }
    int mesh(const std::string& name, const Mesh& m, int material) {
        return w.add_mesh(name, m, material);
    }
    int place(const std::string& name, int mesh, glm::vec3 t, glm::quat r = {1, 0, 0, 0},
              float scale = 1.0f) {
        gltf::Node n;
        n.name = name;
        n.mesh = mesh;
        n.translation = t;
        n.rotation = r;
        n.scale = glm::vec3(scale);
        int i = w.add_node(n);
        w.add_root(i);
        return i;
    }
    // A box ground whose top face is y = 0 (closed, so it casts and receives like the rest).
    void ground(float half_size, glm::vec3 color = {0.62f, 0.62f, 0.6f}) {
        int m = mesh("ground", meshgen::box({half_size, 0.05f, half_size}, 0.02f),
                     material("ground", color, 0.9f));
        place("ground", m, {0.0f, -0.05f, 0.0f});
    }
    void camera(glm::vec3 eye, glm::vec3 target, float yfov = 0.8f, float zfar = 200.0f) {
        gltf::Node n;
        n.name = "main";
        n.camera = w.add_camera({"main", yfov, 0.05f, zfar});
        n.translation = eye;
        n.rotation = gltf::look_at(eye, target);
        w.add_root(w.add_node(n));
    }
    void light(const std::string& name, glm::vec3 pos, glm::vec3 color, float radius,
               float irradiance_at_target, glm::vec3 target) {
        float d = glm::distance(pos, target);
        gltf::Node n;
        n.name = name;
        n.light = w.add_light({name, color, irradiance_at_target * d * d, radius});
        n.translation = pos;
        w.add_root(w.add_node(n));
    }

private:
    std::string name_;
};

glm::quat yaw(float degrees) {
    return glm::angleAxis(glm::radians(degrees), kUp);
}

// Figure 12: spheres and the EG logo over a receiver of teapots; only they are casters in the
// paper, here everything casts (DESIGN), which the logo-over-teapots layout does not change.
Result<gltf::Writer> fig12(const SceneOptions&) {
    Stage s("Figure 12: spheres and the EG logo over teapots");
    s.ground(7.0f);
    int pot = s.mesh("teapot", teapot(36), s.material("teapot", {0.85f, 0.82f, 0.74f}, 0.4f));
    s.place("teapot_0", pot, {-1.5f, 0.0f, -0.4f}, yaw(20.0f), 1.35f);
    s.place("teapot_1", pot, {0.35f, 0.0f, -1.1f}, yaw(-35.0f), 1.6f);
    s.place("teapot_2", pot, {1.75f, 0.0f, 0.55f}, yaw(160.0f), 1.2f);
    s.place("teapot_3", pot, {-0.35f, 0.0f, 1.05f}, yaw(95.0f), 1.1f);
    int ball = s.mesh("sphere", meshgen::uv_sphere(0.28f, 32, 16),
                      s.material("sphere", {0.8f, 0.25f, 0.2f}, 0.35f));
    s.place("sphere_0", ball, {-1.15f, 2.45f, 0.35f});
    s.place("sphere_1", ball, {0.05f, 2.85f, -0.25f});
    s.place("sphere_2", ball, {1.15f, 2.35f, 0.45f});
    auto logo = eg_logo(0.7f, 0.18f);
    if (!logo) return logo.error();
    int eg = s.mesh("EG_logo", *logo, s.material("logo", {0.2f, 0.35f, 0.8f}, 0.5f));
    // Tilted back 60 degrees so the overhead light draws the letters on the teapots.
    s.place("EG_logo", eg, {0.0f, 1.95f, 0.3f},
            glm::angleAxis(glm::radians(-60.0f), glm::vec3(1, 0, 0)));
    s.light("light", {0.6f, 5.5f, 1.2f}, {1.0f, 0.97f, 0.9f}, 0.3f, 2.0f, {0.0f, 0.6f, 0.0f});
    s.camera({0.0f, 4.4f, 6.6f}, {0.0f, 0.9f, 0.0f});
    return std::move(s.w);
}

// Figure 13: two cylinders and a low light, so the right cylinder shadows the left one.
Result<gltf::Writer> fig13(const SceneOptions&) {
    Stage s("Figure 13: two cylinders, a low light");
    s.ground(6.0f);
    int tall = s.mesh("cylinder_tall", meshgen::cylinder(0.3f, 1.8f, 48),
                      s.material("cylinder_left", {0.75f, 0.72f, 0.65f}));
    int shorter = s.mesh("cylinder_short", meshgen::cylinder(0.3f, 1.4f, 48),
                         s.material("cylinder_right", {0.65f, 0.7f, 0.78f}));
    s.place("cylinder_left", tall, {-0.7f, 0.0f, 0.0f});
    s.place("cylinder_right", shorter, {0.7f, 0.0f, 0.25f});
    s.light("light", {5.0f, 1.6f, 0.6f}, {1.0f, 0.96f, 0.88f}, 0.25f, 1.5f, {0.0f, 0.7f, 0.0f});
    s.camera({0.3f, 1.7f, 5.6f}, {0.0f, 0.75f, 0.0f});
    return std::move(s.w);
}

// Figure 14: a fractal landscape of about 100k triangles under a floating "@".
Result<gltf::Writer> fig14(const SceneOptions& o) {
    if (o.landscape_cells < 2 || o.landscape_cells > 2048)
        return Error::make(Errc::InvalidArgument, "landscape_cells {} not in [2, 2048]",
                           o.landscape_cells);
    Stage s("Figure 14: a fractal landscape under an @");
    const int n = o.landscape_cells;
    const float size = 40.0f;
    std::vector<float> heights;
    heights.reserve(size_t(n + 1) * size_t(n + 1));
    meshgen::FbmParams fp;
    fp.octaves = 7;
    fp.seed = o.seed;
    float highest = -1e9f;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            float x = size * (float(i) / float(n) - 0.5f), z = size * (float(j) / float(n) - 0.5f);
            // fBm hills plus a sharper ridged octave set for crags.
            float base = meshgen::fbm(x / 14.0f, z / 14.0f, fp) - 0.5f;
            float ridge =
                1.0f - std::abs(2.0f * meshgen::fbm(x / 7.0f + 31.0f, z / 7.0f, fp) - 1.0f);
            float h = 9.0f * base + 1.6f * ridge * ridge;
            heights.push_back(h);
            highest = std::max(highest, h);
        }
    float lowest = *std::min_element(heights.begin(), heights.end());
    int land = s.mesh("landscape", meshgen::heightfield(n, n, {size, size}, heights, lowest - 1.0f),
                      s.material("landscape", {0.45f, 0.6f, 0.35f}, 0.95f));
    s.place("landscape", land, {0.0f, 0.0f, 0.0f});
    int at = s.mesh("at_sign", at_sign(48), s.material("at_sign", {0.85f, 0.75f, 0.3f}, 0.4f));
    // Centre height: terrain below the @'s footprint plus a clearance.
    s.place("at_sign", at, {0.0f, highest + 4.0f, 0.0f},
            glm::angleAxis(glm::radians(18.0f), glm::normalize(glm::vec3(1, 0, 0.4f))), 1.6f);
    s.light("light", {6.0f, highest + 18.0f, 4.0f}, {1.0f, 0.96f, 0.9f}, 1.0f, 1.5f,
            {0.0f, 0.0f, 0.0f});
    s.camera({0.0f, highest + 12.0f, 26.0f}, {0.0f, 0.0f, 0.0f}, 0.8f, 300.0f);
    return std::move(s.w);
}

// Figure 16: a simple scene lit by two lights of different colours.
Result<gltf::Writer> fig16(const SceneOptions&) {
    Stage s("Figure 16: two lights");
    s.ground(5.0f);
    int cube =
        s.mesh("box", meshgen::box({0.45f, 0.45f, 0.45f}), s.material("box", {0.8f, 0.8f, 0.78f}));
    s.place("box", cube, {-0.8f, 0.45f, -0.2f}, yaw(25.0f));
    int ball = s.mesh("sphere", meshgen::uv_sphere(0.4f, 32, 16),
                      s.material("sphere", {0.85f, 0.85f, 0.85f}, 0.4f));
    s.place("sphere", ball, {0.75f, 0.95f, 0.35f});
    int post =
        s.mesh("post", meshgen::cylinder(0.12f, 0.55f, 24), s.material("post", {0.7f, 0.7f, 0.7f}));
    s.place("post", post, {0.75f, 0.0f, 0.35f});
    glm::vec3 c{0.0f, 0.3f, 0.0f};
    s.light("light_warm", {-3.0f, 4.0f, 2.0f}, {1.0f, 0.55f, 0.25f}, 0.4f, 1.0f, c);
    s.light("light_cool", {3.0f, 3.5f, 1.5f}, {0.3f, 0.5f, 1.0f}, 0.3f, 1.0f, c);
    s.camera({0.0f, 2.6f, 5.2f}, {0.0f, 0.5f, 0.0f});
    return std::move(s.w);
}

// A 9 x 9 grid of spheres over a plane under one large light: penumbrae overlap everywhere,
// the case where adding wedge contributions is an approximation [paper §8, Figure 11].
Result<gltf::Writer> grid_spheres(const SceneOptions& o) {
    if (o.sphere_segments < 6 || o.sphere_segments > 128)
        return Error::make(Errc::InvalidArgument, "sphere_segments {} not in [6, 128]",
                           o.sphere_segments);
    Stage s("9 x 9 spheres, overlapping penumbrae");
    s.ground(5.0f);
    int ball = s.mesh("sphere", meshgen::uv_sphere(0.18f, o.sphere_segments, o.sphere_segments / 2),
                      s.material("sphere", {0.75f, 0.3f, 0.25f}, 0.4f));
    for (int i = 0; i < 9; ++i)
        for (int j = 0; j < 9; ++j)
            s.place("sphere_" + std::to_string(i) + "_" + std::to_string(j), ball,
                    {0.55f * float(i - 4), 0.7f, 0.55f * float(j - 4)});
    s.light("light", {0.5f, 4.5f, 0.8f}, {1.0f, 0.97f, 0.92f}, 0.8f, 1.5f, {0.0f, 0.0f, 0.0f});
    s.camera({0.0f, 5.0f, 6.0f}, {0.0f, 0.2f, 0.0f});
    return std::move(s.w);
}

const char* const kClipNames[] = {"idle", "walk", "run"};

// N characters, each with its own joint hierarchy and skin: node extras name the clip each
// should play and a phase offset so they do not move in lockstep.
Result<gltf::Writer> crowd(const SceneOptions& o) {
    if (o.crowd_count < 1 || o.crowd_count > 1024)
        return Error::make(Errc::InvalidArgument, "crowd_count {} not in [1, 1024]", o.crowd_count);
    Stage s("a crowd of skinned characters");
    const int n = o.crowd_count;
    const int cols = int(std::ceil(std::sqrt(float(n))));
    const int rows = (n + cols - 1) / cols;
    const float spacing = 1.4f;
    float half = 0.5f * spacing * float(std::max(cols, rows)) + 2.0f;
    s.ground(half);
    Humanoid h = build_humanoid(o.humanoid);
    HumanoidData data = write_humanoid_data(
        s.w, h, {"skin", {0.8f, 0.62f, 0.5f, 1.0f}, 0.0f, 0.6f, glm::vec3(0.0f)});
    meshgen::Rng rng(o.seed);
    std::vector<HumanoidInstance> instances;
    for (int i = 0; i < n; ++i) {
        int c = i % cols, r = i / cols;
        glm::vec3 pos{spacing * (float(c) - 0.5f * float(cols - 1)) + rng.uniform(-0.25f, 0.25f),
                      0.0f,
                      spacing * (float(r) - 0.5f * float(rows - 1)) + rng.uniform(-0.25f, 0.25f)};
        float heading = glm::radians(rng.uniform(-40.0f, 40.0f));
        char name[16];
        std::snprintf(name, sizeof name, "npc%02d", i);
        auto inst = add_humanoid_instance(s.w, h, data, name, pos, heading);
        s.w.node(inst.root).extras = {{"clip", kClipNames[i % 3]},
                                      {"phase", gltf::json_number(rng.uniform(0.0f, 1.0f))}};
        instances.push_back(inst);
    }
    add_humanoid_animations(s.w, h, data, instances);
    float extent = spacing * float(std::max(cols, rows));
    glm::vec3 target{0.0f, 0.8f, 0.0f};
    s.light("light", {0.4f * extent + 2.0f, 0.6f * extent + 6.0f, 0.5f * extent + 4.0f},
            {1.0f, 0.96f, 0.9f}, 0.6f, 1.8f, target);
    s.camera({0.0f, 0.45f * extent + 2.5f, 0.9f * extent + 4.0f}, target);
    return std::move(s.w);
}

// The viewer's default: a ground, a few props, the humanoid walking, a warm key and a cool rim.
Result<gltf::Writer> default_scene(const SceneOptions& o) {
    Stage s("Penumbra default scene");
    s.ground(8.0f, {0.55f, 0.58f, 0.55f});
    int crate = s.mesh("crate", meshgen::box({0.4f, 0.4f, 0.4f}),
                       s.material("crate", {0.7f, 0.52f, 0.32f}, 0.8f));
    s.place("crate", crate, {-2.0f, 0.4f, -1.0f}, yaw(30.0f));
    int pillar = s.mesh("pillar", meshgen::cylinder(0.35f, 2.2f, 40),
                        s.material("pillar", {0.78f, 0.78f, 0.76f}, 0.6f));
    s.place("pillar", pillar, {2.2f, 0.0f, -1.5f});
    int ball = s.mesh("ball", meshgen::uv_sphere(0.5f, 32, 16),
                      s.material("ball", {0.3f, 0.45f, 0.8f}, 0.3f));
    s.place("ball", ball, {1.6f, 0.5f, 1.2f});
    int ring = s.mesh("ring", meshgen::torus(0.5f, 0.15f, 48, 16),
                      s.material("ring", {0.85f, 0.7f, 0.25f}, 0.35f));
    // Standing on its rim.
    s.place("ring", ring, {-1.8f, 0.65f, 1.4f},
            yaw(-30.0f) * glm::angleAxis(glm::half_pi<float>(), glm::vec3(1, 0, 0)));
    Humanoid h = build_humanoid(o.humanoid);
    HumanoidData data = write_humanoid_data(
        s.w, h, {"skin", {0.8f, 0.62f, 0.5f, 1.0f}, 0.0f, 0.6f, glm::vec3(0.0f)});
    auto inst = add_humanoid_instance(s.w, h, data, "hero", {0.0f, 0.0f, 0.0f});
    s.w.node(inst.root).extras = {{"clip", "walk"}, {"phase", 0.0}};
    add_humanoid_animations(s.w, h, data, {inst});
    glm::vec3 c{0.0f, 0.8f, 0.0f};
    s.light("key", {3.0f, 6.0f, 4.0f}, {1.0f, 0.9f, 0.75f}, 0.4f, 1.6f, c);
    s.light("rim", {-4.0f, 3.5f, -3.0f}, {0.55f, 0.65f, 1.0f}, 0.25f, 0.6f, c);
    s.camera({0.8f, 2.4f, 6.0f}, {0.0f, 0.8f, 0.0f});
    return std::move(s.w);
}

using Builder = std::function<Result<gltf::Writer>(const SceneOptions&)>;

const std::map<std::string, Builder, std::less<>>& builders() {
    static const std::map<std::string, Builder, std::less<>> b = {
        {"fig12_spheres_logo.gltf", fig12},  {"fig13_cylinders.gltf", fig13},
        {"fig14_landscape.gltf", fig14},     {"fig16_two_lights.gltf", fig16},
        {"grid_spheres.gltf", grid_spheres}, {"crowd.gltf", crowd},
        {"default.gltf", default_scene}};
    return b;
}

} // namespace

const std::vector<SceneInfo>& scene_catalog() {
    static const std::vector<SceneInfo> c = {
        {"fig12_spheres_logo.gltf", "Figure 12: spheres and an EG logo over teapots"},
        {"fig13_cylinders.gltf", "Figure 13: two cylinders, a low light"},
        {"fig14_landscape.gltf", "Figure 14: ~100k-triangle fractal landscape under an @"},
        {"fig16_two_lights.gltf", "Figure 16: two lights of different colours"},
        {"grid_spheres.gltf", "9x9 spheres, overlapping penumbrae"},
        {"crowd.gltf", "a crowd of independently skinned characters"},
        {"default.gltf", "the viewer's default scene"}};
    return c;
}

Result<gltf::Writer> build_scene(std::string_view file, const SceneOptions& options) {
    auto it = builders().find(file);
    if (it == builders().end())
        return Error::make(Errc::InvalidArgument, "unknown scene '{}'", file);
    return it->second(options);
}

gltf::Writer build_humanoid_document(const HumanoidOptions& options) {
    gltf::Writer w("Penumbra penumbra-gen-humanoid");
    Humanoid h = build_humanoid(options);
    HumanoidData data =
        write_humanoid_data(w, h, {"skin", {0.8f, 0.62f, 0.5f, 1.0f}, 0.0f, 0.6f, glm::vec3(0.0f)});
    auto inst = add_humanoid_instance(w, h, data, "humanoid", {0.0f, 0.0f, 0.0f});
    add_humanoid_animations(w, h, data, {inst});
    return w;
}

} // namespace penumbra::contentgen
