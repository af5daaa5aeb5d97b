// The main loop. Owns the GL context (window or headless), the ECS registry, two schedulers and
// the job system. A frame: poll input, run the fixed-step simulation schedule as many times as
// the elapsed time asks (at most max_steps_per_frame, so a slow frame cannot spiral), run the
// per-frame schedule once, call the frame callback (render), present, reset the frame arena.
// Headless runs and replays set `fixed_frame_time` so every frame advances exactly one step:
// the run is repeatable regardless of how long frames take.
#pragma once

#include "penumbra/core/arena.hpp"
#include "penumbra/core/error.hpp"
#include "penumbra/core/jobs.hpp"
#include "penumbra/ecs/registry.hpp"
#include "penumbra/ecs/scheduler.hpp"
#include "penumbra/platform/context.hpp"

#include <functional>
#include <memory>

namespace penumbra::app {

struct AppDesc {
    platform::ContextDesc context;
    double fixed_dt = 1.0 / 60.0; // simulation step, seconds
    int max_steps_per_frame = 4;
    bool fixed_frame_time = false; // each frame = one step (deterministic headless runs)
    int workers = -1;              // job-system threads (-1: cores - 1)
    // SIGINT and SIGTERM end the loop like closing the window (the program's own shutdown runs:
    // screenshots, reports). Process-wide, so only a program's own App asks for it.
    bool quit_on_signals = false;
    // Freed memory stays in the process for the next frame (platform::retain_freed_memory):
    // on llvmpipe the heap's trimming cost up to half the frame. Process-wide, like the above.
    bool retain_heap = false;
};

// What the frame callback gets.
struct FrameInfo {
    uint64_t index = 0;
    double sim_time = 0.0; // seconds of simulation so far
    double frame_dt = 0.0; // wall (or fixed) time of this frame
    int steps = 0;         // fixed steps run this frame
    double alpha = 0.0;    // fraction of a step left over (for interpolation)
};

class App {
public:
    static Result<std::unique_ptr<App>> create(const AppDesc& desc);
    ~App();

    platform::Context& context() { return *context_; }
    ecs::Registry& registry() { return registry_; }
    // Phases "input", "simulate", "animate" run at the fixed step; "frame" runs once a frame.
    ecs::Scheduler& fixed_schedule() { return fixed_; }
    ecs::Scheduler& frame_schedule() { return frame_; }
    JobSystem& jobs() { return *jobs_; }
    FrameArena& arena() { return arena_; }
    const AppDesc& desc() const { return desc_; }

    // One frame; returns false once the window asked to close (or request_quit(), or a signal
    // with quit_on_signals).
    bool frame(const std::function<void(const FrameInfo&)>& render);
    void request_quit() { quit_ = true; }
    const FrameInfo& last_frame() const { return info_; }

private:
    App() = default;
    AppDesc desc_;
    std::unique_ptr<platform::Context> context_;
    std::unique_ptr<JobSystem> jobs_;
    ecs::Registry registry_;
    ecs::Scheduler fixed_, frame_;
    FrameArena arena_;
    FrameInfo info_;
    double accumulator_ = 0.0;
    double last_wall_ = -1.0;
    bool quit_ = false;
};

} // namespace penumbra::app
