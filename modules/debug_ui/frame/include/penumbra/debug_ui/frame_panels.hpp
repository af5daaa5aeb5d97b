// Overlay pieces over the frame (pipeline::FramePipeline and its renderer), shared by every
// runner's overlay so a switch means the same thing everywhere: the ShadowControls applied to
// the frame, the pass-time table and counts read from it, and the shadow methods the parser
// (penumbra/shadow/method.hpp) knows, for the method buttons.
#pragma once

#include "penumbra/debug_ui/panels.hpp"
#include "penumbra/pipeline/frame_pipeline.hpp"

#include <string>
#include <vector>

namespace penumbra::debug_ui {

// The shadow module's method menu (shadow::kShadowMethodMenu: every method, hh and exact at their
// usual sample counts), each one checked to parse.
std::vector<std::string> shadow_method_choices();

// Applies the switches to the frame: LI mode and falloff, the radius scale, the method (its
// pass and build switches), the wedge / silhouette overlay and the LI-buffer view. The light
// count is the caller's (which lights exist is its business). Errors name the method.
Status apply_shadow_controls(const ShadowControls& controls, pipeline::FramePipeline& frame);

// CPU stages (skinning, silhouettes, wedges, shadow update, upload), the renderer's GPU passes
// and the caster / triangle / silhouette / wedge counts of the last frame.
void frame_passes_panel(pipeline::FramePipeline& frame);

} // namespace penumbra::debug_ui
