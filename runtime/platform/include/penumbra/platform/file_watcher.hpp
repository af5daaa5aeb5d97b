// Watches directories (recursively) with inotify and reports files that were written: in-place
// writes end with IN_CLOSE_WRITE, renames onto a name (mv, sed -i, atomic writes) with
// IN_MOVED_TO. Events are debounced: a path is reported once it has been quiet for debounce_ms,
// so an editor's burst of writes is one change. A pending path that is then renamed away or
// deleted is withdrawn (the temporary of a write-then-rename is never reported). Directories
// created or moved in later are watched too.
// Watches are on directories, never on files, because a watch on a file dies when it is renamed
// over. Linux only. Not thread-safe: poll from one thread.
#pragma once

#include "penumbra/core/error.hpp"

#include <filesystem>
#include <memory>
#include <unordered_map>
#include <vector>

namespace penumbra::platform {

class FileWatcher {
public:
    // Every dir must exist (Errc::FileNotFound otherwise); paths are made absolute and canonical.
    static Result<std::unique_ptr<FileWatcher>> create(std::vector<std::filesystem::path> dirs,
                                                       double debounce_ms = 50.0);
    ~FileWatcher();
    FileWatcher(const FileWatcher&) = delete;
    FileWatcher& operator=(const FileWatcher&) = delete;

    // Adds another directory tree to watch (no-op when already watched).
    Status add_directory(const std::filesystem::path& dir);

    // Non-blocking: the files (absolute, canonical directory + name) whose last event is at least
    // debounce_ms old, each once, sorted.
    std::vector<std::filesystem::path> poll();
    // The same with an explicit clock (milliseconds, as penumbra::now_ms()), so tests of the
    // debounce are deterministic.
    std::vector<std::filesystem::path> poll_at(double now_ms);

    // Files seen but not yet quiet long enough.
    size_t pending() const { return pending_.size(); }
    double debounce_ms() const { return debounce_ms_; }
    const std::vector<std::filesystem::path>& directories() const { return roots_; }

private:
    FileWatcher(int fd, double debounce_ms) : fd_(fd), debounce_ms_(debounce_ms) {}
    Status watch_tree(const std::filesystem::path& dir);
    Status watch_one(const std::filesystem::path& dir);
    void read_events(double now_ms);

    int fd_ = -1;
    double debounce_ms_;
    std::vector<std::filesystem::path> roots_;
    std::unordered_map<int, std::filesystem::path> watches_; // watch descriptor → directory
    std::unordered_map<std::string, double> pending_;        // path → time of its last event
};

} // namespace penumbra::platform
