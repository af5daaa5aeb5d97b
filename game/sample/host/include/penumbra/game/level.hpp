// The game's level data (game_level.json, written by penumbra-gen-level beside
// game_level.gltf): start, goal, walkable bounds, the orbs' paths, the props' footprints and the
// terrain heightfield the player walks on. Loading validates everything and names the file and
// the field in its errors; a level never makes the game crash.
#pragma once

#include "penumbra/core/error.hpp"
#include "penumbra/game/logic.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace penumbra::game {

// A regular grid of heights over the xz rectangle centred at the origin.
struct Heightfield {
    int cells_x = 0, cells_z = 0;
    float size_x = 0.0f, size_z = 0.0f;
    std::vector<float> heights; // (cells_x + 1) * (cells_z + 1), row-major in z

    // Height under (x, z), bilinear; clamped to the grid's edge outside it; 0 when empty.
    float at(float x, float z) const;
};

struct LevelData {
    GameLevel level{}; // logic-ready (lights positioned at t = 0 by update_lights)
    std::vector<std::string> light_names;
    Heightfield terrain;
};

Result<LevelData> load_level(const std::filesystem::path& json_file);
// The same from text (tests); `name` is used in messages.
Result<LevelData> parse_level(std::string_view text, const std::string& name);

} // namespace penumbra::game
