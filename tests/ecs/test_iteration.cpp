// Changing the registry while a view iterates: the rules in view.hpp, one test each, under both
// each() and range-for. ASan builds turn any dangling access here into a failure.
#include "components.hpp"

#include <gtest/gtest.h>

#include <set>
#include <vector>

using namespace ecs_test;
using penumbra::ecs::Entity;
using penumbra::ecs::Registry;

namespace {

// Enough entities for the lead to span three component pages, so the page-by-page loop
// crosses page boundaries while the registry changes under it.
constexpr int kMany = 2 * int(penumbra::ecs::Storage<Position>::kPageSize) + 123;

std::vector<Entity> make(Registry& reg, int n, bool velocity = true) {
    std::vector<Entity> out;
    for (int i = 0; i < n; ++i) {
        const Entity e = reg.create();
        reg.emplace<Position>(e, float(i));
        if (velocity) reg.emplace<Velocity>(e, float(i));
        out.push_back(e);
    }
    return out;
}

} // namespace

// Rule 1: removing the current entity's components is allowed; everyone is still visited once.
TEST(EcsIteration, RemoveCurrentLeadComponentInEach) {
    Registry reg;
    const auto all = make(reg, kMany, false);
    std::set<uint32_t> seen;
    reg.view<Position>().each([&](Entity e, Position& p) {
        EXPECT_EQ(p.x, float(e.index)) << "the component belongs to the visited entity";
        EXPECT_TRUE(seen.insert(e.index).second) << "visited twice";
        reg.remove<Position>(e);
    });
    EXPECT_EQ(seen.size(), all.size());
    EXPECT_EQ(reg.count<Position>(), 0u);
}

TEST(EcsIteration, RemoveCurrentComponentsInRangeFor) {
    Registry reg;
    const auto all = make(reg, kMany);
    std::set<uint32_t> seen;
    auto view = reg.view<Position, Velocity>();
    for (Entity e : view) {
        EXPECT_EQ(view.get<Position>(e).x, float(e.index));
        EXPECT_TRUE(seen.insert(e.index).second);
        if (e.index % 2)
            reg.remove<Velocity>(e);
        else
            reg.remove<Position>(e);
    }
    EXPECT_EQ(seen.size(), all.size());
    EXPECT_EQ(reg.count<Position>() + reg.count<Velocity>(), all.size());
}

TEST(EcsIteration, DestroyCurrentEntity) {
    Registry reg;
    const auto all = make(reg, kMany);
    std::set<uint32_t> seen;
    reg.view<Position, Velocity>().each([&](Entity e, Position&, Velocity&) {
        EXPECT_TRUE(seen.insert(e.index).second);
        reg.destroy(e);
    });
    EXPECT_EQ(seen.size(), all.size());
    EXPECT_EQ(reg.alive_count(), 0u);

    const auto again = make(reg, kMany);
    seen.clear();
    for (Entity e : reg.view<Velocity>()) {
        EXPECT_TRUE(seen.insert(e.index).second);
        reg.destroy(e);
    }
    EXPECT_EQ(seen.size(), again.size());
    EXPECT_EQ(reg.alive_count(), 0u);
}

// Rule 2a: components added to the lead storage during iteration are not visited, and the
// references handed to the callback stay valid while the storage grows by many pages.
TEST(EcsIteration, AddingToLeadStorageIsNotVisited) {
    Registry reg;
    const auto all = make(reg, 100);
    std::set<uint32_t> original;
    for (Entity e : all)
        original.insert(e.index);
    size_t visits = 0;
    reg.view<Position, Velocity>().each([&](Entity e, Position& p, Velocity& v) {
        ++visits;
        EXPECT_TRUE(original.count(e.index)) << "a new entity was visited";
        for (int k = 0; k < 30; ++k) {
            const Entity n = reg.create();
            reg.emplace<Position>(n);
            reg.emplace<Velocity>(n);
        }
        p.y = 1; // still valid: pages never move
        v.y = 2;
    });
    EXPECT_EQ(visits, all.size());
    for (Entity e : all)
        EXPECT_EQ(reg.get<Position>(e).y, 1.f);
    EXPECT_EQ(reg.count<Position>(), 100u + 100u * 30u);
}

// Rule 2b: an entity that gains a non-lead component is visited iff its lead element is still
// ahead (at a lower dense position); entities already passed are not revisited.
TEST(EcsIteration, GainingNonLeadComponentVisitedIfNotPassed) {
    Registry reg;
    std::vector<Entity> es;
    for (int i = 0; i < 10; ++i) {
        const Entity e = reg.create();
        reg.emplace<Health>(e, i); // Health: 10 members, the lead
        es.push_back(e);
    }
    // Position on the even ones plus many extra entities, so Health stays the smallest.
    for (int i = 0; i < 10; i += 2)
        reg.emplace<Position>(es[size_t(i)]);
    for (int i = 0; i < 50; ++i)
        reg.emplace<Position>(reg.create());
    std::vector<int> visited;
    reg.view<Health, Position>().each([&](Health& h, Position&) {
        visited.push_back(h.hp);
        // At 8 give Position to 9 (already passed) and to 3 (ahead).
        if (h.hp == 8) {
            reg.emplace<Position>(es[9]);
            reg.emplace<Position>(es[3]);
        }
    });
    EXPECT_EQ(visited, (std::vector<int>{8, 6, 4, 3, 2, 0}));
}

// Rule 3: removing or destroying OTHER entities is memory-safe; the loop ends, every visit is of
// an entity that is in the view at that moment, and nobody outside the view is visited.
TEST(EcsIteration, DestroyingOthersIsSafe) {
    Registry reg;
    auto all = make(reg, kMany);
    size_t visits = 0;
    uint32_t step = 0;
    reg.view<Position, Velocity>().each([&](Entity e, Position& p, Velocity& v) {
        ++visits;
        EXPECT_TRUE(reg.alive(e));
        EXPECT_EQ(&reg.get<Position>(e), &p);
        EXPECT_EQ(&reg.get<Velocity>(e), &v);
        // Destroy up to three other entities, chosen deterministically.
        for (int k = 0; k < 3; ++k) {
            step = step * 1664525u + 1013904223u;
            const Entity victim = all[step % all.size()];
            if (victim != e && reg.alive(victim)) reg.destroy(victim);
        }
        if (step % 7 == 0) reg.remove<Velocity>(e);
    });
    EXPECT_GT(visits, 0u);
    EXPECT_LE(visits, 2 * all.size());
}

TEST(EcsIteration, ClearInsideEachEndsTheLoop) {
    Registry reg;
    make(reg, kMany);
    int visits = 0;
    reg.view<Position, Velocity>().each([&](Position&, Velocity&) {
        ++visits;
        reg.clear();
    });
    EXPECT_EQ(visits, 1);
    int range_visits = 0;
    make(reg, kMany);
    for (Entity e : reg.view<Position>()) {
        (void)e;
        ++range_visits;
        reg.clear();
    }
    EXPECT_EQ(range_visits, 1);
}

TEST(EcsIteration, CreatingNewComponentTypesDuringEach) {
    Registry reg;
    const auto all = make(reg, 50);
    struct Late {
        int v;
    };
    reg.view<Position>().each([&](Entity e, Position&) { reg.emplace<Late>(e, int(e.index)); });
    EXPECT_EQ(reg.count<Late>(), all.size());
}
