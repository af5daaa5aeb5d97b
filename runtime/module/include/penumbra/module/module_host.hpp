// Hosts one hot-reloadable module that speaks module_api.h: it registers the module's systems in
// the host's ECS schedulers (each under the scheduler that has the system's phase), hands the
// module host-owned state blocks, and removes every system before the library is closed, so no
// std::function in a scheduler refers to unloaded code. Reload, probation and rollback are the
// Reloader's (reloader.hpp); while a module is on probation each of its system calls runs under
// the crash guard, and the state blocks are snapshotted before the call and restored if it faults,
// so the previous version resumes from consistent state.
//
// The registry itself is never touched: entities and components are the host's and survive
// every reload unchanged.
#pragma once

#include "penumbra/core/check.hpp"
#include "penumbra/core/error.hpp"
#include "penumbra/module/module_api.h"
#include "penumbra/module/reloader.hpp"

#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace penumbra::ecs {
class Scheduler;
}

namespace penumbra::module {

class ModuleHost {
public:
    // desc.entry_symbol and desc.abi_version are filled in (PENUMBRA_MODULE_ENTRY_NAME,
    // PENUMBRA_MODULE_ABI_VERSION). Systems go to the first scheduler that has their phase.
    // `fallback` (optional) is the same module linked statically (static registration): its
    // systems are registered whenever no library is live — before the first load, when it
    // failed, after a first version crashed — and leave when a library attaches. An invalid
    // fallback is an error here.
    static Result<std::unique_ptr<ModuleHost>> create(ReloaderDesc desc,
                                                      std::vector<ecs::Scheduler*> schedulers,
                                                      const PenumbraModuleApi* fallback = nullptr);
    ~ModuleHost();
    ModuleHost(const ModuleHost&) = delete;
    ModuleHost& operator=(const ModuleHost&) = delete;

    Status load();
    // Once per frame, outside the schedulers' run().
    UpdateResult update();

    // The block `name` of `size` bytes (created zeroed, 16-byte aligned); nullptr when it exists
    // with another size.
    void* state_block(std::string_view name, size_t size);
    // Typed host-side access; the size must match what the module asked for.
    template <class T>
    T& state(std::string_view name) {
        static_assert(std::is_trivially_copyable_v<T>, "state blocks are plain data");
        void* p = state_block(name, sizeof(T));
        PENUMBRA_CHECK(p != nullptr, "state block exists with another size");
        return *static_cast<T*>(p);
    }
    size_t state_block_count() const { return blocks_.size(); }

    // The table whose systems are registered: the live library's, else the fallback (if any),
    // else nullptr; and the names of those systems.
    const PenumbraModuleApi* api() const;
    bool fallback_active() const { return fallback_attached_; }
    const std::vector<std::string>& systems() const { return registered_; }
    Reloader& reloader() { return *reloader_; }
    const Reloader& reloader() const { return *reloader_; }

private:
    struct Block {
        std::unique_ptr<std::byte[]> bytes; // over-allocated by 15 for the alignment
        std::byte* data = nullptr;
        size_t size = 0;
    };
    struct Registered {
        ecs::Scheduler* scheduler;
        std::string name;
    };

    ModuleHost() = default;
    Status validate(const PenumbraModuleApi& api) const;
    Status attach(const PenumbraModuleApi& api, bool is_static);
    void detach(const PenumbraModuleApi& api);
    void sync_fallback(); // registers the fallback when no library is live
    void run_system(PenumbraSystemFn fn, double dt);
    static void* host_state(PenumbraModuleContext* ctx, const char* name, uint64_t size);
    static void host_log(PenumbraModuleContext* ctx, int level, const char* message);

    std::vector<ecs::Scheduler*> schedulers_;
    std::unique_ptr<Reloader> reloader_;
    std::unique_ptr<PenumbraModuleContext> context_;
    PenumbraHostApi host_api_{};
    std::map<std::string, Block, std::less<>> blocks_;
    std::vector<std::string> registered_;
    std::vector<Registered> slots_;
    const PenumbraModuleApi* fallback_ = nullptr;
    bool fallback_attached_ = false;
    bool loaded_ = false;     // on_load accepted; on_unload is owed
    std::string module_name_; // copied from the live table, for logs after it is gone
};

} // namespace penumbra::module
