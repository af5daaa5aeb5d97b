// View: the entities that have every component in T... and none in X..., iterated fast.
//
// How: each() (and begin()) picks the smallest of the T storages as the *lead* and walks the
// lead's dense array backwards. Every other storage is tested through its sparse page table by
// entity index (no hashing, no generation compare: storages only hold live entities) — except
// where its dense array runs in lockstep with the lead's, which each() detects per segment and
// then reads at the lead's position with no lookup. The callback is a template parameter, so it
// inlines into the loop; no std::function anywhere. The loop works on array pointers
// snapshotted from the storages and re-reads them when a storage's version() changed during a
// callback.
//
// A view is a cheap handle on the storages (pointers); it stays usable while the registry (or
// the one it was moved into) lives, and sees later changes. A T written const (view<const A>)
// yields const A&. each_reference() is the plain version each() is tested against.
//
// Changing the registry while iterating (each() or range-for), the rules:
//   1. Removing components from, or destroying, the entity being visited is allowed. Iteration
//      is backwards, so the element that swap-and-pop moves into the hole was already visited.
//      References to the removed components dangle; do not touch them after the removal.
//   2. Adding components of any type to any entity is allowed. A component added to the lead
//      storage goes to the back, which was already passed, so it is never visited in this pass.
//      An entity that gains a non-lead component is visited if its lead element has not been
//      passed yet, and not otherwise. References passed to the callback stay valid (storage
//      pages never move).
//   3. Removing components from, or destroying, OTHER entities is memory-safe (the position is
//      clamped to the lead's size after any callback that changed a storage) but the visit set is
//      then unspecified: an entity may be skipped or visited twice. Collect such entities and
//      change them after the loop.
// Creating entities and adding new component types (new storages) is always fine.
#pragma once

#include "penumbra/core/check.hpp"
#include "penumbra/ecs/entity.hpp"
#include "penumbra/ecs/storage.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstring>
#include <iterator>
#include <tuple>
#include <type_traits>
#include <utility>

namespace penumbra::ecs {

namespace detail {

// Storage<U> for T = U, const Storage<U> for T = const U.
template <class T>
using StorageFor = std::conditional_t<std::is_const_v<T>, const Storage<std::remove_const_t<T>>,
                                      Storage<std::remove_const_t<T>>>;

template <class C, class... T>
constexpr size_t index_in() {
    constexpr bool same[] = {std::is_same_v<std::remove_const_t<C>, std::remove_const_t<T>>...};
    for (size_t i = 0; i < sizeof...(T); ++i)
        if (same[i]) return i;
    return sizeof...(T);
}

// The element type a view hands out for T: U for U, const U for const U.
template <class T>
using Elem = std::conditional_t<std::is_const_v<T>, const typename StorageFor<T>::value_type,
                                typename StorageFor<T>::value_type>;

template <class... T>
constexpr bool all_distinct() {
    constexpr size_t first[] = {index_in<T, T...>()...};
    for (size_t i = 0; i < sizeof...(T); ++i)
        if (first[i] != i) return false;
    return true;
}

} // namespace detail

template <class...>
class View;

template <class... X, class... T>
class View<Exclude<X...>, T...> {
    static_assert(sizeof...(T) > 0, "a view needs at least one component type");
    static_assert(detail::all_distinct<T...>(), "a view names each component type once");
    static constexpr size_t N = sizeof...(T);
    using Pools = std::tuple<detail::StorageFor<T>*...>;
    using Excluded = std::tuple<const Storage<std::remove_const_t<X>>*...>;

public:
    View(detail::StorageFor<T>&... pools, const Storage<std::remove_const_t<X>>&... excluded)
        : pools_(&pools...), excluded_(&excluded...) {}

    // fn(Entity, T&...) or fn(T&...), for every entity of the view. See the rules above.
    template <class Fn>
    void each(Fn&& fn) const {
        dispatch(fn, std::make_index_sequence<N>{});
    }

    // True when e has every T and no X (generation checked).
    bool contains(Entity e) const {
        return std::get<0>(pools_)->contains(e) && matches(e.index, N);
    }

    // The components of e. get<A>(e) gives A&; get<A, B>(e) a tuple of references.
    // Contract: e has them (index and generation).
    template <class... C>
    decltype(auto) get(Entity e) const {
        static_assert(sizeof...(C) > 0, "name at least one component type");
        static_assert(((detail::index_in<C, T...>() < N) && ...), "not a component of this view");
        if constexpr (sizeof...(C) == 1)
            return (std::get<detail::index_in<C..., T...>()>(pools_)->get(e));
        else
            return std::forward_as_tuple(std::get<detail::index_in<C, T...>()>(pools_)->get(e)...);
    }

    // Size of the smallest T storage: an upper bound on the number of entities visited.
    size_t size_hint() const { return lead_pool()->size(); }

    // Plain reference version of each(): walks the FIRST storage forwards and tests membership
    // with full contains(Entity) checks. No changes to the registry are allowed during it. Tests
    // compare each() against it.
    template <class Fn>
    void each_reference(Fn&& fn) const {
        const auto& first = *std::get<0>(pools_);
        for (const Entity e : first.entities()) {
            const bool has_all =
                std::apply([&](auto*... p) { return (p->contains(e) && ...); }, pools_);
            const bool has_none =
                std::apply([&](auto*... p) { return (!p->contains(e) && ...); }, excluded_);
            if (!has_all || !has_none) continue;
            std::apply(
                [&](auto*... p) {
                    if constexpr (std::is_invocable_v<Fn&, Entity, T&...>)
                        fn(e, p->get(e)...);
                    else
                        fn(p->get(e)...);
                },
                pools_);
        }
    }

    // Range-for over the entities: for (Entity e : view). Same order and rules as each(). An
    // iterator holds a copy of the view (a few pointers), so it may outlive the view object.
    class iterator {
    public:
        using value_type = Entity;
        using difference_type = std::ptrdiff_t;
        using reference = Entity;
        using pointer = void;
        using iterator_category = std::input_iterator_tag;

        iterator() = default;
        Entity operator*() const {
            PENUMBRA_DCHECK(next_ != 0 && next_ <= lead_->size(), "View::iterator: past the end");
            return lead_->entity_at(next_ - 1);
        }
        iterator& operator++() {
            // min(): the body may have removed the current element or others (rules 1 and 3).
            next_ = std::min(next_ - 1, lead_->size());
            seek();
            return *this;
        }
        void operator++(int) { ++*this; }
        friend bool operator==(const iterator& a, const iterator& b) { return a.next_ == b.next_; }

    private:
        friend class View;
        iterator(const View& view, const SparseSet* lead, size_t lead_slot, size_t next)
            : pools_(view.pools_), excluded_(view.excluded_), lead_(lead), lead_slot_(lead_slot),
              next_(next) {
            seek();
        }
        void seek() {
            while (next_ != 0 && !View::matches_in(pools_, excluded_,
                                                   lead_->entity_at(next_ - 1).index, lead_slot_))
                --next_;
        }

        Pools pools_{};
        Excluded excluded_{};
        const SparseSet* lead_ = nullptr;
        size_t lead_slot_ = 0; // which of T... leads (its own test is skipped)
        size_t next_ = 0;      // one past the current dense position; 0 is the end
    };

    iterator begin() const {
        const size_t slot = lead_slot();
        const SparseSet* lead = pool_at(slot);
        return iterator(*this, lead, slot, lead->size());
    }
    iterator end() const { return iterator(); }

private:
    const SparseSet* pool_at(size_t slot) const {
        const SparseSet* found = nullptr;
        size_t i = 0;
        std::apply([&](auto*... p) { ((found = (i++ == slot) ? p : found), ...); }, pools_);
        return found;
    }
    size_t lead_slot() const {
        std::array<size_t, N> sizes{};
        size_t i = 0;
        std::apply([&](auto*... p) { ((sizes[i++] = p->size()), ...); }, pools_);
        return size_t(std::min_element(sizes.begin(), sizes.end()) - sizes.begin());
    }
    const SparseSet* lead_pool() const { return pool_at(lead_slot()); }

    // Has every T except the one at slot `skip` (pass N to test all) and no X, by index.
    bool matches(uint32_t index, size_t skip) const {
        return matches_in(pools_, excluded_, index, skip);
    }
    static bool matches_in(const Pools& pools, const Excluded& excluded, uint32_t index,
                           size_t skip) {
        return [&]<size_t... I>(std::index_sequence<I...>) {
            return ((I == skip || std::get<I>(pools)->index_of(index) != SparseSet::kNpos) && ...);
        }
        (std::make_index_sequence<N>{}) &&
            std::apply(
                [&](auto*... x) { return ((x->index_of(index) == SparseSet::kNpos) && ...); },
                excluded);
    }

    template <class Fn, size_t... I>
    void dispatch(Fn& fn, std::index_sequence<I...>) const {
        const size_t lead = lead_slot();
        ((lead == I ? (each_led_by<I>(fn, std::make_index_sequence<N>{}), true) : false) || ...);
    }

    // The hot loop, instantiated once per possible lead. It works on plain pointers snapshotted
    // from the storages and re-snapshots when a callback changed any storage's version (rules
    // 1-3); for a callback that only writes component values the compiler sees that the
    // versions cannot change and the check leaves the loop.
    //
    // The lead is walked in segments that lie inside one page of every T storage. Per segment,
    // a storage whose dense array holds the same entities at the same positions as the lead's
    // ("lockstep", the common case of entities created with their components) is read at the
    // lead's position with no lookup at all; the others go through their sparse page tables.
    // Comparing indices is enough: storages hold live entities only, one per index.
    template <size_t L, class Fn, size_t... I>
    void each_led_by(Fn& fn, std::index_sequence<I...>) const {
        constexpr size_t NX = sizeof...(X);
        constexpr size_t kSeg = size_t(1) << std::min({detail::StorageFor<T>::kPageShift...});
        auto& lead = *std::get<L>(pools_);
        const uint32_t* dense = nullptr;       // the lead's entity indices
        const uint32_t* generations = nullptr; // and their generations
        size_t size = 0;
        std::array<const uint32_t*, N> pdense;
        std::array<size_t, N> psize;
        std::array<SparseSet::Lookup, N> look;
        std::array<SparseSet::Lookup, NX> xlook;
        std::tuple<decltype(std::get<I>(pools_)->component_pages())...> pages;
        std::array<uint64_t, N> ver;
        std::array<uint64_t, NX> xver;
        auto snapshot = [&] {
            dense = lead.dense_indices();
            generations = lead.dense_generations();
            size = lead.size();
            ((pdense[I] = std::get<I>(pools_)->dense_indices()), ...);
            ((psize[I] = std::get<I>(pools_)->size()), ...);
            ((look[I] = std::get<I>(pools_)->lookup()), ...);
            ((std::get<I>(pages) = std::get<I>(pools_)->component_pages()), ...);
            ((ver[I] = std::get<I>(pools_)->version()), ...);
            std::apply(
                [&](auto*... x) {
                    size_t k = 0;
                    ((xlook[k] = x->lookup(), xver[k] = x->version(), ++k), ...);
                },
                excluded_);
        };
        auto changed = [&] {
            bool any = ((ver[I] != std::get<I>(pools_)->version()) || ...);
            std::apply(
                [&](auto*... x) {
                    size_t k = 0;
                    ((any = any || xver[k++] != x->version()), ...);
                },
                excluded_);
            return any;
        };
        snapshot();
        size_t i = size;
        while (i != 0) {
            const size_t first = (i - 1) & ~(kSeg - 1); // the segment holding i - 1
            std::array<bool, N> lock;
            ((lock[I] =
                  I == L || (psize[I] >= i && std::memcmp(pdense[I] + first, dense + first,
                                                          (i - first) * sizeof(uint32_t)) == 0)),
             ...);
            // Where a lockstep storage's segment starts (null for the others).
            const std::tuple<detail::Elem<T>*...> base{
                lock[I] ? &component_at<T>(std::get<I>(pages), uint32_t(first)) : nullptr...};
            while (i != first) {
                --i;
                const uint32_t index = dense[i];
                std::array<uint32_t, N> pos{}; // unused for lockstep storages
                const bool has_all =
                    ((lock[I] || (pos[I] = look[I].index_of(index)) != SparseSet::kNpos) && ...);
                if (!has_all) continue;
                bool excluded = false;
                for (size_t k = 0; k < NX; ++k)
                    excluded = excluded || xlook[k].index_of(index) != SparseSet::kNpos;
                if (excluded) continue;
                if constexpr (std::is_invocable_v<Fn&, Entity, T&...>)
                    fn(Entity{index, generations[i]},
                       (lock[I] ? std::get<I>(base)[i - first]
                                : component_at<T>(std::get<I>(pages), pos[I]))...);
                else
                    fn((lock[I] ? std::get<I>(base)[i - first]
                                : component_at<T>(std::get<I>(pages), pos[I]))...);
                if (changed()) [[unlikely]] {
                    snapshot();
                    i = std::min(i, size); // rule 3: the lead may have lost more than this one
                    break;                 // re-check lockstep and pages for what is left
                }
            }
        }
    }

    template <class C, class P>
    static C& component_at(P* const* pages, uint32_t pos) {
        using S = detail::StorageFor<C>;
        return pages[pos >> S::kPageShift][pos & S::kPageMask];
    }

    Pools pools_;
    Excluded excluded_;
};

} // namespace penumbra::ecs
