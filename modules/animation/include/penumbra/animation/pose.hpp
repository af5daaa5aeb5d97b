// Poses: the local TRS (and morph weights) of every node of a Model at one instant, sampled
// from a clip over the rest pose; and the world matrices of a pose through the node hierarchy.
//
// A Pose is allocated once per model instance (rest_pose) and then overwritten every frame:
// sampling and world matrices allocate nothing once the pose has its shape.
#pragma once

#include <penumbra/animation/clip.hpp>
#include <penumbra/animation/sampler.hpp>
#include <penumbra/assets/model.hpp>

#include <glm/glm.hpp>

#include <span>
#include <vector>

namespace penumbra::animation {

struct Pose {
    std::vector<assets::Transform> local;    // one per node
    std::vector<std::vector<float>> weights; // morph weights per node (empty: no morph targets)
};

// The model's rest pose: every node's own TRS and default morph weights (a node whose mesh has
// targets but no default weights gets zeros, as glTF says).
Pose rest_pose(const assets::Model& model);

// One node's rest state, shared by whole-model and scoped poses (scope.hpp): its default morph
// weights (zeros for every target when it gives none), and a pose slot reset to them and to its
// own TRS without allocating (weights of the shape rest_node_weights made).
void rest_node_weights(const assets::Model& model, int node, std::vector<float>& out);
void reset_slot(const assets::Node& node, assets::Transform& local, std::span<float> weights);

// Overwrites `pose` (which has the model's shape, from rest_pose) with the rest pose and then
// with every channel of the animation at `time`. Nodes without channels keep their rest TRS.
void sample_clip(const assets::Model& model, int animation, float time, Pose& pose,
                 const SampleOptions& options = {});
void sample_clip(const assets::Model& model, const ClipState& clip, Pose& pose,
                 const SampleOptions& options = {});

// T * R * S of one node (same as assets::Transform::matrix(), without the link dependency).
glm::mat4 local_matrix(const assets::Transform& t);

// Nodes in parents-before-children order, built once per model so that world matrices are one
// forward pass. Nodes need not be stored in that order in the file.
struct Hierarchy {
    std::vector<int> parent; // per node, -1 for roots
    std::vector<int> order;  // every node once, each after its parent
};

// The model must be valid (parents in range, no cycles): the importer guarantees it.
Hierarchy build_hierarchy(const assets::Model& model);

// world[i] = world[parent] * local_matrix(pose.local[i]); out.size() >= node count.
void world_matrices(const Hierarchy& hierarchy, const Pose& pose, std::span<glm::mat4> out);

} // namespace penumbra::animation
