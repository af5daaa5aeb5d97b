// penumbra-view: open any glTF and look at its soft shadows. See README.md.
#include "viewer.hpp"

#include "penumbra/core/log.hpp"
#include "penumbra/shadow/method.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <map>

using namespace penumbra;

int main(int argc, char** argv) {
    viewer::ViewerOptions opt;
    const char* shaders = std::getenv("PENUMBRA_SHADER_DIR");
    opt.shader_dir = shaders && *shaders ? shaders : PENUMBRA_SHADER_DIR;
    std::vector<int> size;
    std::string li_mode = "per-light";
    bool quiet = false;
    CLI::App cli{"penumbra-view: any glTF's penumbra-wedge soft shadows, on a ground, under lights "
                 "you can move"};
    cli.add_option("file", opt.file, "a .gltf or .glb file (or drop one on the window)");
    cli.add_flag("--headless", opt.headless, "no window: EGL offscreen (with --screenshot)");
    cli.add_option("--screenshot", opt.screenshot, "write the last frame as PNG at exit");
    cli.add_option("--frames", opt.frames, "stop after N frames (headless default: 3)")
        ->check(CLI::PositiveNumber);
    cli.add_option("--size", size, "image or window size W H")
        ->expected(2)
        ->check(CLI::Range(16, 8192));
    cli.add_option("--method", opt.method,
                   "shadow method: " + std::string(shadow::kShadowMethodNames));
    cli.add_option("--li-mode", li_mode, "per-light (each light its own LI) or mix (255/n)")
        ->check(CLI::IsMember({"per-light", "mix"}));
    cli.add_flag("--falloff", opt.falloff, "the smooth falloff s' = 3s^2 - 2s^3");
    const std::map<std::string, viewer::GroundMode> grounds = {{"auto", viewer::GroundMode::Auto},
                                                               {"on", viewer::GroundMode::On},
                                                               {"off", viewer::GroundMode::Off}};
    cli.add_option("--ground", opt.ground,
                   "ground receiver under the model: auto (when the file has none), on, off")
        ->transform(CLI::CheckedTransformer(grounds));
    cli.add_option("--state-out", opt.state_out, "write camera, lights and message as JSON");
    cli.add_option("--shaders", opt.shader_dir, "shader folder (content/shaders)");
    cli.add_flag("!--no-vsync", opt.vsync, "do not wait for vertical sync");
    cli.add_flag("--quiet", quiet, "warnings and errors only");
    try {
        cli.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return cli.exit(e);
    }
    if (quiet) log::set_level(log::Level::Warn);
    if (size.size() == 2) opt.width = size[0], opt.height = size[1];
    opt.per_light = li_mode == "per-light";
    if (auto m = shadow::parse_shadow_method(opt.method); !m) {
        std::fprintf(stderr, "penumbra-view: --method: %s\n", m.error().message.c_str());
        return 2;
    }
    if (opt.headless && opt.file.empty()) {
        std::fprintf(stderr, "penumbra-view: --headless needs a FILE to show\n");
        return 2;
    }
    auto v = viewer::Viewer::create(opt);
    if (!v) {
        std::fprintf(stderr, "penumbra-view: %s\n", v.error().message.c_str());
        if (v.error().code == Errc::NoDisplay)
            std::fprintf(stderr, "penumbra-view: no display: run under xvfb-run, or --headless "
                                 "--screenshot out.png\n");
        return v.error().code == Errc::NoDisplay ? 3 : 1;
    }
    if (!opt.file.empty()) {
        auto s = (*v)->open(opt.file);
        // Headless there is no window to show the message in: a bad file is a failed run.
        if (!s && opt.headless) {
            std::fprintf(stderr, "penumbra-view: %s\n", s.error().message.c_str());
            return 1;
        }
    }
    return (*v)->run();
}
