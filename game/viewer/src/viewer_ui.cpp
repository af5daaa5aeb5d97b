// The viewer's overlay (ImGui): File menu and the open-by-path popup, the load error, and the
// panels: model and ground, lights, animation clips, and the shared shadow and pass-time pieces
// of modules/debug_ui (the game's overlay draws the same ones).
#include "viewer.hpp"

#include "penumbra/animation/animation_system.hpp"
#include "penumbra/core/limits.hpp"
#include "penumbra/debug_ui/frame_panels.hpp"
#include "penumbra/scene/components.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstring>

namespace penumbra::viewer {

void Viewer::draw_ui(int w, int h) {
    if (!ui_) return;
    ui_->begin_frame(w, h, app_->last_frame().frame_dt);
    main_menu();
    message_window(w);
    if (show_overlay_) {
        ImGui::SetNextWindowPos(ImVec2(10, 30), ImGuiCond_FirstUseEver);
        ImGui::SetNextWindowSize(ImVec2(400, float(h) - 40.0f), ImGuiCond_FirstUseEver);
        if (ImGui::Begin("Penumbra viewer (F1)", &show_overlay_)) {
            model_panel();
            lights_panel();
            animation_panel();
            if (ImGui::CollapsingHeader("shadows", ImGuiTreeNodeFlags_DefaultOpen))
                if (debug_ui::shadow_controls_panel(controls_))
                    if (auto s = apply_controls(); !s) message_ = s.error().message;
            if (ImGui::CollapsingHeader("passes")) {
                debug_ui::frame_stats_panel(frames_);
                debug_ui::frame_passes_panel(*frame_);
            }
            if (auto errors = renderer_->shaders().errors(); !errors.empty())
                if (debug_ui::shader_errors_panel(errors, renderer_->shaders().watching()))
                    renderer_->shaders().reload_all();
            ImGui::TextDisabled("left drag orbit, right drag pan, wheel zoom, R reset;");
            ImGui::TextDisabled("click a light to drag it; N adds, Delete removes; O opens");
        }
        ImGui::End();
    }
    ui_->end_frame();
}

void Viewer::main_menu() {
    if (ImGui::BeginMainMenuBar()) {
        if (ImGui::BeginMenu("File")) {
            if (ImGui::MenuItem("Open...", "O")) open_popup_ = true;
            if (ImGui::MenuItem("Quit")) app_->request_quit();
            ImGui::EndMenu();
        }
        if (ImGui::BeginMenu("View")) {
            if (ImGui::MenuItem("Reset camera", "R")) camera_.reset();
            ImGui::MenuItem("Overlay", "F1", &show_overlay_);
            ImGui::EndMenu();
        }
        ImGui::TextDisabled("%s", file_.empty() ? "drop a .gltf or .glb on the window"
                                                : file_.string().c_str());
        ImGui::EndMainMenuBar();
    }
    if (open_popup_) {
        ImGui::OpenPopup("Open glTF");
        open_popup_ = false;
        const std::string current = file_.string();
        std::strncpy(path_buf_.data(), current.c_str(), path_buf_.size() - 1);
    }
    if (ImGui::BeginPopupModal("Open glTF", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::TextUnformatted("path of a .gltf or .glb file:");
        ImGui::SetNextItemWidth(480.0f);
        const bool enter = ImGui::InputText("##path", path_buf_.data(), path_buf_.size(),
                                            ImGuiInputTextFlags_EnterReturnsTrue);
        if (ImGui::Button("Open") || enter) {
            (void)open(path_buf_.data()); // a failure shows in the message window
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
}

void Viewer::message_window(int w) {
    if (message_.empty()) return;
    ImGui::SetNextWindowPos(ImVec2(float(w) * 0.5f, 34.0f), ImGuiCond_Always, ImVec2(0.5f, 0.0f));
    ImGui::SetNextWindowSizeConstraints(ImVec2(200, 0), ImVec2(float(w) * 0.8f, 400));
    ImGui::Begin("##message", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                     ImGuiWindowFlags_NoSavedSettings);
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "could not open the file");
    ImGui::TextWrapped("%s", message_.c_str());
    if (!file_.empty()) ImGui::Text("still showing %s", file_.string().c_str());
    if (ImGui::Button("dismiss")) message_.clear();
    ImGui::End();
}

void Viewer::model_panel() {
    if (!ImGui::CollapsingHeader("model", ImGuiTreeNodeFlags_DefaultOpen)) return;
    if (!scene_.model) {
        ImGui::TextUnformatted("no model: drop a file or File > Open");
        return;
    }
    const auto& m = *scene_.model;
    ImGui::Text("%zu nodes, %zu meshes, %zu triangles", m.nodes.size(), m.meshes.size(),
                renderer_->stats().triangles);
    const glm::vec3 e = bounds_.extent();
    ImGui::Text("bounds %.3g x %.3g x %.3g", e.x, e.y, e.z);
    bool ground = this->ground();
    if (ImGui::Checkbox("ground under the model", &ground)) set_ground(ground);
    ImGui::SameLine();
    bool cull = renderer_->options().cull_single_sided;
    if (ImGui::Checkbox("cull single-sided", &cull)) renderer_->options().cull_single_sided = cull;
}

void Viewer::lights_panel() {
    if (!ImGui::CollapsingHeader("lights", ImGuiTreeNodeFlags_DefaultOpen)) return;
    auto& reg = app_->registry();
    const auto& lights = lights_.lights();
    for (size_t i = 0; i < lights.size(); ++i) {
        const auto& l = reg.get<scene::SphereLight>(lights[i]);
        const auto* name = reg.try_get<scene::Name>(lights[i]);
        ImGui::PushID(int(i));
        ImGui::ColorButton("##c", ImVec4(l.color.r, l.color.g, l.color.b, 1.0f),
                           ImGuiColorEditFlags_NoTooltip, ImVec2(14, 14));
        ImGui::SameLine();
        if (ImGui::Selectable(name ? name->value.c_str() : "light", lights_.selected == int(i)))
            lights_.selected = int(i);
        ImGui::PopID();
    }
    if (ImGui::Button("add light") && !lights_.add(reg, bounds_))
        message_ = fmt::format("at most {} lights (limits::kMaxLights)", limits::kMaxLights);
    ImGui::SameLine();
    if (ImGui::Button("remove") && lights_.selected >= 0)
        lights_.remove(reg, size_t(lights_.selected));
    if (lights_.selected < 0 || size_t(lights_.selected) >= lights.size()) return;
    ecs::Entity e = lights[size_t(lights_.selected)];
    auto& l = reg.get<scene::SphereLight>(e);
    glm::vec4& p = reg.get<scene::WorldTransform>(e).value[3];
    const float r = std::max(bounds_.radius(), 1e-3f);
    ImGui::DragFloat3("position", &p.x, r * 0.01f);
    ImGui::DragFloat("radius", &l.radius, r * 0.002f, 0.0f, r * 2.0f, "%.4g");
    l.radius = std::max(l.radius, 0.0f);
    ImGui::ColorEdit3("colour", &l.color.x);
    ImGui::DragFloat("intensity", &l.intensity, std::max(l.intensity, 1.0f) * 0.01f, 0.0f, 1e6f,
                     "%.4g");
    ImGui::Checkbox("on", &l.enabled);
}

void Viewer::animation_panel() {
    if (!scene_.model || scene_.model->animations.empty()) return;
    if (!ImGui::CollapsingHeader("animation", ImGuiTreeNodeFlags_DefaultOpen)) return;
    auto* a = app_->registry().try_get<animation::Animator>(scene_.instance);
    if (!a || a->clips.empty()) {
        ImGui::TextUnformatted("clips play per character (node extras)");
        return;
    }
    const auto& anims = scene_.model->animations;
    animation::ClipState& c = a->clips.front();
    auto label = [&](int i) {
        const std::string& n = anims[size_t(i)].name;
        return n.empty() ? fmt::format("clip {}", i) : n;
    };
    if (ImGui::BeginCombo("clip", label(c.animation).c_str())) {
        for (int i = 0; i < int(anims.size()); ++i)
            if (ImGui::Selectable(label(i).c_str(), i == c.animation)) {
                c.animation = i;
                c.time = 0.0f;
            }
        ImGui::EndCombo();
    }
    if (ImGui::Button(a->playing ? "pause" : "play")) a->playing = !a->playing;
    ImGui::SameLine();
    ImGui::Checkbox("loop", &c.loop);
    const float duration = anims[size_t(c.animation)].duration;
    ImGui::SliderFloat("time", &c.time, 0.0f, std::max(duration, 1e-3f), "%.2f s");
    ImGui::SliderFloat("speed", &c.speed, -2.0f, 4.0f, "%.2fx");
}

} // namespace penumbra::viewer
