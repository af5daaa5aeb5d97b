#include "penumbra/debug_ui/frame_panels.hpp"

#include "penumbra/shadow/method.hpp"

#include <imgui.h>

namespace penumbra::debug_ui {

std::vector<std::string> shadow_method_choices() {
    std::vector<std::string> out;
    for (std::string_view name : shadow::kShadowMethodMenu)
        if (shadow::parse_shadow_method(name)) out.emplace_back(name);
    return out;
}

Status apply_shadow_controls(const ShadowControls& c, pipeline::FramePipeline& frame) {
    auto method = shadow::parse_shadow_method(c.method);
    if (!method) return method.error();
    auto& li = frame.li();
    li.falloff = c.falloff;
    li.mode = c.li_mode == LiModeChoice::Mix ? shadow::LiMode::Mix : shadow::LiMode::PerLight;
    frame.set_radius_scale(c.radius_scale);
    const shadow::WedgePassOptions fill{
        .split_hard = c.li_split || c.li_gate, .gate = c.li_gate, .depth_fetch = !c.li_depth_copy};
    const shadow::ExactPassOptions exact{.far_faces = shadow::HullFaces(c.exact_faces)};
    if (auto s = frame.set_method(
            *method,
            {.wedge_pass = fill, .exact_pass = exact, .exact_dihedral_pieces = c.exact_pieces});
        !s)
        return s;
    frame.renderer().options().half_res_visibility = c.li_half;
    frame.set_debug_overlay(c.wedge_wireframe, c.silhouettes);
    frame.renderer().set_debug_view(c.li_buffer ? render::DebugView::LiBuffer
                                                : render::DebugView::None);
    return {};
}

void frame_passes_panel(pipeline::FramePipeline& frame) {
    auto& f = frame;
    const auto& t = frame.shadows().timings();
    const std::vector<CpuTime> cpu = {
        {"skinning", f.skinning().stats().ms},
        {"silhouettes (sum of jobs)", t.silhouette_ms},
        {"wedges (sum of jobs)", t.wedge_ms},
        {"shadow update (wall)", t.wall_ms},
        {"upload", f.renderer().stats().upload_ms + frame.method_upload_ms()},
    };
    auto gpu = f.renderer().timer().latest();
    pass_times_panel(cpu, gpu);
    ImGui::Text("%u casters, %u triangles, %u silhouette edges, %u wedges", t.casters, t.triangles,
                t.silhouette_edges, t.wedges);
}

} // namespace penumbra::debug_ui
