// Monotonic time for frame timing and profiling (steady_clock, milliseconds as double).
#pragma once

#include <chrono>

namespace penumbra {

using SteadyClock = std::chrono::steady_clock;

inline double now_ms() {
    return std::chrono::duration<double, std::milli>(SteadyClock::now().time_since_epoch()).count();
}

// Measures elapsed wall time from construction or the last restart().
class Stopwatch {
public:
    Stopwatch() : start_(SteadyClock::now()) {}
    void restart() { start_ = SteadyClock::now(); }
    double elapsed_ms() const {
        return std::chrono::duration<double, std::milli>(SteadyClock::now() - start_).count();
    }

private:
    SteadyClock::time_point start_;
};

} // namespace penumbra
