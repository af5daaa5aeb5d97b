// Storage<T>: components parallel to the dense array, stable pages, swap-and-pop, lifetimes.
#include "components.hpp"

#include "penumbra/ecs/storage.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>

using namespace ecs_test;
using penumbra::ContractViolation;
using penumbra::ecs::Entity;
using penumbra::ecs::Storage;

namespace {

// Counts live instances, so leaks and double destruction show up.
struct Counted {
    static inline int live = 0;
    int value;
    explicit Counted(int v) : value(v) { ++live; }
    Counted(Counted&& o) noexcept : value(o.value) { ++live; }
    Counted(const Counted&) = delete;
    ~Counted() { --live; }
};

struct Big {
    char bytes[4096];
};

} // namespace

TEST(EcsStorage, ComponentsFollowTheirEntities) {
    Storage<Position> s;
    for (uint32_t i = 0; i < 6; ++i)
        s.emplace(Entity{i, 0}, float(i), 0.f, 0.f);
    s.erase(Entity{1, 0}); // entity 5 moves into position 1
    s.erase(Entity{3, 0}); // entity 4 moves into position 3
    ASSERT_EQ(s.size(), 4u);
    for (size_t pos = 0; pos < s.size(); ++pos)
        EXPECT_EQ(s.at(pos).x, float(s.entity_at(pos).index)) << "component and entity in step";
    EXPECT_EQ(s.get(Entity{5, 0}).x, 5.f);
    EXPECT_EQ(s.try_get(Entity{1, 0}), nullptr);
}

TEST(EcsStorage, AddingNeverMovesExistingComponents) {
    Storage<Position> s;
    Position* first = &s.emplace(Entity{0, 0});
    const uint32_t n = 3 * Storage<Position>::kPageSize + 5; // several pages
    for (uint32_t i = 1; i < n; ++i)
        s.emplace(Entity{i, 0});
    EXPECT_EQ(&s.get(Entity{0, 0}), first);
    first->y = 42.f; // would be a use-after-free under ASan if pages moved
    EXPECT_EQ(s.get(Entity{0, 0}).y, 42.f);
}

TEST(EcsStorage, RemovingMovesOnlyTheBackComponent) {
    Storage<Position> s;
    const uint32_t n = Storage<Position>::kPageSize + 3000; // the back is on another page
    for (uint32_t i = 0; i < n; ++i)
        s.emplace(Entity{i, 0}, float(i));
    Position* kept = &s.get(Entity{10, 0});
    Position* hole = &s.get(Entity{20, 0});
    s.erase(Entity{20, 0});
    EXPECT_EQ(&s.get(Entity{10, 0}), kept);
    EXPECT_EQ(&s.get(Entity{n - 1, 0}), hole) << "the back component fills the hole";
    EXPECT_EQ(hole->x, float(n - 1));
}

TEST(EcsStorage, LifetimesAreBalanced) {
    Counted::live = 0;
    {
        Storage<Counted> s;
        const uint32_t n = 2 * Storage<Counted>::kPageSize + 100; // across pages
        for (uint32_t i = 0; i < n; ++i)
            s.emplace(Entity{i, 0}, int(i));
        EXPECT_EQ(Counted::live, int(n));
        for (uint32_t i = 0; i < n; i += 3)
            s.erase(Entity{i, 0});
        EXPECT_EQ(Counted::live, int(s.size()));
        for (size_t pos = 0; pos < s.size(); ++pos)
            EXPECT_EQ(uint32_t(s.at(pos).value), s.entity_at(pos).index);
        s.clear();
        EXPECT_EQ(Counted::live, 0);
        s.emplace(Entity{7, 1}, 7);
    }
    EXPECT_EQ(Counted::live, 0) << "the destructor destroys what is left";
}

TEST(EcsStorage, MoveOnlyAndOwningComponents) {
    Storage<std::unique_ptr<std::string>> s;
    s.emplace(Entity{0, 0}, std::make_unique<std::string>("zero"));
    s.emplace(Entity{1, 0}, std::make_unique<std::string>("one"));
    s.erase(Entity{0, 0});
    EXPECT_EQ(*s.get(Entity{1, 0}), "one");
}

TEST(EcsStorage, BigComponentsUseSmallerPages) {
    static_assert(Storage<Big>::kPageSize * sizeof(Big) <= Storage<Big>::kPageBytes);
    static_assert(Storage<Big>::kPageSize * 2 * sizeof(Big) > Storage<Big>::kPageBytes);
    static_assert(Storage<Position>::kPageSize == 16384);
    Storage<Big> s;
    const uint32_t n = 3 * Storage<Big>::kPageSize;
    for (uint32_t i = 0; i < n; ++i)
        s.emplace(Entity{i, 0}).bytes[0] = char(i % 128);
    for (uint32_t i = 0; i < n; ++i)
        EXPECT_EQ(s.get(Entity{i, 0}).bytes[0], char(i % 128));
}

TEST(EcsStorage, ContractViolations) {
    Storage<Health> s;
    s.emplace(Entity{1, 0}, 10);
    EXPECT_THROW(s.emplace(Entity{1, 0}, 11), ContractViolation);
    EXPECT_THROW(s.get(Entity{1, 1}), ContractViolation) << "stale generation";
    EXPECT_THROW(s.get(Entity{2, 0}), ContractViolation);
    EXPECT_THROW(s.erase(Entity{2, 0}), ContractViolation);
    EXPECT_EQ(s.get(Entity{1, 0}).hp, 10);
}
