// SparseSet: dense/sparse bookkeeping, swap-and-pop, pages, contracts.
#include "penumbra/ecs/sparse_set.hpp"

#include <gtest/gtest.h>

#include <vector>

using penumbra::ContractViolation;
using penumbra::ecs::Entity;
using penumbra::ecs::SparseSet;

TEST(EcsSparseSet, InsertKeepsDenseOrderAndSparseIndex) {
    SparseSet set;
    const Entity a{3, 0}, b{7, 2}, c{0, 5};
    set.insert(a);
    set.insert(b);
    set.insert(c);
    ASSERT_EQ(set.size(), 3u);
    EXPECT_EQ(set.entity_at(0), a);
    EXPECT_EQ(set.entity_at(1), b);
    EXPECT_EQ(set.entity_at(2), c);
    EXPECT_EQ(set.index_of(7), 1u);
    EXPECT_EQ(set.index_of(1), SparseSet::kNpos);
    EXPECT_TRUE(set.contains(b));
    EXPECT_FALSE(set.contains(Entity{7, 3})) << "same index, other generation";
}

TEST(EcsSparseSet, EraseIsSwapAndPop) {
    SparseSet set;
    for (uint32_t i = 0; i < 5; ++i)
        set.insert(Entity{i, 0});
    set.erase(Entity{1, 0});
    // The back member (4) moved into the hole at position 1.
    ASSERT_EQ(set.size(), 4u);
    EXPECT_EQ(set.entity_at(1), (Entity{4, 0}));
    EXPECT_EQ(set.index_of(4), 1u);
    EXPECT_EQ(set.index_of(1), SparseSet::kNpos);
    // Erasing the back member moves nothing.
    set.erase(Entity{3, 0});
    EXPECT_EQ(set.size(), 3u);
    EXPECT_EQ(set.entity_at(0), (Entity{0, 0}));
    EXPECT_EQ(set.entity_at(1), (Entity{4, 0}));
    EXPECT_EQ(set.entity_at(2), (Entity{2, 0}));
    for (size_t i = 0; i < set.size(); ++i)
        EXPECT_EQ(set.index_of(set.entity_at(i).index), i);
}

TEST(EcsSparseSet, SparsePagesAreAllocatedOnDemand) {
    SparseSet set;
    const uint32_t far = 5 * SparseSet::kSparsePage + 17;
    set.insert(Entity{far, 1});
    EXPECT_TRUE(set.contains(Entity{far, 1}));
    // Pages below it were never written: they answer "absent" through the shared page.
    for (uint32_t i = 0; i < far; i += 97)
        EXPECT_EQ(set.index_of(i), SparseSet::kNpos);
    EXPECT_EQ(set.index_of(far + 1), SparseSet::kNpos);
    EXPECT_EQ(set.index_of(100 * SparseSet::kSparsePage), SparseSet::kNpos) << "beyond the table";
    EXPECT_FALSE(set.contains(penumbra::ecs::kNull));
}

TEST(EcsSparseSet, ContractsAndRemove) {
    SparseSet set;
    set.insert(Entity{2, 0});
    EXPECT_THROW(set.insert(Entity{2, 1}), ContractViolation) << "index already a member";
    EXPECT_THROW(set.insert(penumbra::ecs::kNull), ContractViolation);
    EXPECT_THROW(set.erase(Entity{2, 1}), ContractViolation) << "stale generation";
    EXPECT_FALSE(set.remove(Entity{9, 0}));
    EXPECT_TRUE(set.remove(Entity{2, 0}));
    EXPECT_TRUE(set.empty());
}

TEST(EcsSparseSet, ClearForgetsMembersAndAllowsReinsert) {
    SparseSet set;
    for (uint32_t i = 0; i < 10; ++i)
        set.insert(Entity{i * 1000, 0});
    set.clear();
    EXPECT_TRUE(set.empty());
    for (uint32_t i = 0; i < 10; ++i)
        EXPECT_EQ(set.index_of(i * 1000), SparseSet::kNpos);
    set.insert(Entity{3000, 1});
    EXPECT_EQ(set.index_of(3000), 0u);
}
