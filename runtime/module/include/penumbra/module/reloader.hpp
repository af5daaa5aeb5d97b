// Hot reload of one shared library that exports a C entry point returning a versioned table
// (any struct whose first member is a uint32_t ABI version). The Reloader watches the build
// output, copies each new build to a versioned name, loads it beside the running one, checks the
// entry symbol, the ABI version and the host's own validation, then swaps: detach (the host
// removes everything that points into the old table) and attach the new one.
//
// The new library is on probation for its first `probation_frames` frames: calls into it made
// through call() run under the crash guard (crash_guard.hpp), and the previous library stays
// mapped. A fault rolls back at the next update() to the previous library, the last good one;
// when probation ends the previous library is closed and the Reloader checks in /proc/self/maps
// that it is really unmapped. Every rejection and rollback is logged (channel "module") with the
// reason; the game keeps running the last good code.
//
// Driving it: call update() once per frame, outside any scheduler run (it registers and removes
// systems); make every call into the table through call(). Not thread-safe.
#pragma once

#include "penumbra/core/error.hpp"
#include "penumbra/module/crash_guard.hpp"
#include "penumbra/module/library.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace penumbra::platform {
class FileWatcher;
}

namespace penumbra::module {

struct ReloaderDesc {
    std::filesystem::path library; // the build output; its directory is watched
    std::string entry_symbol;      // extern "C" const <Table>* entry(void)
    uint32_t abi_version = 0;      // required value of the table's first uint32_t
    // Where versioned copies go. Empty: a fresh directory under $TMPDIR, removed at destruction.
    std::filesystem::path cache_dir;
    bool watch = true;          // inotify on the library's directory (FileWatcher)
    double debounce_ms = 50.0;  // quiet time before a written file counts as complete
    int probation_frames = 5;   // update()s with guarded calls before a library counts as good
    bool guard_always = false;  // keep the crash guard after probation (a few syscalls per call)
    bool skip_identical = true; // a build with the same bytes as the running one is not reloaded
};

// The host's side of a swap. All optional; a table stays live from attach() to detach().
struct ReloaderHooks {
    // Check a table whose ABI version matched (null function pointers, sizes); an error rejects.
    std::function<Status(const void* table)> validate;
    // Make the table live: register its systems. An error rejects the library.
    std::function<Status(const void* table)> attach;
    // Remove everything that points into the table's library; runs before its dlclose.
    std::function<void(const void* table)> detach;
};

enum class UpdateResult {
    Idle,       // nothing happened
    Loaded,     // a new library is live (on probation)
    Unchanged,  // the build output changed on disk but has the bytes already running
    Rejected,   // the new library failed to load or validate; the old one keeps running
    RolledBack, // the new library faulted on probation; the previous one is live again
    Promoted,   // probation passed; the previous library was closed
};
const char* to_string(UpdateResult r);

enum class CallResult { Ran, Faulted, Skipped /* no live library, or it already faulted */ };

struct ReloadStats {
    uint64_t loads = 0;        // libraries made live (first load included)
    uint64_t rejected = 0;     // failed dlopen / symbol / ABI / validate / attach
    uint64_t rollbacks = 0;    // faults on probation
    uint64_t closed = 0;       // libraries closed
    uint64_t still_mapped = 0; // closed libraries still found in /proc/self/maps
    std::string last_error;    // why the last rejection or rollback happened
    double last_load_ms = 0.0; // read + copy + dlopen + checks + attach
    // File written (its mtime) → first call into the new code; negative until measured.
    double last_latency_ms = -1.0;
    uint64_t latency_version = 0; // the version last_latency_ms was measured for
};

class Reloader {
public:
    // Sets up the cache directory and the watcher; does not load (call load()).
    static Result<std::unique_ptr<Reloader>> create(ReloaderDesc desc, ReloaderHooks hooks = {});
    ~Reloader(); // detaches and closes everything, removes the copies
    Reloader(const Reloader&) = delete;
    Reloader& operator=(const Reloader&) = delete;

    // Loads desc.library now (the first load, or a forced reload). On an error the running
    // library, if any, stays live.
    Status load();
    // Rolls back after a fault, polls the watcher and loads a changed build, counts probation.
    UpdateResult update();
    // Detaches and closes the live and previous libraries (nothing live afterwards).
    void unload();

    // Runs f (which calls into the table) under the guard while on probation. After a fault no
    // further calls run until update() rolled back.
    template <class F>
    CallResult call(F&& f) {
        if (!current_ || faulted_) return CallResult::Skipped;
        note_call();
        if (!guarding()) {
            f();
            return CallResult::Ran;
        }
        const Fault fault = guarded(f);
        if (fault.signal == 0) return CallResult::Ran;
        on_fault(fault);
        return CallResult::Faulted;
    }

    bool active() const { return current_ && !faulted_; }
    const void* table() const { return current_ ? current_->table : nullptr; }
    template <class T>
    const T* table_as() const {
        return static_cast<const T*>(table());
    }
    // Sequence number of the live copy (1 for the first load); 0 when none.
    uint64_t version() const { return current_ ? current_->seq : 0; }
    bool on_probation() const { return current_ && probation_left_ > 0; }
    bool guarding() const { return desc_.guard_always || on_probation(); }
    // The versioned copy that is live, and the previous one kept for rollback (empty if none).
    std::filesystem::path current_copy() const;
    std::filesystem::path previous_copy() const;
    const ReloadStats& stats() const { return stats_; }
    const ReloaderDesc& desc() const { return desc_; }

private:
    struct Loaded {
        Library lib;
        const void* table = nullptr;
        uint64_t seq = 0;
        uint64_t hash = 0;
        std::filesystem::path copy;
    };

    Reloader() = default;
    Status reject(Error e);
    void retire(std::unique_ptr<Loaded>& l); // close, check unmapped, delete the copy
    void detach(const Loaded& l);
    Status attach(const Loaded& l);
    void note_call();
    void on_fault(const Fault& f);
    void promote();

    ReloaderDesc desc_;
    ReloaderHooks hooks_;
    std::unique_ptr<platform::FileWatcher> watcher_;
    std::filesystem::path watched_; // canonical path of desc_.library
    bool own_cache_dir_ = false;
    std::unique_ptr<Loaded> current_, previous_;
    uint64_t seq_ = 0;
    int probation_left_ = 0;
    bool called_ = false; // call() since the last update()
    bool faulted_ = false;
    Fault fault_;
    std::optional<double> written_at_ms_; // system-clock ms of the live build's mtime, until run
    ReloadStats stats_;
};

} // namespace penumbra::module
