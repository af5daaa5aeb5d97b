#include "penumbra/app/app.hpp"

#include "penumbra/core/clock.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/gpu/debug.hpp"
#include "penumbra/platform/heap.hpp"

#include <algorithm>
#include <atomic>
#include <csignal>

namespace penumbra::app {

namespace {

std::atomic<bool> g_signalled{false};
extern "C" void on_quit_signal(int) {
    g_signalled = true;
}

} // namespace

App::~App() = default;

Result<std::unique_ptr<App>> App::create(const AppDesc& desc) {
    std::unique_ptr<App> app(new App());
    app->desc_ = desc;
    if (desc.quit_on_signals) {
        std::signal(SIGTERM, on_quit_signal);
        std::signal(SIGINT, on_quit_signal);
    }
    // Refused under a sanitizer's allocator, for one: a speed policy, not worth a warning.
    if (desc.retain_heap && !platform::retain_freed_memory())
        log::debug("app", "the heap's thresholds were not taken: freed memory goes back to the OS");
    auto ctx = platform::Context::create(desc.context);
    if (!ctx) return ctx.error();
    app->context_ = std::move(*ctx);
    gpu::install_debug_output();
    log::info("app", "{} context: {} ({})", app->context_->headless() ? "headless EGL" : "window",
              app->context_->renderer_string(), app->context_->version_string());
    app->jobs_ = std::make_unique<JobSystem>(desc.workers);
    for (const char* phase : {"input", "simulate", "animate"})
        app->fixed_.add_phase(phase);
    app->frame_.add_phase("frame");
    return app;
}

bool App::frame(const std::function<void(const FrameInfo&)>& render) {
    arena_.reset();
    context_->poll_events();
    if (desc_.quit_on_signals && g_signalled) quit_ = true;
    if (context_->should_close() || quit_) return false;

    double now = now_ms() / 1000.0;
    double dt = desc_.fixed_frame_time ? desc_.fixed_dt
                                       : (last_wall_ < 0.0 ? desc_.fixed_dt : now - last_wall_);
    last_wall_ = now;
    dt = std::clamp(dt, 0.0, 0.25); // a debugger pause is not a quarter-hour of simulation

    accumulator_ += dt;
    int steps = 0;
    while (accumulator_ + 1e-9 >= desc_.fixed_dt && steps < desc_.max_steps_per_frame) {
        fixed_.run(registry_, desc_.fixed_dt);
        accumulator_ -= desc_.fixed_dt;
        info_.sim_time += desc_.fixed_dt;
        ++steps;
    }
    if (steps == desc_.max_steps_per_frame) accumulator_ = std::min(accumulator_, desc_.fixed_dt);
    frame_.run(registry_, dt);

    info_.frame_dt = dt;
    info_.steps = steps;
    info_.alpha = accumulator_ / desc_.fixed_dt;
    if (render) render(info_);
    context_->swap_buffers();
    ++info_.index;
    return !(context_->should_close() || quit_);
}

} // namespace penumbra::app
