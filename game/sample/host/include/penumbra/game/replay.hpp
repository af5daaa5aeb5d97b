// Input recording and replay. A recording is the exact GameInput of every fixed step, grouped by
// the rendered frame it ran in (why: game/sample/README.md, "Fixed step, repeatable replays"),
// plus the switches that change gameplay (light count, radius scale, shadow method, falloff) when
// they change. Text, one line per step, floats printed so they read back exactly:
//
//   penumbra-game-replay 1
//   dt 0.016666666666666666
//   s <frame> <move_x> <move_y> <look_x> <look_y> <run> <jump> <pause> <restart>
//   c <frame> <light_count> <radius_scale> <method> [<falloff 0|1>]
//
// <method> is a shadow-method name (penumbra/shadow/method.hpp) or a number (0 wedges, 1 hard,
// 2 none); a missing <falloff> reads as 0. The writer always writes the name and the falloff.
#pragma once

#include "penumbra/core/error.hpp"
#include "penumbra/game/logic.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace penumbra::game {

struct ReplayConfig {
    int light_count = 3;
    float radius_scale = 1.0f;
    std::string method = "wedges"; // a shadow-method name
    bool falloff = true;           // s' = 3s^2 - 2s^3 (the gameplay's visibility query uses it)
    bool operator==(const ReplayConfig&) const = default;
};

struct ReplayFrame {
    uint64_t frame = 0;
    std::optional<ReplayConfig> config; // applied before the frame's steps
    std::vector<GameInput> steps;
};

struct Replay {
    double dt = 1.0 / 60.0;
    std::vector<ReplayFrame> frames; // in order, frame numbers strictly increasing
    size_t step_count() const;
};

std::string format_replay(const Replay& r);
Result<Replay> parse_replay(std::string_view text, const std::string& name);
Result<Replay> load_replay(const std::filesystem::path& file);
Status save_replay(const std::filesystem::path& file, const Replay& r);

// Appends steps as they run (records a live session).
class ReplayRecorder {
public:
    explicit ReplayRecorder(double dt) { replay_.dt = dt; }
    void config(uint64_t frame, const ReplayConfig& c);
    void step(uint64_t frame, const GameInput& in);
    const Replay& replay() const { return replay_; }

private:
    ReplayFrame& frame_entry(uint64_t frame);
    Replay replay_;
};

} // namespace penumbra::game
