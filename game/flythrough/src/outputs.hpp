// What --out DIR gets: frames.csv (one row per measured frame of every run), summary.json
// (medians and percentiles per run, where it was measured) and report.html (report.hpp).
// A single run's summary also carries its figures at the top level (frame_ms, stages_ms, gpu_ms,
// method, frames), the shape tools read; sweeps and the suite list every run under "runs".
#pragma once

#include "session.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace penumbra::flythrough {

// A sweep: which parameter, and each run's value of it (parallel to the runs).
struct SweepInfo {
    std::string param; // "triangles", "lights", "resolution", "radius"; "" for none
    std::vector<double> values;
};

// GPU pass medians summed over the shadow passes (li_*, sv_*, ...): everything but depth,
// shading and overlay.
double shadow_gpu_ms(const nlohmann::json& gpu_ms);

nlohmann::json run_summary(const RunResult& run);
nlohmann::json summary_json(const std::vector<RunResult>& runs, const SystemInfo& info,
                            const std::optional<SweepInfo>& sweep);
std::string frames_csv(const std::vector<RunResult>& runs);

// Writes frames.csv, summary.json and report.html into dir (created).
Status write_outputs(const std::filesystem::path& dir, const std::vector<RunResult>& runs,
                     const SystemInfo& info, const std::optional<SweepInfo>& sweep,
                     const std::string& title);

} // namespace penumbra::flythrough
