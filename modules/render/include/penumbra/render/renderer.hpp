// The forward renderer: depth pre-pass, an optional visibility (LI) pass plugged in by the
// shadow module, shading (diffuse + specular × LI, then ambient), sRGB output. One code path for
// windows and headless runs: everything renders into an offscreen target, which present()
// blits to the window or read_color() reads back.
#pragma once

#include "penumbra/core/image.hpp"
#include "penumbra/core/limits.hpp"
#include "penumbra/ecs/registry.hpp"
#include "penumbra/gpu/framebuffer.hpp"
#include "penumbra/gpu/pass_timer.hpp"
#include "penumbra/gpu/shader_library.hpp"
#include "penumbra/render/render_pass.hpp"

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

namespace penumbra::render {

class SkyPass;
class LightSpheresPass;
class HalfVisibility;

// The backdrop where nothing was drawn: a vertical gradient (and stars) instead of the flat
// clear colour. Linear colours.
struct Sky {
    glm::vec3 zenith{0.0f}, horizon{0.0f}, nadir{0.0f}; // nadir: below the horizon
    float stars = 0.0f;                                 // fraction of sky cells with a star
};

// Every frame light drawn as an emissive sphere of its radius (the frame's, scaled) with a
// halo, so a player sees what lights them and how wide its penumbrae are. Drawn after shading,
// never part of the scene's geometry: no shadow method sees it (a light inside a closed caster
// would darken the world).
struct LightSpheres {
    bool enabled = false;
    float min_radius = 0.0f;     // drawn at least this big (a point light's marker)
    float glow_size = 2.5f;      // halo radius, in sphere radii (1: no halo)
    float glow_strength = 0.35f; // halo brightness at the sphere's edge
    int highlight = -1;          // index into the frame's lights drawn with a white halo
};

struct RendererOptions {
    int width = 1280, height = 720;
    std::vector<std::filesystem::path> shader_dirs; // content/shaders
    glm::vec3 ambient{0.03f};
    glm::vec3 clear_color{0.02f, 0.025f, 0.03f}; // linear
    gpu::TimingMode timing = gpu::TimingMode::TimerQuery;
    bool hot_reload = true;
    bool depth_prepass = true; // switch: shading with depth EQUAL against the pre-pass
    // glTF doubleSided: false culls back faces and lights the front only; off, every mesh is
    // drawn and lit two-sided.
    bool cull_single_sided = true;
    std::optional<Sky> sky; // none: the flat clear_color
    // Switch: the visibility pass at half resolution against a half-size depth (the nearest of
    // each 2x2), its LI upsampled by nearest depth. A quarter of the pass's fill, at the price
    // of the LI's detail below two pixels (README "Half-resolution visibility").
    bool half_res_visibility = false;
    LightSpheres light_spheres;
};

enum class DebugView : int { None = 0, LiBuffer = 1 };

struct RenderStats {
    size_t triangles = 0;
    UploadStats upload;
    double upload_ms = 0.0, submit_ms = 0.0; // CPU
};

class Renderer {
public:
    static Result<std::unique_ptr<Renderer>> create(const RendererOptions& options);
    ~Renderer();

    void resize(int width, int height);
    // Draws the registry's WorldGeometry lit by `lights` (the frame's list, scene::frame_lights)
    // from `camera`, at the camera's size (the targets follow it).
    void render(ecs::Registry& reg, const scene::CameraView& camera,
                std::span<const scene::FrameLight> lights);
    // The same with the registry's lights as they are (radius scale 1).
    void render(ecs::Registry& reg, const scene::CameraView& camera);
    // Blits the frame to the window's default framebuffer (windowed contexts).
    void present(int window_width, int window_height);

    void set_visibility_pass(VisibilityPass* pass) { visibility_ = pass; }
    VisibilityPass* visibility_pass() const { return visibility_; }
    // Overlays run in the order added, after shading (nullptr entries are skipped).
    void add_overlay(OverlayPass* pass) { overlays_.push_back(pass); }
    void remove_overlay(OverlayPass* pass) { std::erase(overlays_, pass); }
    void set_debug_view(DebugView v) { debug_view_ = v; }
    DebugView debug_view() const { return debug_view_; }
    RendererOptions& options() { return options_; }

    Image8 read_color() const;             // sRGB RGBA8, top row first
    std::vector<float> read_depth() const; // reversed-Z depth, top row first
    // LI layer as values in [0,255] (clamped), top row first.
    std::vector<float> read_li(int layer) const;

    gpu::ShaderLibrary& shaders() { return *shaders_; }
    gpu::PassTimer& timer() { return timer_; }
    GpuScene& gpu_scene() { return scene_; }
    const RenderStats& stats() const { return stats_; }
    const std::vector<scene::FrameLight>& lights() const { return lights_; }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    Renderer() = default;
    Status init(const RendererOptions& options);
    void create_targets();
    void draw_meshes(const gpu::Program& program, bool with_materials);
    // The shading program with the light count and visibility mode compiled in (forward.frag);
    // the generic one (both read from the frame uniforms) when a variant does not compile.
    const gpu::Program& forward_program(int lights, VisibilityMode vis);
    bool ensure_half(); // the half-resolution targets' programs; false (logged once) if broken

    RendererOptions options_;
    std::unique_ptr<gpu::ShaderLibrary> shaders_;
    std::unique_ptr<SkyPass> sky_;
    std::unique_ptr<LightSpheresPass> light_spheres_;
    std::unique_ptr<HalfVisibility> half_; // created when half_res_visibility is first on
    bool half_failed_ = false;
    gpu::ProgramHandle depth_program_, forward_program_;
    // [lights][visibility mode]: loaded on first use; failed_ marks variants that did not compile.
    std::array<std::array<gpu::ProgramHandle, 3>, limits::kMaxLights + 1> forward_variants_;
    std::array<std::array<bool, 3>, limits::kMaxLights + 1> forward_failed_{};
    gpu::PassTimer timer_;
    GpuScene scene_;
    gpu::Buffer frame_ubo_;
    gpu::Texture color_, depth_, li_;
    gpu::Framebuffer frame_fbo_;
    std::vector<gpu::Framebuffer> li_fbos_;
    gpu::Texture white_;
    std::vector<scene::FrameLight> lights_;
    VisibilityPass* visibility_ = nullptr;
    std::vector<OverlayPass*> overlays_;
    DebugView debug_view_ = DebugView::None;
    RenderStats stats_;
    int width_ = 0, height_ = 0;
};

} // namespace penumbra::render
