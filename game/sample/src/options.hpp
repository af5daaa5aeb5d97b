// Command-line options of penumbra-game (CLI11).
#pragma once

#include <filesystem>
#include <string>

namespace penumbra::game {

struct Options {
    int width = 1280, height = 720;
    bool headless = false; // EGL, no window; with --replay: a deterministic re-run
    bool fullscreen = false;
    bool vsync = true;
    std::filesystem::path record;     // write every step's input here at exit
    std::filesystem::path replay;     // play these inputs instead of the devices
    std::filesystem::path state_out;  // final GameState as JSON at exit
    std::filesystem::path screenshot; // last frame as PNG at exit
    std::filesystem::path screenshot_dir = "screenshots"; // F12 writes here
    std::filesystem::path content_dir;  // generated content: game_level.*, humanoid.gltf
    std::filesystem::path shader_dir;   // content/shaders
    std::filesystem::path logic_module; // hot-reloaded game logic; empty: built-in logic only
    int frames = 0;            // stop after this many frames (0: no limit; headless default 600)
    int extra_frames = 0;      // frames to run after a replay ended
    double dt = 1.0 / 60.0;    // fixed simulation step
    float render_scale = 0.0f; // offscreen resolution / window; 0: auto (0.5 on llvmpipe)
    int lights = 3;
    std::string method = "wedges"; // wedges | hard | none
    bool terrain_casts = false;    // the terrain's own wedges (costly on llvmpipe)
    bool li_half = false;          // shadows at half resolution (RendererOptions)
    bool debug = false;            // start with the debug overlay open
    bool quiet = false;
};

} // namespace penumbra::game
