#include "penumbra/debug_ui/panels.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <numeric>

namespace penumbra::debug_ui {

void FrameHistory::push(double ms) {
    ring_[head_] = float(ms);
    head_ = (head_ + 1) % kSize;
    count_ = std::min(count_ + 1, kSize);
}

std::vector<float> FrameHistory::ordered() const {
    std::vector<float> out(count_);
    size_t first = (head_ + kSize - count_) % kSize;
    for (size_t i = 0; i < count_; ++i)
        out[i] = ring_[(first + i) % kSize];
    return out;
}

double FrameHistory::mean_ms() const {
    if (!count_) return 0.0;
    auto v = ordered();
    return std::accumulate(v.begin(), v.end(), 0.0) / double(count_);
}

double FrameHistory::max_ms() const {
    auto v = ordered();
    return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

void frame_stats_panel(const FrameHistory& frames) {
    double mean = frames.mean_ms();
    ImGui::Text("%.1f fps  (%.2f ms mean, %.2f ms worst of %zu)", mean > 0 ? 1000.0 / mean : 0.0,
                mean, frames.max_ms(), frames.size());
    auto v = frames.ordered();
    char label[32];
    std::snprintf(label, sizeof label, "%.1f ms", frames.last_ms());
    float top = std::max(33.3f, float(frames.max_ms()) * 1.1f);
    ImGui::PlotLines("##frame_ms", v.data(), int(v.size()), 0, label, 0.0f, top,
                     ImVec2(ImGui::GetContentRegionAvail().x, 60.0f));
}

void pass_times_panel(std::span<const CpuTime> cpu, std::span<const gpu::PassTime> gpu) {
    if (!ImGui::BeginTable("passes", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp))
        return;
    ImGui::TableSetupColumn("pass");
    ImGui::TableSetupColumn("ms");
    ImGui::TableSetupColumn("how");
    ImGui::TableHeadersRow();
    for (const auto& c : cpu) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(c.name.c_str());
        ImGui::TableNextColumn();
        ImGui::Text("%.2f", c.ms);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted("cpu");
    }
    for (const auto& g : gpu) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(g.name.c_str());
        ImGui::TableNextColumn();
        ImGui::Text("%.2f", g.median_ms > 0.0 ? g.median_ms : g.ms);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(g.source.c_str());
    }
    ImGui::EndTable();
}

bool shader_errors_panel(std::span<const std::string> errors, bool watching) {
    bool reload = false;
    ImGui::Text("shader hot reload: %s", watching ? "watching content/shaders" : "off");
    ImGui::SameLine();
    if (ImGui::SmallButton("reload all")) reload = true;
    if (errors.empty()) return reload;
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::Text("%zu shader(s) failed; the last good program keeps running:", errors.size());
    for (const auto& e : errors)
        ImGui::TextWrapped("%s", e.c_str());
    ImGui::PopStyleColor();
    return reload;
}

bool shadow_controls_panel(ShadowControls& c) {
    bool changed = false;
    for (size_t i = 0; i < c.methods.size(); ++i) {
        if (i > 0) ImGui::SameLine();
        if (ImGui::RadioButton(c.methods[i].c_str(), c.method == c.methods[i])) {
            changed |= c.method != c.methods[i];
            c.method = c.methods[i];
        }
    }
    int mode = int(c.li_mode);
    changed |= ImGui::RadioButton("LI per light", &mode, int(LiModeChoice::PerLight));
    ImGui::SameLine();
    changed |= ImGui::RadioButton("LI mix 255/n", &mode, int(LiModeChoice::Mix));
    c.li_mode = LiModeChoice(mode);
    changed |= ImGui::Checkbox("falloff s' = 3s^2 - 2s^3", &c.falloff);
    changed |= ImGui::Checkbox("wedge wireframe", &c.wedge_wireframe);
    ImGui::SameLine();
    changed |= ImGui::Checkbox("silhouettes", &c.silhouettes);
    ImGui::SameLine();
    changed |= ImGui::Checkbox("LI buffer", &c.li_buffer);
    changed |= ImGui::Checkbox("LI split", &c.li_split);
    ImGui::SameLine();
    changed |= ImGui::Checkbox("LI gate", &c.li_gate);
    ImGui::SameLine();
    changed |= ImGui::Checkbox("LI half resolution", &c.li_half);
    ImGui::SameLine();
    changed |= ImGui::Checkbox("LI depth copy", &c.li_depth_copy);
    changed |= ImGui::Combo("exact hull faces", &c.exact_faces, "adaptive\0front\0back\0");
    ImGui::SameLine();
    changed |= ImGui::Checkbox("exact dihedral pieces", &c.exact_pieces);
    changed |= ImGui::SliderFloat("light radius x", &c.radius_scale, 0.0f, 4.0f, "%.2f");
    if (c.light_count_slider)
        changed |= ImGui::SliderInt("lights", &c.light_count, c.min_lights, c.max_lights);
    return changed;
}

} // namespace penumbra::debug_ui
