// Small hand-made Models for the animation tests (no importer needed): nodes, samplers and
// channels built in code, plus random skinned primitives and joint palettes.
#pragma once

#include <penumbra/assets/model.hpp>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <random>
#include <vector>

namespace penumbra::test {

inline assets::Transform trs(glm::vec3 t, glm::quat r = glm::quat(1, 0, 0, 0),
                             glm::vec3 s = glm::vec3(1)) {
    assets::Transform x;
    x.translation = t;
    x.rotation = r;
    x.scale = s;
    return x;
}

inline glm::quat axis_angle(float degrees, glm::vec3 axis) {
    return glm::angleAxis(glm::radians(degrees), glm::normalize(axis));
}

// Appends a node (parent index, local TRS) and links it into its parent's children.
inline int add_node(assets::Model& m, int parent, const assets::Transform& local) {
    assets::Node n;
    n.parent = parent;
    n.local = local;
    m.nodes.push_back(n);
    const int index = int(m.nodes.size()) - 1;
    if (parent >= 0)
        m.nodes[size_t(parent)].children.push_back(index);
    else
        m.roots.push_back(index);
    return index;
}

// Appends a channel with its own sampler to animation `a` (created when missing).
inline void add_channel(assets::Model& m, size_t a, int node, assets::ChannelPath path,
                        assets::Interpolation interp, std::vector<float> times,
                        std::vector<float> values, int components) {
    if (m.animations.size() <= a) m.animations.resize(a + 1);
    assets::Animation& anim = m.animations[a];
    assets::AnimationSampler s;
    s.interpolation = interp;
    s.times = std::move(times);
    s.values = std::move(values);
    s.components = components;
    anim.duration = std::max(anim.duration, s.times.back());
    anim.samplers.push_back(std::move(s));
    assets::AnimationChannel ch;
    ch.sampler = int(anim.samplers.size()) - 1;
    ch.node = node;
    ch.path = path;
    anim.channels.push_back(ch);
}

// A random affine joint matrix: rotation, translation in [-2, 2], scale in [0.5, 2] per axis
// (non-uniform), mirrored on x when `mirror`.
inline glm::mat4 random_joint(std::mt19937& rng, bool mirror = false) {
    std::uniform_real_distribution<float> u(-1, 1), sc(0.5f, 2.0f);
    const glm::quat q =
        glm::normalize(glm::quat(u(rng), u(rng), u(rng), u(rng)) + glm::quat(0.1f, 0, 0, 0));
    glm::mat4 m = glm::mat4_cast(q);
    m[0] *= sc(rng) * (mirror ? -1.0f : 1.0f);
    m[1] *= sc(rng);
    m[2] *= sc(rng);
    m[3] = glm::vec4(2 * u(rng), 2 * u(rng), 2 * u(rng), 1);
    return m;
}

// A random skinned primitive: `influences` non-zero weights per vertex at most (1..8), some
// vertices with fewer (zero weights mixed in), weights normalised to sum to 1.
inline assets::Primitive random_skinned(std::mt19937& rng, size_t vertices, size_t joints,
                                        int influences, bool vary_counts = true) {
    std::uniform_real_distribution<float> u(-1, 1), pos(0.05f, 1);
    std::uniform_int_distribution<int> joint(0, int(joints) - 1), count(1, influences);
    assets::Primitive p;
    const int sets = influences > 4 ? 2 : 1;
    for (int s = 0; s < sets; ++s) {
        p.joints[s].resize(vertices, glm::u16vec4(0));
        p.weights[s].resize(vertices, glm::vec4(0));
    }
    for (size_t v = 0; v < vertices; ++v) {
        p.positions.push_back({3 * u(rng), 3 * u(rng), 3 * u(rng)});
        glm::vec3 n{u(rng), u(rng), u(rng)};
        p.normals.push_back(glm::length(n) > 1e-3f ? glm::normalize(n) : glm::vec3(0, 0, 1));
        const int k = vary_counts ? count(rng) : influences;
        float w[8] = {};
        float total = 0;
        for (int i = 0; i < k; ++i)
            total += (w[i] = pos(rng));
        // Scatter the k weights over the 4 * sets slots so zeros sit between them.
        std::vector<int> slots(size_t(4 * sets));
        for (size_t i = 0; i < slots.size(); ++i)
            slots[i] = int(i);
        if (vary_counts) std::shuffle(slots.begin(), slots.end(), rng);
        for (size_t i = 0; i < slots.size(); ++i) {
            const int slot = slots[i];
            p.joints[slot / 4][v][slot % 4] = uint16_t(joint(rng));
            p.weights[slot / 4][v][slot % 4] = int(i) < k ? w[i] / total : 0.0f;
        }
    }
    for (uint32_t i = 0; i + 2 < vertices; i += 3)
        p.indices.insert(p.indices.end(), {i, i + 1, i + 2});
    return p;
}

} // namespace penumbra::test
