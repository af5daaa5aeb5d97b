// ModuleHost + Reloader: swapping versions under a running host, every way a new build can be
// broken, rollback after a crash on probation, and repeated reloads without leaks.
#include "module_fixture.hpp"

#include "penumbra/core/log.hpp"
#include "penumbra/module/library.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>

namespace penumbra::test {
namespace {
namespace fs = std::filesystem;
using module::UpdateResult;

size_t files_in(const fs::path& d) {
    size_t n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(d))
        ++n;
    return n;
}

TEST_F(ModuleTest, LoadsAndRunsTheModuleSystemsInTheirPhases) {
    make_host("test_module_v1");
    EXPECT_EQ(host->systems(), (std::vector<std::string>{"test.simulate", "test.frame"}));
    EXPECT_EQ(fixed.order(), (std::vector<std::string>{"test.input", "test.simulate"}));
    EXPECT_TRUE(frame.has_system("test.frame"));
    ASSERT_NE(host->api(), nullptr);
    EXPECT_EQ(host->api()->module_version, 1u);
    steps(3);
    EXPECT_EQ(state->counter, 3);
    EXPECT_EQ(state->steps, 3);
    EXPECT_EQ(state->frames, 3);
    EXPECT_EQ(state->loads, 1);
    const fs::path copy = host->reloader().current_copy();
    EXPECT_TRUE(module::is_mapped(copy));
    // Destroying the host removes every system (no std::function into the module is left in a
    // scheduler) before the library is closed and unmapped.
    host.reset();
    EXPECT_EQ(fixed.order(), (std::vector<std::string>{"test.input"}));
    EXPECT_FALSE(frame.has_system("test.frame"));
    EXPECT_FALSE(module::is_mapped(copy));
    EXPECT_FALSE(fs::exists(copy));
    fixed.run(reg, 1.0 / 60.0); // runs only the host's system
    frame.run(reg, 1.0 / 60.0);
}

TEST_F(ModuleTest, SwapKeepsStateAndChangesBehaviour) {
    make_host("test_module_v1");
    const ecs::Entity e = reg.create();
    reg.emplace<int>(e, 42);
    steps(10);
    ASSERT_EQ(state->counter, 10);
    const fs::path v1_copy = host->reloader().current_copy();

    const auto written = std::chrono::system_clock::now();
    install_module(test_module("test_module_v2"), watched);
    ASSERT_TRUE(step_until(UpdateResult::Loaded)) << "the watcher never reported the new build";
    const double waited =
        std::chrono::duration<double, std::milli>(std::chrono::system_clock::now() - written)
            .count();
    // The step that reported Loaded already ran version 2 once, on the state version 1 left.
    EXPECT_EQ(before.version, 1);
    EXPECT_EQ(state->version, 2);
    EXPECT_EQ(state->counter, before.counter + 10);
    EXPECT_EQ(state->steps, before.steps + 1);
    EXPECT_EQ(host->api()->module_version, 2u);
    EXPECT_EQ(state->unloads, 1);
    EXPECT_EQ(state->loads, 2);
    steps(2);
    EXPECT_EQ(state->counter, before.counter + 3 * 10);
    // ECS state was never touched.
    ASSERT_TRUE(reg.alive(e));
    EXPECT_EQ(reg.get<int>(e), 42);
    // Version 1 stays mapped as the fallback during probation, then is really unmapped.
    EXPECT_TRUE(module::is_mapped(v1_copy));
    ASSERT_TRUE(step_until(UpdateResult::Promoted));
    EXPECT_FALSE(module::is_mapped(v1_copy));
    EXPECT_FALSE(fs::exists(v1_copy));
    EXPECT_EQ(host->reloader().stats().still_mapped, 0u);
    // Latency runs from the file's mtime to the new code's first call: at least the watcher's
    // debounce (10 ms, make_host), at most what this test waited for the load, plus a tick of the
    // kernel's coarse file clock (mtime may lag the write by up to one, 4 ms at HZ=250).
    EXPECT_GE(host->reloader().stats().last_latency_ms, 10.0);
    EXPECT_LE(host->reloader().stats().last_latency_ms, waited + 10.0);
    EXPECT_EQ(host->reloader().stats().latency_version, 2u);
}

TEST_F(ModuleTest, SameBytesAreNotReloaded) {
    make_host("test_module_v1");
    install_module(test_module("test_module_v1"), watched);
    ASSERT_TRUE(step_until(UpdateResult::Unchanged));
    EXPECT_EQ(host->reloader().stats().loads, 1u);
    EXPECT_EQ(host->reloader().version(), 1u);
}

struct Broken {
    const char* module; // or nullptr: write garbage bytes
    const char* reason; // a substring of the logged reason
};

class BrokenModuleTest : public ModuleTest, public ::testing::WithParamInterface<Broken> {};

TEST_P(BrokenModuleTest, IsRejectedAndTheOldVersionKeepsRunning) {
    make_host("test_module_v1");
    steps(6); // past probation
    log::Capture capture;
    if (GetParam().module) {
        install_module(test_module(GetParam().module), watched);
    } else {
        std::ofstream(watched, std::ios::binary | std::ios::trunc) << "not an ELF file\n";
    }
    ASSERT_TRUE(step_until(UpdateResult::Rejected));
    EXPECT_TRUE(capture.contains(GetParam().reason, log::Level::Error))
        << host->reloader().stats().last_error;
    EXPECT_TRUE(capture.contains("keeping version 1", log::Level::Error));
    EXPECT_EQ(host->reloader().stats().rejected, 1u);
    EXPECT_EQ(host->api()->module_version, 1u);
    EXPECT_EQ(host->systems().size(), 2u);
    EXPECT_EQ(fixed.order(), (std::vector<std::string>{"test.input", "test.simulate"}));
    EXPECT_EQ(state->counter, before.counter + 1); // the rejecting step ran version 1
    steps(2);
    EXPECT_EQ(state->version, 1);
    EXPECT_EQ(state->counter, before.counter + 3);
    // The rejected copy is closed, unmapped and deleted: only version 1's copy is left.
    EXPECT_EQ(host->reloader().stats().still_mapped, 0u);
    EXPECT_EQ(files_in(dir / "cache"), 1u);
}

INSTANTIATE_TEST_SUITE_P(
    Ways, BrokenModuleTest,
    ::testing::Values(
        Broken{nullptr, "dlopen failed"},
        Broken{"test_module_bad_abi", "ABI version 999 but the host speaks version 1"},
        Broken{"test_module_no_entry", "symbol 'penumbra_module_entry' not found"},
        Broken{"test_module_undefined", "undefined symbol: penumbra_test_no_such_function"},
        Broken{"test_module_bad_layout", "on_load refused"},
        Broken{"test_module_bad_phase", "phase 'no-such-phase'"}),
    [](const auto& info) {
        return std::string(info.param.module ? info.param.module + 12 : "garbage");
    });

TEST_F(ModuleTest, CrashOnProbationRollsBackWithStateRestored) {
    make_host("test_module_v1");
    state->crash_after = 3; // version 3 runs three steps, then faults
    steps(10);
    const fs::path v1_copy = host->reloader().current_copy();
    log::Capture capture;
    install_module(test_module("test_module_crash"), watched);
    ASSERT_TRUE(step_until(UpdateResult::Loaded));
    EXPECT_EQ(state->version, 3);
    EXPECT_TRUE(host->reloader().on_probation());
    const TestCounterState at_load = before;

    int64_t counter_before_fault = 0;
    module::UpdateResult r = UpdateResult::Idle;
    for (int i = 0; i < 10 && r != UpdateResult::RolledBack; ++i) {
        counter_before_fault = state->counter;
        r = step();
    }
    ASSERT_EQ(r, UpdateResult::RolledBack);
    EXPECT_TRUE(capture.contains("crashed on probation (SIGSEGV at 0x10)", log::Level::Error))
        << host->reloader().stats().last_error;
    EXPECT_TRUE(capture.contains("rolled back to version 1", log::Level::Error));
    EXPECT_EQ(host->reloader().stats().rollbacks, 1u);
    EXPECT_EQ(host->api()->module_version, 1u);
    EXPECT_EQ(host->reloader().current_copy(), v1_copy);
    EXPECT_FALSE(host->reloader().on_probation());
    // The step that rolled back ran version 1 on the state as it was before the faulting call
    // (the crashing module had written -999 into it before faulting).
    EXPECT_EQ(state->version, 1);
    EXPECT_EQ(state->counter, counter_before_fault + 1);
    EXPECT_EQ(state->steps, at_load.steps + 3 + 1);
    EXPECT_EQ(host->reloader().stats().still_mapped, 0u);
    EXPECT_EQ(files_in(dir / "cache"), 1u);
    steps(3);
    EXPECT_EQ(state->counter, counter_before_fault + 4);
}

TEST_F(ModuleTest, CrashOfTheFirstLoadLeavesNoModule) {
    install_module(test_module("test_module_crash"), watched);
    module::ReloaderDesc desc;
    desc.library = watched;
    desc.cache_dir = dir / "cache";
    desc.watch = false;
    auto h = module::ModuleHost::create(desc, {&fixed, &frame});
    ASSERT_TRUE(h.has_value());
    host = std::move(*h);
    ASSERT_TRUE(host->load().has_value());
    log::Capture capture;
    EXPECT_EQ(step(), UpdateResult::Idle); // faults in this step's run
    EXPECT_EQ(step(), UpdateResult::RolledBack);
    EXPECT_TRUE(capture.contains("no earlier version to roll back to", log::Level::Error));
    EXPECT_EQ(host->api(), nullptr);
    EXPECT_TRUE(host->systems().empty());
    EXPECT_EQ(fixed.order(), (std::vector<std::string>{"test.input"}));
    EXPECT_EQ(host->state<TestCounterState>(TEST_COUNTER_BLOCK).counter, 0); // restored
}

TEST_F(ModuleTest, HundredReloadsLeakNeitherMappingsNorMemory) {
    make_host("test_module_v1", /*probation=*/1);
    // Warm up: the first swaps allocate the dynamic linker's and the host's steady-state memory.
    for (const char* m : {"test_module_v2", "test_module_v1"}) {
        install_module(test_module(m), watched);
        ASSERT_TRUE(step_until(UpdateResult::Loaded));
        ASSERT_TRUE(step_until(UpdateResult::Promoted));
    }
    const size_t maps_before = module::count_mappings();
    const size_t ours_before = module::count_mappings(dir / "cache");
    ASSERT_GT(ours_before, 0u); // the live library
    const size_t rss_before = module::resident_bytes();
    int64_t expected = state->counter;
    for (int i = 0; i < 100; ++i) {
        const bool v2 = i % 2 == 0;
        install_module(test_module(v2 ? "test_module_v2" : "test_module_v1"), watched);
        ASSERT_TRUE(step_until(UpdateResult::Loaded)) << "reload " << i;
        expected = state->counter; // includes the first step of the new version
        ASSERT_EQ(state->version, v2 ? 2 : 1);
        ASSERT_TRUE(step_until(UpdateResult::Promoted)) << "reload " << i;
        expected += v2 ? 10 : 1;
        ASSERT_EQ(state->counter, expected);
    }
    const size_t maps_after = module::count_mappings();
    const size_t ours_after = module::count_mappings(dir / "cache");
    const size_t rss_after = module::resident_bytes();
    EXPECT_EQ(host->reloader().stats().loads, 103u);
    EXPECT_EQ(host->reloader().stats().closed, 102u);
    EXPECT_EQ(host->reloader().stats().still_mapped, 0u);
    EXPECT_EQ(files_in(dir / "cache"), 1u);
    // Only the live library's mappings are left of all the copies, and the process has as many
    // mappings as before (a leaked library would add 4-5 per reload). ASan's allocator maps more
    // memory as its quarantine fills, so there the total may grow by a few.
    EXPECT_EQ(ours_after, ours_before);
#ifndef __SANITIZE_ADDRESS__
    EXPECT_EQ(maps_after, maps_before);
#else
    EXPECT_LT(maps_after, maps_before + 10);
#endif
    // A leaked library would cost at least its pages (~16 KiB each, 1.6 MiB for 100). Under ASan
    // freed memory sits in the sanitizer's quarantine (up to 256 MiB), so RSS says nothing there;
    // the mapping count above still does.
#ifndef __SANITIZE_ADDRESS__
    EXPECT_LT(double(rss_after), double(rss_before) + 1.0 * 1024 * 1024)
        << "RSS " << rss_before << " -> " << rss_after;
#else
    std::printf("[ asan ] RSS %zu -> %zu bytes over 100 reloads (quarantine)\n", rss_before,
                rss_after);
#endif
    EXPECT_EQ(state->loads, 103);
    EXPECT_EQ(state->unloads, 102);
}

TEST_F(ModuleTest, ALibraryWithGnuUniqueSymbolsIsReportedStillMapped) {
    make_host("test_module_sticky", /*probation=*/0);
    const fs::path sticky_copy = host->reloader().current_copy();
    log::Capture capture(true);
    log::set_level(log::Level::Warn);
    install_module(test_module("test_module_v1"), watched);
    ASSERT_TRUE(step_until(UpdateResult::Loaded));
    log::set_level(log::Level::Error);
    // Without -fno-gnu-unique glibc keeps the library: the check must see it.
    EXPECT_EQ(host->reloader().stats().still_mapped, 1u);
    EXPECT_TRUE(module::is_mapped(sticky_copy));
    EXPECT_TRUE(capture.contains("still mapped after dlclose", log::Level::Warn));
}

} // namespace
} // namespace penumbra::test

namespace penumbra::test {
namespace {

// The module "linked statically": same system names, adds 1000 per step.
void static_simulate(PenumbraModuleContext* ctx, const PenumbraHostApi* host, double) {
    auto* s = static_cast<TestCounterState*>(
        host->state(ctx, TEST_COUNTER_BLOCK, sizeof(TestCounterState)));
    s->counter += 1000;
    s->version = 1000;
}
const PenumbraSystemDesc kStaticSystems[] = {
    {"test.simulate", "simulate", nullptr, nullptr, static_simulate}};
const PenumbraModuleApi kStatic{
    PENUMBRA_MODULE_ABI_VERSION, 1000, "static", kStaticSystems, 1, nullptr, nullptr};

TEST_F(ModuleTest, StaticModuleRunsWhileNoLibraryIsLive) {
    module::ReloaderDesc desc;
    desc.library = watched; // not there yet
    desc.cache_dir = dir / "cache";
    desc.debounce_ms = 10.0;
    auto h = module::ModuleHost::create(desc, {&fixed, &frame}, &kStatic);
    ASSERT_TRUE(h.has_value()) << h.error().message;
    host = std::move(*h);
    state = &host->state<TestCounterState>(TEST_COUNTER_BLOCK);
    {
        log::Capture quiet;
        EXPECT_FALSE(host->load().has_value());
        EXPECT_TRUE(quiet.contains("file not found", log::Level::Error));
    }
    EXPECT_TRUE(host->fallback_active());
    EXPECT_STREQ(host->api()->name, "static");
    step();
    EXPECT_EQ(state->counter, 1000);

    // The library appears: it replaces the static systems, state carries on.
    install_module(test_module("test_module_v1"), watched);
    ASSERT_TRUE(step_until(UpdateResult::Loaded));
    EXPECT_FALSE(host->fallback_active());
    EXPECT_EQ(host->api()->module_version, 1u);
    EXPECT_EQ(state->counter, before.counter + 1);
    EXPECT_EQ(fixed.order(), (std::vector<std::string>{"test.input", "test.simulate"}));
    EXPECT_TRUE(frame.has_system("test.frame"));
}

TEST_F(ModuleTest, StaticModuleComesBackWhenTheFirstLibraryCrashes) {
    install_module(test_module("test_module_crash"), watched);
    module::ReloaderDesc desc;
    desc.library = watched;
    desc.cache_dir = dir / "cache";
    desc.watch = false;
    auto h = module::ModuleHost::create(desc, {&fixed, &frame}, &kStatic);
    ASSERT_TRUE(h.has_value());
    host = std::move(*h);
    ASSERT_TRUE(host->load().has_value());
    EXPECT_FALSE(host->fallback_active());
    log::Capture capture;
    step(); // faults; state restored
    EXPECT_EQ(step(), UpdateResult::RolledBack);
    EXPECT_TRUE(host->fallback_active());
    EXPECT_FALSE(frame.has_system("test.frame")); // the static module has no frame system
    auto& s = host->state<TestCounterState>(TEST_COUNTER_BLOCK);
    EXPECT_EQ(s.counter, 1000); // the rollback step ran the static system on restored state
}

TEST(ModuleHostStatic, AnInvalidStaticModuleIsAnError) {
    ecs::Scheduler sched;
    sched.add_phase("simulate");
    const PenumbraSystemDesc bad[] = {{"x", "simulate", nullptr, nullptr, nullptr}};
    const PenumbraModuleApi api{PENUMBRA_MODULE_ABI_VERSION, 1, "bad", bad, 1, nullptr, nullptr};
    module::ReloaderDesc desc;
    desc.library = scratch_dir() / "none.so";
    desc.watch = false;
    auto h = module::ModuleHost::create(desc, {&sched}, &api);
    ASSERT_FALSE(h.has_value());
    EXPECT_NE(h.error().message.find("lacks a name, a phase or a function"), std::string::npos)
        << h.error().message;
}

} // namespace
} // namespace penumbra::test
