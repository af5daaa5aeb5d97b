#include "penumbra/pipeline/frame_pipeline.hpp"

#include "penumbra/core/clock.hpp"
#include "penumbra/scene/instantiate.hpp"

namespace penumbra::pipeline {

FramePipeline::FramePipeline(render::Renderer& renderer)
    : renderer_(renderer), debug_view_(shadows_.frame()) {}

FramePipeline::~FramePipeline() {
    renderer_.remove_overlay(&debug_view_);
}

Status FramePipeline::set_method(const shadow::ShadowMethod& method, const MethodOptions& options) {
    setup_.reset(); // unplugs the old pass before the new one is made
    auto setup = configure_shadow_method(method, shadows_, renderer_, options);
    if (!setup) return setup.error();
    setup_ = std::move(*setup);
    return {};
}

void FramePipeline::set_debug_overlay(bool wedges, bool silhouettes) {
    debug_view_.options().wedges = wedges;
    debug_view_.options().silhouettes = silhouettes;
    renderer_.remove_overlay(&debug_view_);
    if (wedges || silhouettes) renderer_.add_overlay(&debug_view_);
}

void FramePipeline::run(ecs::Registry& reg, JobSystem& jobs, const CameraFn& camera,
                        const WorldHook& after_transforms) {
    times_ = {};
    Stopwatch sw;
    if (renderer_.options().hot_reload) renderer_.shaders().poll();
    times_.reload_ms = sw.elapsed_ms();

    sw.restart();
    scene::update_world_transforms(reg);
    if (after_transforms) after_transforms(reg);
    times_.transforms_ms = sw.elapsed_ms();

    sw.restart();
    skinning_.update(reg, jobs);
    times_.skinning_ms = sw.elapsed_ms();

    scene::frame_lights(reg, radius_scale_, lights_);
    view_ = camera();
    sw.restart();
    if (shadow_update())
        shadows_.update(reg, jobs, lights_, view_.position, scene::near_radius(view_));
    times_.shadows_ms = sw.elapsed_ms();

    sw.restart();
    renderer_.render(reg, view_, lights_);
    times_.render_ms = sw.elapsed_ms();
}

void FramePipeline::run(ecs::Registry& reg, JobSystem& jobs, const scene::CameraView& view) {
    run(reg, jobs, [&view] { return view; });
}

} // namespace penumbra::pipeline
