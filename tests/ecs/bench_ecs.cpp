// ECS benchmarks: ns per entity (items/s) for creation, view iteration with 1, 2 and 3
// components (each() and range-for), and add+remove of one component, on 1M entities (and 16K,
// which fits in cache). Target: a two-component each() at or under 2 ns per entity in a Release
// build. BM_Each2Shuffled shows the lookup path (storages not in lockstep).
#include "penumbra/ecs/ecs.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <memory>
#include <random>
#include <vector>

namespace {

using penumbra::ecs::Entity;
using penumbra::ecs::Registry;

struct Position {
    float x, y, z;
};
struct Velocity {
    float x, y, z;
};
struct Accel {
    float x, y, z;
};
struct Health {
    int hp;
};

constexpr int kEntities = 1'000'000;
constexpr float kDt = 1.0f / 60.0f;

// One world per size for the iteration benchmarks: every entity has Position, Velocity, Accel.
Registry& world(int n = kEntities) {
    static std::map<int, std::unique_ptr<Registry>> worlds;
    auto& reg = worlds[n];
    if (!reg) {
        auto r = std::make_unique<Registry>();
        for (int i = 0; i < n; ++i) {
            const Entity e = r->create();
            r->emplace<Position>(e, float(i), 0.f, 0.f);
            r->emplace<Velocity>(e, 1.f, 2.f, 3.f);
            r->emplace<Accel>(e, 0.f, -9.8f, 0.f);
        }
        reg = std::move(r);
    }
    return *reg;
}

// Position in creation order, Velocity added in a shuffled order: the two storages are not in
// lockstep, so each() takes the sparse-lookup path for Velocity (and memory access is random).
Registry& shuffled_world(int n) {
    static std::map<int, std::unique_ptr<Registry>> worlds;
    auto& reg = worlds[n];
    if (!reg) {
        auto r = std::make_unique<Registry>();
        std::vector<Entity> all;
        for (int i = 0; i < n; ++i) {
            all.push_back(r->create());
            r->emplace<Position>(all.back(), float(i), 0.f, 0.f);
        }
        std::shuffle(all.begin(), all.end(), std::mt19937(42));
        for (Entity e : all)
            r->emplace<Velocity>(e, 1.f, 2.f, 3.f);
        reg = std::move(r);
    }
    return *reg;
}

void BM_CreateTwoComponents(benchmark::State& state) {
    for (auto _ : state) {
        auto reg = std::make_unique<Registry>();
        for (int i = 0; i < kEntities; ++i) {
            const Entity e = reg->create();
            reg->emplace<Position>(e, float(i), 0.f, 0.f);
            reg->emplace<Velocity>(e, 1.f, 0.f, 0.f);
        }
        benchmark::DoNotOptimize(reg.get());
        state.PauseTiming();
        reg.reset();
        state.ResumeTiming();
    }
    state.SetItemsProcessed(state.iterations() * kEntities);
}
BENCHMARK(BM_CreateTwoComponents)->Unit(benchmark::kMillisecond);

void BM_Each1(benchmark::State& state) {
    auto view = world(int(state.range(0))).view<Position>();
    for (auto _ : state) {
        view.each([](Position& p) { p.x += kDt; });
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Each1)->Arg(kEntities)->Arg(16384)->Unit(benchmark::kMicrosecond);

void BM_Each2(benchmark::State& state) {
    auto view = world(int(state.range(0))).view<Position, Velocity>();
    for (auto _ : state) {
        view.each([](Position& p, const Velocity& v) {
            p.x += v.x * kDt;
            p.y += v.y * kDt;
            p.z += v.z * kDt;
        });
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Each2)->Arg(kEntities)->Arg(16384)->Unit(benchmark::kMicrosecond);

void BM_Each2WithEntity(benchmark::State& state) {
    auto view = world(int(state.range(0))).view<Position, Velocity>();
    for (auto _ : state) {
        view.each([](Entity e, Position& p, const Velocity& v) {
            p.x += v.x * kDt + float(e.index & 1);
        });
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Each2WithEntity)->Arg(kEntities)->Arg(16384)->Unit(benchmark::kMicrosecond);

void BM_Each3(benchmark::State& state) {
    auto view = world(int(state.range(0))).view<Position, Velocity, Accel>();
    for (auto _ : state) {
        view.each([](Position& p, Velocity& v, const Accel& a) {
            v.x += a.x * kDt;
            v.y += a.y * kDt;
            v.z += a.z * kDt;
            p.x += v.x * kDt;
            p.y += v.y * kDt;
            p.z += v.z * kDt;
        });
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Each3)->Arg(kEntities)->Arg(16384)->Unit(benchmark::kMicrosecond);

void BM_Range1(benchmark::State& state) {
    auto view = world(int(state.range(0))).view<Position>();
    for (auto _ : state) {
        for (Entity e : view)
            view.get<Position>(e).x += kDt;
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Range1)->Arg(kEntities)->Arg(16384)->Unit(benchmark::kMicrosecond);

void BM_Range2(benchmark::State& state) {
    auto view = world(int(state.range(0))).view<Position, Velocity>();
    for (auto _ : state) {
        for (Entity e : view) {
            auto [p, v] = view.get<Position, Velocity>(e);
            p.x += v.x * kDt;
            p.y += v.y * kDt;
            p.z += v.z * kDt;
        }
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Range2)->Arg(kEntities)->Arg(16384)->Unit(benchmark::kMicrosecond);

void BM_Range3(benchmark::State& state) {
    auto view = world(int(state.range(0))).view<Position, Velocity, Accel>();
    for (auto _ : state) {
        for (Entity e : view) {
            auto [p, v, a] = view.get<Position, Velocity, Accel>(e);
            v.x += a.x * kDt;
            v.y += a.y * kDt;
            v.z += a.z * kDt;
            p.x += v.x * kDt;
            p.y += v.y * kDt;
            p.z += v.z * kDt;
        }
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Range3)->Arg(kEntities)->Arg(16384)->Unit(benchmark::kMicrosecond);

void BM_Each2Shuffled(benchmark::State& state) {
    auto view = shuffled_world(int(state.range(0))).view<Position, Velocity>();
    for (auto _ : state) {
        view.each([](Position& p, const Velocity& v) {
            p.x += v.x * kDt;
            p.y += v.y * kDt;
            p.z += v.z * kDt;
        });
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Each2Shuffled)->Arg(kEntities)->Arg(16384)->Unit(benchmark::kMicrosecond);

// The reference walk (first storage forwards, full contains() checks), for comparison.
void BM_Each2Reference(benchmark::State& state) {
    auto view = world(int(state.range(0))).view<Position, Velocity>();
    for (auto _ : state) {
        view.each_reference([](Position& p, const Velocity& v) {
            p.x += v.x * kDt;
            p.y += v.y * kDt;
            p.z += v.z * kDt;
        });
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Each2Reference)->Arg(kEntities)->Arg(16384)->Unit(benchmark::kMicrosecond);

// Add then remove one component on every entity (one item = one add plus one remove).
void BM_AddRemove(benchmark::State& state) {
    Registry& reg = world();
    const auto entities = reg.storage<Position>().entities();
    std::vector<Entity> all(entities.begin(), entities.end());
    for (auto _ : state) {
        for (Entity e : all)
            reg.emplace<Health>(e, 100);
        for (Entity e : all)
            reg.remove<Health>(e);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * kEntities);
}
BENCHMARK(BM_AddRemove)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
