// Command-line options of penumbra-flythrough (CLI11). The --scene/--camera/--size/--frames/
// --dump-li interface is relied on by tools outside the project: keep it stable.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace penumbra::flythrough {

struct Options {
    std::filesystem::path scene; // glTF file
    std::string camera = "main"; // camera node name; framed from bounds when absent
    int width = 512, height = 512;
    int frames = 1;
    int warmup = 0;
    int repeats = 1;
    double dt = 1.0 / 60.0;            // fixed simulation step per frame
    std::string method = "wedges";     // wedges | hard | hh:N | pcss | none
    std::string li_mode = "mix";       // mix | per-light
    std::optional<int> light_count;    // use the first N lights (or add defaults up to N)
    std::optional<float> light_radius; // override every light's sphere radius
    std::filesystem::path dump_li;     // write light<k>.png, mix.png, mask.png after the run
    std::filesystem::path out;         // frames.csv, summary.json, report.html, images
    std::filesystem::path screenshot;  // PNG of the last frame
    std::filesystem::path content_dir; // where shaders/ live
    bool window = false;
    bool profile_finish = true; // glFinish-bracketed pass timing (llvmpipe)
    bool falloff = false;       // s' = 3s^2 - 2s^3
    bool quiet = false;
    bool verbose = false;
    bool debug_wedges = false; // wedge hull wireframes and silhouettes over the image
    bool debug_li = false;     // show the LI buffer instead of the shaded image
};

} // namespace penumbra::flythrough
