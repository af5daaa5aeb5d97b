// Small component types shared by the ECS tests.
#pragma once

#include "penumbra/ecs/ecs.hpp"

#include <algorithm>
#include <vector>

namespace ecs_test {

struct Position {
    float x = 0, y = 0, z = 0;
};
struct Velocity {
    float x = 0, y = 0, z = 0;
};
struct Health {
    int hp = 0;
};
struct Frozen {}; // an empty tag component

inline std::vector<penumbra::ecs::Entity> sorted(std::vector<penumbra::ecs::Entity> v) {
    std::sort(v.begin(), v.end(), [](auto a, auto b) { return a.index < b.index; });
    return v;
}

} // namespace ecs_test
