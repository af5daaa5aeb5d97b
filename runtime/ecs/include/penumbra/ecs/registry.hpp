// Registry: owns the entities, one Storage<T> per component type, the resources (one instance per
// type) and the add/remove hooks. Single-threaded: systems that fan out to the job system read
// storages in parallel but change the registry from one thread.
//
// Rules (each has a test in tests/ecs):
// - Generations. destroy() bumps the slot's generation, so the old handle is !alive() for ever;
//   get()/emplace()/destroy() on it are contract violations, has()/try_get() answer false/null
//   and remove() is a no-op. create() reuses freed slots (last freed first) under the new
//   generation. A slot whose generation reaches 0xFFFFFFFF is retired, never reused.
//   clear() keeps generations, so handles from before a clear() stay stale.
// - Contracts vs queries: operations that presume something (get: present; emplace: absent and
//   alive; destroy: alive; resource: set) check it with PENUMBRA_CHECK. Queries (alive, has,
//   try_get, try_resource, count) and remove() accept anything, stale handles included.
// - Hooks. on_add<T> hooks run after T was constructed on the entity; on_remove<T> hooks run
//   before T is destroyed (the component is still readable through get<T>). Hooks of one event
//   run in registration order. destroy(e) removes e's components in reverse order of their
//   types' first use in this registry, firing each type's remove hooks first; e is alive() until
//   all of them ran. clear() destroys entities from the highest slot down, the same way, and
//   also destroys the entities its hooks create.
//   emplace_or_replace() on a present component assigns a new value and fires no hook.
//   Hooks may change the registry (add or remove components, create or destroy entities, add or
//   remove hooks; a hook added while an event fires runs from the next event, a hook removed
//   while it fires stops at once). Not allowed:
//   adding a component to an entity that is being destroyed (contract violation), and removing
//   in an on_add hook the component being added (contract violation in emplace). Removing T from
//   e inside an on_remove<T> hook for e is a no-op (the removal is already under way).
//   destroy(e) from inside such a hook is fine: e is !alive() when it returns, and its slot is
//   reused only after the outer removal finished.
//   The destructor fires no hooks: call clear() first when hooks release outside resources.
// - Resources: set_resource<T> constructs (or replaces) the one T; they live until the registry
//   dies (clear() keeps them) and are destroyed after all components, in reverse order of
//   first set.
// - Const access: a const Registry& hands out const T& only (get, try_get, resource, view).
// - Iteration and changes during it: see view.hpp. References to components: see storage.hpp.
#pragma once

#include "penumbra/core/check.hpp"
#include "penumbra/ecs/entity.hpp"
#include "penumbra/ecs/sparse_set.hpp"
#include "penumbra/ecs/storage.hpp"
#include "penumbra/ecs/type_index.hpp"
#include "penumbra/ecs/view.hpp"

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace penumbra::ecs {

class Registry {
public:
    using HookFn = std::function<void(Registry&, Entity)>;

    Registry();
    ~Registry();
    Registry(Registry&&) noexcept;
    Registry& operator=(Registry&&) noexcept;
    Registry(const Registry&) = delete;
    Registry& operator=(const Registry&) = delete;

    // --- Entities ---------------------------------------------------------------------------
    Entity create();
    // Removes all of e's components (remove hooks fire) and frees the slot. Contract: alive(e).
    // Destroying an entity whose destruction is already under way (from one of its hooks) is a
    // no-op.
    void destroy(Entity e);
    // False for kNull, never-created and stale handles (generation mismatch).
    bool alive(Entity e) const;
    size_t alive_count() const { return alive_count_; }
    // Destroys every entity (hooks fire, see above); keeps resources, hooks and generations.
    void clear();

    // --- Components -------------------------------------------------------------------------
    // Constructs T(args...) on e and fires on_add<T>. Contract: alive(e), e has no T.
    template <class T, class... A>
    T& emplace(Entity e, A&&... args) {
        check_can_add(e);
        Pool& pool = assure<T>();
        auto& s = storage_of<T>(pool);
        PENUMBRA_CHECK(!s.contains(e), "emplace: the entity already has this component");
        T& added = s.emplace(e, std::forward<A>(args)...);
        if (pool.on_add.empty()) return added;
        fire(pool, pool.on_add, e);
        T* still = s.try_get(e);
        PENUMBRA_CHECK(still != nullptr, "emplace: an on_add hook removed the component it added");
        return *still;
    }

    // emplace() when absent; when present, assigns T(args...) and fires no hook.
    template <class T, class... A>
    T& emplace_or_replace(Entity e, A&&... args) {
        if (T* existing = try_get<T>(e)) {
            *existing = T(std::forward<A>(args)...);
            return *existing;
        }
        return emplace<T>(e, std::forward<A>(args)...);
    }

    // Removes T from e, firing on_remove<T> first. No-op when e has no T (or is stale).
    template <class T>
    void remove(Entity e) {
        Pool* pool = find_pool<T>();
        if (pool == nullptr || !pool->set->contains(e)) return;
        if (pool->on_remove.empty() && pool->removing.empty())
            storage_of<T>(*pool).erase(e); // the common case: no hooks, no virtual call
        else
            remove_from(*pool, e);
    }

    template <class T>
    bool has(Entity e) const {
        const Pool* pool = find_pool<T>();
        return pool != nullptr && pool->set->contains(e);
    }

    // Contract: e has T.
    template <class T>
    T& get(Entity e) {
        Pool* pool = find_pool<T>();
        PENUMBRA_CHECK(pool != nullptr, "get: no entity has this component type");
        return storage_of<T>(*pool).get(e);
    }
    template <class T>
    const T& get(Entity e) const {
        const Pool* pool = find_pool<T>();
        PENUMBRA_CHECK(pool != nullptr, "get: no entity has this component type");
        return storage_of<T>(*pool).get(e);
    }
    template <class T>
    T* try_get(Entity e) {
        Pool* pool = find_pool<T>();
        return pool != nullptr ? storage_of<T>(*pool).try_get(e) : nullptr;
    }
    template <class T>
    const T* try_get(Entity e) const {
        const Pool* pool = find_pool<T>();
        return pool != nullptr ? storage_of<T>(*pool).try_get(e) : nullptr;
    }

    // Number of entities with T.
    template <class T>
    size_t count() const {
        const Pool* pool = find_pool<T>();
        return pool != nullptr ? pool->set->size() : 0;
    }

    // The storage of T (created on first use), for tools and tests that want the raw arrays.
    template <class T>
    Storage<T>& storage() {
        return storage_of<T>(assure<T>());
    }

    // --- Views ------------------------------------------------------------------------------
    // Entities with every T and no X. T may be const (yields const T&). Creates missing
    // storages, so the view sees components added later.
    template <class... T, class... X>
    View<Exclude<X...>, T...> view(Exclude<X...> = {}) {
        return View<Exclude<X...>, T...>(storage<std::remove_const_t<T>>()...,
                                         storage<std::remove_const_t<X>>()...);
    }
    // Read-only view of a const registry: every component comes as const T&. A type no entity
    // ever had is seen through an empty storage.
    template <class... T, class... X>
    View<Exclude<X...>, const T...> view(Exclude<X...> = {}) const {
        return View<Exclude<X...>, const T...>(const_storage<std::remove_const_t<T>>()...,
                                               const_storage<std::remove_const_t<X>>()...);
    }

    // --- Resources (singletons) -------------------------------------------------------------
    // Constructs T(args...) as the registry's one T, replacing (destroying) a previous one.
    template <class T, class... A>
    T& set_resource(A&&... args) {
        static_assert(std::is_same_v<T, std::remove_cvref_t<T>>, "resources are plain types");
        const uint32_t id = detail::type_index<T>();
        auto fresh = std::make_unique<ResourceHolder<T>>(std::forward<A>(args)...);
        T& value = fresh->value;
        put_resource(id, std::move(fresh));
        return value;
    }
    // Contract: set_resource<T> was called.
    template <class T>
    T& resource() {
        T* r = try_resource<T>();
        PENUMBRA_CHECK(r != nullptr, "resource: this resource type was never set");
        return *r;
    }
    template <class T>
    const T& resource() const {
        const T* r = try_resource<T>();
        PENUMBRA_CHECK(r != nullptr, "resource: this resource type was never set");
        return *r;
    }
    template <class T>
    T* try_resource() {
        ResourceBase* r = find_resource(detail::type_index<std::remove_cvref_t<T>>());
        return r != nullptr ? &static_cast<ResourceHolder<T>*>(r)->value : nullptr;
    }
    template <class T>
    const T* try_resource() const {
        const ResourceBase* r = find_resource(detail::type_index<std::remove_cvref_t<T>>());
        return r != nullptr ? &static_cast<const ResourceHolder<T>*>(r)->value : nullptr;
    }

    // --- Hooks ------------------------------------------------------------------------------
    // Returns an id for remove_hook (ids are unique within this registry, never 0).
    template <class T>
    int on_add(HookFn fn) {
        return add_hook(assure<T>().on_add, std::move(fn));
    }
    template <class T>
    int on_remove(HookFn fn) {
        return add_hook(assure<T>().on_remove, std::move(fn));
    }
    // Unregisters a hook; unknown ids are ignored. Safe from inside a hook.
    void remove_hook(int id);

private:
    // Dying: destroy() is removing the components (hooks run, the entity is still alive).
    // Doomed: destroy() finished while a remove hook of the entity is still running (it called
    // destroy from that hook); the entity is dead, but its slot is freed only once that
    // component is gone, so no new entity can take the index while a storage still holds it.
    enum class SlotState : uint8_t { Free, Alive, Dying, Doomed };
    struct Slot {
        uint32_t generation = 0;
        SlotState state = SlotState::Free;
        uint32_t removals = 0; // remove_from() calls under way for this entity
    };
    struct Hook {
        int id;
        HookFn fn;
        bool removed = false; // removed while firing; erased when no event is firing
    };
    // One component type: its storage, its hooks. Heap-allocated so addresses never move.
    struct Pool {
        std::unique_ptr<SparseSet> set;
        std::deque<Hook> on_add, on_remove; // deque: push_back keeps references to hooks valid
        int firing = 0;                     // nesting depth of events of this type
        std::vector<uint32_t> removing;     // entity indices whose remove hooks are running
    };
    struct ResourceBase {
        virtual ~ResourceBase() = default;
    };
    template <class T>
    struct ResourceHolder final : ResourceBase {
        template <class... A>
        explicit ResourceHolder(A&&... args) : value(std::forward<A>(args)...) {}
        T value;
    };

    template <class T>
    Pool* find_pool() const {
        const uint32_t id = detail::type_index<T>();
        return id < pools_.size() ? pools_[id].get() : nullptr;
    }
    template <class T>
    Pool& assure() {
        const uint32_t id = detail::type_index<T>();
        if (id < pools_.size() && pools_[id]) return *pools_[id];
        return add_pool(id, std::make_unique<Storage<T>>());
    }
    template <class T>
    static Storage<T>& storage_of(Pool& pool) {
        return static_cast<Storage<T>&>(*pool.set);
    }
    template <class T>
    static const Storage<T>& storage_of(const Pool& pool) {
        return static_cast<const Storage<T>&>(*pool.set);
    }
    template <class T>
    const Storage<T>& const_storage() const {
        static const Storage<T> empty;
        const Pool* pool = find_pool<T>();
        return pool != nullptr ? storage_of<T>(*pool) : empty;
    }

    Pool& add_pool(uint32_t id, std::unique_ptr<SparseSet> set);
    void check_can_add(Entity e) const;
    void remove_from(Pool& pool, Entity e);
    void free_slot(uint32_t index);
    void fire(Pool& pool, std::deque<Hook>& hooks, Entity e);
    int add_hook(std::deque<Hook>& hooks, HookFn fn);
    void put_resource(uint32_t id, std::unique_ptr<ResourceBase> r);
    ResourceBase* find_resource(uint32_t id) const;
    void release() noexcept;

    std::vector<Slot> slots_;
    std::vector<uint32_t> free_; // freed slot indices, reused last-in first-out
    size_t alive_count_ = 0;
    std::vector<std::unique_ptr<Pool>> pools_;             // by type index; null where unused
    std::vector<Pool*> pool_order_;                        // in order of first use
    std::vector<std::unique_ptr<ResourceBase>> resources_; // by type index
    std::vector<uint32_t> resource_order_;                 // type indices in order of first set
    int next_hook_id_ = 1;
};

} // namespace penumbra::ecs
