// Part of a model driven by one clip: a set of nodes (one character's subtree, or everything but
// the characters), the channels of an animation that target them, and compact poses over just
// those nodes. Several animators can then play different clips on disjoint parts of one model
// (a crowd written as one file) without any of them sampling, resetting or writing the others'
// nodes. Bound once per (animator, clip); sampling allocates nothing afterwards.
#pragma once

#include <penumbra/animation/pose.hpp>
#include <penumbra/animation/sampler.hpp>
#include <penumbra/assets/model.hpp>

#include <span>
#include <utility>
#include <vector>

namespace penumbra::animation {

// Node indices of the subtree under `root` (root included), parents before children. The model
// must be valid (the importer guarantees it); `root` out of range is a contract violation.
std::vector<int> subtree_nodes(const assets::Model& model, int root);

// The model's nodes split among subtree roots: each node goes to the nearest of `roots` among
// itself and its ancestors, so a root inside another root's subtree takes its own subtree away
// from the outer one and no node is driven twice. Nodes under no root go to `rest`.
struct NodePartition {
    std::vector<std::vector<int>> parts; // parts[i]: the nodes of roots[i], parents first
    std::vector<int> rest;               // in index order
};

// `roots` in range and distinct (contract).
NodePartition partition_nodes(const assets::Model& model, std::span<const int> roots);

// The nodes one animator drives. Slot i of a scoped Pose holds node `nodes[i]`.
struct NodeScope {
    std::vector<int> nodes;                 // slot -> model node
    std::vector<std::pair<int, int>> index; // (node, slot), sorted by node, for slot_of()

    size_t size() const { return nodes.size(); }
    int slot_of(int node) const; // -1 when the node is outside the scope
};

// A scope over `nodes` (each in range, no duplicates: contract).
NodeScope make_scope(const assets::Model& model, std::vector<int> nodes);
// The whole model: slot i is node i, so scoped poses equal rest_pose(model)'s layout.
NodeScope whole_model_scope(const assets::Model& model);

// The channels of one animation that target nodes in a scope, with each target's slot.
struct ClipBinding {
    int animation = -1;
    std::vector<int> channels; // indices into Animation::channels, file order
    std::vector<int> slots;    // per bound channel: the slot of its target node
};

ClipBinding bind_clip(const assets::Model& model, int animation, const NodeScope& scope);

// The rest pose of the scope's nodes (slot order), with glTF's zero default morph weights.
Pose rest_pose(const assets::Model& model, const NodeScope& scope);

// Overwrites the scoped `pose` (from rest_pose(model, scope)) with the rest pose of the scope's
// nodes and then with the bound channels at `time`. Equal, slot by slot, to sample_clip() of
// the whole model restricted to the scope when no channel outside the binding targets it.
void sample_clip(const assets::Model& model, const ClipBinding& binding, const NodeScope& scope,
                 float time, Pose& pose, const SampleOptions& options = {});

} // namespace penumbra::animation
