// Node scopes, clip bindings and scoped sampling.
#include <penumbra/animation/scope.hpp>
#include <penumbra/core/check.hpp>

#include <algorithm>

namespace penumbra::animation {

using assets::Model;

std::vector<int> subtree_nodes(const Model& model, int root) {
    PENUMBRA_CHECK(root >= 0 && size_t(root) < model.nodes.size(), "subtree root out of range");
    // Breadth first over children: parents come before children, and the visited guard keeps a
    // malformed child list from looping.
    std::vector<int> out{root};
    std::vector<char> seen(model.nodes.size(), 0);
    seen[size_t(root)] = 1;
    for (size_t i = 0; i < out.size(); ++i)
        for (int c : model.nodes[size_t(out[i])].children) {
            PENUMBRA_CHECK(c >= 0 && size_t(c) < model.nodes.size(), "node child out of range");
            if (seen[size_t(c)]) continue;
            seen[size_t(c)] = 1;
            out.push_back(c);
        }
    return out;
}

NodePartition partition_nodes(const Model& model, std::span<const int> roots) {
    const size_t n = model.nodes.size();
    std::vector<int> owner(n, -1); // index into roots
    for (size_t r = 0; r < roots.size(); ++r) {
        PENUMBRA_CHECK(roots[r] >= 0 && size_t(roots[r]) < n, "partition root out of range");
        PENUMBRA_CHECK(owner[size_t(roots[r])] < 0, "partition lists a root twice");
        owner[size_t(roots[r])] = int(r);
    }
    // Parents first, so each node inherits its parent's final owner unless it is a root itself.
    const Hierarchy h = build_hierarchy(model);
    std::vector<char> is_root(n, 0);
    for (int r : roots)
        is_root[size_t(r)] = 1;
    for (int i : h.order) {
        const int p = h.parent[size_t(i)];
        if (!is_root[size_t(i)] && p >= 0) owner[size_t(i)] = owner[size_t(p)];
    }
    NodePartition out;
    out.parts.resize(roots.size());
    for (int i : h.order)
        if (owner[size_t(i)] >= 0) out.parts[size_t(owner[size_t(i)])].push_back(i);
    for (size_t i = 0; i < n; ++i)
        if (owner[i] < 0) out.rest.push_back(int(i));
    return out;
}

int NodeScope::slot_of(int node) const {
    auto it = std::lower_bound(index.begin(), index.end(), std::pair<int, int>{node, -1});
    return it != index.end() && it->first == node ? it->second : -1;
}

NodeScope make_scope(const Model& model, std::vector<int> nodes) {
    NodeScope s;
    s.nodes = std::move(nodes);
    s.index.reserve(s.nodes.size());
    for (size_t i = 0; i < s.nodes.size(); ++i) {
        PENUMBRA_CHECK(s.nodes[i] >= 0 && size_t(s.nodes[i]) < model.nodes.size(),
                       "scope node out of range");
        s.index.emplace_back(s.nodes[i], int(i));
    }
    std::sort(s.index.begin(), s.index.end());
    for (size_t i = 1; i < s.index.size(); ++i)
        PENUMBRA_CHECK(s.index[i].first != s.index[i - 1].first, "scope lists a node twice");
    return s;
}

NodeScope whole_model_scope(const Model& model) {
    std::vector<int> all(model.nodes.size());
    for (size_t i = 0; i < all.size(); ++i)
        all[i] = int(i);
    return make_scope(model, std::move(all));
}

ClipBinding bind_clip(const Model& model, int animation, const NodeScope& scope) {
    PENUMBRA_CHECK(animation >= 0 && size_t(animation) < model.animations.size(),
                   "animation index out of range");
    ClipBinding b;
    b.animation = animation;
    const assets::Animation& anim = model.animations[size_t(animation)];
    for (size_t c = 0; c < anim.channels.size(); ++c) {
        const assets::AnimationChannel& ch = anim.channels[c];
        PENUMBRA_CHECK(ch.sampler >= 0 && size_t(ch.sampler) < anim.samplers.size(),
                       "animation channel names a sampler out of range");
        const int slot = scope.slot_of(ch.node);
        if (slot < 0) continue;
        b.channels.push_back(int(c));
        b.slots.push_back(slot);
    }
    return b;
}

Pose rest_pose(const Model& model, const NodeScope& scope) {
    Pose pose;
    pose.local.reserve(scope.size());
    pose.weights.resize(scope.size());
    for (size_t i = 0; i < scope.size(); ++i) {
        pose.local.push_back(model.nodes[size_t(scope.nodes[i])].local);
        rest_node_weights(model, scope.nodes[i], pose.weights[i]);
    }
    return pose;
}

void sample_clip(const Model& model, const ClipBinding& b, const NodeScope& scope, float time,
                 Pose& pose, const SampleOptions& options) {
    PENUMBRA_CHECK(b.animation >= 0 && size_t(b.animation) < model.animations.size(),
                   "binding names an animation out of range");
    PENUMBRA_CHECK(pose.local.size() == scope.size() && pose.weights.size() == scope.size(),
                   "pose does not have the scope's shape (make it with rest_pose(model, scope))");
    PENUMBRA_CHECK(b.channels.size() == b.slots.size(), "binding channels and slots differ");
    for (size_t i = 0; i < scope.size(); ++i)
        reset_slot(model.nodes[size_t(scope.nodes[i])], pose.local[i], pose.weights[i]);
    const assets::Animation& anim = model.animations[size_t(b.animation)];
    for (size_t k = 0; k < b.channels.size(); ++k) {
        PENUMBRA_CHECK(b.channels[k] >= 0 && size_t(b.channels[k]) < anim.channels.size() &&
                           b.slots[k] >= 0 && size_t(b.slots[k]) < scope.size(),
                       "binding does not match the animation or the scope");
        const assets::AnimationChannel& ch = anim.channels[size_t(b.channels[k])];
        const assets::AnimationSampler& s = anim.samplers[size_t(ch.sampler)];
        assets::Transform& t = pose.local[size_t(b.slots[k])];
        apply_channel(ch, s, time, options, t, pose.weights[size_t(b.slots[k])]);
    }
}

} // namespace penumbra::animation
