#include "penumbra/ecs/registry.hpp"

#include <algorithm>
#include <atomic>

namespace penumbra::ecs {

namespace detail {
uint32_t next_type_index() {
    static std::atomic<uint32_t> next{0};
    return next.fetch_add(1, std::memory_order_relaxed);
}
} // namespace detail

namespace {
// A slot whose generation reaches this is retired: reusing it would wrap to generations that old
// handles may still carry.
constexpr uint32_t kRetiredGeneration = 0xFFFFFFFFu;
} // namespace

Registry::Registry() = default;
Registry::Registry(Registry&& other) noexcept {
    *this = std::move(other);
}

Registry& Registry::operator=(Registry&& other) noexcept {
    if (this != &other) {
        release();
        slots_ = std::move(other.slots_);
        free_ = std::move(other.free_);
        alive_count_ = std::exchange(other.alive_count_, 0);
        pools_ = std::move(other.pools_);
        pool_order_ = std::move(other.pool_order_);
        resources_ = std::move(other.resources_);
        resource_order_ = std::move(other.resource_order_);
        next_hook_id_ = other.next_hook_id_;
    }
    return *this;
}

Registry::~Registry() {
    release();
}

// Components first (newest type first), then resources (newest first): a component's destructor
// may still look at a resource, never the reverse. No hooks fire.
void Registry::release() noexcept {
    for (size_t k = pool_order_.size(); k-- > 0;)
        pool_order_[k]->set.reset();
    pool_order_.clear();
    pools_.clear();
    for (size_t k = resource_order_.size(); k-- > 0;)
        resources_[resource_order_[k]].reset();
    resource_order_.clear();
    resources_.clear();
    slots_.clear();
    free_.clear();
    alive_count_ = 0;
}

// --- Entities ------------------------------------------------------------------------------

Entity Registry::create() {
    uint32_t index;
    if (!free_.empty()) {
        index = free_.back();
        free_.pop_back();
    } else {
        PENUMBRA_CHECK(slots_.size() < Entity::kInvalidIndex, "create: out of entity indices");
        index = static_cast<uint32_t>(slots_.size());
        slots_.emplace_back();
    }
    Slot& slot = slots_[index];
    slot.state = SlotState::Alive;
    ++alive_count_;
    return Entity{index, slot.generation};
}

bool Registry::alive(Entity e) const {
    if (e.index >= slots_.size()) return false;
    const Slot& slot = slots_[e.index];
    return (slot.state == SlotState::Alive || slot.state == SlotState::Dying) &&
           slot.generation == e.generation;
}

void Registry::destroy(Entity e) {
    PENUMBRA_CHECK(alive(e), "destroy: the entity is not alive (stale handle or destroyed twice)");
    if (slots_[e.index].state == SlotState::Dying) return; // a hook of e destroys e again
    slots_[e.index].state = SlotState::Dying;
    // Newest type first. Index loop: hooks may append pools (they cannot add to e, which is
    // dying, so new pools never hold it).
    for (size_t k = pool_order_.size(); k-- > 0;) {
        Pool& pool = *pool_order_[k];
        if (pool.set->contains(e)) remove_from(pool, e);
    }
    --alive_count_;
    Slot& slot = slots_[e.index]; // hooks may have created entities and grown slots_
    if (slot.removals == 0)
        free_slot(e.index);
    else
        slot.state = SlotState::Doomed; // remove_from() frees it when the hook returns
}

void Registry::free_slot(uint32_t index) {
    Slot& slot = slots_[index];
    slot.state = SlotState::Free;
    ++slot.generation;
    if (slot.generation != kRetiredGeneration) free_.push_back(index);
}

void Registry::clear() {
    // Hooks may create entities while we destroy; repeat until a pass finds none alive. A hook
    // that creates an entity for every one destroyed would never let this end: a contract.
    for (int pass = 0;; ++pass) {
        PENUMBRA_CHECK(pass < 64, "clear: hooks keep creating entities");
        bool destroyed = false;
        for (size_t i = slots_.size(); i-- > 0;) {
            if (slots_[i].state != SlotState::Alive) continue; // Dying: its destroy() is running
            destroy(Entity{uint32_t(i), slots_[i].generation});
            destroyed = true;
        }
        if (!destroyed) return;
    }
}

void Registry::check_can_add(Entity e) const {
    PENUMBRA_CHECK(alive(e), "emplace: the entity is not alive (stale or null handle)");
    PENUMBRA_CHECK(slots_[e.index].state != SlotState::Dying,
                   "emplace: the entity is being destroyed");
}

// --- Pools and hooks -----------------------------------------------------------------------

Registry::Pool& Registry::add_pool(uint32_t id, std::unique_ptr<SparseSet> set) {
    if (id >= pools_.size()) pools_.resize(size_t(id) + 1);
    auto pool = std::make_unique<Pool>();
    pool->set = std::move(set);
    if (pool_order_.size() == pool_order_.capacity())
        pool_order_.reserve(2 * pool_order_.size() + 4);
    pools_[id] = std::move(pool);
    pool_order_.push_back(pools_[id].get());
    return *pools_[id];
}

void Registry::remove_from(Pool& pool, Entity e) {
    if (!pool.set->contains(e)) return;
    // Already removing this component from e (a remove hook asked again): that removal stands.
    if (std::find(pool.removing.begin(), pool.removing.end(), e.index) != pool.removing.end())
        return;
    if (!pool.on_remove.empty()) {
        pool.removing.push_back(e.index);
        ++slots_[e.index].removals;
        struct Guard {
            Registry& reg;
            Pool& p;
            uint32_t index;
            ~Guard() {
                p.removing.erase(std::find(p.removing.begin(), p.removing.end(), index));
                --reg.slots_[index].removals; // re-indexed: hooks may have grown slots_
            }
        } guard{*this, pool, e.index};
        fire(pool, pool.on_remove, e);
    }
    if (pool.set->contains(e)) pool.set->erase(e);
    // A hook destroyed e while this removal was under way: the slot can go now.
    const Slot& slot = slots_[e.index];
    if (slot.state == SlotState::Doomed && slot.removals == 0 && slot.generation == e.generation)
        free_slot(e.index);
}

void Registry::fire(Pool& pool, std::deque<Hook>& hooks, Entity e) {
    struct Depth {
        Pool& p;
        explicit Depth(Pool& of) : p(of) { ++p.firing; }
        ~Depth() {
            if (--p.firing != 0) return;
            auto gone = [](const Hook& h) { return h.removed; };
            p.on_add.erase(std::remove_if(p.on_add.begin(), p.on_add.end(), gone), p.on_add.end());
            p.on_remove.erase(std::remove_if(p.on_remove.begin(), p.on_remove.end(), gone),
                              p.on_remove.end());
        }
    } depth{pool};
    const size_t n = hooks.size(); // hooks added meanwhile run from the next event
    for (size_t k = 0; k < n; ++k)
        if (!hooks[k].removed) hooks[k].fn(*this, e);
}

int Registry::add_hook(std::deque<Hook>& hooks, HookFn fn) {
    PENUMBRA_CHECK(static_cast<bool>(fn), "on_add/on_remove: empty hook function");
    const int id = next_hook_id_++;
    hooks.push_back(Hook{id, std::move(fn)});
    return id;
}

void Registry::remove_hook(int id) {
    for (Pool* pool : pool_order_) {
        for (std::deque<Hook>* hooks : {&pool->on_add, &pool->on_remove}) {
            auto it = std::find_if(hooks->begin(), hooks->end(),
                                   [id](const Hook& h) { return h.id == id && !h.removed; });
            if (it == hooks->end()) continue;
            if (pool->firing > 0)
                it->removed = true; // a hook may be running: erase once the event is over
            else
                hooks->erase(it);
            return;
        }
    }
}

// --- Resources -----------------------------------------------------------------------------

void Registry::put_resource(uint32_t id, std::unique_ptr<ResourceBase> r) {
    if (id >= resources_.size()) resources_.resize(size_t(id) + 1);
    if (!resources_[id]) resource_order_.push_back(id);
    std::swap(resources_[id], r); // the old one (if any) dies with r, after the new one is in
}

Registry::ResourceBase* Registry::find_resource(uint32_t id) const {
    return id < resources_.size() ? resources_[id].get() : nullptr;
}

} // namespace penumbra::ecs
