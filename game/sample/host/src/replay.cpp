#include "penumbra/game/replay.hpp"

#include "penumbra/core/file.hpp"
#include "penumbra/shadow/method.hpp"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

namespace penumbra::game {

namespace {

// A method field: a shadow-method name, or a number (0 wedges, 1 hard, 2 none).
bool read_method(std::string& method) {
    static constexpr const char* kNumbered[] = {"wedges", "hard", "none"};
    if (method.size() == 1 && method[0] >= '0' && method[0] <= '2') {
        method = kNumbered[method[0] - '0'];
        return true;
    }
    return shadow::parse_shadow_method(method).has_value();
}

} // namespace

size_t Replay::step_count() const {
    size_t n = 0;
    for (const auto& f : frames)
        n += f.steps.size();
    return n;
}

std::string format_replay(const Replay& r) {
    std::string out = fmt::format("penumbra-game-replay 1\ndt {:.17g}\n", r.dt);
    for (const auto& f : r.frames) {
        if (f.config)
            out += fmt::format("c {} {} {:.9g} {} {}\n", f.frame, f.config->light_count,
                               f.config->radius_scale, f.config->method, int(f.config->falloff));
        for (const auto& s : f.steps)
            out += fmt::format("s {} {:.9g} {:.9g} {:.9g} {:.9g} {} {} {} {}\n", f.frame, s.move_x,
                               s.move_y, s.look_x, s.look_y, int(s.run), int(s.jump), int(s.pause),
                               int(s.restart));
    }
    return out;
}

Result<Replay> parse_replay(std::string_view text, const std::string& name) {
    std::istringstream in{std::string(text)};
    std::string line;
    int n = 0;
    auto fail = [&](const char* what) {
        return Error::make(Errc::ParseError, "{}:{}: {}", name, n, what);
    };
    Replay r;
    if (!std::getline(in, line) || (++n, line != "penumbra-game-replay 1"))
        return Error::make(Errc::ParseError, "{}:1: not a penumbra-game-replay 1 file", name);
    while (std::getline(in, line)) {
        ++n;
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ls(line);
        std::string tag;
        ls >> tag;
        if (tag == "dt") {
            if (!(ls >> r.dt) || !std::isfinite(r.dt) || r.dt <= 0.0 || r.dt > 1.0)
                return fail("dt must be in (0, 1] seconds");
            continue;
        }
        uint64_t frame = 0;
        if ((tag != "s" && tag != "c") || !(ls >> frame)) return fail("expected 's' or 'c' line");
        if (!r.frames.empty() && frame < r.frames.back().frame)
            return fail("frame numbers must not decrease");
        if (r.frames.empty() || r.frames.back().frame != frame) r.frames.push_back({frame, {}, {}});
        ReplayFrame& f = r.frames.back();
        if (tag == "c") {
            ReplayConfig c;
            if (!(ls >> c.light_count >> c.radius_scale >> c.method) || c.light_count < 0 ||
                c.light_count > int(kGameMaxLights) || !std::isfinite(c.radius_scale) ||
                c.radius_scale < 0.0f || !read_method(c.method))
                return fail("bad 'c' line: c <frame> <lights 0-4> <radius_scale> <method name> "
                            "[<falloff 0|1>]");
            std::string falloff;
            ls >> falloff;
            if (falloff != "" && falloff != "0" && falloff != "1")
                return fail("bad 'c' line: the falloff field is 0 or 1");
            c.falloff = falloff == "1"; // absent: off
            if (!f.steps.empty()) return fail("'c' must come before the frame's steps");
            f.config = c;
            continue;
        }
        GameInput s{};
        int run, jump, pause, restart;
        if (!(ls >> s.move_x >> s.move_y >> s.look_x >> s.look_y >> run >> jump >> pause >>
              restart))
            return fail(
                "bad 's' line: s <frame> <mx> <my> <lx> <ly> <run> <jump> <pause> <restart>");
        for (float v : {s.move_x, s.move_y, s.look_x, s.look_y})
            if (!std::isfinite(v)) return fail("non-finite input value");
        if (std::abs(s.move_x) > 1.0f || std::abs(s.move_y) > 1.0f)
            return fail("move axes must be in [-1, 1]");
        s.run = run != 0, s.jump = jump != 0, s.pause = pause != 0, s.restart = restart != 0;
        f.steps.push_back(s);
    }
    return r;
}

Result<Replay> load_replay(const std::filesystem::path& file) {
    auto text = file::read_text(file);
    if (!text) return text.error();
    return parse_replay(*text, file.string());
}

Status save_replay(const std::filesystem::path& file, const Replay& r) {
    return file::write_atomic(file, format_replay(r));
}

ReplayFrame& ReplayRecorder::frame_entry(uint64_t frame) {
    if (replay_.frames.empty() || replay_.frames.back().frame != frame)
        replay_.frames.push_back({frame, {}, {}});
    return replay_.frames.back();
}

void ReplayRecorder::config(uint64_t frame, const ReplayConfig& c) {
    ReplayFrame& f = frame_entry(frame);
    if (!f.steps.empty()) { // a change after this frame's steps applies from the next frame
        replay_.frames.push_back({frame + 1, c, {}});
        return;
    }
    f.config = c;
}

void ReplayRecorder::step(uint64_t frame, const GameInput& in) {
    frame_entry(frame).steps.push_back(in);
}

} // namespace penumbra::game
