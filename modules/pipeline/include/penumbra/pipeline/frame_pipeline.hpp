// One frame, in one place: what the game, the viewer, the flythrough, the comparison tool, the
// soak run and the GPU test fixtures all call, so what is measured is what ships (DESIGN "One
// frame, as data"). A frame is: shader hot reload (when the renderer watches its files) ->
// world transforms -> the caller's hook (path-driven lights) -> skinning -> the frame's light
// list (every shadow setting applied: the radius scale) -> the camera ->
// the CPU shadow update (methods that read it) -> the renderer's passes. Simulation (logic,
// animation clips) runs before, in the App's fixed steps; presenting and UI after.
//
// It also owns the knobs that belong to the whole frame: the shadow method (its pass and the
// shadow system's build switches, through configure_shadow_method), the LI settings, the light
// radius scale and the shadow debug overlay.
#pragma once

#include "penumbra/animation/animation_system.hpp"
#include "penumbra/pipeline/method_setup.hpp"
#include "penumbra/render/renderer.hpp"
#include "penumbra/scene/camera.hpp"
#include "penumbra/scene/lights.hpp"
#include "penumbra/shadow/debug_view.hpp"
#include "penumbra/shadow/shadow_system.hpp"

#include <functional>
#include <memory>
#include <vector>

namespace penumbra::pipeline {

// CPU wall time of each stage of the last frame (the GPU passes are the renderer's timer's).
struct FrameTimes {
    double reload_ms = 0.0, transforms_ms = 0.0, skinning_ms = 0.0, shadows_ms = 0.0,
           render_ms = 0.0;
};

class FramePipeline {
public:
    using CameraFn = std::function<scene::CameraView()>;
    using WorldHook = std::function<void(ecs::Registry&)>;

    // The renderer outlives the pipeline. Starts with no shadow method (set_method).
    explicit FramePipeline(render::Renderer& renderer);
    ~FramePipeline();
    FramePipeline(const FramePipeline&) = delete;
    FramePipeline& operator=(const FramePipeline&) = delete;

    // Makes `method` the frame's: its pass in the renderer and the shadow system's build
    // switches. Call again after changing li().mode (hh and pcss take it when configured).
    Status set_method(const shadow::ShadowMethod& method, const MethodOptions& options = {});
    // The configured method (none before the first set_method).
    shadow::ShadowMethod method() const {
        return setup_ ? setup_->method() : shadow::ShadowMethod{.kind = shadow::MethodKind::None};
    }
    // Whether this frame's method reads the shadow system (wedges, hard).
    bool shadow_update() const { return setup_ && setup_->needs_shadow_update(); }
    double method_upload_ms() const { return setup_ ? setup_->upload_ms() : 0.0; }
    uint32_t method_list_nodes() const { return setup_ ? setup_->list_nodes() : 0; }

    // Multiplies every light's radius, for every method and the shading.
    void set_radius_scale(float scale) { radius_scale_ = scale; }
    float radius_scale() const { return radius_scale_; }
    // The shadow debug overlay (wedge hulls, silhouettes): drawn when either is on.
    void set_debug_overlay(bool wedges, bool silhouettes);

    shadow::ShadowSystem& shadows() { return shadows_; }
    const shadow::ShadowSystem& shadows() const { return shadows_; }
    shadow::LiSettings& li() { return shadows_.li(); }
    animation::SkinningSystem& skinning() { return skinning_; }
    render::Renderer& renderer() { return renderer_; }

    // One frame (see the header comment). `camera` is asked after the transforms; the renderer
    // takes the view's size.
    void run(ecs::Registry& reg, JobSystem& jobs, const CameraFn& camera,
             const WorldHook& after_transforms = {});
    // One frame from a fixed view.
    void run(ecs::Registry& reg, JobSystem& jobs, const scene::CameraView& view);

    const std::vector<scene::FrameLight>& lights() const { return lights_; }
    const scene::CameraView& view() const { return view_; }
    const FrameTimes& times() const { return times_; }

private:
    render::Renderer& renderer_;
    shadow::ShadowSystem shadows_;
    animation::SkinningSystem skinning_;
    shadow::ShadowDebugView debug_view_;
    std::unique_ptr<MethodSetup> setup_;
    float radius_scale_ = 1.0f;
    std::vector<scene::FrameLight> lights_;
    scene::CameraView view_;
    FrameTimes times_;
};

} // namespace penumbra::pipeline
