// Registry: entity lifetimes and generations, component access, const access, moves.
#include "components.hpp"

#include <gtest/gtest.h>

#include <string>
#include <type_traits>

using namespace ecs_test;
using penumbra::ContractViolation;
using penumbra::ecs::Entity;
using penumbra::ecs::kNull;
using penumbra::ecs::Registry;

TEST(EcsRegistry, CreateAndDestroyCountEntities) {
    Registry reg;
    EXPECT_EQ(reg.alive_count(), 0u);
    const Entity a = reg.create(), b = reg.create();
    EXPECT_NE(a, b);
    EXPECT_TRUE(reg.alive(a));
    EXPECT_TRUE(reg.alive(b));
    EXPECT_EQ(reg.alive_count(), 2u);
    reg.destroy(a);
    EXPECT_FALSE(reg.alive(a));
    EXPECT_EQ(reg.alive_count(), 1u);
    EXPECT_FALSE(reg.alive(kNull));
    EXPECT_FALSE(reg.alive(Entity{12345, 0})) << "never created";
}

// Rule: destroy bumps the generation; the stale handle is dead for every operation; the slot is
// reused under a new generation.
TEST(EcsRegistry, GenerationsMakeStaleHandlesDetectable) {
    Registry reg;
    const Entity old = reg.create();
    reg.emplace<Health>(old, 5);
    reg.destroy(old);

    EXPECT_FALSE(reg.alive(old));
    EXPECT_THROW(reg.get<Health>(old), ContractViolation);
    EXPECT_THROW(reg.emplace<Health>(old, 1), ContractViolation);
    EXPECT_THROW(reg.destroy(old), ContractViolation);
    EXPECT_FALSE(reg.has<Health>(old));
    EXPECT_EQ(reg.try_get<Health>(old), nullptr);
    reg.remove<Health>(old); // a query-like operation: no-op

    const Entity fresh = reg.create();
    EXPECT_EQ(fresh.index, old.index) << "the freed slot is reused";
    EXPECT_NE(fresh.generation, old.generation) << "...under a new generation";
    EXPECT_TRUE(reg.alive(fresh));
    EXPECT_FALSE(reg.alive(old)) << "no silent reuse: the old handle stays stale";
    reg.emplace<Health>(fresh, 9);
    EXPECT_FALSE(reg.has<Health>(old));
    EXPECT_THROW(reg.get<Health>(old), ContractViolation);
    EXPECT_EQ(reg.get<Health>(fresh).hp, 9);
}

TEST(EcsRegistry, ClearKeepsGenerations) {
    Registry reg;
    const Entity a = reg.create();
    reg.emplace<Position>(a);
    reg.clear();
    EXPECT_EQ(reg.alive_count(), 0u);
    EXPECT_EQ(reg.count<Position>(), 0u);
    const Entity b = reg.create();
    EXPECT_EQ(b.index, a.index);
    EXPECT_FALSE(reg.alive(a));
    EXPECT_TRUE(reg.alive(b));
}

TEST(EcsRegistry, EmplaceGetRemove) {
    Registry reg;
    const Entity e = reg.create();
    Position& p = reg.emplace<Position>(e, 1.f, 2.f, 3.f);
    EXPECT_EQ(p.y, 2.f);
    EXPECT_TRUE(reg.has<Position>(e));
    EXPECT_FALSE(reg.has<Velocity>(e));
    EXPECT_EQ(&reg.get<Position>(e), &p);
    EXPECT_EQ(reg.try_get<Velocity>(e), nullptr);
    EXPECT_THROW(reg.emplace<Position>(e), ContractViolation) << "already present";
    EXPECT_THROW(reg.get<Velocity>(e), ContractViolation) << "absent";
    reg.remove<Velocity>(e); // absent: no-op
    reg.remove<Position>(e);
    EXPECT_FALSE(reg.has<Position>(e));
    reg.remove<Position>(e); // twice: no-op
    EXPECT_TRUE(reg.alive(e)) << "removing components does not destroy the entity";
}

TEST(EcsRegistry, EmplaceOrReplace) {
    Registry reg;
    const Entity e = reg.create();
    reg.emplace_or_replace<Health>(e, 1);
    Health& h = reg.emplace_or_replace<Health>(e, 2);
    EXPECT_EQ(h.hp, 2);
    EXPECT_EQ(&h, &reg.get<Health>(e));
    EXPECT_EQ(reg.count<Health>(), 1u);
}

TEST(EcsRegistry, DestroyRemovesAllComponents) {
    Registry reg;
    const Entity a = reg.create(), b = reg.create();
    reg.emplace<Position>(a);
    reg.emplace<Velocity>(a);
    reg.emplace<Frozen>(a);
    reg.emplace<Position>(b);
    reg.destroy(a);
    EXPECT_EQ(reg.count<Position>(), 1u);
    EXPECT_EQ(reg.count<Velocity>(), 0u);
    EXPECT_EQ(reg.count<Frozen>(), 0u);
    EXPECT_TRUE(reg.has<Position>(b));
}

TEST(EcsRegistry, CountsPerType) {
    Registry reg;
    EXPECT_EQ(reg.count<Position>(), 0u) << "a type never used";
    for (int i = 0; i < 10; ++i) {
        const Entity e = reg.create();
        reg.emplace<Position>(e);
        if (i % 2 == 0) reg.emplace<Velocity>(e);
    }
    EXPECT_EQ(reg.count<Position>(), 10u);
    EXPECT_EQ(reg.count<Velocity>(), 5u);
}

TEST(EcsRegistry, ConstAccess) {
    Registry reg;
    const Entity e = reg.create();
    reg.emplace<Health>(e, 7);
    const Registry& c = reg;
    static_assert(std::is_same_v<decltype(c.get<Health>(e)), const Health&>);
    static_assert(std::is_same_v<decltype(c.try_get<Health>(e)), const Health*>);
    EXPECT_EQ(c.get<Health>(e).hp, 7);
    EXPECT_EQ(c.try_get<Position>(e), nullptr);
    EXPECT_TRUE(c.has<Health>(e));
    EXPECT_EQ(c.count<Health>(), 1u);
    EXPECT_THROW(c.get<Velocity>(e), ContractViolation) << "type never used";
    int visited = 0;
    c.view<Health>().each([&](Entity, const Health& h) {
        EXPECT_EQ(h.hp, 7);
        ++visited;
    });
    EXPECT_EQ(visited, 1);
    // A const view of a type nobody has is simply empty.
    c.view<Health, Velocity>().each([&](const Health&, const Velocity&) { ++visited; });
    EXPECT_EQ(visited, 1);
}

TEST(EcsRegistry, MoveKeepsEntitiesAndComponents) {
    Registry a;
    const Entity e = a.create();
    a.emplace<Health>(e, 3);
    Registry b = std::move(a);
    EXPECT_TRUE(b.alive(e));
    EXPECT_EQ(b.get<Health>(e).hp, 3);
    Registry c;
    c.create();
    c = std::move(b);
    EXPECT_EQ(c.alive_count(), 1u);
    EXPECT_EQ(c.get<Health>(e).hp, 3);
}

TEST(EcsRegistry, NullEntityIsRejected) {
    Registry reg;
    EXPECT_THROW(reg.emplace<Health>(kNull, 1), ContractViolation);
    EXPECT_THROW(reg.destroy(kNull), ContractViolation);
    EXPECT_FALSE(reg.has<Health>(kNull));
}

TEST(EcsRegistry, StorageReferencesSurviveOtherAdds) {
    Registry reg;
    const Entity first = reg.create();
    Position& p = reg.emplace<Position>(first, 1.f);
    for (int i = 0; i < 5000; ++i)
        reg.emplace<Position>(reg.create());
    p.x = 8.f; // storage pages never move: still valid (ASan checks)
    EXPECT_EQ(reg.get<Position>(first).x, 8.f);
}
