// Hooks: when they fire, in which order, on destroy() and clear(), and changes made from them.
#include "components.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace ecs_test;
using penumbra::ContractViolation;
using penumbra::ecs::Entity;
using penumbra::ecs::Registry;

TEST(EcsHooks, AddFiresAfterAndRemoveBefore) {
    Registry reg;
    std::vector<std::string> log;
    reg.on_add<Health>([&](Registry& r, Entity e) {
        ASSERT_TRUE(r.has<Health>(e)) << "on_add runs after the component exists";
        log.push_back("add " + std::to_string(r.get<Health>(e).hp));
    });
    reg.on_remove<Health>([&](Registry& r, Entity e) {
        ASSERT_TRUE(r.has<Health>(e)) << "on_remove runs while the component still exists";
        log.push_back("remove " + std::to_string(r.get<Health>(e).hp));
    });
    const Entity e = reg.create();
    reg.emplace<Health>(e, 4);
    reg.remove<Health>(e);
    reg.remove<Health>(e); // absent: no hook
    EXPECT_EQ(log, (std::vector<std::string>{"add 4", "remove 4"}));
}

TEST(EcsHooks, HooksOfOneEventRunInRegistrationOrder) {
    Registry reg;
    std::vector<int> order;
    for (int k = 0; k < 4; ++k)
        reg.on_add<Position>([&, k](Registry&, Entity) { order.push_back(k); });
    reg.emplace<Position>(reg.create());
    EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3}));
}

// destroy(): components go in reverse order of their types' first use; the entity is alive and
// every component still readable while its hooks run.
TEST(EcsHooks, DestroyFiresRemoveHooksNewestTypeFirst) {
    Registry reg;
    std::vector<std::string> log;
    const Entity e = reg.create();
    reg.emplace<Position>(e); // first use of Position
    reg.emplace<Velocity>(e);
    reg.emplace<Health>(e, 1);
    auto hook = [&](const char* name) {
        return [&log, name](Registry& r, Entity x) {
            EXPECT_TRUE(r.alive(x));
            log.push_back(name);
        };
    };
    reg.on_remove<Velocity>(hook("velocity"));
    reg.on_remove<Position>(hook("position"));
    reg.on_remove<Health>(hook("health"));
    reg.destroy(e);
    EXPECT_EQ(log, (std::vector<std::string>{"health", "velocity", "position"}));
    EXPECT_FALSE(reg.alive(e));
}

TEST(EcsHooks, ClearFiresForEveryEntityHighestSlotFirst) {
    Registry reg;
    std::vector<uint32_t> removed;
    reg.on_remove<Health>([&](Registry&, Entity e) { removed.push_back(e.index); });
    for (int i = 0; i < 5; ++i) {
        const Entity e = reg.create();
        if (i != 2) reg.emplace<Health>(e, i);
    }
    reg.clear();
    EXPECT_EQ(removed, (std::vector<uint32_t>{4, 3, 1, 0}));
    EXPECT_EQ(reg.alive_count(), 0u);
}

TEST(EcsHooks, ClearAlsoDestroysEntitiesCreatedByHooks) {
    Registry reg;
    int spawned = 0;
    reg.on_remove<Health>([&](Registry& r, Entity) {
        if (spawned++ < 3) r.emplace<Position>(r.create()); // a "death effect" entity
    });
    for (int i = 0; i < 3; ++i)
        reg.emplace<Health>(reg.create(), i);
    reg.clear();
    EXPECT_EQ(reg.alive_count(), 0u);
    EXPECT_EQ(reg.count<Position>(), 0u);
}

TEST(EcsHooks, RemoveHook) {
    Registry reg;
    int a = 0, b = 0;
    const int ida = reg.on_add<Health>([&](Registry&, Entity) { ++a; });
    reg.on_add<Health>([&](Registry&, Entity) { ++b; });
    EXPECT_NE(ida, 0);
    reg.emplace<Health>(reg.create());
    reg.remove_hook(ida);
    reg.remove_hook(ida);   // twice: ignored
    reg.remove_hook(99999); // unknown: ignored
    reg.emplace<Health>(reg.create());
    EXPECT_EQ(a, 1);
    EXPECT_EQ(b, 2);
}

TEST(EcsHooks, ChangingHooksWhileFiring) {
    Registry reg;
    std::vector<std::string> log;
    int second = 0;
    int self = 0;
    self = reg.on_add<Health>([&](Registry& r, Entity) {
        log.push_back("self");
        r.remove_hook(self);   // removes itself while running
        r.remove_hook(second); // and the next hook of the same event, which must not run
        r.on_add<Health>([&](Registry&, Entity) { log.push_back("late"); });
    });
    second = reg.on_add<Health>([&](Registry&, Entity) { log.push_back("second"); });
    reg.emplace<Health>(reg.create());
    EXPECT_EQ(log, (std::vector<std::string>{"self"})) << "a hook added while firing waits";
    reg.emplace<Health>(reg.create());
    EXPECT_EQ(log, (std::vector<std::string>{"self", "late"}));
}

TEST(EcsHooks, HooksMayChangeTheRegistry) {
    Registry reg;
    // Adding Velocity gives a Position; removing Velocity removes the Position.
    reg.on_add<Velocity>([](Registry& r, Entity e) { r.emplace<Position>(e, 5.f); });
    reg.on_remove<Velocity>([](Registry& r, Entity e) { r.remove<Position>(e); });
    const Entity e = reg.create();
    reg.emplace<Velocity>(e);
    EXPECT_EQ(reg.get<Position>(e).x, 5.f);
    reg.remove<Velocity>(e);
    EXPECT_FALSE(reg.has<Position>(e));
    reg.emplace<Velocity>(e);
    reg.destroy(e);
    EXPECT_EQ(reg.count<Position>(), 0u);
}

TEST(EcsHooks, ReentrantRemovalAndDestroyAreNoOps) {
    Registry reg;
    int fired = 0;
    reg.on_remove<Health>([&](Registry& r, Entity e) {
        ++fired;
        r.remove<Health>(e); // the removal under way stands: no recursion
        r.destroy(e);        // destroys e (and would remove Health, already under way)
    });
    const Entity e = reg.create();
    reg.emplace<Health>(e, 1);
    reg.remove<Health>(e);
    EXPECT_EQ(fired, 1);
    EXPECT_FALSE(reg.alive(e));

    const Entity f = reg.create();
    reg.emplace<Health>(f, 2);
    reg.destroy(f); // the hook's destroy(f) is nested in f's own destruction: a no-op
    EXPECT_EQ(fired, 2);
    EXPECT_FALSE(reg.alive(f));
}

// destroy(e) from e's own remove hook: e is dead at once, but the slot is not handed to a new
// entity while Health still holds e (that would let a view pair e's Health with a stranger).
TEST(EcsHooks, DestroyFromOwnRemoveHookDefersTheSlot) {
    Registry reg;
    Entity spawned = penumbra::ecs::kNull;
    reg.on_remove<Health>([&](Registry& r, Entity e) {
        r.destroy(e);
        EXPECT_FALSE(r.alive(e));
        EXPECT_TRUE(r.has<Health>(e)) << "the removal under way is not finished yet";
        EXPECT_THROW(r.destroy(e), ContractViolation) << "destroyed twice";
        spawned = r.create();
        EXPECT_NE(spawned.index, e.index) << "the slot is still taken";
        r.emplace<Health>(spawned, 7);
    });
    const Entity e = reg.create();
    reg.emplace<Health>(e, 1);
    reg.emplace<Position>(e);
    reg.remove<Health>(e);
    EXPECT_FALSE(reg.alive(e));
    EXPECT_EQ(reg.alive_count(), 1u);
    EXPECT_EQ(reg.count<Position>(), 0u);
    ASSERT_EQ(reg.count<Health>(), 1u);
    EXPECT_EQ(reg.get<Health>(spawned).hp, 7);
    const Entity next = reg.create();
    EXPECT_EQ(next.index, e.index) << "freed once the removal finished";
    EXPECT_NE(next.generation, e.generation);
}

TEST(EcsHooks, ForbiddenChangesAreContractViolations) {
    Registry reg;
    reg.on_remove<Health>([](Registry& r, Entity e) { r.emplace<Position>(e); });
    const Entity e = reg.create();
    reg.emplace<Health>(e);
    EXPECT_THROW(reg.destroy(e), ContractViolation) << "adding to an entity being destroyed";

    Registry other;
    other.on_add<Velocity>([](Registry& r, Entity x) { r.remove<Velocity>(x); });
    EXPECT_THROW(other.emplace<Velocity>(other.create()), ContractViolation)
        << "an on_add hook removed the component it was told about";
}

TEST(EcsHooks, ReplaceFiresNothing) {
    Registry reg;
    int fired = 0;
    reg.on_add<Health>([&](Registry&, Entity) { ++fired; });
    reg.on_remove<Health>([&](Registry&, Entity) { ++fired; });
    const Entity e = reg.create();
    reg.emplace_or_replace<Health>(e, 1);
    EXPECT_EQ(fired, 1);
    reg.emplace_or_replace<Health>(e, 2);
    EXPECT_EQ(fired, 1);
}

TEST(EcsHooks, DestructorFiresNoHooks) {
    int fired = 0;
    {
        Registry reg;
        reg.on_remove<Health>([&](Registry&, Entity) { ++fired; });
        reg.emplace<Health>(reg.create());
    }
    EXPECT_EQ(fired, 0);
}
