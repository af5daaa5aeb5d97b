// Scheduler: systems (functions over the registry) in named phases with explicit ordering.
//
// Phases run in the order they were added. Inside a phase, systems are ordered topologically
// by their after/before lists (names of systems in the same phase); systems the lists leave
// unordered keep the order in which they were added, so the result is deterministic.
//
// Errors are data errors (Status; why: runtime/ecs/README.md):
//   add_system: no name, no function, duplicate name, unknown phase
//               (the message lists the phases)                            -> Errc::InvalidArgument
//   remove_system / set_enabled: unknown name                             -> Errc::InvalidArgument
//   build: unknown name in after/before, name of another phase's system,
//          a cycle (the message lists the cycle, "a -> b -> a", and the
//          systems it leaves unordered)                                   -> Errc::InvalidData
// run() builds first when the systems changed; if that build fails it logs the error once (channel
// "ecs") and runs nothing until the systems change again — it never runs a half-ordered frame.
//
// Contracts: add_phase with an empty or existing name; add/remove systems or add phases from
// inside run() (set_enabled is fine there).
#pragma once

#include "penumbra/core/error.hpp"

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace penumbra::ecs {

class Registry;

struct SystemDesc {
    std::string name;
    std::string phase;
    std::vector<std::string> after, before; // names of systems in the same phase
    std::function<void(Registry&, double dt)> fn;
};

struct SchedulerOptions {
    // Measure each system's wall time in run() (two clock reads per system); see timings().
    bool time_systems = false;
};

struct SystemTiming {
    std::string name;
    std::string phase;
    double ms = 0.0; // wall time of the last run; 0 for disabled systems
};

class Scheduler {
public:
    explicit Scheduler(SchedulerOptions options = {}) : options_(options) {}

    void add_phase(std::string name); // phases run in the order added
    Status add_system(SystemDesc desc);
    Status remove_system(const std::string& name);
    // A disabled system keeps its place in the order but is skipped by run().
    Status set_enabled(const std::string& name, bool enabled);

    // Topological order per phase; a cycle or an unknown name is Errc::InvalidData.
    Status build();
    // Builds first if the systems changed; then runs phase by phase.
    void run(Registry& reg, double dt);

    // Flattened execution order (disabled systems included), for tests and UI. Empty when the
    // systems do not build.
    std::vector<std::string> order() const;
    std::vector<std::string> phases() const;
    bool has_system(const std::string& name) const;

    SchedulerOptions& options() { return options_; }
    // Per system of the last run(), in execution order; empty unless options().time_systems.
    std::vector<SystemTiming> timings() const;

private:
    struct System {
        SystemDesc desc;
        bool enabled = true;
    };
    struct Phase {
        std::string name;
        std::vector<System> systems; // in order added
    };
    struct Slot {
        size_t phase;
        size_t system;
    };

    Result<std::vector<Slot>> compute_order() const;
    System* find(const std::string& name);
    const System* find(const std::string& name) const;

    SchedulerOptions options_;
    std::vector<Phase> phases_;
    std::vector<Slot> order_; // valid when !dirty_ and !error_
    std::vector<double> last_ms_;
    bool dirty_ = true;
    bool running_ = false;
    std::optional<Error> error_; // the last build's failure, logged once by run()
    bool error_logged_ = false;
};

} // namespace penumbra::ecs
