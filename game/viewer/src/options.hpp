// Command-line options of penumbra-view (CLI11 in main.cpp).
#pragma once

#include <filesystem>
#include <string>

namespace penumbra::viewer {

enum class GroundMode { Auto, On, Off }; // auto: only when the file has no ground of its own

struct ViewerOptions {
    std::filesystem::path file; // .gltf or .glb; empty: open one later (drop or File > Open)
    bool headless = false;
    std::filesystem::path screenshot; // the last frame as PNG at exit
    std::filesystem::path state_out;  // camera, lights and message as JSON at exit
    int frames = 0;                   // stop after N frames (0: until closed; headless: 3)
    int width = 1280, height = 720;
    std::string method = "wedges"; // any name penumbra/shadow/method.hpp parses
    bool per_light = true;         // LI per light, else the paper's 255/n mix
    bool falloff = false;          // s' = 3s^2 - 2s^3
    GroundMode ground = GroundMode::Auto;
    std::filesystem::path shader_dir; // content/shaders
    bool vsync = true;
};

} // namespace penumbra::viewer
