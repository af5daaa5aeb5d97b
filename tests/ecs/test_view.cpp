// Views: membership, exclusion, each() forms, range-for, get, lead choice, const views.
#include "components.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <tuple>
#include <type_traits>
#include <vector>

using namespace ecs_test;
using penumbra::ContractViolation;
using penumbra::ecs::Entity;
using penumbra::ecs::exclude;
using penumbra::ecs::Registry;

namespace {

// Entities 0..n-1; entity i has Position always, Velocity when i%2==0, Health when i%3==0,
// Frozen when i%5==0.
std::vector<Entity> populate(Registry& reg, int n) {
    std::vector<Entity> out;
    for (int i = 0; i < n; ++i) {
        const Entity e = reg.create();
        reg.emplace<Position>(e, float(i));
        if (i % 2 == 0) reg.emplace<Velocity>(e, float(i));
        if (i % 3 == 0) reg.emplace<Health>(e, i);
        if (i % 5 == 0) reg.emplace<Frozen>(e);
        out.push_back(e);
    }
    return out;
}

template <class Pred>
std::vector<Entity> expected(const std::vector<Entity>& all, Pred pred) {
    std::vector<Entity> out;
    for (size_t i = 0; i < all.size(); ++i)
        if (pred(int(i))) out.push_back(all[i]);
    return out;
}

} // namespace

TEST(EcsView, OneTwoThreeComponents) {
    Registry reg;
    const auto all = populate(reg, 60);
    std::vector<Entity> one, two, three;
    reg.view<Position>().each([&](Entity e, Position&) { one.push_back(e); });
    reg.view<Position, Velocity>().each([&](Entity e, Position& p, Velocity& v) {
        EXPECT_EQ(p.x, v.x) << "components belong to the same entity";
        two.push_back(e);
    });
    reg.view<Position, Velocity, Health>().each([&](Entity e, Position&, Velocity&, Health& h) {
        EXPECT_EQ(h.hp, int(e.index));
        three.push_back(e);
    });
    EXPECT_EQ(sorted(one), all);
    EXPECT_EQ(sorted(two), expected(all, [](int i) { return i % 2 == 0; }));
    EXPECT_EQ(sorted(three), expected(all, [](int i) { return i % 6 == 0; }));
}

TEST(EcsView, ExcludeFiltersOut) {
    Registry reg;
    const auto all = populate(reg, 60);
    std::vector<Entity> got;
    reg.view<Position, Velocity>(exclude<Frozen>).each([&](Entity e, Position&, Velocity&) {
        got.push_back(e);
    });
    EXPECT_EQ(sorted(got), expected(all, [](int i) { return i % 2 == 0 && i % 5 != 0; }));
    got.clear();
    for (Entity e : reg.view<Position>(exclude<Velocity, Health>))
        got.push_back(e);
    EXPECT_EQ(sorted(got), expected(all, [](int i) { return i % 2 != 0 && i % 3 != 0; }));
    auto v = reg.view<Position>(exclude<Frozen>);
    EXPECT_TRUE(v.contains(all[1]));
    EXPECT_FALSE(v.contains(all[5]));
}

TEST(EcsView, EachWithoutEntityArgument) {
    Registry reg;
    populate(reg, 10);
    reg.view<Position, Velocity>().each([](Position& p, const Velocity& v) { p.y = v.x + 1; });
    for (Entity e : reg.view<Position, Velocity>())
        EXPECT_EQ(reg.get<Position>(e).y, reg.get<Velocity>(e).x + 1);
    int n = 0;
    reg.view<Health>().each([&](Health&) { ++n; });
    EXPECT_EQ(n, 4);
}

TEST(EcsView, RangeForMatchesEachInOrder) {
    Registry reg;
    populate(reg, 100);
    auto view = reg.view<Position, Health>(exclude<Frozen>);
    std::vector<Entity> by_each, by_range;
    view.each([&](Entity e, Position&, Health&) { by_each.push_back(e); });
    for (Entity e : view)
        by_range.push_back(e);
    EXPECT_EQ(by_each, by_range);
    EXPECT_FALSE(by_each.empty());
}

TEST(EcsView, GetOneOrSeveral) {
    Registry reg;
    const auto all = populate(reg, 10);
    auto view = reg.view<Position, Velocity>();
    Position& p = view.get<Position>(all[2]);
    EXPECT_EQ(p.x, 2.f);
    auto [pp, vv] = view.get<Position, Velocity>(all[4]);
    EXPECT_EQ(pp.x, 4.f);
    EXPECT_EQ(vv.x, 4.f);
    vv.y = 9.f;
    EXPECT_EQ(reg.get<Velocity>(all[4]).y, 9.f);
    EXPECT_THROW(view.get<Velocity>(all[1]), ContractViolation) << "entity 1 has no Velocity";
}

// Iteration walks the smallest storage backwards.
TEST(EcsView, LeadIsTheSmallestStorageWalkedBackwards) {
    Registry reg;
    const auto all = populate(reg, 30);
    std::vector<Entity> got;
    reg.view<Position, Health>().each([&](Entity e, Position&, Health&) { got.push_back(e); });
    const auto health = reg.storage<Health>().entities();
    ASSERT_EQ(got.size(), health.size());
    for (size_t i = 0; i < got.size(); ++i)
        EXPECT_EQ(got[i], health[health.size() - 1 - i]);
    // Now make Position the smallest: the order follows Position's dense array instead.
    for (size_t i = 0; i < all.size(); ++i)
        if (i % 6 != 0) reg.remove<Position>(all[i]);
    got.clear();
    for (Entity e : reg.view<Health, Position>())
        got.push_back(e);
    const auto pos = reg.storage<Position>().entities();
    ASSERT_EQ(got.size(), pos.size());
    for (size_t i = 0; i < got.size(); ++i)
        EXPECT_EQ(got[i], pos[pos.size() - 1 - i]);
}

TEST(EcsView, ConstComponentsAreConst) {
    Registry reg;
    populate(reg, 6);
    auto view = reg.view<const Position, Velocity>();
    static_assert(std::is_same_v<decltype(view.get<Position>(Entity{})), const Position&>);
    static_assert(std::is_same_v<decltype(view.get<Velocity>(Entity{})), Velocity&>);
    int n = 0;
    view.each([&](const Position& p, Velocity& v) {
        v.z = p.x;
        ++n;
    });
    EXPECT_EQ(n, 3);
    // A generic callback sees the constness too.
    view.each([](auto& p, auto&) {
        static_assert(std::is_const_v<std::remove_reference_t<decltype(p)>>);
    });
}

TEST(EcsView, SeesLaterChanges) {
    Registry reg;
    auto view = reg.view<Position, Velocity>(); // created before any component exists
    EXPECT_EQ(view.begin(), view.end());
    const Entity e = reg.create();
    reg.emplace<Position>(e);
    reg.emplace<Velocity>(e);
    std::vector<Entity> got(view.begin(), view.end());
    EXPECT_EQ(got, std::vector<Entity>{e});
    EXPECT_EQ(view.size_hint(), 1u);
}

TEST(EcsView, IteratorOutlivesTheViewObject) {
    Registry reg;
    const auto all = populate(reg, 8);
    auto it = reg.view<Position, Velocity>().begin(); // the view temporary dies here
    std::vector<Entity> got;
    for (; it != decltype(it){}; ++it)
        got.push_back(*it);
    EXPECT_EQ(sorted(got), expected(all, [](int i) { return i % 2 == 0; }));
}

// The fast each() against the plain reference version, on random registries.
TEST(EcsView, EachAgreesWithReference) {
    std::mt19937 rng(1234);
    for (int round = 0; round < 20; ++round) {
        Registry reg;
        std::vector<Entity> live;
        for (int i = 0; i < 500; ++i) {
            const Entity e = reg.create();
            live.push_back(e);
            if (rng() % 2) reg.emplace<Position>(e, float(i));
            if (rng() % 3) reg.emplace<Velocity>(e);
            if (rng() % 4 == 0) reg.emplace<Health>(e, i);
            if (rng() % 7 == 0) reg.emplace<Frozen>(e);
            if (rng() % 5 == 0) {
                const size_t k = rng() % live.size();
                reg.destroy(live[k]);
                live.erase(live.begin() + long(k));
            }
        }
        using Seen = std::set<std::tuple<uint32_t, uint32_t, const void*, const void*>>;
        Seen fast, ref;
        auto view = reg.view<Position, Velocity>(exclude<Frozen>);
        view.each([&](Entity e, Position& p, Velocity& v) {
            EXPECT_TRUE(fast.emplace(e.index, e.generation, &p, &v).second) << "visited twice";
        });
        view.each_reference([&](Entity e, Position& p, Velocity& v) {
            ref.emplace(e.index, e.generation, &p, &v);
        });
        EXPECT_EQ(fast, ref) << "round " << round;
    }
}

namespace {
struct Wide {
    float v[300]; // ~1.2 KB: small pages, so view segments are shorter than Position's pages
};
} // namespace

// each() has a lockstep fast path for storages whose dense arrays line up with the lead's. Mix
// segments that line up with segments that do not, and storages with different page sizes, and
// check every visit against the reference walk and against the entity's own values.
TEST(EcsView, LockstepAndLookupSegmentsAgreeWithReference) {
    using penumbra::ecs::Storage;
    Registry reg;
    const int n = 2 * int(Storage<Position>::kPageSize) + 777;
    std::vector<Entity> all;
    for (int i = 0; i < n; ++i) {
        const Entity e = reg.create();
        reg.emplace<Position>(e, float(i));
        reg.emplace<Velocity>(e, float(i));
        Wide& w = reg.emplace<Wide>(e);
        w.v[0] = float(i);
        all.push_back(e);
    }
    // Break the lockstep in the middle page only: Velocity loses and regains some entities
    // (which moves them to its back), and a few entities lose Wide.
    const int mid = int(Storage<Position>::kPageSize);
    for (int i = mid + 10; i < mid + 400; i += 7) {
        reg.remove<Velocity>(all[size_t(i)]);
        if (i % 2) reg.emplace<Velocity>(all[size_t(i)], float(i));
    }
    for (int i = mid + 1000; i < mid + 1100; i += 3)
        reg.remove<Wide>(all[size_t(i)]);

    auto check = [&](auto view, const char* what) {
        using Seen = std::set<std::tuple<uint32_t, const void*, const void*>>;
        Seen fast, ref;
        view.each([&](Entity e, auto& a, auto& b) {
            EXPECT_TRUE(fast.emplace(e.index, &a, &b).second) << what << ": visited twice";
        });
        view.each_reference([&](Entity e, auto& a, auto& b) { ref.emplace(e.index, &a, &b); });
        EXPECT_EQ(fast, ref) << what;
        EXPECT_FALSE(fast.empty()) << what;
    };
    check(reg.view<Position, Velocity>(), "Position, Velocity");
    check(reg.view<Velocity, Position>(), "Velocity, Position");
    check(reg.view<Position, Wide>(), "Position, Wide (different page sizes)");
    check(reg.view<Wide, Velocity>(exclude<Frozen>), "Wide, Velocity");

    // Every visit hands out the entity's own components.
    size_t visits = 0;
    reg.view<Position, Velocity, Wide>().each([&](Entity e, Position& p, Velocity& v, Wide& w) {
        const float id = float(e.index);
        EXPECT_EQ(p.x, id);
        EXPECT_EQ(v.x, id);
        EXPECT_EQ(w.v[0], id);
        ++visits;
    });
    size_t expected_visits = 0;
    for (Entity e : all)
        expected_visits += reg.has<Velocity>(e) && reg.has<Wide>(e);
    EXPECT_EQ(visits, expected_visits);
}
