// Load, swap, probation and rollback. The order of a swap matters (why: runtime/module/README.md,
// "Load beside, close after probation"): the new library is fully checked while the old one
// still runs, and the old one is closed only once the new one has survived its probation.
#include "penumbra/module/reloader.hpp"

#include "penumbra/core/clock.hpp"
#include "penumbra/core/file.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/platform/file_watcher.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <string_view>

namespace penumbra::module {
namespace fs = std::filesystem;

namespace {

constexpr std::string_view kChannel = "module";

uint64_t fnv1a(const std::vector<uint8_t>& bytes) {
    uint64_t h = 1469598103934665603ull;
    for (uint8_t b : bytes)
        h = (h ^ b) * 1099511628211ull;
    return h;
}

double system_now_ms() {
    using namespace std::chrono;
    return duration<double, std::milli>(system_clock::now().time_since_epoch()).count();
}

std::optional<double> mtime_ms(const fs::path& p) {
    std::error_code ec;
    const auto t = fs::last_write_time(p, ec);
    if (ec) return std::nullopt;
    using namespace std::chrono;
    const auto sys = file_clock::to_sys(t);
    return duration<double, std::milli>(sys.time_since_epoch()).count();
}

} // namespace

const char* to_string(UpdateResult r) {
    switch (r) {
    case UpdateResult::Idle:
        return "idle";
    case UpdateResult::Loaded:
        return "loaded";
    case UpdateResult::Unchanged:
        return "unchanged";
    case UpdateResult::Rejected:
        return "rejected";
    case UpdateResult::RolledBack:
        return "rolled back";
    case UpdateResult::Promoted:
        return "promoted";
    }
    return "?";
}

Result<std::unique_ptr<Reloader>> Reloader::create(ReloaderDesc desc, ReloaderHooks hooks) {
    if (desc.library.empty())
        return Error::make(Errc::InvalidArgument, "module reloader: no library path given");
    if (desc.entry_symbol.empty())
        return Error::make(Errc::InvalidArgument, "module reloader: {}: no entry symbol given",
                           desc.library.string());
    if (desc.probation_frames < 0)
        return Error::make(Errc::InvalidArgument, "module reloader: probation of {} frames",
                           desc.probation_frames);
    std::unique_ptr<Reloader> r(new Reloader());
    std::error_code ec;
    r->watched_ = fs::weakly_canonical(fs::absolute(desc.library), ec);
    if (ec) r->watched_ = fs::absolute(desc.library);
    if (desc.cache_dir.empty()) {
        static std::atomic<int> counter{0};
        desc.cache_dir = fs::temp_directory_path(ec) /
                         fmt::format("penumbra-modules-{}-{}", getpid(), counter++);
        r->own_cache_dir_ = true;
    }
    fs::create_directories(desc.cache_dir, ec);
    if (ec)
        return Error::make(Errc::IoError, "module reloader: cannot create {}: {}",
                           desc.cache_dir.string(), ec.message());
    if (desc.watch) {
        auto w = platform::FileWatcher::create({r->watched_.parent_path()}, desc.debounce_ms);
        if (!w) return w.error();
        r->watcher_ = std::move(*w);
    }
    r->desc_ = std::move(desc);
    r->hooks_ = std::move(hooks);
    return r;
}

Reloader::~Reloader() {
    unload();
    if (own_cache_dir_) {
        std::error_code ec;
        fs::remove_all(desc_.cache_dir, ec);
    }
}

void Reloader::unload() {
    if (current_) {
        detach(*current_);
        retire(current_);
    }
    if (previous_) retire(previous_);
    faulted_ = false;
    probation_left_ = 0;
}

fs::path Reloader::current_copy() const {
    return current_ ? current_->copy : fs::path();
}
fs::path Reloader::previous_copy() const {
    return previous_ ? previous_->copy : fs::path();
}

Status Reloader::reject(Error e) {
    ++stats_.rejected;
    stats_.last_error = e.message;
    if (current_)
        log::error(kChannel, "{}; keeping version {} ({})", e.message, current_->seq,
                   current_->copy.filename().string());
    else
        log::error(kChannel, "{}; no version of {} is live", e.message,
                   desc_.library.filename().string());
    return e;
}

void Reloader::retire(std::unique_ptr<Loaded>& l) {
    if (!l) return;
    const fs::path copy = l->copy;
    const bool closed = l->lib.close();
    l.reset();
    ++stats_.closed;
    if (!closed) log::warn(kChannel, "{}: dlclose reported an error", copy.string());
    if (is_mapped(copy)) {
        ++stats_.still_mapped;
        log::warn(kChannel,
                  "{}: still mapped after dlclose (a STB_GNU_UNIQUE symbol? build modules with "
                  "-fno-gnu-unique); its code stays in memory",
                  copy.string());
    }
    std::error_code ec;
    fs::remove(copy, ec);
}

void Reloader::detach(const Loaded& l) {
    if (hooks_.detach) hooks_.detach(l.table);
}

Status Reloader::attach(const Loaded& l) {
    return hooks_.attach ? hooks_.attach(l.table) : Status{};
}

Status Reloader::load() {
    const Stopwatch watch;
    auto bytes = file::read_binary(desc_.library);
    if (!bytes)
        return reject(Error::make(Errc::ModuleLoad, "{}: cannot read the module: {}",
                                  desc_.library.string(), bytes.error().message));
    const uint64_t hash = fnv1a(*bytes);
    if (desc_.skip_identical && current_ && !faulted_ && current_->hash == hash) {
        log::debug(kChannel, "{}: same bytes as version {}, not reloaded", desc_.library.string(),
                   current_->seq);
        return {};
    }
    auto l = std::make_unique<Loaded>();
    l->seq = ++seq_;
    l->hash = hash;
    l->copy = desc_.cache_dir / fmt::format("{}.v{}{}", desc_.library.stem().string(), l->seq,
                                            desc_.library.extension().string());
    const std::string_view view(reinterpret_cast<const char*>(bytes->data()), bytes->size());
    if (Status s = file::write_text(l->copy, view); !s)
        return reject(Error::make(Errc::ModuleLoad, "{}: cannot copy the module: {}",
                                  desc_.library.string(), s.error().message));

    // From here on a failure must close the new library before reporting.
    auto fail = [&](Error e) {
        retire(l);
        return reject(std::move(e));
    };
    auto lib = Library::open(l->copy);
    if (!lib) {
        std::error_code ec;
        fs::remove(l->copy, ec);
        return reject(
            Error::make(Errc::ModuleLoad, "{}: {}", desc_.library.string(), lib.error().message));
    }
    l->lib = std::move(*lib);
    auto sym = l->lib.symbol(desc_.entry_symbol.c_str());
    if (!sym)
        return fail(Error::make(Errc::ModuleLoad, "{}: no entry point: {}", desc_.library.string(),
                                sym.error().message));
    using Entry = const void* (*)();
    const auto entry = reinterpret_cast<Entry>(*sym);
    const void* table = nullptr;
    const Fault fault = guarded([&] { table = entry(); });
    if (fault.signal != 0)
        return fail(Error::make(Errc::ModuleLoad, "{}: {}() crashed: {}", desc_.library.string(),
                                desc_.entry_symbol, fault.what()));
    if (table == nullptr)
        return fail(Error::make(Errc::ModuleLoad, "{}: {}() returned no table",
                                desc_.library.string(), desc_.entry_symbol));
    uint32_t abi = 0;
    std::memcpy(&abi, table, sizeof abi);
    if (abi != desc_.abi_version)
        return fail(Error::make(Errc::ModuleLoad,
                                "{}: ABI version {} but the host speaks version {}",
                                desc_.library.string(), abi, desc_.abi_version));
    if (hooks_.validate)
        if (Status s = hooks_.validate(table); !s)
            return fail(Error::make(Errc::ModuleLoad, "{}: rejected: {}", desc_.library.string(),
                                    s.error().message));
    l->table = table;

    // Swap: the old table leaves the host before the new one enters (systems have unique names).
    if (current_) detach(*current_);
    if (Status s = attach(*l); !s) {
        detach(*l);
        if (current_ && !faulted_) {
            if (Status back = attach(*current_); !back) {
                log::error(kChannel, "re-attaching version {} failed too: {}", current_->seq,
                           back.error().message);
                detach(*current_);
                retire(current_);
            }
        }
        return fail(Error::make(Errc::ModuleLoad, "{}: attach failed: {}", desc_.library.string(),
                                s.error().message));
    }
    if (current_) {
        // A proven library becomes the fallback; an unproven (or faulted) one is dropped and the
        // fallback stays what it was.
        if (probation_left_ == 0 && !faulted_) {
            retire(previous_);
            previous_ = std::move(current_);
        } else {
            retire(current_);
        }
    }
    current_ = std::move(l);
    faulted_ = false;
    called_ = false;
    probation_left_ = desc_.probation_frames;
    written_at_ms_ = mtime_ms(desc_.library);
    ++stats_.loads;
    stats_.last_load_ms = watch.elapsed_ms();
    log::info(kChannel, "{}: version {} live ({:.1f} ms to load{})",
              desc_.library.filename().string(), current_->seq, stats_.last_load_ms,
              probation_left_ > 0 ? fmt::format(", on probation for {} frames", probation_left_)
                                  : std::string());
    if (probation_left_ == 0) promote();
    return {};
}

void Reloader::note_call() {
    called_ = true;
    if (written_at_ms_) {
        stats_.last_latency_ms = system_now_ms() - *written_at_ms_;
        stats_.latency_version = current_->seq;
        written_at_ms_.reset();
    }
}

void Reloader::on_fault(const Fault& f) {
    faulted_ = true;
    fault_ = f;
}

void Reloader::promote() {
    probation_left_ = 0;
    if (previous_) {
        const uint64_t seq = previous_->seq;
        retire(previous_);
        log::debug(kChannel, "version {} passed probation; version {} closed", current_->seq, seq);
    }
}

UpdateResult Reloader::update() {
    if (faulted_ && current_) {
        const std::string why = fmt::format("{}: version {} crashed on probation ({})",
                                            desc_.library.string(), current_->seq, fault_.what());
        detach(*current_);
        retire(current_);
        faulted_ = false;
        ++stats_.rollbacks;
        stats_.last_error = why;
        if (previous_) {
            current_ = std::move(previous_);
            probation_left_ = 0;
            if (Status s = attach(*current_); !s) {
                log::error(kChannel, "{}; rolling back to version {} failed: {}", why,
                           current_->seq, s.error().message);
                detach(*current_);
                retire(current_);
            } else {
                log::error(kChannel, "{}; rolled back to version {}", why, current_->seq);
            }
        } else {
            log::error(kChannel, "{}; no earlier version to roll back to", why);
        }
        return UpdateResult::RolledBack;
    }

    if (on_probation() && called_) {
        called_ = false;
        if (--probation_left_ == 0) {
            promote();
            return UpdateResult::Promoted;
        }
    }

    if (!watcher_) return UpdateResult::Idle;
    bool changed = false;
    for (const fs::path& p : watcher_->poll())
        if (p == watched_) changed = true;
    if (!changed) return UpdateResult::Idle;
    const uint64_t before = stats_.loads;
    if (Status s = load(); !s) return UpdateResult::Rejected;
    return stats_.loads == before ? UpdateResult::Unchanged : UpdateResult::Loaded;
}

} // namespace penumbra::module
