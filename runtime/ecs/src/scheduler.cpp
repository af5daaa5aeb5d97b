#include "penumbra/ecs/scheduler.hpp"

#include "penumbra/core/check.hpp"
#include "penumbra/core/clock.hpp"
#include "penumbra/core/log.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cstdint>
#include <set>
#include <unordered_map>
#include <utility>

namespace penumbra::ecs {

void Scheduler::add_phase(std::string name) {
    PENUMBRA_CHECK(!running_, "add_phase: not allowed while the scheduler runs");
    PENUMBRA_CHECK(!name.empty(), "add_phase: a phase needs a name");
    const bool exists =
        std::any_of(phases_.begin(), phases_.end(), [&](const Phase& p) { return p.name == name; });
    PENUMBRA_CHECK(!exists, "add_phase: a phase of that name exists");
    phases_.push_back(Phase{std::move(name), {}});
    dirty_ = true;
}

Status Scheduler::add_system(SystemDesc desc) {
    PENUMBRA_CHECK(!running_, "add_system: not allowed while the scheduler runs");
    if (desc.name.empty())
        return Error::make(Errc::InvalidArgument, "add_system: a system in phase '{}' has no name",
                           desc.phase);
    if (!desc.fn)
        return Error::make(Errc::InvalidArgument, "add_system: system '{}' has no function",
                           desc.name);
    if (find(desc.name) != nullptr)
        return Error::make(Errc::InvalidArgument, "add_system: a system named '{}' exists",
                           desc.name);
    auto phase = std::find_if(phases_.begin(), phases_.end(),
                              [&](const Phase& p) { return p.name == desc.phase; });
    if (phase == phases_.end()) {
        std::vector<std::string> names = this->phases();
        return Error::make(Errc::InvalidArgument,
                           "add_system: system '{}' names unknown phase '{}' (phases: {})",
                           desc.name, desc.phase, fmt::join(names, ", "));
    }
    phase->systems.push_back(System{std::move(desc)});
    dirty_ = true;
    return {};
}

Status Scheduler::remove_system(const std::string& name) {
    PENUMBRA_CHECK(!running_, "remove_system: not allowed while the scheduler runs");
    for (Phase& phase : phases_) {
        auto it = std::find_if(phase.systems.begin(), phase.systems.end(),
                               [&](const System& s) { return s.desc.name == name; });
        if (it == phase.systems.end()) continue;
        phase.systems.erase(it);
        dirty_ = true;
        return {};
    }
    return Error::make(Errc::InvalidArgument, "remove_system: no system named '{}'", name);
}

Status Scheduler::set_enabled(const std::string& name, bool enabled) {
    System* s = find(name);
    if (s == nullptr)
        return Error::make(Errc::InvalidArgument, "set_enabled: no system named '{}'", name);
    s->enabled = enabled;
    return {};
}

Scheduler::System* Scheduler::find(const std::string& name) {
    return const_cast<System*>(std::as_const(*this).find(name));
}

const Scheduler::System* Scheduler::find(const std::string& name) const {
    for (const Phase& phase : phases_)
        for (const System& s : phase.systems)
            if (s.desc.name == name) return &s;
    return nullptr;
}

// Kahn's algorithm per phase; among the systems that are ready, the one added first goes first.
Result<std::vector<Scheduler::Slot>> Scheduler::compute_order() const {
    std::vector<Slot> order;
    std::vector<std::string> problems;
    std::unordered_map<std::string, size_t> phase_of;
    for (size_t p = 0; p < phases_.size(); ++p)
        for (const System& s : phases_[p].systems)
            phase_of.emplace(s.desc.name, p);

    for (size_t p = 0; p < phases_.size(); ++p) {
        const Phase& phase = phases_[p];
        const size_t n = phase.systems.size();
        std::unordered_map<std::string, size_t> local;
        for (size_t i = 0; i < n; ++i)
            local.emplace(phase.systems[i].desc.name, i);

        std::vector<std::vector<size_t>> succ(n), pred(n);
        bool names_ok = true;
        auto resolve = [&](const System& s, const std::string& other, const char* relation,
                           size_t& out) {
            if (auto it = local.find(other); it != local.end()) {
                out = it->second;
                return true;
            }
            names_ok = false;
            if (auto it = phase_of.find(other); it != phase_of.end())
                problems.push_back(fmt::format(
                    "system '{}' (phase '{}') is ordered {} '{}', which is in phase '{}'; "
                    "after/before only order systems of the same phase",
                    s.desc.name, phase.name, relation, other, phases_[it->second].name));
            else
                problems.push_back(fmt::format("system '{}' (phase '{}') is ordered {} unknown "
                                               "system '{}'",
                                               s.desc.name, phase.name, relation, other));
            return false;
        };
        for (size_t i = 0; i < n; ++i) {
            const System& s = phase.systems[i];
            size_t j = 0;
            for (const std::string& a : s.desc.after)
                if (resolve(s, a, "after", j)) succ[j].push_back(i), pred[i].push_back(j);
            for (const std::string& b : s.desc.before)
                if (resolve(s, b, "before", j)) succ[i].push_back(j), pred[j].push_back(i);
        }
        if (!names_ok) continue;

        std::vector<size_t> indegree(n);
        for (size_t i = 0; i < n; ++i)
            indegree[i] = pred[i].size();
        std::set<size_t> ready;
        for (size_t i = 0; i < n; ++i)
            if (indegree[i] == 0) ready.insert(i);
        size_t placed = 0;
        while (!ready.empty()) {
            const size_t i = *ready.begin();
            ready.erase(ready.begin());
            order.push_back(Slot{p, i});
            ++placed;
            for (size_t j : succ[i])
                if (--indegree[j] == 0) ready.insert(j);
        }
        if (placed == n) continue;

        // Every system left has a predecessor that is also left, so walking predecessors from
        // any of them must come back to a system already seen: that loop is a cycle.
        size_t cur = 0;
        while (indegree[cur] == 0)
            ++cur;
        std::vector<size_t> walk;
        std::vector<size_t> seen_at(n, SIZE_MAX);
        while (seen_at[cur] == SIZE_MAX) {
            seen_at[cur] = walk.size();
            walk.push_back(cur);
            cur = *std::find_if(pred[cur].begin(), pred[cur].end(),
                                [&](size_t j) { return indegree[j] != 0; });
        }
        // walk[seen_at[cur]..] runs against the edges; reverse it to read "runs before".
        std::vector<std::string> names;
        for (size_t k = walk.size(); k-- > seen_at[cur];)
            names.push_back(phase.systems[walk[k]].desc.name);
        names.push_back(names.front());
        std::vector<std::string> blocked;
        for (size_t i = 0; i < n; ++i)
            if (indegree[i] != 0) blocked.push_back(phase.systems[i].desc.name);
        problems.push_back(fmt::format("cycle in phase '{}': {} (systems left unordered: {})",
                                       phase.name, fmt::join(names, " -> "),
                                       fmt::join(blocked, ", ")));
    }
    if (!problems.empty())
        return Error::make(Errc::InvalidData, "scheduler: {}", fmt::join(problems, "; "));
    return order;
}

Status Scheduler::build() {
    PENUMBRA_CHECK(!running_, "build: not allowed while the scheduler runs");
    auto order = compute_order();
    dirty_ = false;
    error_logged_ = false;
    if (!order) {
        error_ = order.error();
        order_.clear();
        return order.error();
    }
    error_.reset();
    order_ = std::move(order.value());
    last_ms_.assign(order_.size(), 0.0);
    return {};
}

void Scheduler::run(Registry& reg, double dt) {
    PENUMBRA_CHECK(!running_, "run: the scheduler is already running");
    if (dirty_) (void)build();
    if (error_) {
        if (!error_logged_) log::error("ecs", "{}; no systems run", error_->message);
        error_logged_ = true;
        return;
    }
    running_ = true;
    struct Reset {
        bool& flag;
        ~Reset() { flag = false; }
    } reset{running_};
    for (size_t k = 0; k < order_.size(); ++k) {
        System& s = phases_[order_[k].phase].systems[order_[k].system];
        if (!s.enabled) {
            last_ms_[k] = 0.0;
            continue;
        }
        if (!options_.time_systems) {
            s.desc.fn(reg, dt);
            continue;
        }
        const Stopwatch watch;
        s.desc.fn(reg, dt);
        last_ms_[k] = watch.elapsed_ms();
    }
}

std::vector<std::string> Scheduler::order() const {
    std::vector<std::string> names;
    auto collect = [&](const std::vector<Slot>& slots) {
        for (const Slot& s : slots)
            names.push_back(phases_[s.phase].systems[s.system].desc.name);
    };
    if (!dirty_) {
        collect(order_);
    } else if (auto fresh = compute_order()) {
        collect(fresh.value());
    }
    return names;
}

std::vector<std::string> Scheduler::phases() const {
    std::vector<std::string> names;
    for (const Phase& p : phases_)
        names.push_back(p.name);
    return names;
}

bool Scheduler::has_system(const std::string& name) const {
    return find(name) != nullptr;
}

std::vector<SystemTiming> Scheduler::timings() const {
    std::vector<SystemTiming> out;
    if (!options_.time_systems || dirty_ || error_) return out;
    for (size_t k = 0; k < order_.size(); ++k) {
        const System& s = phases_[order_[k].phase].systems[order_[k].system];
        out.push_back(SystemTiming{s.desc.name, phases_[order_[k].phase].name, last_ms_[k]});
    }
    return out;
}

} // namespace penumbra::ecs
