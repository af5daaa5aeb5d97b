// A two-character model for the per-character clip tests: characters A and B, each a root with
// a hip and a knee joint and its own skinned triangle, and two clips ("idle", 2 s, and "walk",
// 1 s) whose channels target the joints of both characters, as the crowd generator writes them.
// A prop node outside both characters spins in clip 0 only. Every curve differs per clip and per
// character, so a channel applied to the wrong character, or at the wrong time, shows.
#pragma once

#include "hand_models.hpp"

#include <penumbra/assets/model.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <initializer_list>
#include <string>
#include <vector>

namespace penumbra::test {

struct TwoCharacters {
    assets::Model model;
    int a_root = -1, a_hip = -1, a_knee = -1, a_mesh = -1;
    int b_root = -1, b_hip = -1, b_knee = -1, b_mesh = -1;
    int prop = -1;
    int idle = 0, walk = 1; // animation indices
};

// Rotation keys about x (degrees) as flattened x, y, z, w values.
inline std::vector<float> x_rotations(std::initializer_list<float> degrees) {
    std::vector<float> v;
    for (float d : degrees) {
        const glm::quat q = axis_angle(d, {1, 0, 0});
        v.insert(v.end(), {q.x, q.y, q.z, q.w});
    }
    return v;
}

inline TwoCharacters two_characters() {
    using assets::ChannelPath;
    using assets::Interpolation;
    TwoCharacters c;
    assets::Model& m = c.model;
    m.source = "two_characters";
    c.a_root = add_node(m, -1, trs({-2, 0, 0}));
    c.a_hip = add_node(m, c.a_root, trs({0, 1, 0}));
    c.a_knee = add_node(m, c.a_hip, trs({0, -0.5f, 0}));
    c.b_root = add_node(m, -1, trs({2, 0, 0}));
    c.b_hip = add_node(m, c.b_root, trs({0, 1, 0}));
    c.b_knee = add_node(m, c.b_hip, trs({0, -0.5f, 0}));
    c.prop = add_node(m, -1, trs({0, 0, -3}));

    // One triangle per character, skinned to its hip and knee.
    assets::Mesh mesh;
    mesh.name = "leg";
    assets::Primitive p;
    p.positions = {{0, 1, 0}, {0.2f, 0.5f, 0}, {0, 0.2f, 0.1f}};
    p.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    p.indices = {0, 1, 2};
    p.joints[0] = {{0, 1, 0, 0}, {0, 1, 0, 0}, {1, 0, 0, 0}};
    p.weights[0] = {{1, 0, 0, 0}, {0.5f, 0.5f, 0, 0}, {1, 0, 0, 0}};
    mesh.primitives.push_back(std::move(p));
    m.meshes.push_back(std::move(mesh));
    for (int root : {c.a_root, c.b_root}) {
        assets::Skin s;
        s.joints = {root + 1, root + 2};
        // Bind pose: hip at root + (0, 1, 0), knee 0.5 below it.
        const glm::vec3 base = m.nodes[size_t(root)].local.translation;
        s.inverse_bind = {glm::translate(glm::mat4(1), -(base + glm::vec3(0, 1, 0))),
                          glm::translate(glm::mat4(1), -(base + glm::vec3(0, 0.5f, 0)))};
        m.skins.push_back(std::move(s));
        const int mesh_node = add_node(m, -1, trs({0, 0, 0}));
        m.nodes[size_t(mesh_node)].mesh = 0;
        m.nodes[size_t(mesh_node)].skin = int(m.skins.size()) - 1;
        (root == c.a_root ? c.a_mesh : c.b_mesh) = mesh_node;
    }
    for (size_t i = 0; i < m.nodes.size(); ++i)
        m.nodes[i].name = i == size_t(c.prop) ? "prop" : "n" + std::to_string(i);
    m.nodes[size_t(c.a_root)].name = "A";
    m.nodes[size_t(c.b_root)].name = "B";

    // idle (clip 0): slow sway, 2 s; the prop spins only here.
    add_channel(m, 0, c.a_hip, ChannelPath::Rotation, Interpolation::Linear, {0, 1, 2},
                x_rotations({0, 6, 0}), 4);
    add_channel(m, 0, c.a_knee, ChannelPath::Rotation, Interpolation::Linear, {0, 1, 2},
                x_rotations({0, -4, 0}), 4);
    add_channel(m, 0, c.b_hip, ChannelPath::Rotation, Interpolation::Linear, {0, 1, 2},
                x_rotations({2, 8, 2}), 4);
    add_channel(m, 0, c.b_knee, ChannelPath::Rotation, Interpolation::Linear, {0, 1, 2},
                x_rotations({-1, -5, -1}), 4);
    add_channel(m, 0, c.prop, ChannelPath::Rotation, Interpolation::Linear, {0, 2},
                x_rotations({0, 90}), 4);
    m.animations[0].name = "idle";
    // walk (clip 1): big swings and a root bob, 1 s; B's walk curves also scale its knee, which
    // must never show while B idles.
    add_channel(m, 1, c.a_hip, ChannelPath::Rotation, Interpolation::Linear, {0, 0.5f, 1},
                x_rotations({-30, 30, -30}), 4);
    add_channel(m, 1, c.a_knee, ChannelPath::Rotation, Interpolation::Linear, {0, 0.5f, 1},
                x_rotations({0, -45, 0}), 4);
    add_channel(m, 1, c.a_hip, ChannelPath::Translation, Interpolation::Linear, {0, 0.5f, 1},
                {0, 1, 0, 0, 1.1f, 0, 0, 1, 0}, 3);
    add_channel(m, 1, c.b_hip, ChannelPath::Rotation, Interpolation::Linear, {0, 0.5f, 1},
                x_rotations({-20, 25, -20}), 4);
    add_channel(m, 1, c.b_knee, ChannelPath::Scale, Interpolation::Linear, {0, 1},
                {3, 3, 3, 3, 3, 3}, 3);
    m.animations[1].name = "walk";
    return c;
}

} // namespace penumbra::test
