// One process-wide benchmark session: one App (one GL context) and one Renderer, reused by
// every run so methods and sweep points measured in one process compare as ratios. A run loads
// its scene into the cleared registry, configures the method (methods.hpp), renders warm-up and
// measured frames along an optional camera path at a fixed simulation step, and records per-frame
// CPU stage times, GPU pass times (labelled with their source) and counts.
#pragma once

#include "methods.hpp"
#include "system_info.hpp"

#include "penumbra/app/app.hpp"
#include "penumbra/render/renderer.hpp"
#include "penumbra/scene/camera_path.hpp"
#include "penumbra/shadow/exact_pass.hpp"
#include "penumbra/shadow/hull_faces.hpp"
#include "penumbra/shadow/wedge_pass.hpp"

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace penumbra::flythrough {

struct RunSpec {
    std::string label;               // e.g. "fig12_spheres_logo" or "triangles=10000"
    std::filesystem::path scene;     // glTF file; empty with procedural_triangles > 0
    size_t procedural_triangles = 0; // > 0: the generated sphere-caster scene
    std::string camera = "main";
    std::optional<scene::CameraPath> path; // world or bounds space; none: the scene camera
    Method method;
    int width = 512, height = 512;
    int frames = 60, warmup = 5, repeats = 1;
    std::optional<double> dt; // default: the path spread over the frames, else 1/60 s
    std::optional<int> light_count;
    std::optional<float> light_radius;
    bool li_per_light = false; // LI mode: per-light layers instead of the 255/n mix
    bool falloff = false;
    shadow::WedgePassOptions wedge_pass; // the LI pass's fill switches
    bool exact_clip_quads = true;        // MethodOptions::exact_clip_quads
    bool exact_dihedral_pieces = false;  // MethodOptions::exact_dihedral_pieces
    shadow::HullFaces exact_faces = shadow::HullFaces::Adaptive; // ExactPassOptions::far_faces
    shadow::ExactStages exact_stages = shadow::ExactStages::All; // ExactPassOptions::stages
    bool li_half = false; // RendererOptions::half_res_visibility
    bool debug_wedges = false, debug_li = false;
    bool thumbnails = true;
    int thumbnail_width = 192;
    std::filesystem::path dump_li;    // --dump-li DIR (after the last frame)
    std::filesystem::path screenshot; // PNG of the last frame
};

struct FrameRecord {
    int repeat = 0, index = 0;            // measured frame index within its repeat
    double time = 0.0;                    // path time, seconds
    double frame_ms = 0.0;                // wall: animation + frame callback through glFinish
    std::map<std::string, double> cpu_ms; // animation, skinning, silhouettes, wedges, upload,
                                          // submit, shadow_wall
    std::vector<std::pair<std::string, double>> gpu_ms; // pass name → ms, in issue order
    uint64_t triangles = 0, silhouette_edges = 0, wedges = 0;
    uint64_t list_nodes = 0; // exact: the largest light's list entries (the frame before)
};

struct Thumbnail {
    double time = 0.0;
    std::string label;
    int width = 0, height = 0;
    std::vector<uint8_t> png; // encoded PNG
};

struct RunResult {
    std::string label, scene, method;
    int width = 0, height = 0, lights = 0, warmup = 0, repeats = 1;
    float light_radius = 0.0f; // first enabled light's
    double dt = 0.0;
    std::string path;       // path file or "" (scene camera)
    std::string gpu_source; // "glFinish-wall" or "timer-query"
    std::vector<FrameRecord> frames;
    std::vector<Thumbnail> thumbnails;
};

struct SessionOptions {
    bool window = false;
    int width = 512, height = 512; // initial context/renderer size
    std::filesystem::path content_dir;
    bool profile_finish = true; // glFinish-bracketed GPU pass timing (llvmpipe)
    bool progress = true;       // progress bar (only when stdout is a terminal)
};

class Session {
public:
    static Result<std::unique_ptr<Session>> create(const SessionOptions& options);
    ~Session();

    Result<RunResult> run(const RunSpec& spec);
    const SystemInfo& system_info() const { return info_; }
    app::App& app() { return *app_; }

private:
    Session() = default;
    SessionOptions options_;
    std::unique_ptr<app::App> app_;
    std::unique_ptr<render::Renderer> renderer_;
    SystemInfo info_;
    double anim_dt_ = 0.0; // what the fixed-step animate system advances this frame
    double anim_ms_ = 0.0; // its last duration
};

// Ends every run at its next frame, which still writes its outputs (a window closed early, or
// SIGTERM / SIGINT through main's handler). Safe from a signal handler.
void request_stop();

// Encodes an RGBA8 image as PNG in memory (stb_image_write); box-filters it down to
// `width` pixels wide first when it is wider.
std::vector<uint8_t> encode_thumbnail(const Image8& rgba, int width, int& out_w, int& out_h);

} // namespace penumbra::flythrough
