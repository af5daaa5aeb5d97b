#include "outputs.hpp"

#include "report.hpp"
#include "stats.hpp"

#include "penumbra/core/file.hpp"

#include <set>

namespace penumbra::flythrough {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* const kStages[] = {"animation", "skinning", "silhouettes", "wedges",
                               "upload",    "submit",   "shadow_wall"};

json summary_of(const Summary& s) {
    return {{"mean", s.mean}, {"median", s.median}, {"p95", s.p95},
            {"p99", s.p99},   {"min", s.min},       {"max", s.max}};
}

double median_of(std::vector<double> v) {
    return percentile(std::move(v), 0.5);
}

// Pass names of every run, in first-seen order.
std::vector<std::string> gpu_pass_names(const std::vector<RunResult>& runs) {
    std::vector<std::string> names;
    for (const auto& r : runs)
        for (const auto& f : r.frames)
            for (const auto& [n, ms] : f.gpu_ms)
                if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
    return names;
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s)
        q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

} // namespace

double shadow_gpu_ms(const json& gpu_ms) {
    double sum = 0.0;
    for (auto it = gpu_ms.begin(); it != gpu_ms.end(); ++it) {
        const std::string& k = it.key();
        if (k == "depth" || k == "shading" || k == "overlay" || k == "total" || !it->is_number())
            continue;
        sum += it->get<double>();
    }
    return sum;
}

json run_summary(const RunResult& run) {
    json j;
    j["label"] = run.label;
    j["scene"] = run.scene;
    j["method"] = run.method;
    j["frames"] = run.frames.size();
    j["warmup"] = run.warmup;
    j["repeats"] = run.repeats;
    j["width"] = run.width;
    j["height"] = run.height;
    j["lights"] = run.lights;
    j["light_radius"] = run.light_radius;
    j["dt"] = run.dt;
    j["path"] = run.path;
    std::vector<double> frame;
    for (const auto& f : run.frames)
        frame.push_back(f.frame_ms);
    j["frame_ms"] = summary_of(summarize(frame));
    j["frame_ms_source"] = "wall clock per frame: animation + shadows + render, then glFinish";
    json stages = json::object();
    for (const char* s : kStages) {
        std::vector<double> v;
        for (const auto& f : run.frames)
            if (auto it = f.cpu_ms.find(s); it != f.cpu_ms.end()) v.push_back(it->second);
        stages[s] = median_of(v);
    }
    j["stages_ms"] = stages;
    json gpu = json::object();
    double total = 0.0;
    for (const auto& name : gpu_pass_names({run})) {
        std::vector<double> v;
        for (const auto& f : run.frames)
            for (const auto& [n, ms] : f.gpu_ms)
                if (n == name) v.push_back(ms);
        gpu[name] = median_of(v);
        total += gpu[name].get<double>();
    }
    gpu["total"] = total;
    j["gpu_ms"] = gpu;
    j["gpu_ms_source"] = run.gpu_source;
    j["shadow_gpu_ms"] = shadow_gpu_ms(gpu);
    std::vector<double> tri, sil, wed, nodes;
    for (const auto& f : run.frames) {
        tri.push_back(double(f.triangles));
        sil.push_back(double(f.silhouette_edges));
        wed.push_back(double(f.wedges));
        nodes.push_back(double(f.list_nodes));
    }
    j["counts"] = {{"triangles", median_of(tri)},
                   {"silhouette_edges", median_of(sil)},
                   {"wedges", median_of(wed)},
                   {"list_nodes", median_of(nodes)}};
    double med = j["frame_ms"]["median"].get<double>();
    j["fps_median"] = med > 0.0 ? 1000.0 / med : 0.0;
    return j;
}

json summary_json(const std::vector<RunResult>& runs, const SystemInfo& info,
                  const std::optional<SweepInfo>& sweep) {
    json j;
    j["renderer"] = info.renderer;
    j["gl_version"] = info.gl_version;
    j["mesa_version"] = info.mesa_version;
    j["cpu"] = info.cpu;
    j["cpu_threads"] = info.cpu_threads;
    j["build_type"] = info.build_type;
    j["git_revision"] = info.git_revision;
    j["date"] = info.date;
    json list = json::array();
    for (const auto& r : runs)
        list.push_back(run_summary(r));
    if (runs.size() == 1)
        for (auto it = list[0].begin(); it != list[0].end(); ++it)
            j[it.key()] = *it;
    if (sweep && !sweep->param.empty()) {
        j["sweep"] = {{"param", sweep->param}, {"values", sweep->values}};
        for (size_t i = 0; i < list.size() && i < sweep->values.size(); ++i)
            list[i][sweep->param] = sweep->values[i];
    }
    j["runs"] = list;
    return j;
}

std::string frames_csv(const std::vector<RunResult>& runs) {
    auto passes = gpu_pass_names(runs);
    std::string out = "label,method,repeat,frame,time_s,frame_ms";
    for (const char* s : kStages)
        out += fmt::format(",cpu_{}_ms", s);
    for (const auto& p : passes)
        out += fmt::format(",gpu_{}_ms", p);
    out += ",gpu_source,triangles,silhouette_edges,wedges,list_nodes\n";
    for (const auto& r : runs)
        for (const auto& f : r.frames) {
            out += fmt::format("{},{},{},{},{:.6f},{:.4f}", csv_field(r.label), csv_field(r.method),
                               f.repeat, f.index, f.time, f.frame_ms);
            for (const char* s : kStages) {
                auto it = f.cpu_ms.find(s);
                out += it != f.cpu_ms.end() ? fmt::format(",{:.4f}", it->second) : ",";
            }
            for (const auto& p : passes) {
                auto it = std::find_if(f.gpu_ms.begin(), f.gpu_ms.end(),
                                       [&](const auto& kv) { return kv.first == p; });
                out += it != f.gpu_ms.end() ? fmt::format(",{:.4f}", it->second) : ",";
            }
            out += fmt::format(",{},{},{},{},{}\n", r.gpu_source, f.triangles, f.silhouette_edges,
                               f.wedges, f.list_nodes);
        }
    return out;
}

Status write_outputs(const fs::path& dir, const std::vector<RunResult>& runs,
                     const SystemInfo& info, const std::optional<SweepInfo>& sweep,
                     const std::string& title) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return Error::make(Errc::IoError, "{}: cannot create ({})", dir.string(), ec.message());
    json summary = summary_json(runs, info, sweep);
    if (auto s = file::write_atomic(dir / "frames.csv", frames_csv(runs)); !s) return s;
    if (auto s = file::write_atomic(dir / "summary.json", summary.dump(2) + "\n"); !s) return s;
    return file::write_atomic(dir / "report.html", report_html(runs, summary, sweep, title));
}

} // namespace penumbra::flythrough
