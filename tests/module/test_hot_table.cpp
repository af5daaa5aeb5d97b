// HotTable: a plain C table (no systems) with a static fallback, as the sample game uses it.
// The test module's table is driven by hand here, with a fake host API over a local state.
#include "module_fixture.hpp"

#include "penumbra/core/log.hpp"
#include "penumbra/module/hot_table.hpp"

namespace penumbra::test {
namespace {
namespace fs = std::filesystem;
using module::CallResult;
using module::UpdateResult;

TestCounterState g_state{};

void* fake_state(PenumbraModuleContext*, const char*, uint64_t size) {
    return size == sizeof(TestCounterState) ? &g_state : nullptr;
}
void fake_log(PenumbraModuleContext*, int, const char*) {}
const PenumbraHostApi kFakeHost{PENUMBRA_MODULE_ABI_VERSION, fake_state, fake_log};

// The "statically linked" version: adds 100 and says version 100.
void fallback_simulate(PenumbraModuleContext*, const PenumbraHostApi*, double) {
    g_state.counter += 100;
    g_state.version = 100;
}
const PenumbraSystemDesc kFallbackSystems[] = {
    {"f", "simulate", nullptr, nullptr, fallback_simulate}};
const PenumbraModuleApi kFallback{
    PENUMBRA_MODULE_ABI_VERSION, 100, "fallback", kFallbackSystems, 1, nullptr, nullptr};

class HotTableTest : public ::testing::Test {
protected:
    void SetUp() override {
        g_state = {};
        dir = scratch_dir();
        watched = dir / "logic.so";
    }
    void make(bool install = true) {
        if (install) install_module(test_module("test_module_v1"), watched);
        module::ReloaderDesc d;
        d.library = watched;
        d.entry_symbol = PENUMBRA_MODULE_ENTRY_NAME;
        d.abi_version = PENUMBRA_MODULE_ABI_VERSION;
        d.cache_dir = dir / "cache";
        d.debounce_ms = 10.0;
        auto t = module::HotTable<PenumbraModuleApi>::create(
            d, &kFallback, [](const PenumbraModuleApi& api) -> Status {
                if (api.system_count < 1 || api.systems[0].run == nullptr)
                    return Error::make(Errc::InvalidData, "no simulate system");
                return {};
            });
        ASSERT_TRUE(t.has_value()) << t.error().message;
        table = std::move(*t);
    }
    CallResult simulate() {
        return table->call(g_state, [](const PenumbraModuleApi& api) {
            api.systems[0].run(nullptr, &kFakeHost, 1.0 / 60.0);
        });
    }
    // update() + one call until update() says `want` (5 s at most).
    bool until(UpdateResult want) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
        while (std::chrono::steady_clock::now() < deadline) {
            const UpdateResult r = table->update();
            simulate();
            if (r == want) return true;
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        return false;
    }

    fs::path dir, watched;
    std::unique_ptr<module::HotTable<PenumbraModuleApi>> table;
};

TEST_F(HotTableTest, FallsBackToTheStaticTableWhenTheModuleIsMissing) {
    make(/*install=*/false);
    log::Capture capture;
    EXPECT_FALSE(table->load().has_value());
    EXPECT_FALSE(table->live());
    EXPECT_EQ(&table->get(), &kFallback);
    EXPECT_EQ(simulate(), CallResult::Skipped);
    EXPECT_EQ(g_state.counter, 100);
    // The module appears later (first build finished): it goes live.
    install_module(test_module("test_module_v2"), watched);
    ASSERT_TRUE(until(UpdateResult::Loaded));
    EXPECT_TRUE(table->live());
    EXPECT_EQ(table->get().module_version, 2u);
    EXPECT_EQ(g_state.version, 2);
}

TEST_F(HotTableTest, SwapsAndRunsTheNewCode) {
    make();
    ASSERT_TRUE(table->load().has_value());
    EXPECT_EQ(simulate(), CallResult::Ran);
    EXPECT_EQ(g_state.counter, 1);
    install_module(test_module("test_module_v2"), watched);
    ASSERT_TRUE(until(UpdateResult::Loaded));
    EXPECT_EQ(table->get().module_version, 2u);
    EXPECT_EQ(g_state.version, 2);
}

TEST_F(HotTableTest, AFaultRestoresTheStateRerunsTheStepOnTheFallbackAndRollsBack) {
    make();
    ASSERT_TRUE(table->load().has_value());
    for (int i = 0; i < 8; ++i)
        simulate(), table->update(); // v1 passes probation
    ASSERT_FALSE(table->reloader().on_probation());
    g_state.crash_after = 0; // the crashing module faults in its first call
    log::Capture capture;
    install_module(test_module("test_module_crash"), watched);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (table->update() != UpdateResult::Loaded && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    ASSERT_TRUE(table->live());
    const int64_t before = g_state.counter;
    EXPECT_EQ(simulate(), CallResult::Faulted);
    // The crashing module wrote -999 before faulting; restored, then the fallback's +100 ran.
    EXPECT_EQ(g_state.counter, before + 100);
    EXPECT_EQ(g_state.version, 100);
    EXPECT_FALSE(table->live());
    EXPECT_EQ(table->update(), UpdateResult::RolledBack);
    EXPECT_TRUE(capture.contains("rolled back to version 1", log::Level::Error));
    EXPECT_TRUE(table->live());
    EXPECT_EQ(table->get().module_version, 1u);
    EXPECT_EQ(simulate(), CallResult::Ran);
    EXPECT_EQ(g_state.counter, before + 101);
}

} // namespace
} // namespace penumbra::test
