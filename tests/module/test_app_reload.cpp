// The whole loop: a headless App runs the test module's systems from its own schedulers while the
// build output is replaced; entities, components and the module's state block survive and the new
// behaviour shows in the next frames. Also measures the reload latency (file written → new code
// running) and prints it; there is no assertion on it (timings are for bench_module).
#include "module_fixture.hpp"

#include "penumbra/app/app.hpp"
#include "penumbra/core/clock.hpp"
#include "testing/requirement.hpp"

#include <algorithm>
#include <cstdio>

namespace penumbra::test {
namespace {
namespace fs = std::filesystem;

struct Position {
    float x, y, z;
};

TEST(AppReload, SwapUnderARunningHeadlessApp) {
    app::AppDesc desc;
    desc.context.headless = true;
    desc.fixed_frame_time = true;
    desc.workers = 1;
    auto created = app::App::create(desc);
    PENUMBRA_REQUIRE(created, "a headless GL context",
                     created ? std::string() : created.error().message);
    app::App& app = **created;

    const fs::path dir = scratch_dir();
    const fs::path watched = dir / "logic.so";
    install_module(test_module("test_module_v1"), watched);
    ASSERT_TRUE(app.fixed_schedule()
                    .add_system({.name = "test.input",
                                 .phase = "simulate",
                                 .after = {},
                                 .before = {},
                                 .fn =
                                     [](ecs::Registry& r, double) {
                                         r.view<Position>().each([](Position& p) { p.x += 1.f; });
                                     }})
                    .has_value());
    module::ReloaderDesc rd;
    rd.library = watched;
    rd.cache_dir = dir / "cache";
    rd.debounce_ms = 20.0;
    auto h = module::ModuleHost::create(rd, {&app.fixed_schedule(), &app.frame_schedule()});
    ASSERT_TRUE(h.has_value()) << h.error().message;
    module::ModuleHost& host = **h;
    ASSERT_TRUE(host.load().has_value());

    ecs::Registry& reg = app.registry();
    std::vector<ecs::Entity> entities;
    for (int i = 0; i < 100; ++i) {
        entities.push_back(reg.create());
        reg.emplace<Position>(entities.back(), float(i), 0.f, 0.f);
    }
    const auto& s = host.state<TestCounterState>(TEST_COUNTER_BLOCK);
    auto frame = [&] {
        host.update();
        return app.frame({});
    };
    for (int i = 0; i < 20; ++i)
        ASSERT_TRUE(frame());
    EXPECT_EQ(s.counter, 20);
    EXPECT_EQ(s.frames, 20);

    // Swap back and forth a few times and time each: file written → first frame of new code.
    std::vector<double> latencies;
    int64_t counter = s.counter;
    for (int swap = 0; swap < 6; ++swap) {
        const int want = swap % 2 == 0 ? 2 : 1;
        const double written = now_ms();
        install_module(test_module(want == 2 ? "test_module_v2" : "test_module_v1"), watched);
        while (s.version != want && now_ms() - written < 5000.0) {
            counter = s.counter;
            ASSERT_TRUE(frame());
        }
        ASSERT_EQ(s.version, want) << "the new build never ran";
        latencies.push_back(now_ms() - written);
        // State survived: the counter went on from where the old code left it.
        EXPECT_EQ(s.counter, counter + (want == 2 ? 10 : 1));
        for (int i = 0; i < 10; ++i)
            ASSERT_TRUE(frame());
        EXPECT_EQ(s.counter, counter + 11 * (want == 2 ? 10 : 1));
    }
    EXPECT_EQ(host.reloader().stats().loads, 7u);
    EXPECT_EQ(host.reloader().stats().still_mapped, 0u);
    // The registry kept every entity and the host system kept moving them.
    const int total_steps = s.steps;
    for (int i = 0; i < 100; ++i) {
        ASSERT_TRUE(reg.alive(entities[size_t(i)]));
        EXPECT_FLOAT_EQ(reg.get<Position>(entities[size_t(i)]).x, float(i + total_steps));
    }
    std::sort(latencies.begin(), latencies.end());
    std::printf("[ reload ] file written -> new code running: median %.1f ms, max %.1f ms "
                "(debounce %.0f ms, %zu swaps, headless App at its own frame rate)\n",
                latencies[latencies.size() / 2], latencies.back(), rd.debounce_ms,
                latencies.size());
}

} // namespace
} // namespace penumbra::test
