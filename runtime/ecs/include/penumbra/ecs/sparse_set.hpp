// SparseSet: the set of entities that have one component type, laid out for fast iteration.
//
//   dense   the members, packed, in no particular order, as two parallel arrays: entity indices
//           and generations. Split so that iteration, which needs only the indices (to probe
//           other storages), streams 4 bytes per member instead of 8.
//   sparse  a page table indexed by entity index: sparse[index] = position in dense, or kNpos.
//           Pages hold kSparsePage entries and are allocated on first write; pages that were
//           never written all point at one shared read-only page of kNpos, so a lookup is a
//           bounds check and two loads, never a null test or a hash.
//
// Removal is swap-and-pop: the last member moves into the hole, so the dense array stays packed
// and the member that moved is the one at the back. Views iterate dense backwards, which is why
// removing the element being visited is safe (the element that moves in was already visited).
//
// A SparseSet alone is a plain entity set (usable for tags or tests); Storage<T> (storage.hpp)
// extends it with a component array kept parallel to dense.
//
// Invariant the registry keeps and views rely on: a set holds at most one entity per index and
// only live entities, so a lookup by index alone (index_of) answers membership for an entity that
// is known to be alive. contains(Entity) also compares the generation, for handles of unknown age.
#pragma once

#include "penumbra/core/check.hpp"
#include "penumbra/ecs/entity.hpp"

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <vector>

namespace penumbra::ecs {

class SparseSet {
public:
    static constexpr uint32_t kNpos = 0xFFFFFFFFu;
    static constexpr uint32_t kSparseShift = 12;
    static constexpr uint32_t kSparsePage = 1u << kSparseShift; // 16 KiB of uint32_t
    static constexpr uint32_t kSparseMask = kSparsePage - 1;

    SparseSet() = default;
    virtual ~SparseSet();
    SparseSet(const SparseSet&) = delete;
    SparseSet& operator=(const SparseSet&) = delete;

    size_t size() const { return index_.size(); }
    bool empty() const { return index_.empty(); }

    // Position of the member with this entity index in dense, or kNpos. Ignores generations.
    uint32_t index_of(uint32_t entity_index) const {
        const uint32_t page = entity_index >> kSparseShift;
        return page < sparse_.size() ? sparse_[page][entity_index & kSparseMask] : kNpos;
    }
    // True when exactly this entity (index and generation) is a member. (sparse[e.index] == pos
    // already means index_[pos] == e.index; only the generation is left to compare.)
    bool contains(Entity e) const {
        const uint32_t pos = index_of(e.index);
        return pos != kNpos && generation_[pos] == e.generation;
    }
    // The member at a dense position; contract: pos < size().
    Entity entity_at(size_t pos) const {
        PENUMBRA_DCHECK(pos < index_.size(), "SparseSet::entity_at: position out of range");
        return Entity{index_[pos], generation_[pos]};
    }

    // The members in dense order, as Entity values (random access).
    class Entities {
    public:
        class iterator {
        public:
            using value_type = Entity;
            using difference_type = std::ptrdiff_t;
            using reference = Entity;
            using pointer = void;
            using iterator_category = std::input_iterator_tag;
            iterator() = default;
            Entity operator*() const { return set_->entity_at(pos_); }
            iterator& operator++() {
                ++pos_;
                return *this;
            }
            iterator operator++(int) {
                iterator old = *this;
                ++pos_;
                return old;
            }
            friend bool operator==(const iterator&, const iterator&) = default;

        private:
            friend class Entities;
            iterator(const SparseSet* set, size_t pos) : set_(set), pos_(pos) {}
            const SparseSet* set_ = nullptr;
            size_t pos_ = 0;
        };
        size_t size() const { return set_->size(); }
        bool empty() const { return set_->empty(); }
        Entity operator[](size_t pos) const { return set_->entity_at(pos); }
        iterator begin() const { return iterator(set_, 0); }
        iterator end() const { return iterator(set_, set_->size()); }

    private:
        friend class SparseSet;
        explicit Entities(const SparseSet* set) : set_(set) {}
        const SparseSet* set_;
    };
    Entities entities() const { return Entities(this); }

    // The dense arrays as plain pointers, valid until version() changes.
    const uint32_t* dense_indices() const { return index_.data(); }
    const uint32_t* dense_generations() const { return generation_.data(); }

    // Bumped by every insert, erase and clear. Views snapshot array pointers for their hot loop
    // and re-read them only when a callback changed a version (which the compiler can prove does
    // not happen for a callback that only writes component values).
    uint64_t version() const { return version_; }

    // The sparse page table as plain pointers, valid until version() changes.
    struct Lookup {
        uint32_t* const* pages;
        size_t page_count;
        uint32_t index_of(uint32_t entity_index) const {
            const uint32_t page = entity_index >> kSparseShift;
            return page < page_count ? pages[page][entity_index & kSparseMask] : kNpos;
        }
    };
    Lookup lookup() const { return Lookup{sparse_.data(), sparse_.size()}; }

    // Adds e at the back of dense. Contract: e is valid and no entity with its index is a member.
    void insert(Entity e);
    // Removes e by swap-and-pop (Storage<T> also moves the component). Contract: contains(e).
    virtual void erase(Entity e);
    // Removes e if it is a member; returns whether it was.
    bool remove(Entity e);
    // Removes every member; keeps the allocated pages for reuse.
    virtual void clear();

protected:
    // Makes room for e without changing membership (allocates its sparse page, grows dense), so
    // that a derived class can construct its component and then commit without failing.
    void prepare(Entity e);
    // Appends e; prepare(e) must have been called. Returns e's dense position.
    uint32_t commit(Entity e);
    // The dense bookkeeping of swap-and-pop: moves the last member into e's position and drops
    // the back. Returns e's old position (where the last member now is, unless e was last).
    uint32_t erase_dense(Entity e);

private:
    uint32_t* page_for_write(uint32_t entity_index);

    std::vector<uint32_t> index_;      // dense: entity indices
    std::vector<uint32_t> generation_; // dense: their generations, parallel to index_
    std::vector<uint32_t*> sparse_;    // owned pages, or the shared page of kNpos (never written)
    uint64_t version_ = 0;
};

} // namespace penumbra::ecs
