// inotify on directories. A file's events only refresh its timestamp in pending_; poll_at()
// hands out the paths that have been quiet for the debounce time, which coalesces bursts.
#include "penumbra/platform/file_watcher.hpp"

#include "penumbra/core/clock.hpp"
#include "penumbra/core/log.hpp"

#include <sys/inotify.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>

namespace penumbra::platform {
namespace fs = std::filesystem;

namespace {
// CLOSE_WRITE/MOVED_TO report a file; MOVED_FROM/DELETE withdraw a pending report (the temp
// file of a write-then-rename is gone by the time anyone would read it); CREATE finds new dirs.
constexpr uint32_t kWatchMask =
    IN_CLOSE_WRITE | IN_MOVED_TO | IN_MOVED_FROM | IN_DELETE | IN_CREATE | IN_ONLYDIR;
} // namespace

Result<std::unique_ptr<FileWatcher>> FileWatcher::create(std::vector<fs::path> dirs,
                                                         double debounce_ms) {
    if (debounce_ms < 0.0)
        return Error::make(Errc::InvalidArgument, "file watcher debounce {} ms is negative",
                           debounce_ms);
    const int fd = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (fd < 0) return Error::make(Errc::IoError, "inotify_init1 failed: {}", std::strerror(errno));
    std::unique_ptr<FileWatcher> w(new FileWatcher(fd, debounce_ms));
    for (const fs::path& d : dirs)
        if (Status s = w->add_directory(d); !s) return s.error();
    return w;
}

FileWatcher::~FileWatcher() {
    if (fd_ >= 0) close(fd_);
}

Status FileWatcher::add_directory(const fs::path& dir) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        return Error::make(Errc::FileNotFound, "{}: not a directory, cannot watch it",
                           dir.string());
    fs::path canon = fs::canonical(dir, ec);
    if (ec) return Error::make(Errc::IoError, "{}: {}", dir.string(), ec.message());
    for (const fs::path& r : roots_) {
        // Already inside a watched tree.
        auto [a, b] = std::mismatch(r.begin(), r.end(), canon.begin(), canon.end());
        if (a == r.end()) return {};
    }
    roots_.push_back(canon);
    return watch_tree(canon);
}

Status FileWatcher::watch_one(const fs::path& dir) {
    const int wd = inotify_add_watch(fd_, dir.c_str(), kWatchMask);
    if (wd < 0)
        return Error::make(Errc::IoError, "{}: inotify_add_watch failed: {}", dir.string(),
                           std::strerror(errno));
    watches_[wd] = dir;
    return {};
}

Status FileWatcher::watch_tree(const fs::path& dir) {
    if (Status s = watch_one(dir); !s) return s;
    std::error_code ec;
    for (fs::recursive_directory_iterator
             it(dir, fs::directory_options::skip_permission_denied, ec),
         end;
         !ec && it != end; it.increment(ec)) {
        if (it->is_directory(ec) && !it->is_symlink(ec))
            if (Status s = watch_one(it->path()); !s) return s;
    }
    return {};
}

void FileWatcher::read_events(double now) {
    // Large enough for many events; inotify never splits one.
    alignas(inotify_event) std::array<char, 16384> buf;
    for (;;) {
        const ssize_t n = read(fd_, buf.data(), buf.size());
        if (n <= 0) {
            if (n < 0 && errno == EINTR) continue;
            break; // EAGAIN: nothing more now
        }
        for (ssize_t off = 0; off < n;) {
            inotify_event ev;
            std::memcpy(&ev, buf.data() + off, sizeof ev);
            const char* name = buf.data() + off + sizeof(inotify_event);
            off += ssize_t(sizeof(inotify_event) + ev.len);
            if (ev.mask & IN_Q_OVERFLOW) {
                log::warn("platform", "inotify queue overflowed: some file changes were missed");
                continue;
            }
            if (ev.mask & IN_IGNORED) {
                watches_.erase(ev.wd);
                continue;
            }
            auto it = watches_.find(ev.wd);
            if (it == watches_.end() || ev.len == 0) continue;
            fs::path path = it->second / std::string(name);
            if (ev.mask & IN_ISDIR) {
                // A new directory: watch it, and report files already in it (mv of a tree).
                if (ev.mask & (IN_CREATE | IN_MOVED_TO)) {
                    if (Status s = watch_tree(path); !s)
                        log::warn("platform", "{}", s.error().message);
                    std::error_code ec;
                    for (fs::recursive_directory_iterator f(path, ec), end; !ec && f != end;
                         f.increment(ec))
                        if (f->is_regular_file(ec)) pending_[f->path().string()] = now;
                }
                continue;
            }
            if (ev.mask & (IN_CLOSE_WRITE | IN_MOVED_TO))
                pending_[path.string()] = now;
            else if (ev.mask & (IN_MOVED_FROM | IN_DELETE))
                pending_.erase(path.string());
        }
    }
}

std::vector<fs::path> FileWatcher::poll() {
    return poll_at(now_ms());
}

std::vector<fs::path> FileWatcher::poll_at(double now) {
    read_events(now);
    std::vector<fs::path> ready;
    for (auto it = pending_.begin(); it != pending_.end();) {
        if (now - it->second >= debounce_ms_) {
            ready.emplace_back(it->first);
            it = pending_.erase(it);
        } else {
            ++it;
        }
    }
    std::sort(ready.begin(), ready.end());
    return ready;
}

} // namespace penumbra::platform
