// The sample game's level, built in memory: a glTF document (terrain heightfield, props, the
// moving orbs at their t = 0 positions, a camera "main" over the start) and a JSON sidecar with
// the gameplay data glTF has no place for: start and goal, each orb's path, the terrain heights
// (the game walks on them) and the props' footprints (the game collides with them).
#pragma once

#include "penumbra/meshgen/gltf_writer.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>

namespace penumbra::level {

struct LevelOptions {
    uint32_t seed = 7;
    int cell_size = 2; // terrain cell size in metres
};

struct Level {
    meshgen::gltf::Writer gltf{"Penumbra penumbra-gen-level"};
    nlohmann::json data; // the sidecar (game_level.json)
};

Level build_level(const LevelOptions& options = {});

} // namespace penumbra::level
