// Logging: a global sink table under one mutex. Formatting happens before the lock.
#include "penumbra/core/log.hpp"

#include <atomic>
#include <cstdio>
#include <utility>

namespace penumbra::log {
namespace {

struct State {
    std::mutex mutex;
    std::vector<std::pair<int, Sink>> sinks;
    int next_id = 1;
    std::atomic<bool> stderr_enabled{true};
    std::atomic<Level> level{Level::Info};
};

State& state() {
    static State s;
    return s;
}

} // namespace

std::string_view level_name(Level l) {
    switch (l) {
    case Level::Trace:
        return "trace";
    case Level::Debug:
        return "debug";
    case Level::Info:
        return "info";
    case Level::Warn:
        return "warn";
    case Level::Error:
        return "error";
    case Level::Off:
        return "off";
    }
    return "?";
}

void set_level(Level l) {
    state().level.store(l);
}
Level level() {
    return state().level.load(std::memory_order_relaxed);
}

int add_sink(Sink sink) {
    auto& s = state();
    std::lock_guard lock(s.mutex);
    int id = s.next_id++;
    s.sinks.emplace_back(id, std::move(sink));
    return id;
}

void remove_sink(int id) {
    auto& s = state();
    std::lock_guard lock(s.mutex);
    std::erase_if(s.sinks, [id](const auto& p) { return p.first == id; });
}

void set_stderr_enabled(bool enabled) {
    state().stderr_enabled.store(enabled);
}

void write(Level l, std::string_view channel, std::string message) {
    auto& s = state();
    if (l < s.level.load(std::memory_order_relaxed)) return;
    Record record{l, std::string(channel), std::move(message)};
    std::lock_guard lock(s.mutex);
    if (s.stderr_enabled.load()) {
        std::fprintf(stderr, "[%s] %s: %s\n", level_name(l).data(), record.channel.c_str(),
                     record.message.c_str());
    }
    for (auto& [id, sink] : s.sinks)
        sink(record);
}

Capture::Capture(bool silence_stderr) {
    if (silence_stderr && state().stderr_enabled.load()) {
        set_stderr_enabled(false);
        restored_stderr_ = true;
    }
    sink_id_ = add_sink([this](const Record& r) {
        std::lock_guard lock(mutex_);
        records_.push_back(r);
    });
}

Capture::~Capture() {
    remove_sink(sink_id_);
    if (restored_stderr_) set_stderr_enabled(true);
}

std::vector<Record> Capture::records() const {
    std::lock_guard lock(mutex_);
    return records_;
}

bool Capture::contains(std::string_view needle, Level at_least) const {
    std::lock_guard lock(mutex_);
    for (const auto& r : records_)
        if (r.level >= at_least && r.message.find(needle) != std::string::npos) return true;
    return false;
}

size_t Capture::count(Level at_least) const {
    std::lock_guard lock(mutex_);
    size_t n = 0;
    for (const auto& r : records_)
        n += r.level >= at_least;
    return n;
}

} // namespace penumbra::log
