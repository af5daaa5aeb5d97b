#include "penumbra/module/module_host.hpp"

#include "penumbra/core/log.hpp"
#include "penumbra/ecs/scheduler.hpp"

#include <algorithm>
#include <cstring>

// The C ABI's opaque context: which host a module call belongs to.
struct PenumbraModuleContext {
    penumbra::module::ModuleHost* host;
    std::string log_channel;
};

namespace penumbra::module {

namespace {
constexpr uint32_t kMaxSystems = 1024;

std::vector<std::string> name_list(const char* const* names) {
    std::vector<std::string> out;
    for (; names != nullptr && *names != nullptr; ++names)
        out.emplace_back(*names);
    return out;
}
} // namespace

Result<std::unique_ptr<ModuleHost>> ModuleHost::create(ReloaderDesc desc,
                                                       std::vector<ecs::Scheduler*> schedulers,
                                                       const PenumbraModuleApi* fallback) {
    PENUMBRA_CHECK(!schedulers.empty(), "ModuleHost needs at least one scheduler");
    std::unique_ptr<ModuleHost> host(new ModuleHost());
    ModuleHost* self = host.get();
    host->schedulers_ = std::move(schedulers);
    host->context_ = std::make_unique<PenumbraModuleContext>(PenumbraModuleContext{self, "module"});
    host->host_api_ = PenumbraHostApi{PENUMBRA_MODULE_ABI_VERSION, &ModuleHost::host_state,
                                      &ModuleHost::host_log};
    desc.entry_symbol = PENUMBRA_MODULE_ENTRY_NAME;
    desc.abi_version = PENUMBRA_MODULE_ABI_VERSION;
    ReloaderHooks hooks;
    hooks.validate = [self](const void* t) {
        return self->validate(*static_cast<const PenumbraModuleApi*>(t));
    };
    hooks.attach = [self](const void* t) {
        if (self->fallback_attached_) {
            self->detach(*self->fallback_);
            self->fallback_attached_ = false;
        }
        return self->attach(*static_cast<const PenumbraModuleApi*>(t), false);
    };
    hooks.detach = [self](const void* t) {
        self->detach(*static_cast<const PenumbraModuleApi*>(t));
    };
    auto r = Reloader::create(std::move(desc), std::move(hooks));
    if (!r) return r.error();
    host->reloader_ = std::move(*r);
    if (fallback) {
        if (fallback->abi_version != PENUMBRA_MODULE_ABI_VERSION)
            return Error::make(Errc::InvalidArgument, "static module: ABI version {}, host {}",
                               fallback->abi_version, PENUMBRA_MODULE_ABI_VERSION);
        if (Status s = host->validate(*fallback); !s)
            return Error::make(Errc::InvalidArgument, "static module: {}", s.error().message);
        host->fallback_ = fallback;
        if (Status s = host->attach(*fallback, true); !s)
            return Error::make(Errc::InvalidArgument, "static module: {}", s.error().message);
        host->fallback_attached_ = true;
    }
    return host;
}

Status ModuleHost::load() {
    Status s = reloader_->load();
    sync_fallback();
    return s;
}

UpdateResult ModuleHost::update() {
    const UpdateResult r = reloader_->update();
    sync_fallback();
    return r;
}

void ModuleHost::sync_fallback() {
    if (!fallback_ || fallback_attached_ || reloader_->active()) return;
    if (Status s = attach(*fallback_, true); !s) {
        log::error("module", "static module '{}' did not attach: {}", fallback_->name,
                   s.error().message);
        return;
    }
    fallback_attached_ = true;
    log::info("module", "running the static module '{}'", fallback_->name);
}

ModuleHost::~ModuleHost() {
    // The reloader's detach hook points at this object: unload while it is whole.
    if (reloader_) reloader_->unload();
    if (fallback_attached_) detach(*fallback_);
}

const PenumbraModuleApi* ModuleHost::api() const {
    if (reloader_->active()) return reloader_->table_as<PenumbraModuleApi>();
    return fallback_attached_ ? fallback_ : nullptr;
}

void* ModuleHost::state_block(std::string_view name, size_t size) {
    if (auto it = blocks_.find(name); it != blocks_.end()) {
        if (it->second.size == size) return it->second.data;
        log::error("module", "state block '{}' is {} bytes but {} were asked for", name,
                   it->second.size, size);
        return nullptr;
    }
    Block b;
    b.bytes = std::make_unique<std::byte[]>(size + 15); // value-initialized: zeroed
    const auto addr = reinterpret_cast<uintptr_t>(b.bytes.get());
    b.data = b.bytes.get() + ((16 - addr % 16) % 16);
    b.size = size;
    void* data = b.data;
    blocks_.emplace(std::string(name), std::move(b));
    return data;
}

void* ModuleHost::host_state(PenumbraModuleContext* ctx, const char* name, uint64_t size) {
    if (ctx == nullptr || name == nullptr) return nullptr;
    return ctx->host->state_block(name, size_t(size));
}

void ModuleHost::host_log(PenumbraModuleContext* ctx, int level, const char* message) {
    const std::string_view ch = ctx ? std::string_view(ctx->log_channel) : "module";
    const char* m = message ? message : "";
    switch (level) {
    case PENUMBRA_LOG_DEBUG:
        log::debug(ch, "{}", m);
        break;
    case PENUMBRA_LOG_WARN:
        log::warn(ch, "{}", m);
        break;
    case PENUMBRA_LOG_ERROR:
        log::error(ch, "{}", m);
        break;
    default:
        log::info(ch, "{}", m);
        break;
    }
}

Status ModuleHost::validate(const PenumbraModuleApi& api) const {
    if (api.name == nullptr || api.name[0] == '\0')
        return Error::make(Errc::InvalidData, "the module has no name");
    if (api.system_count > kMaxSystems)
        return Error::make(Errc::InvalidData, "module '{}' declares {} systems (at most {})",
                           api.name, api.system_count, kMaxSystems);
    if (api.system_count > 0 && api.systems == nullptr)
        return Error::make(Errc::InvalidData, "module '{}' declares {} systems but no array",
                           api.name, api.system_count);
    for (uint32_t i = 0; i < api.system_count; ++i) {
        const PenumbraSystemDesc& s = api.systems[i];
        if (s.name == nullptr || s.phase == nullptr || s.run == nullptr)
            return Error::make(Errc::InvalidData,
                               "module '{}': system {} lacks a name, a phase or a function",
                               api.name, i);
    }
    return {};
}

Status ModuleHost::attach(const PenumbraModuleApi& api, bool is_static) {
    module_name_ = api.name;
    context_->log_channel = "module." + module_name_;
    std::vector<ecs::Scheduler*> touched;
    auto undo = [&](Error e) {
        detach(api);
        for (ecs::Scheduler* s : touched)
            (void)s->build(); // back to the systems without this module
        return e;
    };
    for (uint32_t i = 0; i < api.system_count; ++i) {
        const PenumbraSystemDesc& s = api.systems[i];
        auto sched = std::find_if(schedulers_.begin(), schedulers_.end(), [&](ecs::Scheduler* x) {
            const auto phases = x->phases();
            return std::find(phases.begin(), phases.end(), s.phase) != phases.end();
        });
        if (sched == schedulers_.end())
            return undo(Error::make(Errc::InvalidData,
                                    "module '{}': system '{}' names phase '{}', which no "
                                    "scheduler of the host has",
                                    api.name, s.name, s.phase));
        ecs::SystemDesc d;
        d.name = s.name;
        d.phase = s.phase;
        d.after = name_list(s.after);
        d.before = name_list(s.before);
        // Captures a pointer into the module's code; removed in detach() before dlclose.
        if (is_static)
            d.fn = [this, fn = s.run](ecs::Registry&, double dt) {
                fn(context_.get(), &host_api_, dt);
            };
        else
            d.fn = [this, fn = s.run](ecs::Registry&, double dt) { run_system(fn, dt); };
        if (Status st = (*sched)->add_system(std::move(d)); !st)
            return undo(
                Error::make(Errc::InvalidData, "module '{}': {}", api.name, st.error().message));
        registered_.emplace_back(s.name);
        slots_.push_back(Registered{*sched, s.name});
        if (std::find(touched.begin(), touched.end(), *sched) == touched.end())
            touched.push_back(*sched);
    }
    for (ecs::Scheduler* s : touched)
        if (Status st = s->build(); !st)
            return undo(
                Error::make(Errc::InvalidData, "module '{}': {}", api.name, st.error().message));
    if (api.on_load != nullptr) {
        int rc = 0;
        const Fault f = guarded([&] { rc = api.on_load(context_.get(), &host_api_); });
        if (f.signal != 0)
            return undo(Error::make(Errc::ModuleLoad, "module '{}': on_load crashed: {}", api.name,
                                    f.what()));
        if (rc != 0)
            return undo(Error::make(Errc::ModuleLoad, "module '{}': on_load refused (code {})",
                                    api.name, rc));
    }
    loaded_ = true;
    return {};
}

void ModuleHost::detach(const PenumbraModuleApi& api) {
    // on_unload only for a module whose on_load ran and accepted.
    if (loaded_ && api.on_unload != nullptr) {
        const Fault f = guarded([&] { api.on_unload(context_.get(), &host_api_); });
        if (f.signal != 0)
            log::error("module", "module '{}': on_unload crashed: {}", module_name_, f.what());
    }
    for (auto it = slots_.rbegin(); it != slots_.rend(); ++it)
        if (Status s = it->scheduler->remove_system(it->name); !s)
            log::warn("module", "{}", s.error().message);
    slots_.clear();
    registered_.clear();
    loaded_ = false;
}

void ModuleHost::run_system(PenumbraSystemFn fn, double dt) {
    if (!reloader_->guarding()) {
        (void)reloader_->call([&] { fn(context_.get(), &host_api_, dt); });
        return;
    }
    // Probation: a fault must not leave half-written state behind for the previous version.
    // Blocks live in map nodes, which never move; a block the faulting call created stays zeroed.
    std::vector<std::pair<std::byte*, std::vector<std::byte>>> snapshot;
    snapshot.reserve(blocks_.size());
    for (const auto& [name, b] : blocks_)
        snapshot.emplace_back(b.data, std::vector<std::byte>(b.data, b.data + b.size));
    if (reloader_->call([&] { fn(context_.get(), &host_api_, dt); }) != CallResult::Faulted) return;
    for (const auto& [data, bytes] : snapshot)
        std::memcpy(data, bytes.data(), bytes.size());
    log::error("module",
               "module '{}' faulted in a system; its state was restored to before the "
               "call; rolling back at the next update",
               module_name_);
}

} // namespace penumbra::module
