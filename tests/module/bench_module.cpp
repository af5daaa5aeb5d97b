// Reload latency: the build output is replaced, then the host loop (update + one scheduler run,
// no sleeping) spins until the new version's system has run. Debounce 0 measures the machinery
// (inotify, copy, dlopen, checks, swap); 50 ms is the Reloader's default.
#include "penumbra/ecs/registry.hpp"
#include "penumbra/ecs/scheduler.hpp"
#include "penumbra/module/module_host.hpp"
#include "test_module_state.h"

#include <benchmark/benchmark.h>

#include <filesystem>

namespace {
namespace fs = std::filesystem;
using namespace penumbra;

fs::path test_module(const char* name) {
    return fs::path(TEST_MODULE_DIR) / (std::string(name) + ".so");
}

void BM_ReloadLatency(benchmark::State& st) {
    const fs::path dir = fs::temp_directory_path() / "penumbra-bench-module";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path watched = dir / "logic.so";
    fs::copy_file(test_module("test_module_v1"), watched, fs::copy_options::overwrite_existing);
    ecs::Registry reg;
    ecs::Scheduler fixed, frame;
    fixed.add_phase("simulate");
    frame.add_phase("frame");
    (void)fixed.add_system({.name = "test.input",
                            .phase = "simulate",
                            .after = {},
                            .before = {},
                            .fn = [](auto&, double) {}});
    module::ReloaderDesc d;
    d.library = watched;
    d.cache_dir = dir / "cache";
    d.debounce_ms = double(st.range(0));
    d.probation_frames = 1;
    auto created = module::ModuleHost::create(d, {&fixed, &frame});
    if (!created) {
        st.SkipWithError(created.error().message.c_str());
        return;
    }
    auto host = std::move(*created);
    (void)host->load();
    const auto& s = host->state<TestCounterState>(TEST_COUNTER_BLOCK);
    int want = 1;
    for (auto _ : st) {
        want = want == 1 ? 2 : 1;
        fs::copy_file(test_module(want == 2 ? "test_module_v2" : "test_module_v1"), watched,
                      fs::copy_options::overwrite_existing);
        while (s.version != want) {
            host->update();
            fixed.run(reg, 0.016);
        }
    }
    st.counters["load_ms"] = host->reloader().stats().last_load_ms;
    host.reset();
    fs::remove_all(dir);
}
BENCHMARK(BM_ReloadLatency)->Arg(0)->Arg(50)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
