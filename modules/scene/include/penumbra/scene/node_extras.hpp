// Per-node animation hints from a glTF file's node extras: {"clip": "walk", "phase": 0.25} on the
// node that roots a character. The importer keeps every node's extras (assets::Node::extras);
// this reads the hints out of them, and instantiate() puts them on the instance's node entities
// as scene::AnimationHint components (InstantiateOptions::animation_hints).
#pragma once

#include "penumbra/assets/model.hpp"
#include "penumbra/ecs/registry.hpp"

#include <span>
#include <string>
#include <vector>

namespace penumbra::scene {

struct NodeClipHint {
    int node = -1;      // glTF node index
    std::string clip;   // animation name
    float phase = 0.0f; // in [0, 1): start at phase x clip duration
};

// The hints in the model's node extras, in node order. A node whose extras are not an object or
// hold no "clip" has no hint; a "clip" that is not a string is skipped, and a "phase" that is not
// a finite number becomes 0, each with a warning naming the model's file (Model::source) and the
// node; a phase outside [0, 1) wraps. Warnings are logged (channel "scene") and, when `warnings`
// is given, appended there. Never fails: bad extras only lose their hint.
std::vector<NodeClipHint> clip_hints(const assets::Model& model,
                                     std::vector<std::string>* warnings = nullptr);

// Puts an AnimationHint on the node entity of each hint of the SceneInstance on `instance`
// (replacing one already there). A hint naming a node the instance lacks (outside the default
// scene) is skipped with a warning naming `what`.
void attach_clip_hints(ecs::Registry& reg, ecs::Entity instance,
                       std::span<const NodeClipHint> hints, const std::string& what);

} // namespace penumbra::scene
