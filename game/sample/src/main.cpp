// penumbra-game: the playable sample. Cross a night field lit by moving orbs; their light burns
// the player's energy and their penumbra-wedge shadows are where it recharges. See README.md.
#include "game.hpp"
#include "options.hpp"

#include "penumbra/core/log.hpp"

#include <CLI/CLI.hpp>

#include <cstdlib>

using namespace penumbra;

namespace {

std::filesystem::path env_or(const char* name, const char* fallback) {
    if (const char* v = std::getenv(name); v && *v) return v;
    return fallback;
}

} // namespace

int main(int argc, char** argv) {
    game::Options opt;
    opt.content_dir = env_or("PENUMBRA_GAME_CONTENT_DIR", PENUMBRA_GENERATED_CONTENT_DIR);
    opt.shader_dir = env_or("PENUMBRA_SHADER_DIR", PENUMBRA_SHADER_DIR);
    opt.logic_module = env_or("PENUMBRA_GAME_LOGIC_MODULE", PENUMBRA_GAME_LOGIC_MODULE);
    bool no_hot_reload = false;
    CLI::App cli{"penumbra-game: cross the field in the shadows of moving orbs"};
    cli.add_option("--width", opt.width, "window (or headless image) width")
        ->check(CLI::Range(64, 8192))
        ->capture_default_str();
    cli.add_option("--height", opt.height, "window (or headless image) height")
        ->check(CLI::Range(64, 8192))
        ->capture_default_str();
    cli.add_flag("--headless", opt.headless, "no window: EGL offscreen (for --replay)");
    cli.add_flag("--fullscreen", opt.fullscreen, "start fullscreen (F11 toggles)");
    cli.add_flag("!--no-vsync", opt.vsync, "do not wait for vertical sync (V toggles)");
    cli.add_option("--record", opt.record, "write every step's input to FILE at exit");
    cli.add_option("--replay", opt.replay, "play the inputs recorded in FILE")
        ->check(CLI::ExistingFile);
    cli.add_option("--state-out", opt.state_out, "write the final game state as JSON");
    cli.add_option("--screenshot", opt.screenshot, "write the last frame as PNG at exit");
    cli.add_option("--screenshot-dir", opt.screenshot_dir, "where F12 writes screenshots")
        ->capture_default_str();
    cli.add_option("--frames", opt.frames, "stop after N frames (headless default: 600)")
        ->check(CLI::NonNegativeNumber);
    cli.add_option("--extra-frames", opt.extra_frames, "frames to keep running after a replay")
        ->check(CLI::NonNegativeNumber);
    cli.add_option("--dt", opt.dt, "fixed simulation step, seconds")
        ->check(CLI::Range(1e-3, 0.1))
        ->capture_default_str();
    cli.add_option("--render-scale", opt.render_scale,
                   "offscreen resolution relative to the window (default: 0.5 on llvmpipe, "
                   "else 1; headless runs render at --width x --height)")
        ->check(CLI::Range(0.25, 1.0));
    cli.add_option("--lights", opt.lights, "active orbs (2-4 in play)")
        ->check(CLI::Range(1, 4))
        ->capture_default_str();
    cli.add_option("--method", opt.method,
                   "shadows: wedges | exact (the visible fraction of each light) | hard | none")
        ->check(CLI::IsMember({"wedges", "exact", "hard", "none"}))
        ->capture_default_str();
    cli.add_flag("--li-half", opt.li_half,
                 "shadows (the LI pass) at half resolution, upsampled by nearest depth");
    cli.add_flag("--terrain-casts", opt.terrain_casts,
                 "let the terrain cast wedges too (many more wedges)");
    cli.add_flag("--debug", opt.debug, "open the debug overlay at start (F1)");
    cli.add_option("--content", opt.content_dir, "generated content (game_level.*, humanoid.gltf)");
    cli.add_option("--shaders", opt.shader_dir, "shader folder (content/shaders)");
    cli.add_flag("--quiet", opt.quiet, "warnings and errors only");
    cli.add_option("--logic-module", opt.logic_module, "game logic module to load and hot-reload");
    cli.add_flag("--no-hot-reload", no_hot_reload, "use the built-in game logic only");
    try {
        cli.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return cli.exit(e);
    }
    if (opt.quiet) log::set_level(log::Level::Warn);
    if (no_hot_reload) opt.logic_module.clear();
    return game::Game::run(opt);
}
