// Rest pose, clip sampling over it, and world matrices through the hierarchy.
#include <penumbra/animation/pose.hpp>
#include <penumbra/core/check.hpp>

#include <algorithm>

namespace penumbra::animation {

using assets::Model;

void rest_node_weights(const Model& model, int node, std::vector<float>& out) {
    const assets::Node& n = model.nodes[size_t(node)];
    if (!n.morph_weights.empty()) {
        out.assign(n.morph_weights.begin(), n.morph_weights.end());
        return;
    }
    // glTF: without default weights every target starts at weight 0.
    size_t targets = 0;
    if (n.mesh >= 0 && size_t(n.mesh) < model.meshes.size())
        for (const auto& prim : model.meshes[size_t(n.mesh)].primitives)
            targets = std::max(targets, prim.morph_targets.size());
    out.assign(targets, 0.0f);
}

void reset_slot(const assets::Node& node, assets::Transform& local, std::span<float> w) {
    local = node.local;
    const auto& rest = node.morph_weights;
    if (rest.size() == w.size())
        std::copy(rest.begin(), rest.end(), w.begin()); // no allocation
    else
        std::fill(w.begin(), w.end(), 0.0f); // zeros made by rest_node_weights
}

Pose rest_pose(const Model& model) {
    Pose pose;
    pose.local.reserve(model.nodes.size());
    pose.weights.resize(model.nodes.size());
    for (size_t i = 0; i < model.nodes.size(); ++i) {
        pose.local.push_back(model.nodes[i].local);
        rest_node_weights(model, int(i), pose.weights[i]);
    }
    return pose;
}

static void reset_to_rest(const Model& model, Pose& pose) {
    PENUMBRA_CHECK(pose.local.size() == model.nodes.size() &&
                       pose.weights.size() == model.nodes.size(),
                   "pose does not have the model's shape (make it with rest_pose)");
    for (size_t i = 0; i < model.nodes.size(); ++i)
        reset_slot(model.nodes[i], pose.local[i], pose.weights[i]);
}

void sample_clip(const Model& model, int animation, float time, Pose& pose,
                 const SampleOptions& options) {
    PENUMBRA_CHECK(animation >= 0 && size_t(animation) < model.animations.size(),
                   "animation index out of range");
    reset_to_rest(model, pose);
    const assets::Animation& anim = model.animations[size_t(animation)];
    for (const assets::AnimationChannel& ch : anim.channels) {
        PENUMBRA_CHECK(ch.node >= 0 && size_t(ch.node) < model.nodes.size(),
                       "animation channel targets a node out of range");
        PENUMBRA_CHECK(ch.sampler >= 0 && size_t(ch.sampler) < anim.samplers.size(),
                       "animation channel names a sampler out of range");
        const assets::AnimationSampler& s = anim.samplers[size_t(ch.sampler)];
        assets::Transform& t = pose.local[size_t(ch.node)];
        apply_channel(ch, s, time, options, t, pose.weights[size_t(ch.node)]);
    }
}

void sample_clip(const Model& model, const ClipState& clip, Pose& pose,
                 const SampleOptions& options) {
    sample_clip(model, clip.animation, clip.time, pose, options);
}

glm::mat4 local_matrix(const assets::Transform& t) {
    // Normalised here too: a rest rotation straight from a file may be slightly off unit length.
    const float len = glm::length(t.rotation);
    const glm::mat3 r = glm::mat3_cast(len > 0.0f ? t.rotation / len : glm::quat(1, 0, 0, 0));
    glm::mat4 m(1.0f);
    m[0] = glm::vec4(r[0] * t.scale.x, 0.0f);
    m[1] = glm::vec4(r[1] * t.scale.y, 0.0f);
    m[2] = glm::vec4(r[2] * t.scale.z, 0.0f);
    m[3] = glm::vec4(t.translation, 1.0f);
    return m;
}

Hierarchy build_hierarchy(const Model& model) {
    const size_t n = model.nodes.size();
    Hierarchy h;
    h.parent.resize(n);
    std::vector<int> depth(n, 0);
    for (size_t i = 0; i < n; ++i) {
        const int p = model.nodes[i].parent;
        PENUMBRA_CHECK(p >= -1 && p < int(n) && p != int(i), "node parent out of range");
        h.parent[i] = p;
    }
    for (size_t i = 0; i < n; ++i) {
        int d = 0;
        for (int p = h.parent[i]; p >= 0; p = h.parent[size_t(p)]) {
            ++d;
            PENUMBRA_CHECK(size_t(d) <= n, "node hierarchy has a cycle");
        }
        depth[i] = d;
    }
    h.order.resize(n);
    for (size_t i = 0; i < n; ++i)
        h.order[i] = int(i);
    std::stable_sort(h.order.begin(), h.order.end(),
                     [&](int a, int b) { return depth[size_t(a)] < depth[size_t(b)]; });
    return h;
}

void world_matrices(const Hierarchy& h, const Pose& pose, std::span<glm::mat4> out) {
    PENUMBRA_CHECK(pose.local.size() == h.parent.size(), "pose and hierarchy differ in nodes");
    PENUMBRA_CHECK(out.size() >= h.parent.size(), "world matrix span too small");
    for (const int i : h.order) {
        const glm::mat4 local = local_matrix(pose.local[size_t(i)]);
        const int p = h.parent[size_t(i)];
        out[size_t(i)] = p < 0 ? local : out[size_t(p)] * local;
    }
}

} // namespace penumbra::animation
