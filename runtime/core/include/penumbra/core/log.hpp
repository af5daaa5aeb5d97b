// Levelled logging with pluggable sinks. Tests capture records with log::Capture and assert on
// them; the default sink writes to stderr. Thread-safe: jobs may log.
#pragma once

#include <fmt/format.h>

#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace penumbra::log {

enum class Level { Trace = 0, Debug, Info, Warn, Error, Off };

std::string_view level_name(Level level);

struct Record {
    Level level;
    std::string channel; // subsystem, e.g. "gpu", "assets", "shadow"
    std::string message;
};

using Sink = std::function<void(const Record&)>;

// Records below this level are dropped before formatting.
void set_level(Level level);
Level level();
inline bool enabled(Level l) {
    return l >= level();
}

// Sinks receive every record that passes the level; returns an id for remove_sink.
int add_sink(Sink sink);
void remove_sink(int id);
// The stderr sink is on by default; tests that capture may silence it.
void set_stderr_enabled(bool enabled);

void write(Level level, std::string_view channel, std::string message);

template <class... Args>
void trace(std::string_view ch, fmt::format_string<Args...> f, Args&&... a) {
    if (enabled(Level::Trace)) write(Level::Trace, ch, fmt::format(f, std::forward<Args>(a)...));
}
template <class... Args>
void debug(std::string_view ch, fmt::format_string<Args...> f, Args&&... a) {
    if (enabled(Level::Debug)) write(Level::Debug, ch, fmt::format(f, std::forward<Args>(a)...));
}
template <class... Args>
void info(std::string_view ch, fmt::format_string<Args...> f, Args&&... a) {
    if (enabled(Level::Info)) write(Level::Info, ch, fmt::format(f, std::forward<Args>(a)...));
}
template <class... Args>
void warn(std::string_view ch, fmt::format_string<Args...> f, Args&&... a) {
    if (enabled(Level::Warn)) write(Level::Warn, ch, fmt::format(f, std::forward<Args>(a)...));
}
template <class... Args>
void error(std::string_view ch, fmt::format_string<Args...> f, Args&&... a) {
    if (enabled(Level::Error)) write(Level::Error, ch, fmt::format(f, std::forward<Args>(a)...));
}

// Collects every record written while it lives (RAII). Used by tests to assert on messages.
class Capture {
public:
    explicit Capture(bool silence_stderr = true);
    ~Capture();
    Capture(const Capture&) = delete;
    Capture& operator=(const Capture&) = delete;

    std::vector<Record> records() const;
    // True when some record at `level` or above contains `needle`.
    bool contains(std::string_view needle, Level at_least = Level::Trace) const;
    size_t count(Level at_least) const;

private:
    mutable std::mutex mutex_;
    std::vector<Record> records_;
    int sink_id_ = -1;
    bool restored_stderr_ = false;
};

} // namespace penumbra::log
