// The player's HUD (energy, light exposure, objective, controls, pause/win/lose banners) and the
// debug overlay (frame stats, per-pass timings, shadow switches, shader errors), both ImGui.
#include "game.hpp"

#include "penumbra/core/clock.hpp"
#include "penumbra/debug_ui/frame_panels.hpp"

#include <imgui.h>

#include <cmath>
#include <cstdio>

namespace penumbra::game {

namespace {

const char* light_state(float v) {
    if (v <= 0.02f) return "umbra";
    if (v >= 0.98f) return "lit";
    return "penumbra";
}

void banner(const char* title, const char* line, ImVec4 color, int w, int h) {
    ImGui::SetNextWindowPos(ImVec2(float(w) * 0.5f, float(h) * 0.42f), ImGuiCond_Always,
                            ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.7f);
    ImGui::Begin("##banner", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                     ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings);
    ImGui::SetWindowFontScale(2.0f);
    ImGui::TextColored(color, "%s", title);
    ImGui::SetWindowFontScale(1.0f);
    ImGui::TextUnformatted(line);
    ImGui::End();
}

} // namespace

void Game::draw_ui(int w, int h) {
    if (!ui_) return;
    ui_->begin_frame(w, h, app_->last_frame().frame_dt);
    hud();
    if (show_overlay_) overlay();
    ui_->end_frame();
}

void Game::hud() {
    ImGuiIO& io = ImGui::GetIO();
    const GamePlayer& p = state_.player;
    const float w = io.DisplaySize.x, h = io.DisplaySize.y;
    const auto flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                       ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                       ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoInputs;

    // Energy and exposure, top left.
    ImGui::SetNextWindowPos(ImVec2(12, 12));
    ImGui::SetNextWindowBgAlpha(0.55f);
    ImGui::Begin("##energy", nullptr, flags);
    float e = p.energy / std::max(1.0f, state_.tuning.energy_max);
    ImVec4 col = ImVec4(1.0f - e, 0.35f + 0.55f * e, 0.25f, 1.0f);
    ImGui::PushStyleColor(ImGuiCol_PlotHistogram, col);
    char label[64];
    std::snprintf(label, sizeof label, "energy %.0f", p.energy);
    ImGui::ProgressBar(e, ImVec2(260, 22), label);
    ImGui::PopStyleColor();
    bool safe = p.exposure < state_.tuning.safe_exposure;
    ImGui::TextColored(safe ? ImVec4(0.5f, 0.9f, 1.0f, 1.0f) : ImVec4(1.0f, 0.6f, 0.3f, 1.0f),
                       safe ? "in shadow: recharging" : "light burns: %.1f / s",
                       state_.tuning.burn_rate * p.exposure);
    for (uint32_t k = 0; k < state_.level.light_count; ++k) {
        const GameLight& l = state_.level.lights[k];
        ImGui::TextColored(ImVec4(l.color.x, l.color.y, l.color.z, 1.0f), "o");
        ImGui::SameLine();
        ImGui::Text("%-9s %3.0f%% visible (%s)",
                    k < level_.light_names.size() ? level_.light_names[k].c_str() : "orb",
                    100.0f * l.visibility, light_state(l.visibility));
    }
    float gd = std::hypot(p.position.x - state_.level.goal.x, p.position.z - state_.level.goal.z);
    ImGui::Text("gate: %.0f m   time: %.1f s", gd, state_.time);
    ImGui::End();

    // Objective, top centre.
    // Top centre; below the energy panel when the window is too narrow for both.
    ImGui::SetNextWindowPos(ImVec2(w * 0.5f, w > 1100 ? 12.0f : 150.0f), ImGuiCond_Always,
                            ImVec2(0.5f, 0.0f));
    ImGui::SetNextWindowBgAlpha(0.45f);
    ImGui::Begin("##objective", nullptr, flags);
    ImGui::TextUnformatted("Reach the golden gate at the far end of the field.");
    ImGui::TextUnformatted(
        "Orb light burns your energy; shadow restores it. Soft edges burn less.");
    ImGui::End();

    // Controls, bottom left.
    if (show_help_) {
        ImGui::SetNextWindowPos(ImVec2(12, h - 12), ImGuiCond_Always, ImVec2(0.0f, 1.0f));
        ImGui::SetNextWindowBgAlpha(0.45f);
        ImGui::Begin("##controls", nullptr, flags);
        ImGui::TextUnformatted("WASD move   Shift run   Space jump   Q/E or right-drag: camera");
        ImGui::TextUnformatted("P/Esc pause   R restart   F1 debug   F12 screenshot   F11 "
                               "fullscreen   V vsync   F5 reload shaders   H hide help");
        ImGui::End();
    }
    if (!status_line_.empty() && now_ms() - status_time_ < 4000.0) {
        ImGui::SetNextWindowPos(ImVec2(w - 12, h - 12), ImGuiCond_Always, ImVec2(1.0f, 1.0f));
        ImGui::Begin("##status", nullptr, flags);
        ImGui::TextUnformatted(status_line_.c_str());
        ImGui::End();
    }
    auto errors = renderer_->shaders().errors();
    if (!errors.empty() && !show_overlay_) {
        ImGui::SetNextWindowPos(ImVec2(w - 12, 12), ImGuiCond_Always, ImVec2(1.0f, 0.0f));
        ImGui::Begin("##shader_errors", nullptr, flags);
        ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "shader error (old shader still running):");
        ImGui::TextUnformatted(errors.front().c_str());
        ImGui::End();
    }

    switch (state_.phase) {
    case kGamePaused:
        banner("PAUSED", "P or Esc to resume, R to restart", ImVec4(0.8f, 0.85f, 1, 1), int(w),
               int(h));
        break;
    case kGameWon: {
        char line[128];
        std::snprintf(line, sizeof line,
                      "You reached the gate in %.1f s with %.0f energy. R to "
                      "play again.",
                      state_.time, p.energy);
        banner("YOU MADE IT", line, ImVec4(1.0f, 0.85f, 0.3f, 1), int(w), int(h));
        break;
    }
    case kGameLost:
        banner("BURNED OUT", "The light took all your energy. Stay in the shadows. R to retry.",
               ImVec4(1.0f, 0.4f, 0.3f, 1), int(w), int(h));
        break;
    default:
        break;
    }
}

void Game::overlay() {
    ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x - 12, 12), ImGuiCond_FirstUseEver,
                            ImVec2(1.0f, 0.0f));
    ImGui::SetNextWindowSize(ImVec2(420, ImGui::GetIO().DisplaySize.y - 24),
                             ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Penumbra debug (F1)", &show_overlay_)) {
        ImGui::End();
        return;
    }
    ImGui::TextUnformatted(app_->context().renderer_string().c_str());
    ImGui::Text("render %dx%d (scale %.2f)", renderer_->width(), renderer_->height(),
                render_scale_);
    // A failed hot reload first: the error is what the person editing the shader looks for.
    if (auto errors = renderer_->shaders().errors(); !errors.empty())
        if (debug_ui::shader_errors_panel(errors, renderer_->shaders().watching()))
            renderer_->shaders().reload_all();
    debug_ui::frame_stats_panel(frames_);
    if (ImGui::CollapsingHeader("passes", ImGuiTreeNodeFlags_DefaultOpen)) {
        debug_ui::frame_passes_panel(*frame_);
        if (ImGui::Checkbox("glFinish pass timing (llvmpipe)", &finish_timing_))
            renderer_->timer().set_mode(finish_timing_ ? gpu::TimingMode::Finish
                                                       : gpu::TimingMode::TimerQuery);
    }
    if (ImGui::CollapsingHeader("shadows", ImGuiTreeNodeFlags_DefaultOpen)) {
        if (debug_ui::shadow_controls_panel(controls_)) apply_controls();
        if (terrain_geometry_.valid()) {
            auto& g = app_->registry().get<scene::WorldGeometry>(terrain_geometry_);
            ImGui::Checkbox("terrain casts (many wedges)", &g.casts_shadows);
        }
    }
    if (ImGui::CollapsingHeader("display", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::SliderFloat("render scale", &render_scale_, 0.25f, 1.0f, "%.2f");
        if (ImGui::Checkbox("vsync", &vsync_)) app_->context().set_vsync(vsync_);
        ImGui::SameLine();
        bool fs = app_->context().fullscreen();
        if (ImGui::Checkbox("fullscreen", &fs)) app_->context().set_fullscreen(fs);
        ImGui::SameLine();
        if (ImGui::Button("screenshot")) screenshot();
    }
    if (ImGui::CollapsingHeader("shaders", ImGuiTreeNodeFlags_DefaultOpen)) {
        if (debug_ui::shader_errors_panel({}, renderer_->shaders().watching()))
            renderer_->shaders().reload_all();
        ImGui::Text("%zu programs, %llu failed reloads", renderer_->shaders().size(),
                    (unsigned long long)renderer_->shaders().reload_failures());
    }
    if (ImGui::CollapsingHeader("state")) {
        const GamePlayer& p = state_.player;
        ImGui::Text("phase %s, step %llu, t %.2f s", logic_->phase_name(state_.phase),
                    (unsigned long long)state_.steps, state_.time);
        ImGui::Text("pos (%.2f, %.2f, %.2f) speed %.2f", p.position.x, p.position.y, p.position.z,
                    p.speed);
        ImGui::Text("energy %.1f exposure %.3f burned %.1f", p.energy, p.exposure, state_.burned);
        ImGui::SliderFloat("burn rate", &state_.tuning.burn_rate, 0.0f, 30.0f);
        ImGui::SliderFloat("recharge", &state_.tuning.recharge_rate, 0.0f, 40.0f);
    }
    ImGui::End();
}

} // namespace penumbra::game
