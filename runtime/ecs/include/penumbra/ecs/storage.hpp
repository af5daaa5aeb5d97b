// Storage<T>: the components of one type, in a SparseSet plus a component array parallel to its
// dense array (the component of entity_at(i) is at(i)).
//
// Components live in fixed-size pages that never move, so:
//   - adding components (to any entity) never invalidates references to other components of the
//     type, even while a view is iterating;
//   - removing one moves exactly one other component: swap-and-pop moves the back component into
//     the hole, so a reference to the component that was at the back now dangles, and a
//     reference to the removed component now names the moved one.
// In short, a reference stays valid until a component of that type is removed (or the storage is
// cleared); adding never breaks it. Components must be move-constructible; a move that throws
// during a removal terminates (removals are noexcept so the arrays can never disagree).
#pragma once

#include "penumbra/core/check.hpp"
#include "penumbra/ecs/sparse_set.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace penumbra::ecs {

template <class T>
class Storage final : public SparseSet {
    static_assert(std::is_same_v<T, std::remove_cvref_t<T>>, "components are plain object types");
    static_assert(std::is_move_constructible_v<T> && std::is_destructible_v<T>,
                  "components move when a neighbour is removed (swap-and-pop)");

public:
    // Bytes per component page (a power-of-two count of components fits in it). Large on
    // purpose: iteration streams through a page at memory speed, but each page boundary restarts
    // the hardware prefetcher (bench_ecs figures: runtime/ecs/README.md). glibc serves blocks this
    // size with mmap, and untouched parts of a page cost no physical memory, so a small storage
    // stays cheap.
    static constexpr size_t kPageBytes = size_t(1) << 18; // 256 KiB

private:
    static constexpr uint32_t page_shift() {
        uint32_t s = 0;
        while ((size_t(2) << s) * sizeof(T) <= kPageBytes && s < 20)
            ++s;
        return s;
    }

public:
    using value_type = T;
    static constexpr uint32_t kPageShift = page_shift();
    static constexpr uint32_t kPageSize = 1u << kPageShift;
    static constexpr uint32_t kPageMask = kPageSize - 1;

    Storage() = default;
    ~Storage() override {
        destroy_components();
        for (T* page : pages_)
            ::operator delete (page, std::align_val_t{alignof(T)});
    }

    // Constructs e's component as T(args...) (aggregates too). Contract: e is not a member.
    template <class... A>
    T& emplace(Entity e, A&&... args) {
        prepare(e);
        T* slot = slot_for_write(size());
        // Braces for aggregates: parenthesised aggregate init (P0960) needs clang >= 16.
        if constexpr (std::is_constructible_v<T, A&&...>)
            ::new (static_cast<void*>(slot)) T(std::forward<A>(args)...);
        else
            ::new (static_cast<void*>(slot)) T{std::forward<A>(args)...};
        commit(e); // cannot fail after prepare()
        return *slot;
    }

    // The component at a dense position. Contract (debug builds): pos < size().
    T& at(size_t pos) {
        PENUMBRA_DCHECK(pos < size(), "Storage::at: position out of range");
        return pages_[pos >> kPageShift][pos & kPageMask];
    }
    const T& at(size_t pos) const {
        PENUMBRA_DCHECK(pos < size(), "Storage::at: position out of range");
        return pages_[pos >> kPageShift][pos & kPageMask];
    }

    // The component pages as plain pointers (component at pos: pages[pos >> kPageShift]
    // [pos & kPageMask]), valid until version() changes.
    T* const* component_pages() const { return pages_.data(); }

    // e's component. Contract: contains(e) (index and generation).
    T& get(Entity e) { return at(checked_pos(e)); }
    const T& get(Entity e) const { return at(checked_pos(e)); }
    T* try_get(Entity e) {
        const uint32_t pos = index_of(e.index);
        return pos != kNpos && dense_generations()[pos] == e.generation ? &at(pos) : nullptr;
    }
    const T* try_get(Entity e) const { return const_cast<Storage*>(this)->try_get(e); }

    void erase(Entity e) override {
        PENUMBRA_CHECK(contains(e), "Storage::erase: the entity has no such component");
        move_back_into(index_of(e.index));
        erase_dense(e);
    }

    void clear() override {
        destroy_components();
        SparseSet::clear();
    }

private:
    uint32_t checked_pos(Entity e) const {
        const uint32_t pos = index_of(e.index);
        PENUMBRA_CHECK(pos != kNpos && dense_generations()[pos] == e.generation,
                       "component missing: the entity does not have it (or the handle is stale)");
        return pos;
    }

    T* slot_for_write(size_t pos) {
        const size_t page = pos >> kPageShift;
        if (page == pages_.size()) {
            if (pages_.size() == pages_.capacity()) pages_.reserve(2 * pages_.size() + 1);
            pages_.push_back(static_cast<T*>(
                ::operator new (sizeof(T) * kPageSize, std::align_val_t{alignof(T)})));
        }
        return &pages_[page][pos & kPageMask];
    }

    // Swap-and-pop of the component array: the back component moves into pos, the back slot
    // is destroyed. noexcept: a half-done move would leave the arrays out of step.
    void move_back_into(size_t pos) noexcept {
        const size_t last = size() - 1;
        if (pos != last) {
            T& hole = at(pos);
            std::destroy_at(&hole);
            ::new (static_cast<void*>(&hole)) T(std::move(at(last)));
        }
        std::destroy_at(&at(last));
    }

    void destroy_components() noexcept {
        if constexpr (!std::is_trivially_destructible_v<T>)
            for (size_t i = 0; i < size(); ++i)
                std::destroy_at(&at(i));
    }

    std::vector<T*> pages_; // each holds kPageSize slots; pages are never freed before ~Storage
};

} // namespace penumbra::ecs
