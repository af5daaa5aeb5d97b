// Reusable debug panels over plain data: frame times (fps, a graph), per-pass CPU and GPU
// timings, shader compile errors, and the shadow switches. They take plain structs, not the
// modules' classes, so any runner can feed them (the sample game maps them onto ShadowSystem,
// Renderer and ShadowDebugView). Call between DebugUi::begin_frame() and end_frame().
#pragma once

#include "penumbra/gpu/pass_timer.hpp"

#include <array>
#include <span>
#include <string>
#include <vector>

namespace penumbra::debug_ui {

// A ring of the last N frame times in milliseconds.
class FrameHistory {
public:
    static constexpr size_t kSize = 240;
    void push(double ms);
    size_t size() const { return count_; }
    // Oldest first, for graphs.
    std::vector<float> ordered() const;
    double mean_ms() const;
    double max_ms() const;
    double last_ms() const { return count_ ? ring_[(head_ + kSize - 1) % kSize] : 0.0; }

private:
    std::array<float, kSize> ring_{};
    size_t head_ = 0, count_ = 0;
};

struct CpuTime {
    std::string name;
    double ms = 0.0;
};

// fps, a frame-time graph (ms, oldest left), mean and worst of the window.
void frame_stats_panel(const FrameHistory& frames);
// A table of CPU stages and GPU passes (with how each GPU figure was measured).
void pass_times_panel(std::span<const CpuTime> cpu, std::span<const gpu::PassTime> gpu);
// Compile/link errors of the shaders that failed to hot reload (the old program keeps running).
// Shows nothing when `errors` is empty. Returns true when the user asked to reload all.
bool shader_errors_panel(std::span<const std::string> errors, bool watching);

enum class LiModeChoice : int { PerLight = 0, Mix = 1 };

// The switches DESIGN asks for; a panel edits them, the caller applies them.
struct ShadowControls {
    // The shadow method by name (penumbra/shadow/method.hpp parses it), one of `methods`.
    std::string method = "wedges";
    std::vector<std::string> methods = {"wedges", "exact", "hard", "none"};
    LiModeChoice li_mode = LiModeChoice::PerLight;
    bool falloff = true; // s' = 3s^2 - 2s^3 [§4.2]; on: the game's default (its README says why)
    bool wedge_wireframe = false; // ShadowDebugView
    bool silhouettes = false;
    bool li_buffer = false; // the LI buffer as the image (Renderer DebugView::LiBuffer)
    // The LI pass's fill switches: WedgePassOptions split_hard / gate (wedges only) and
    // RendererOptions::half_res_visibility (every method).
    bool li_split = false, li_gate = false, li_half = false;
    bool li_depth_copy = false; // WedgePassOptions::depth_fetch off
    // exact's list pass: the far hulls' faces (shadow::HullFaces: 0 adaptive, 1 front, 2 back)
    // and the hulls cut to their dihedral pieces (BuildSettings::exact_dihedral_pieces).
    int exact_faces = 0;
    bool exact_pieces = false;
    float radius_scale = 1.0f; // multiplies every light's radius
    int light_count = 3;
    int max_lights = 4;
    int min_lights = 1;
    bool light_count_slider = true; // off: the runner edits its lights itself (the viewer)
};
// Returns true when something changed.
bool shadow_controls_panel(ShadowControls& c);

} // namespace penumbra::debug_ui
