// Per-node animation hints from a glTF file's node extras: {"clip": "walk", "phase": 0.25} on the
// node that roots a character. The importer (runtime/assets) keeps no extras besides the light
// radius, so this reads the file's JSON once more (the JSON only: buffers are never decoded) and
// maps the hints onto the instance's node entities as scene::AnimationHint components.
#pragma once

#include "penumbra/core/error.hpp"
#include "penumbra/ecs/registry.hpp"

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace penumbra::scene {

struct NodeClipHint {
    int node = -1;      // glTF node index
    std::string clip;   // animation name
    float phase = 0.0f; // in [0, 1): start at phase x clip duration
};

// The hints in a glTF JSON document. A node whose extras hold no "clip" has no hint; a "clip"
// that is not a string, or a "phase" that is not a finite number, is skipped or replaced by 0
// with a warning naming `what` and the node; a phase outside [0, 1) wraps. Not JSON, or no
// object at the top: a ParseError naming `what`.
Result<std::vector<NodeClipHint>> parse_clip_hints(std::string_view json, const std::string& what,
                                                   std::vector<std::string>* warnings = nullptr);

// The same for a .gltf or .glb file (chosen by the first bytes, like the importer).
Result<std::vector<NodeClipHint>> read_clip_hints(const std::filesystem::path& file,
                                                  std::vector<std::string>* warnings = nullptr);

// Puts an AnimationHint on the node entity of each hint of the SceneInstance on `instance`
// (replacing one already there). A hint naming a node the instance lacks is skipped with a
// warning: the file and the model disagree.
void attach_clip_hints(ecs::Registry& reg, ecs::Entity instance,
                       std::span<const NodeClipHint> hints, const std::string& what);

} // namespace penumbra::scene
