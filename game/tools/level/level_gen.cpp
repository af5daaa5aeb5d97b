// Layout (metres, y up, the player walks from +z to -z):
//   z = +29     start pad, crates for cover
//   z = +16     four pillars around a warm orb circling them: their shadows sweep round
//   z =  +4..-4 staggered walls; a cool orb patrols across the field above them
//   z = -16     rocks and pillars under a red orb on an ellipse
//   z = -29     the goal gate (a standing ring); a fourth orb circles it when enabled
#include "level_gen.hpp"

#include "penumbra/meshgen/noise.hpp"
#include "penumbra/meshgen/primitives.hpp"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace penumbra::level {
namespace gltf = meshgen::gltf;
using nlohmann::json;

namespace {

constexpr float kHalfX = 15.0f, kHalfZ = 33.0f;
constexpr float kStartZ = 29.0f, kGoalZ = -29.0f;

struct Terrain {
    int cx = 0, cz = 0;
    glm::vec2 size{0.0f};
    std::vector<float> h;
    // Bilinear over the grid (the mesh's triangles differ from it by the cell's twist, a few mm).
    float at(float x, float z) const {
        float fx = std::clamp((x / size.x + 0.5f) * float(cx), 0.0f, float(cx) - 1e-3f);
        float fz = std::clamp((z / size.y + 0.5f) * float(cz), 0.0f, float(cz) - 1e-3f);
        int i = int(fx), j = int(fz);
        float u = fx - float(i), v = fz - float(j);
        auto H = [&](int a, int b) { return h[size_t(b * (cx + 1) + a)]; };
        return (1 - v) * ((1 - u) * H(i, j) + u * H(i + 1, j)) +
               v * ((1 - u) * H(i, j + 1) + u * H(i + 1, j + 1));
    }
};

Terrain make_terrain(const LevelOptions& o) {
    Terrain t;
    float cell = float(std::max(1, o.cell_size));
    t.size = {2.0f * kHalfX, 2.0f * kHalfZ};
    t.cx = int(t.size.x / cell);
    t.cz = int(t.size.y / cell);
    t.h.resize(size_t((t.cx + 1) * (t.cz + 1)));
    meshgen::FbmParams fp;
    fp.octaves = 3;
    fp.seed = o.seed;
    for (int j = 0; j <= t.cz; ++j)
        for (int i = 0; i <= t.cx; ++i) {
            float x = (float(i) / float(t.cx) - 0.5f) * t.size.x;
            float z = (float(j) / float(t.cz) - 0.5f) * t.size.y;
            float n = meshgen::fbm(x * 0.06f + 10.0f, z * 0.06f + 10.0f, fp) - 0.5f;
            // Flat pads at the start and the goal; the rim rises a little so the field reads
            // as a valley.
            float pad = std::min(std::abs(z - kStartZ), std::abs(z - kGoalZ));
            float flat = std::clamp((pad - 2.5f) / 4.0f, 0.0f, 1.0f);
            float rim = std::pow(std::clamp((std::abs(x) - 10.0f) / 5.0f, 0.0f, 1.0f), 2.0f);
            t.h[size_t(j * (t.cx + 1) + i)] = 1.4f * n * flat + 1.2f * rim;
        }
    return t;
}

json vec(glm::vec3 v) {
    return json::array({gltf::json_number(v.x), gltf::json_number(v.y), gltf::json_number(v.z)});
}

class Builder {
public:
    Builder(Level& level, const Terrain& t) : L(level), T(t) {
        L.data["colliders"] = json::array();
        L.data["lights"] = json::array();
    }
    int material(const std::string& name, glm::vec3 c, float roughness = 0.7f) {
        return L.gltf.add_material({name, glm::vec4(c, 1.0f), 0.0f, roughness, glm::vec3(0.0f)});
    }
    int mesh(const std::string& name, const meshgen::Mesh& m, int mat) {
        return L.gltf.add_mesh(name, m, mat);
    }
    // Places a prop standing on the terrain (sunk a little so no gap shows on slopes) and
    // records its footprint as a collider: the mesh's bounds after the yaw, in xz.
    void prop(const std::string& name, int mesh, const meshgen::Mesh& m, float x, float z,
              float yaw_deg = 0.0f, float lift = 0.0f, bool collide = true) {
        float ground = std::min({T.at(x, z), T.at(x - 0.5f, z), T.at(x + 0.5f, z),
                                 T.at(x, z - 0.5f), T.at(x, z + 0.5f)});
        meshgen::Bounds b = meshgen::bounds(m);
        glm::vec3 pos{x, ground - 0.15f - b.min.y + lift, z};
        glm::quat r = glm::angleAxis(glm::radians(yaw_deg), glm::vec3(0, 1, 0));
        gltf::Node n;
        n.name = name;
        n.mesh = mesh;
        n.translation = pos;
        n.rotation = r;
        L.gltf.add_root(L.gltf.add_node(n));
        if (!collide) return;
        glm::vec2 lo(1e9f), hi(-1e9f);
        for (int k = 0; k < 8; ++k) {
            glm::vec3 c{(k & 1) ? b.max.x : b.min.x, 0.0f, (k & 2) ? b.max.z : b.min.z};
            glm::vec3 w = pos + r * c;
            lo = glm::min(lo, glm::vec2(w.x, w.z));
            hi = glm::max(hi, glm::vec2(w.x, w.z));
        }
        L.data["colliders"].push_back({gltf::json_number(lo.x), gltf::json_number(lo.y),
                                       gltf::json_number(hi.x), gltf::json_number(hi.y)});
    }
    // An orb on an ellipse: centre + (ax cos(wt + p), bob sin(2(wt + p)), az sin(wt + p)).
    void orb(const std::string& name, glm::vec3 centre, glm::vec2 axes, float bob, float omega,
             float phase, float radius, float intensity, glm::vec3 color) {
        glm::vec3 p0 = centre + glm::vec3(axes.x * std::cos(phase), bob * std::sin(2.0f * phase),
                                          axes.y * std::sin(phase));
        gltf::Node n;
        n.name = name;
        n.light = L.gltf.add_light({name, color, intensity, radius});
        n.translation = p0;
        L.gltf.add_root(L.gltf.add_node(n));
        L.data["lights"].push_back({{"name", name},
                                    {"centre", vec(centre)},
                                    {"axes", {axes.x, axes.y}},
                                    {"bob", bob},
                                    {"omega", omega},
                                    {"phase", phase},
                                    {"radius", radius},
                                    {"intensity", intensity},
                                    {"color", vec(color)}});
    }
    Level& L;
    const Terrain& T;
};

} // namespace

Level build_level(const LevelOptions& o) {
    Level L;
    L.gltf.set_scene_extras({{"title", "Penumbra sample game level"}});
    Terrain t = make_terrain(o);
    Builder b(L, t);

    int ground_mat = b.material("ground", {0.42f, 0.47f, 0.38f}, 0.95f);
    meshgen::Mesh terrain = meshgen::heightfield(t.cx, t.cz, t.size, t.h, -1.0f);
    gltf::Node tn;
    tn.name = "terrain";
    tn.mesh = b.mesh("terrain", terrain, ground_mat);
    L.gltf.add_root(L.gltf.add_node(tn));

    int stone = b.material("stone", {0.72f, 0.7f, 0.66f}, 0.7f);
    int wood = b.material("wood", {0.62f, 0.45f, 0.28f}, 0.8f);
    int rock_mat = b.material("rock", {0.5f, 0.48f, 0.5f}, 0.9f);
    int gold = b.material("gate", {0.9f, 0.72f, 0.25f}, 0.3f);

    // Few segments: every silhouette edge is a wedge, and wedges are the cost on a software
    // rasterizer.
    meshgen::Mesh pillar = meshgen::cylinder(0.55f, 3.6f, 12);
    meshgen::Mesh crate = meshgen::box({0.55f, 0.55f, 0.55f});
    meshgen::Mesh wall = meshgen::box({2.6f, 1.3f, 0.3f});
    meshgen::Mesh rock = meshgen::uv_sphere(1.1f, 10, 5);
    meshgen::Mesh pad = meshgen::cylinder(1.4f, 0.3f, 24);
    int m_pillar = b.mesh("pillar", pillar, stone);
    int m_crate = b.mesh("crate", crate, wood);
    int m_wall = b.mesh("wall", wall, stone);
    int m_rock = b.mesh("rock", rock, rock_mat);
    int m_pad = b.mesh("pad", pad, stone);

    // Start: a pad and crates that shade it from the first orb.
    b.prop("start_pad", m_pad, pad, 0.0f, kStartZ, 0.0f, 0.0f, false);
    b.prop("crate_s0", m_crate, crate, -2.2f, 25.5f, 15.0f);
    b.prop("crate_s1", m_crate, crate, 1.8f, 25.0f, -20.0f);
    b.prop("crate_s2", m_crate, crate, 2.9f, 25.6f, 40.0f);
    // Zone A: pillars around the warm orb.
    const float za = 16.0f;
    b.prop("pillar_a0", m_pillar, pillar, -3.0f, za + 3.0f);
    b.prop("pillar_a1", m_pillar, pillar, 3.0f, za + 3.0f);
    b.prop("pillar_a2", m_pillar, pillar, -3.0f, za - 3.0f);
    b.prop("pillar_a3", m_pillar, pillar, 3.0f, za - 3.0f);
    b.prop("crate_a0", m_crate, crate, -7.5f, za + 0.5f, 30.0f);
    b.prop("crate_a1", m_crate, crate, 7.0f, za - 1.0f, 10.0f);
    // Zone B: staggered walls under the patrolling orb.
    b.prop("wall_b0", m_wall, wall, -5.5f, 6.0f, 0.0f);
    b.prop("wall_b1", m_wall, wall, 4.5f, 5.0f, 0.0f);
    b.prop("wall_b2", m_wall, wall, -1.0f, 0.5f, 8.0f);
    b.prop("wall_b3", m_wall, wall, 7.0f, -2.5f, -12.0f);
    b.prop("wall_b4", m_wall, wall, -7.0f, -4.0f, 10.0f);
    b.prop("crate_b0", m_crate, crate, 1.5f, -5.5f, 25.0f);
    // Zone C: rocks and pillars under the red orb.
    const float zc = -16.0f;
    b.prop("rock_c0", m_rock, rock, -2.5f, zc + 3.5f, 0.0f, -0.3f);
    b.prop("rock_c1", m_rock, rock, 3.5f, zc + 1.0f, 0.0f, -0.3f);
    b.prop("rock_c2", m_rock, rock, -4.5f, zc - 3.0f, 0.0f, -0.3f);
    b.prop("rock_c3", m_rock, rock, 1.0f, zc - 4.0f, 0.0f, -0.3f);
    b.prop("pillar_c0", m_pillar, pillar, 6.5f, zc - 2.5f);
    b.prop("pillar_c1", m_pillar, pillar, -7.0f, zc + 1.0f);
    b.prop("crate_c0", m_crate, crate, -0.5f, -23.5f, 5.0f);
    b.prop("crate_c1", m_crate, crate, 3.0f, -24.0f, -30.0f);

    // The goal: a gate ring standing across the path on two posts.
    meshgen::Mesh ring = meshgen::torus(1.6f, 0.18f, 40, 10);
    ring = meshgen::transformed(
        ring,
        meshgen::trs(glm::vec3(0.0f), glm::angleAxis(glm::half_pi<float>(), glm::vec3(1, 0, 0))));
    b.prop("goal_gate", b.mesh("gate", ring, gold), ring, 0.0f, kGoalZ, 0.0f, 0.35f, false);
    b.prop("goal_pad", m_pad, pad, 0.0f, kGoalZ, 0.0f, 0.0f, false);

    // Orbs (radius = penumbra width; intensity in candela: ~2 W/m^2-ish 4 m below).
    b.orb("orb_warm", {0.0f, 3.0f, za}, {5.5f, 5.5f}, 0.3f, 0.55f, 0.0f, 0.45f, 45.0f,
          {1.0f, 0.78f, 0.5f});
    b.orb("orb_cool", {0.0f, 3.8f, 0.5f}, {11.0f, 2.0f}, 0.4f, 0.42f, 1.6f, 0.6f, 60.0f,
          {0.55f, 0.72f, 1.0f});
    b.orb("orb_red", {0.0f, 3.0f, zc}, {6.5f, 4.5f}, 0.3f, -0.5f, 2.5f, 0.4f, 45.0f,
          {1.0f, 0.45f, 0.35f});
    b.orb("orb_green", {0.0f, 4.5f, kGoalZ + 1.0f}, {4.5f, 3.0f}, 0.3f, 0.35f, 0.5f, 0.5f, 40.0f,
          {0.6f, 1.0f, 0.6f});

    // A camera over the start looking down the field (for viewers of the file; the game has its
    // own third-person camera).
    gltf::Node cam;
    cam.name = "main";
    cam.camera = L.gltf.add_camera({"main", 0.9f, 0.1f, 300.0f});
    cam.translation = {0.0f, 9.0f, kStartZ + 8.0f};
    cam.rotation = gltf::look_at(cam.translation, {0.0f, 0.0f, 8.0f});
    L.gltf.add_root(L.gltf.add_node(cam));

    float sy = t.at(0.0f, kStartZ), gy = t.at(0.0f, kGoalZ);
    L.data["version"] = 1;
    L.data["start"] = vec({0.0f, sy + 0.15f, kStartZ});
    L.data["start_yaw"] = 0.0;
    L.data["goal"] = vec({0.0f, gy + 0.15f, kGoalZ});
    L.data["goal_radius"] = 1.5;
    L.data["bounds"] = {-kHalfX + 0.8f, -kHalfZ + 0.8f, kHalfX - 0.8f, kHalfZ - 0.8f};
    json heights = json::array();
    for (float h : t.h)
        heights.push_back(gltf::json_number(h));
    L.data["terrain"] = {
        {"cells", {t.cx, t.cz}}, {"size", {t.size.x, t.size.y}}, {"heights", heights}};
    return L;
}

} // namespace penumbra::level
