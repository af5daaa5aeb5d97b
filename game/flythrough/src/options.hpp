// Command-line options of penumbra-flythrough (CLI11, cli.cpp). The --scene/--camera/--size/
// --frames/--dump-li interface is relied on by tools outside the project: keep it stable.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace penumbra::flythrough {

struct Options {
    std::filesystem::path scene; // glTF file
    std::string camera = "main"; // camera node name; framed from bounds when absent
    std::filesystem::path path;  // camera path file (content/paths/*.path); none: scene camera
    int width = 512, height = 512;
    int frames = 1;
    int warmup = 0;
    int repeats = 1;
    bool frames_given = false, warmup_given = false; // sweeps/suite pick their own defaults
    std::optional<double> dt;      // fixed simulation step; default: path over the frames
    std::string method = "wedges"; // wedges | hard | hh:N | pcss | none
    std::string methods = "wedges,exact,hard,hh:128,pcss,none"; // sweeps and suite
    std::string li_mode = "mix";                                // mix | per-light
    std::optional<int> light_count;      // use the first N lights (or add defaults up to N)
    std::optional<float> light_radius;   // override every light's sphere radius
    std::filesystem::path dump_li;       // write light<k>.png, mix.png, mask.png after the run
    std::filesystem::path out;           // frames.csv, summary.json, report.html
    std::filesystem::path screenshot;    // PNG of the last frame
    std::filesystem::path content_dir;   // where shaders/ and paths/ live
    std::filesystem::path generated_dir; // generated scenes (<build>/content), for the suite
    std::string sweep;                   // triangles | lights | resolution | radius
    std::vector<double> sweep_values;    // default per parameter
    int ref_frames = 1; // sweeps/suite: measured frames (and at most 1 warm-up) for hh:N
    bool suite = false;
    bool quick = false; // suite/sweeps: fewer frames (tests, smoke runs)
    bool window = false;
    bool profile_finish = true; // glFinish-bracketed pass timing (llvmpipe); false: timer queries
    bool progress = true;
    bool falloff = false;                   // s' = 3s^2 - 2s^3
    bool li_split = false, li_gate = false; // the LI pass's fill switches (WedgePassOptions)
    bool li_depth_copy = false;             // off: fragments fetch the depth (DepthCopy)
    bool exact_whole_quads = false;         // exact: quads not cut to the receivers' box
    bool exact_dihedral_pieces = false;     // exact: hulls cut to their dihedral pieces
    std::string exact_faces = "adaptive";   // exact: far hulls' faces (shadow::HullFaces)
    bool li_half = false;                   // RendererOptions::half_res_visibility
    bool quiet = false;
    bool verbose = false;
    bool debug_wedges = false; // wedge hull wireframes and silhouettes over the image
    bool debug_li = false;     // show the LI buffer instead of the shaded image
};

} // namespace penumbra::flythrough
