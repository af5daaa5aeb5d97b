// Per-pass GPU timing, labelled by how it was measured. Two modes:
//  - TimingMode::TimerQuery: one GL_TIME_ELAPSED query per pass in a ring of frames; a frame's
//    results are read `latency` frames later and only when GL_QUERY_RESULT_AVAILABLE says so, so
//    timing never stalls the pipeline (a frame not ready by then is dropped and counted).
//  - TimingMode::Finish: glFinish before and after each pass and the CPU clock between. It
//    serializes the GPU; it is what works on llvmpipe, whose GL_TIME_ELAPSED misses raster work.
// Every PassTime carries source "timer-query" or "glFinish-wall" so a figure is never unlabelled.
// Passes do not nest (GL_TIME_ELAPSED queries cannot).
#pragma once

#include "penumbra/gpu/query.hpp"

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace penumbra::gpu {

enum class TimingMode { TimerQuery, Finish };

std::string_view timing_source(TimingMode mode); // "timer-query" or "glFinish-wall"

struct PassTime {
    std::string name;
    double ms = 0.0;        // the latest completed frame's figure
    std::string source;     // "timer-query" or "glFinish-wall"
    double median_ms = 0.0; // median over the last `history` completed frames
    int samples = 0;        // how many frames the median covers
};

struct PassTimerOptions {
    TimingMode mode = TimingMode::TimerQuery;
    int latency = 3;  // frames between issuing and reading queries (≥ 3 by design)
    int history = 60; // frames kept per pass for the median
};

class PassTimer {
public:
    explicit PassTimer(PassTimerOptions options = {});
    explicit PassTimer(TimingMode mode) : PassTimer(PassTimerOptions{mode}) {}

    void begin(std::string_view name);
    void end();
    void end_frame();

    // The latest completed frame's passes, in issue order (empty until one completed).
    std::vector<PassTime> latest() const;
    // Median over the last `history` completed frames of one pass.
    std::optional<double> median_ms(std::string_view name) const;

    TimingMode mode() const { return options_.mode; }
    void set_mode(TimingMode mode); // drops pending queries and history
    std::string_view source() const { return timing_source(options_.mode); }
    uint64_t frames_completed() const { return frames_completed_; }
    uint64_t frames_dropped() const { return frames_dropped_; } // results not ready in time
    bool in_pass() const { return in_pass_; }

private:
    struct Pending {
        std::string name;
        Query query;
        double wall_ms = 0.0; // Finish mode
    };
    struct Slot {
        std::vector<Pending> passes;
        size_t used = 0;
        bool issued = false;
    };
    struct History {
        std::string name;
        std::deque<double> values;
    };
    void complete(const std::vector<std::pair<std::string, double>>& frame);
    void harvest(Slot& slot);
    History& history_for(const std::string& name);

    PassTimerOptions options_;
    std::vector<Slot> ring_;
    size_t frame_ = 0; // slot being written
    bool in_pass_ = false;
    double pass_start_ms_ = 0.0;
    std::vector<std::pair<std::string, double>> latest_;
    std::vector<History> history_;
    uint64_t frames_completed_ = 0, frames_dropped_ = 0;
};

} // namespace penumbra::gpu
