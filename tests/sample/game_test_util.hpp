// A scripted host for the game logic: visibility and ground height chosen by the test, every
// visibility query recorded; a small default level; helpers to build inputs.
#pragma once

#include "penumbra/game/logic.hpp"

#include <cmath>
#include <functional>
#include <vector>

namespace penumbra::game::test {

struct Query {
    uint32_t light;
    GameVec3 p;
};

inline float dist(GameVec3 a, GameVec3 b) {
    return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                     (a.z - b.z) * (a.z - b.z));
}

inline GameInput forward(bool run = false) {
    GameInput in{};
    in.move_y = 1.0f;
    in.run = run;
    return in;
}

struct FakeWorld {
    float visibility = 1.0f;
    float ground = 0.0f;
    std::function<float(uint32_t, GameVec3)> visibility_fn;
    std::function<float(float, float)> ground_fn;
    std::vector<Query> queries;
    const GameLogicApi* api = penumbra_game_logic_api();
    GameHost host{this, &FakeWorld::vis, &FakeWorld::height};
    double dt = 1.0 / 60.0;

    static float vis(void* u, uint32_t k, GameVec3 p) {
        auto* w = static_cast<FakeWorld*>(u);
        w->queries.push_back({k, p});
        return w->visibility_fn ? w->visibility_fn(k, p) : w->visibility;
    }
    static float height(void* u, float x, float z) {
        auto* w = static_cast<FakeWorld*>(u);
        return w->ground_fn ? w->ground_fn(x, z) : w->ground;
    }

    // A 20 x 60 m field, start at z = 25 facing -z, goal at z = -25, two orbs.
    static GameLevel default_level() {
        GameLevel L{};
        L.start = {0.0f, 0.0f, 25.0f};
        L.goal = {0.0f, 0.0f, -25.0f};
        L.goal_radius = 1.5f;
        L.min_x = -10, L.min_z = -30, L.max_x = 10, L.max_z = 30;
        L.light_count = 2;
        L.lights[0] = {{0, 3, 20}, 4, 4, 0.3f, 0.5f, 0.0f, 0.4f, 40.0f, {1, 1, 1}, {}, 1, 0};
        L.lights[1] = {{0, 4, 0}, 8, 2, 0.3f, -0.4f, 1.0f, 0.5f, 50.0f, {1, 1, 1}, {}, 1, 0};
        return L;
    }

    GameState new_state(const GameLevel& level = default_level()) {
        GameState s{};
        s.level = level;
        api->default_tuning(&s.tuning);
        api->reset(&s, &host);
        return s;
    }
    void step(GameState& s, const GameInput& in) { api->step(&s, &in, &host, dt); }
};

} // namespace penumbra::game::test
