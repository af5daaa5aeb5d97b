#include "penumbra/ecs/sparse_set.hpp"

#include <algorithm>
#include <array>
#include <memory>

namespace penumbra::ecs {
namespace {

constexpr std::array<uint32_t, SparseSet::kSparsePage> make_null_page() {
    std::array<uint32_t, SparseSet::kSparsePage> page{};
    for (uint32_t& v : page)
        v = SparseSet::kNpos;
    return page;
}

// Every page that was never written points here; it is never written either (page_for_write
// replaces it with an owned page first), which is what lets lookups skip a null test.
constinit std::array<uint32_t, SparseSet::kSparsePage> g_null_page = make_null_page();

bool is_null_page(const uint32_t* page) {
    return page == g_null_page.data();
}

} // namespace

SparseSet::~SparseSet() {
    for (uint32_t* page : sparse_)
        if (!is_null_page(page)) delete[] page;
}

uint32_t* SparseSet::page_for_write(uint32_t entity_index) {
    const uint32_t page = entity_index >> kSparseShift;
    if (page >= sparse_.size()) sparse_.resize(size_t(page) + 1, g_null_page.data());
    if (is_null_page(sparse_[page])) {
        auto fresh = std::make_unique<uint32_t[]>(kSparsePage);
        std::fill_n(fresh.get(), kSparsePage, kNpos);
        sparse_[page] = fresh.release();
    }
    return sparse_[page];
}

void SparseSet::prepare(Entity e) {
    PENUMBRA_CHECK(e.valid(), "SparseSet: the null entity cannot be a member");
    PENUMBRA_CHECK(index_of(e.index) == kNpos, "SparseSet: an entity with this index is a member");
    PENUMBRA_CHECK(index_.size() < kNpos, "SparseSet: too many members");
    page_for_write(e.index);
    // Geometric growth by hand: reserve(size + 1) alone would reallocate on every insert.
    if (index_.size() == index_.capacity()) index_.reserve(std::max<size_t>(16, 2 * index_.size()));
    if (generation_.size() == generation_.capacity())
        generation_.reserve(std::max<size_t>(16, 2 * generation_.size()));
}

uint32_t SparseSet::commit(Entity e) {
    const auto pos = static_cast<uint32_t>(index_.size());
    index_.push_back(e.index); // cannot throw: prepare() reserved
    generation_.push_back(e.generation);
    sparse_[e.index >> kSparseShift][e.index & kSparseMask] = pos;
    ++version_;
    return pos;
}

void SparseSet::insert(Entity e) {
    prepare(e);
    commit(e);
}

uint32_t SparseSet::erase_dense(Entity e) {
    PENUMBRA_CHECK(contains(e), "SparseSet::erase: not a member");
    const uint32_t pos = index_of(e.index);
    const uint32_t last = index_.back();
    index_[pos] = last;
    generation_[pos] = generation_.back();
    sparse_[last >> kSparseShift][last & kSparseMask] = pos;
    sparse_[e.index >> kSparseShift][e.index & kSparseMask] = kNpos;
    index_.pop_back();
    generation_.pop_back();
    ++version_;
    return pos;
}

void SparseSet::erase(Entity e) {
    erase_dense(e);
}

bool SparseSet::remove(Entity e) {
    if (!contains(e)) return false;
    erase(e);
    return true;
}

void SparseSet::clear() {
    for (const uint32_t index : index_)
        sparse_[index >> kSparseShift][index & kSparseMask] = kNpos;
    index_.clear();
    generation_.clear();
    ++version_;
}

} // namespace penumbra::ecs
