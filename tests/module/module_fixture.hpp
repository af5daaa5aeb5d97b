// Shared by the module tests: where the prebuilt test modules are, a watched scratch directory,
// and a host loop that pumps a ModuleHost and two schedulers until something happens.
#pragma once

#include "penumbra/ecs/registry.hpp"
#include "penumbra/ecs/scheduler.hpp"
#include "penumbra/module/module_host.hpp"
#include "test_module_state.h"
#include "testing/paths.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <thread>

namespace penumbra::test {

// A module built by CMake at build time (tests/module/CMakeLists.txt).
inline std::filesystem::path test_module(const std::string& name) {
    return std::filesystem::path(TEST_MODULE_DIR) / (name + ".so");
}

// Replaces `to` in place (open, truncate, write, close → IN_CLOSE_WRITE), as cp and most build
// tools do; the Reloader must not care that the live code came from this path.
inline void install_module(const std::filesystem::path& from, const std::filesystem::path& to) {
    std::filesystem::copy_file(from, to, std::filesystem::copy_options::overwrite_existing);
}

class ModuleTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir = scratch_dir();
        watched = dir / "game_logic.so";
        fixed.add_phase("input");
        fixed.add_phase("simulate");
        frame.add_phase("frame");
        // The host's own system that the module orders itself after.
        ASSERT_TRUE(fixed
                        .add_system({.name = "test.input",
                                     .phase = "simulate",
                                     .after = {},
                                     .before = {},
                                     .fn = [](auto&, double) {}})
                        .has_value());
    }

    void make_host(const std::string& initial, int probation = 5) {
        install_module(test_module(initial), watched);
        module::ReloaderDesc desc;
        desc.library = watched;
        desc.cache_dir = dir / "cache";
        desc.debounce_ms = 10.0;
        desc.probation_frames = probation;
        auto h = module::ModuleHost::create(desc, {&fixed, &frame});
        ASSERT_TRUE(h.has_value()) << h.error().message;
        host = std::move(*h);
        Status s = host->load();
        ASSERT_TRUE(s.has_value()) << s.error().message;
        state = &host->state<TestCounterState>(TEST_COUNTER_BLOCK);
    }

    // One host frame: reload bookkeeping, one fixed step, one frame step.
    module::UpdateResult step() {
        const module::UpdateResult r = host->update();
        fixed.run(reg, 1.0 / 60.0);
        frame.run(reg, 1.0 / 60.0);
        return r;
    }

    // Steps until update() reports `want` (returns true) or 5 s pass (a broken watcher).
    // `before` keeps the state as it was before the last step.
    bool step_until(module::UpdateResult want) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
        while (std::chrono::steady_clock::now() < deadline) {
            if (state) before = *state;
            if (step() == want) return true;
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        return false;
    }

    void steps(int n) {
        for (int i = 0; i < n; ++i)
            step();
    }

    std::filesystem::path dir, watched;
    ecs::Registry reg;
    ecs::Scheduler fixed, frame;
    std::unique_ptr<module::ModuleHost> host;
    TestCounterState* state = nullptr;
    TestCounterState before{};
};

} // namespace penumbra::test
