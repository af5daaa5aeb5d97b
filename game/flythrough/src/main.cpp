// penumbra-flythrough: renders scenes headless (or in a window) along camera paths at a fixed
// simulation step, measures every frame and writes reports; sweeps and the default suite run
// every shadow method side by side in one process. The --scene/--camera/--size/--frames/
// --dump-li interface is used by tools outside the project; keep it stable.
#include "methods.hpp"
#include "options.hpp"
#include "runner.hpp"
#include "session.hpp"

#include "penumbra/core/log.hpp"

#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdlib>

using namespace penumbra;
namespace fs = std::filesystem;

namespace {

extern "C" void on_signal(int) {
    flythrough::request_stop();
}

fs::path env_or(const char* name, const char* fallback) {
    if (const char* env = std::getenv(name); env && *env) return env;
    return fallback;
}

} // namespace

int main(int argc, char** argv) {
    flythrough::Options opt;
    opt.content_dir = env_or("PENUMBRA_CONTENT_DIR", PENUMBRA_CONTENT_DIR);
    opt.generated_dir = env_or("PENUMBRA_GENERATED_CONTENT_DIR", PENUMBRA_GENERATED_CONTENT_DIR);
    CLI::App cli{"penumbra-flythrough: render scenes headless (or in a window) along camera paths, "
                 "measure every frame, write reports.\n"
                 "Modes: a single run (--scene), a sweep (--sweep PARAM: every method of "
                 "--methods at each point), the default suite (--suite)."};
    cli.add_option("--scene", opt.scene,
                   "glTF 2.0 scene (.gltf or .glb); required for a single run");
    cli.add_option("--camera", opt.camera, "camera node name; framed from bounds when absent")
        ->capture_default_str();
    cli.add_option("--path", opt.path,
                   "camera path file (content/paths/*.path); without it the scene camera is used "
                   "(the suite defaults to content/paths/orbit.path)");
    cli.add_option(
           "--size",
           [&](const std::vector<std::string>& v) {
               try {
                   opt.width = std::stoi(v.at(0));
                   opt.height = std::stoi(v.at(1));
               } catch (const std::exception&) {
                   return false;
               }
               return opt.width > 0 && opt.height > 0 && opt.width <= 16384 && opt.height <= 16384;
           },
           "image width and height in pixels (default 512 512)")
        ->expected(2)
        ->type_name("W H");
    auto* frames =
        cli.add_option("--frames", opt.frames,
                       "measured frames (one fixed simulation step each); sweeps and the "
                       "suite pick their own when absent")
            ->check(CLI::Range(1, 1000000))
            ->capture_default_str();
    auto* warmup = cli.add_option("--warmup", opt.warmup,
                                  "frames rendered at the path's start before the measured ones")
                       ->check(CLI::Range(0, 100000));
    cli.add_option("--repeats", opt.repeats, "run the measured frames this many times")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    cli.add_option("--dt", opt.dt,
                   "simulation step per frame, seconds (default: the path's duration over the "
                   "frames, else 1/60)")
        ->check(CLI::PositiveNumber);
    cli.add_option("--method", opt.method,
                   "shadow method: wedges (penumbra wedges) | exact[:N] (the visible fraction "
                   "from depth complexity, N light samples) | hard (stencil shadow volumes from "
                   "each light's centre) | hh:N (Heckbert/Herf, N samples) | pcss | none")
        ->check([](const std::string& s) {
            auto m = flythrough::parse_method(s);
            return m ? std::string() : m.error().message;
        })
        ->capture_default_str();
    cli.add_option("--methods", opt.methods, "comma-separated methods of sweeps and the suite")
        ->capture_default_str();
    cli.add_option("--li-mode", opt.li_mode, "mix (255/n single buffer) | per-light")
        ->check(CLI::IsMember({"mix", "per-light"}))
        ->capture_default_str();
    cli.add_option("--lights", opt.light_count, "use N lights (adds default lights if needed)")
        ->check(CLI::Range(1, 8));
    cli.add_option("--radius", opt.light_radius, "override every light's sphere radius")
        ->check(CLI::Range(0.0f, 1.0e4f));
    cli.add_option("--dump-li", opt.dump_li,
                   "after the last frame write light<k>.png, mix.png (16-bit, 65535 = lit) and "
                   "mask.png into DIR");
    cli.add_option("--screenshot", opt.screenshot, "write the last frame as PNG");
    cli.add_option("--out", opt.out,
                   "write frames.csv, summary.json and report.html into DIR (sweeps and the suite "
                   "default to ./flythrough-sweep-PARAM and ./flythrough-suite)");
    cli.add_option("--sweep", opt.sweep,
                   "sweep one parameter: triangles (procedural caster, 1k..1M) | lights (1..8) | "
                   "resolution (square) | radius | fill (the LI pass's switches: 0 off, "
                   "1 --li-split, 2 --li-gate, 3 --li-half, 4 --li-depth-copy, 5 the hulls "
                   "with an empty shader) | exact-stages (0 all, 1 no resolve, 2 the list "
                   "hulls with an empty shader, 3 the hard count alone)")
        ->check(
            CLI::IsMember({"triangles", "lights", "resolution", "radius", "fill", "exact-stages"}));
    cli.add_option("--values", opt.sweep_values, "the sweep's values (default per parameter)")
        ->delimiter(',');
    cli.add_flag("--suite", opt.suite,
                 "the default suite: every generated paper scene and the crowd along "
                 "content/paths/orbit.path, every method of --methods");
    cli.add_option("--ref-frames", opt.ref_frames,
                   "sweeps and the suite: measured frames of hh:N runs (after at most one warm-up; "
                   "each frame renders N hard shadows per light)")
        ->check(CLI::Range(1, 100000))
        ->capture_default_str();
    cli.add_flag("--quick", opt.quick, "sweeps and the suite: a few frames per run (smoke test)");
    cli.add_option("--content", opt.content_dir, "content directory (shaders/, paths/)");
    cli.add_option("--generated", opt.generated_dir,
                   "generated scenes directory (<build>/content) for the suite and sweeps");
    cli.add_option(
           "--gpu-timing",
           [&](const std::vector<std::string>& v) {
               if (v.at(0) == "finish")
                   opt.profile_finish = true;
               else if (v.at(0) == "timer-query")
                   opt.profile_finish = false;
               else
                   return false;
               return true;
           },
           "finish (glFinish around each pass, CPU clock: right on llvmpipe; default) | "
           "timer-query (GL_TIME_ELAPSED: right on a real GPU)")
        ->type_name("MODE");
    cli.add_flag("--window", opt.window, "open a window instead of rendering headless");
    cli.add_flag("!--no-progress", opt.progress, "no progress bar (it shows only on a terminal)");
    cli.add_flag("--falloff", opt.falloff, "use s' = 3s^2 - 2s^3");
    cli.add_flag("--li-split", opt.li_split,
                 "LI pass: the hard count from rasterized quads, the wedge shader the correction");
    cli.add_flag("--li-gate", opt.li_gate,
                 "LI pass: the wedge shader only where a hull can hold the scene point (implies "
                 "--li-split)");
    cli.add_flag("--li-depth-copy", opt.li_depth_copy,
                 "LI pass: read the scene depth from a copy (texture fetch, early depth tests), "
                 "not from the depth buffer itself (framebuffer fetch, where the driver has it)");
    cli.add_flag("--exact-whole-quads", opt.exact_whole_quads,
                 "exact: count the hard part with the quads whole, not cut to the receivers' box");
    cli.add_option("--exact-faces", opt.exact_faces,
                   "exact: the far influence hulls' faces the list pass draws (the same lists "
                   "every way): adaptive (the fewer fragments, measured), front, back")
        ->check(CLI::IsMember({"adaptive", "front", "back"}));
    cli.add_flag("--exact-dihedral-pieces", opt.exact_dihedral_pieces,
                 "exact: list pass hulls cut to the two dihedral pieces of each edge (fewer "
                 "fragments, three times the triangles)");
    cli.add_flag("--li-half", opt.li_half,
                 "the visibility pass at half resolution, upsampled by nearest depth (any method)");
    cli.add_flag("--quiet", opt.quiet, "log warnings and errors only");
    cli.add_flag("--verbose", opt.verbose, "log debug messages too");
    cli.add_flag("--debug-wedges", opt.debug_wedges, "draw wedge hulls and silhouette edges");
    cli.add_flag("--debug-li", opt.debug_li, "show the LI buffer instead of the shaded image");
    try {
        cli.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return cli.exit(e);
    }
    // A stopped run still writes its screenshot, LI dumps and report.
    std::signal(SIGTERM, on_signal);
    std::signal(SIGINT, on_signal);
    opt.frames_given = frames->count() > 0;
    opt.warmup_given = warmup->count() > 0;
    if (opt.quiet) log::set_level(log::Level::Warn);
    if (opt.verbose) log::set_level(log::Level::Debug);
    if (opt.suite && !opt.sweep.empty()) {
        std::fprintf(stderr, "penumbra-flythrough: --suite and --sweep are separate modes\n");
        return 1;
    }
    if (opt.suite) return flythrough::run_suite(opt);
    if (!opt.sweep.empty()) return flythrough::run_sweep(opt);
    if (opt.scene.empty()) {
        std::fprintf(stderr, "penumbra-flythrough: --scene is required (or --suite, --sweep); "
                             "see --help\n");
        return 1;
    }
    return flythrough::run_single(opt);
}
