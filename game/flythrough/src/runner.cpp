#include "runner.hpp"

#include "outputs.hpp"
#include "session.hpp"

#include "penumbra/core/log.hpp"

#include <cstdio>
#include <iterator>
#include <sstream>

namespace penumbra::flythrough {

namespace fs = std::filesystem;

namespace {

// Whether a sweep value names one of `count` numbered settings (0, 1, ..., count - 1).
bool is_setting(double v, size_t count) {
    return v >= 0 && v < double(count) && v == int(v);
}

int fail(const Error& e, int code = 1) {
    std::fprintf(stderr, "penumbra-flythrough: %s\n", e.message.c_str());
    return code;
}

Result<std::unique_ptr<Session>> open_session(const Options& opt) {
    SessionOptions so;
    so.window = opt.window;
    so.width = opt.width;
    so.height = opt.height;
    so.content_dir = opt.content_dir;
    so.profile_finish = opt.profile_finish;
    so.progress = opt.progress && !opt.quiet;
    return Session::create(so);
}

// The methods of a sweep or the suite, parsed.
Result<std::vector<Method>> parse_methods(const std::string& list) {
    std::vector<Method> out;
    std::stringstream ss(list);
    std::string item;
    while (std::getline(ss, item, ','))
        if (!item.empty()) {
            auto m = parse_method(item);
            if (!m) return m.error();
            out.push_back(*m);
        }
    if (out.empty()) return Error::make(Errc::InvalidArgument, "--methods: no method given");
    return out;
}

RunSpec base_spec(const Options& opt) {
    RunSpec s;
    s.scene = opt.scene;
    s.camera = opt.camera;
    s.width = opt.width;
    s.height = opt.height;
    s.frames = opt.frames;
    s.warmup = opt.warmup;
    s.repeats = opt.repeats;
    s.dt = opt.dt;
    s.light_count = opt.light_count;
    s.light_radius = opt.light_radius;
    s.li_per_light = opt.li_mode == "per-light";
    s.falloff = opt.falloff;
    s.wedge_pass = {.split_hard = opt.li_split || opt.li_gate,
                    .gate = opt.li_gate,
                    .depth_fetch = !opt.li_depth_copy};
    s.li_half = opt.li_half;
    s.exact_clip_quads = !opt.exact_whole_quads;
    s.exact_dihedral_pieces = opt.exact_dihedral_pieces;
    s.exact_faces = opt.exact_faces == "front"  ? shadow::HullFaces::Front
                    : opt.exact_faces == "back" ? shadow::HullFaces::Back
                                                : shadow::HullFaces::Adaptive;
    s.debug_wedges = opt.debug_wedges;
    s.debug_li = opt.debug_li;
    return s;
}

Result<std::optional<scene::CameraPath>> load_path(const fs::path& file) {
    if (file.empty()) return std::optional<scene::CameraPath>{};
    auto p = scene::load_camera_path(file);
    if (!p) return p.error();
    return std::optional<scene::CameraPath>(std::move(*p));
}

void print_table(const std::vector<RunResult>& runs, const SystemInfo& info) {
    std::printf("renderer: %s (%s), CPU: %s, build %s, revision %s\n", info.renderer.c_str(),
                info.mesa_version.c_str(), info.cpu.c_str(), info.build_type.c_str(),
                info.git_revision.c_str());
    std::printf("%-28s %-8s %9s %9s %9s %9s %9s %9s %9s\n", "run", "method", "frame_md", "p95",
                "silh_ms", "wedge_ms", "shadowCPU", "shadowGPU", "wedges");
    for (const auto& r : runs) {
        auto j = run_summary(r);
        std::printf("%-28.28s %-8s %9.2f %9.2f %9.3f %9.3f %9.3f %9.3f %9.0f\n", r.label.c_str(),
                    r.method.c_str(), j["frame_ms"]["median"].get<double>(),
                    j["frame_ms"]["p95"].get<double>(), j["stages_ms"]["silhouettes"].get<double>(),
                    j["stages_ms"]["wedges"].get<double>(),
                    j["stages_ms"]["shadow_wall"].get<double>(), j["shadow_gpu_ms"].get<double>(),
                    j["counts"]["wedges"].get<double>());
    }
    if (!runs.empty()) std::printf("GPU figures: %s\n", runs[0].gpu_source.c_str());
}

// Runs `spec` once per method (in the same session: the ratios hold). Heckbert/Herf renders N
// hard shadows per light per frame (seconds on llvmpipe), so it runs `ref_frames` frames after at
// most one warm-up: enough for its ratio, short enough for the suite.
Status run_methods(Session& session, const RunSpec& base, const std::vector<Method>& methods,
                   std::vector<RunResult>& out, std::vector<double>* values, double value,
                   int ref_frames) {
    for (const Method& m : methods) {
        RunSpec spec = base;
        spec.method = m;
        if (m.kind == MethodKind::HeckbertHerf) {
            spec.frames = std::min(spec.frames, ref_frames);
            spec.warmup = std::min(spec.warmup, 1);
        }
        auto r = session.run(spec);
        if (!r) return r.error();
        out.push_back(std::move(*r));
        if (values) values->push_back(value);
    }
    return {};
}

} // namespace

std::vector<double> default_sweep_values(const std::string& param) {
    if (param == "triangles") return {1000, 10000, 100000, 1000000};
    if (param == "lights") return {1, 2, 4, 8};
    if (param == "resolution") return {256, 512, 768, 1024};
    if (param == "radius") return {0.0, 0.05, 0.1, 0.2, 0.4};
    if (param == "fill") return {0, 1, 2, 3, 4, 5};
    if (param == "exact-stages") return {0, 1, 2, 3};
    return {};
}

int run_single(const Options& opt) {
    auto method = parse_method(opt.method);
    if (!method) return fail(method.error());
    auto path = load_path(opt.path);
    if (!path) return fail(path.error());
    auto session = open_session(opt);
    if (!session) return fail(session.error(), 2);
    RunSpec spec = base_spec(opt);
    spec.label = opt.scene.stem().string();
    spec.method = *method;
    spec.path = std::move(*path);
    spec.dump_li = opt.dump_li;
    spec.screenshot = opt.screenshot;
    spec.thumbnails = !opt.out.empty();
    auto r = (*session)->run(spec);
    if (!r) return fail(r.error());
    std::vector<RunResult> runs{std::move(*r)};
    if (!opt.quiet) print_table(runs, (*session)->system_info());
    if (!opt.out.empty()) {
        if (auto s = write_outputs(opt.out, runs, (*session)->system_info(), std::nullopt,
                                   "Penumbra flythrough: " + spec.label);
            !s)
            return fail(s.error());
        if (!opt.quiet)
            std::printf("wrote %s/{frames.csv,summary.json,report.html}\n",
                        opt.out.string().c_str());
    }
    return 0;
}

int run_sweep(const Options& opt) {
    std::vector<double> values =
        opt.sweep_values.empty() ? default_sweep_values(opt.sweep) : opt.sweep_values;
    if (values.empty())
        return fail(Error::make(Errc::InvalidArgument,
                                "--sweep: unknown parameter '{}' (expected triangles, lights, "
                                "resolution, radius, fill or exact-stages)",
                                opt.sweep));
    auto methods = parse_methods(opt.methods);
    if (!methods) return fail(methods.error());
    fs::path scene = opt.scene;
    if (opt.sweep != "triangles" && scene.empty())
        scene = opt.generated_dir / "fig12_spheres_logo.gltf";
    auto path = load_path(opt.path);
    if (!path) return fail(path.error());
    auto session = open_session(opt);
    if (!session) return fail(session.error(), 2);
    std::vector<RunResult> runs;
    SweepInfo sweep{opt.sweep, {}};
    for (double v : values) {
        RunSpec spec = base_spec(opt);
        spec.scene = scene;
        spec.path = *path;
        spec.frames = opt.frames_given ? opt.frames : (opt.quick ? 3 : 12);
        spec.warmup = opt.warmup_given ? opt.warmup : (opt.quick ? 1 : 2);
        if (opt.sweep == "triangles") {
            if (!(v >= 1.0 && v <= 4.0e6))
                return fail(Error::make(Errc::InvalidArgument,
                                        "--sweep triangles: {} is outside 1..4e6", v));
            spec.scene.clear();
            spec.procedural_triangles = size_t(v);
            spec.label = fmt::format("triangles={}", size_t(v));
        } else if (opt.sweep == "lights") {
            if (!(v >= 1 && v <= 8))
                return fail(
                    Error::make(Errc::InvalidArgument, "--sweep lights: {} is outside 1..8", v));
            spec.light_count = int(v);
            spec.label = fmt::format("lights={}", int(v));
        } else if (opt.sweep == "resolution") {
            if (!(v >= 16 && v <= 8192))
                return fail(Error::make(Errc::InvalidArgument,
                                        "--sweep resolution: {} is outside 16..8192", v));
            spec.width = spec.height = int(v);
            spec.label = fmt::format("resolution={}", int(v));
        } else if (opt.sweep == "fill") {
            // The LI pass's fill switches: 0 off, 1 split_hard, 2 + gate (WedgePassOptions), 3
            // half-resolution visibility (RendererOptions), 4 the depth from a copy; 5 the
            // hulls with an empty shader, the floor under the pass (a diagnostic).
            static constexpr const char* kFill[] = {"off",  "split", "gate",
                                                    "half", "copy",  "floor"};
            if (!is_setting(v, std::size(kFill)))
                return fail(Error::make(Errc::InvalidArgument,
                                        "--sweep fill: {} is not 0 (off), 1 (split), 2 (gate), "
                                        "3 (half), 4 (depth copy) or 5 (floor)",
                                        v));
            spec.wedge_pass = {.split_hard = v == 1 || v == 2,
                               .gate = v == 2,
                               .depth_fetch = v != 4,
                               .raster_only = v == 5};
            spec.li_half = v == 3;
            spec.label = fmt::format("fill={}", kFill[int(v)]);
        } else if (opt.sweep == "exact-stages") {
            // How much of exact's pass runs (ExactPassOptions::stages): the stages' costs are
            // the differences of neighbouring values.
            static constexpr const char* kStages[] = {"all", "no-resolve", "hull-raster",
                                                      "hard-count"};
            if (!is_setting(v, std::size(kStages)))
                return fail(Error::make(Errc::InvalidArgument,
                                        "--sweep exact-stages: {} is not 0 (all), 1 (no resolve), "
                                        "2 (hull raster) or 3 (hard count)",
                                        v));
            spec.exact_stages = shadow::ExactStages(int(v));
            spec.label = fmt::format("exact-stages={}", kStages[int(v)]);
        } else {
            if (!(v >= 0 && v <= 1e4))
                return fail(
                    Error::make(Errc::InvalidArgument, "--sweep radius: {} is outside 0..1e4", v));
            spec.light_radius = float(v);
            spec.label = fmt::format("radius={}", v);
        }
        if (auto s = run_methods(**session, spec, *methods, runs, &sweep.values, v, opt.ref_frames);
            !s)
            return fail(s.error());
    }
    if (!opt.quiet) print_table(runs, (*session)->system_info());
    fs::path out = opt.out.empty() ? fs::path("flythrough-sweep-" + opt.sweep) : opt.out;
    if (auto s = write_outputs(out, runs, (*session)->system_info(), sweep,
                               "Penumbra flythrough sweep: " + opt.sweep);
        !s)
        return fail(s.error());
    if (!opt.quiet) std::printf("wrote %s/report.html\n", out.string().c_str());
    return 0;
}

int run_suite(const Options& opt) {
    auto methods = parse_methods(opt.methods);
    if (!methods) return fail(methods.error());
    fs::path path_file = opt.path.empty() ? opt.content_dir / "paths" / "orbit.path" : opt.path;
    auto path = load_path(path_file);
    if (!path) return fail(path.error());
    const char* scenes[] = {
        "fig12_spheres_logo", "fig13_cylinders", "fig14_landscape", "fig16_two_lights",
        "grid_spheres",       "crowd",           "default"};
    auto session = open_session(opt);
    if (!session) return fail(session.error(), 2);
    std::vector<RunResult> runs;
    for (const char* name : scenes) {
        fs::path file = opt.generated_dir / (std::string(name) + ".gltf");
        if (!fs::exists(file))
            return fail(Error::make(Errc::FileNotFound,
                                    "{}: not found (build the target penumbra_content, or pass "
                                    "--generated DIR)",
                                    file.string()));
        RunSpec spec = base_spec(opt);
        spec.scene = file;
        spec.label = name;
        spec.path = *path;
        spec.frames = opt.frames_given ? opt.frames : (opt.quick ? 4 : 24);
        spec.warmup = opt.warmup_given ? opt.warmup : (opt.quick ? 1 : 3);
        if (auto s = run_methods(**session, spec, *methods, runs, nullptr, 0.0, opt.ref_frames); !s)
            return fail(s.error());
    }
    if (!opt.quiet) print_table(runs, (*session)->system_info());
    fs::path out = opt.out.empty() ? fs::path("flythrough-suite") : opt.out;
    if (auto s = write_outputs(out, runs, (*session)->system_info(), std::nullopt,
                               "Penumbra flythrough: default suite");
        !s)
        return fail(s.error());
    if (!opt.quiet) std::printf("wrote %s/report.html\n", out.string().c_str());
    return 0;
}

} // namespace penumbra::flythrough
