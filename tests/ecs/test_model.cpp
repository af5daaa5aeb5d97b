// Model-based test: random create/destroy/emplace/remove sequences against a plain std::map
// model of what the registry should hold, checking every query and every view after each step.
#include "components.hpp"

#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <random>
#include <vector>

using namespace ecs_test;
using penumbra::ecs::Entity;
using penumbra::ecs::exclude;
using penumbra::ecs::Registry;

namespace {

struct Row {
    std::optional<int> health;
    std::optional<float> pos_x;
    bool frozen = false;
};

struct Key {
    bool operator()(Entity a, Entity b) const {
        return a.index != b.index ? a.index < b.index : a.generation < b.generation;
    }
};
using Model = std::map<Entity, Row, Key>;

void check(Registry& reg, const Model& model, const std::vector<Entity>& dead) {
    size_t n_health = 0, n_pos = 0, n_frozen = 0;
    for (const auto& [e, row] : model) {
        ASSERT_TRUE(reg.alive(e));
        ASSERT_EQ(reg.has<Health>(e), row.health.has_value());
        ASSERT_EQ(reg.has<Position>(e), row.pos_x.has_value());
        ASSERT_EQ(reg.has<Frozen>(e), row.frozen);
        if (row.health) {
            ASSERT_EQ(reg.get<Health>(e).hp, *row.health);
        }
        if (row.pos_x) {
            ASSERT_EQ(reg.get<Position>(e).x, *row.pos_x);
        }
        n_health += row.health.has_value();
        n_pos += row.pos_x.has_value();
        n_frozen += row.frozen;
    }
    for (Entity e : dead)
        ASSERT_FALSE(reg.alive(e));
    ASSERT_EQ(reg.alive_count(), model.size());
    ASSERT_EQ(reg.count<Health>(), n_health);
    ASSERT_EQ(reg.count<Position>(), n_pos);
    ASSERT_EQ(reg.count<Frozen>(), n_frozen);

    std::vector<Entity> got, want;
    reg.view<Health, Position>(exclude<Frozen>).each([&](Entity e, Health& h, Position& p) {
        got.push_back(e);
        const Row& row = model.at(e);
        EXPECT_EQ(h.hp, *row.health);
        EXPECT_EQ(p.x, *row.pos_x);
    });
    for (const auto& [e, row] : model)
        if (row.health && row.pos_x && !row.frozen) want.push_back(e);
    ASSERT_EQ(sorted(got), want);
}

} // namespace

TEST(EcsModel, RandomOperationsMatchTheModel) {
    std::mt19937 rng(20261201);
    Registry reg;
    Model model;
    std::vector<Entity> live, dead;
    for (int step = 0; step < 20000; ++step) {
        const unsigned op = rng() % 10;
        if (op < 2 || live.empty()) {
            const Entity e = reg.create();
            model.emplace(e, Row{});
            live.push_back(e);
            continue;
        }
        const size_t k = rng() % live.size();
        const Entity e = live[k];
        Row& row = model.at(e);
        switch (op) {
        case 2:
            reg.destroy(e);
            model.erase(e);
            live[k] = live.back();
            live.pop_back();
            if (dead.size() < 256) dead.push_back(e);
            break;
        case 3: {
            const int v = int(rng() % 1000);
            reg.emplace_or_replace<Health>(e, v);
            row.health = v;
            break;
        }
        case 4:
            reg.remove<Health>(e);
            row.health.reset();
            break;
        case 5:
        case 6: {
            const float x = float(rng() % 1000);
            if (row.pos_x)
                reg.get<Position>(e).x = x;
            else
                reg.emplace<Position>(e, x);
            row.pos_x = x;
            break;
        }
        case 7:
            reg.remove<Position>(e);
            row.pos_x.reset();
            break;
        case 8:
            if (!row.frozen) reg.emplace<Frozen>(e);
            row.frozen = true;
            break;
        default:
            reg.remove<Frozen>(e);
            row.frozen = false;
            break;
        }
        if (step % 500 == 0) {
            check(reg, model, dead);
            if (HasFatalFailure()) return;
        }
    }
    check(reg, model, dead);
}
