// A hot-reloadable C function table with a statically linked fallback: the shape of game logic
// that is plain functions over host-owned data (no ECS systems of its own). get() is the live
// module's table, or the fallback while no module is live (the first load failed, or a first
// version crashed on probation), so the host never holds a pointer into unloaded code as long as
// it asks get() again after each update() instead of keeping the pointer.
//
// call(state, f) runs f(api) under the crash guard while the module is on probation; if it
// faults, `state` is restored from the copy taken before the call and f runs again on the
// fallback, so the host loses no step; the Reloader rolls back at the next update().
#pragma once

#include "penumbra/core/check.hpp"
#include "penumbra/module/reloader.hpp"

#include <functional>
#include <memory>
#include <type_traits>

namespace penumbra::module {

template <class Api>
class HotTable {
public:
    // desc.entry_symbol and desc.abi_version name the table; `fallback` is the same table linked
    // statically (never null). `validate` checks a loaded table beyond its ABI version.
    static Result<std::unique_ptr<HotTable>>
    create(ReloaderDesc desc, const Api* fallback,
           std::function<Status(const Api&)> validate = {}) {
        PENUMBRA_CHECK(fallback != nullptr, "HotTable needs a fallback table");
        std::unique_ptr<HotTable> t(new HotTable());
        t->fallback_ = fallback;
        ReloaderHooks hooks;
        if (validate)
            hooks.validate = [v = std::move(validate)](const void* p) {
                return v(*static_cast<const Api*>(p));
            };
        auto r = Reloader::create(std::move(desc), std::move(hooks));
        if (!r) return r.error();
        t->reloader_ = std::move(*r);
        return t;
    }

    Status load() { return reloader_->load(); }
    // Once per frame, outside any call().
    UpdateResult update() { return reloader_->update(); }

    const Api& get() const {
        return reloader_->active() ? *reloader_->table_as<Api>() : *fallback_;
    }
    bool live() const { return reloader_->active(); }
    const Api& fallback() const { return *fallback_; }

    template <class State, class F>
    CallResult call(State& state, F&& f) {
        static_assert(std::is_trivially_copyable_v<State>, "state must be plain data");
        if (!reloader_->active()) {
            f(*fallback_);
            return CallResult::Skipped;
        }
        const Api& api = *reloader_->table_as<Api>();
        if (!reloader_->guarding()) return reloader_->call([&] { f(api); });
        const State backup = state;
        const CallResult r = reloader_->call([&] { f(api); });
        if (r == CallResult::Faulted) {
            state = backup;
            f(*fallback_);
        }
        return r;
    }

    Reloader& reloader() { return *reloader_; }
    const Reloader& reloader() const { return *reloader_; }

private:
    HotTable() = default;
    const Api* fallback_ = nullptr;
    std::unique_ptr<Reloader> reloader_;
};

} // namespace penumbra::module
