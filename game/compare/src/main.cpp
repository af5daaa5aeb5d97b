// penumbra-compare: renders one scene and camera with every shadow method at one resolution and
// measures each against the Heckbert/Herf reference (per light and for the 255/n mix: LI images,
// |method − reference| heat maps, a JSON + Markdown table of the image_metrics.hpp statistics,
// each method's frame and shadow-pass time, all in one run); --pcss-sweep tunes PCSS against the
// same reference; --figures reproduces the paper's Fig. 7, 11, 12, 13 and 16.
#include "commands.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>

using namespace penumbra::compare;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
    CompareArgs opt;
    std::vector<fs::path> sweep;
    bool figures = false;
    fs::path content = PENUMBRA_CONTENT_BUILD_DIR;
    CLI::App cli{"penumbra-compare: every shadow method against the Heckbert/Herf reference"};
    cli.add_option("--scene", opt.scene, "glTF 2.0 scene (the comparison table)");
    cli.add_option("--camera", opt.camera, "camera node name (framed from bounds when absent)");
    cli.add_option(
           "--size",
           [&](const std::vector<std::string>& v) {
               opt.width = std::stoi(v.at(0)), opt.height = std::stoi(v.at(1));
               return opt.width > 0 && opt.height > 0 && opt.width <= 8192 && opt.height <= 8192;
           },
           "width height")
        ->expected(2);
    cli.add_option("--reference-samples", opt.reference_samples,
                   "Heckbert/Herf reference samples per light")
        ->check(CLI::Range(1, 4096));
    cli.add_option("--methods", opt.methods,
                   "methods to compare (wedges wedges:falloff hard hh:N pcss none)");
    cli.add_option("--frames", opt.frames, "timed frames per method")->check(CLI::Range(1, 1000));
    cli.add_option("--out", opt.out, "output directory");
    cli.add_option("--pcss-sweep", sweep, "sweep PCSS parameters on these scenes instead");
    cli.add_flag("--figures", figures, "write the paper's figures into --out instead");
    cli.add_option("--content", content, "generated scenes for --figures")->capture_default_str();
    CLI11_PARSE(cli, argc, argv);
    try {
        if (figures) return run_figures(content, opt);
        if (!sweep.empty()) return run_pcss_sweep(sweep, opt);
        if (opt.scene.empty()) {
            std::fputs("penumbra-compare: --scene, --pcss-sweep or --figures is required\n",
                       stderr);
            return 2;
        }
        return run_compare(opt);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "penumbra-compare: %s\n", e.what());
        return 1;
    }
}
