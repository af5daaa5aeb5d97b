// PassTimer: a ring of latency+1 frames of GL_TIME_ELAPSED queries (or glFinish wall times),
// and a per-pass history for medians.
#include "penumbra/gpu/pass_timer.hpp"

#include "penumbra/core/check.hpp"
#include "penumbra/core/clock.hpp"
#include "penumbra/core/log.hpp"

#include <algorithm>

namespace penumbra::gpu {

std::string_view timing_source(TimingMode mode) {
    return mode == TimingMode::TimerQuery ? "timer-query" : "glFinish-wall";
}

PassTimer::PassTimer(PassTimerOptions options) : options_(options) {
    PENUMBRA_CHECK(options_.latency >= 1, "PassTimer latency must be at least one frame");
    PENUMBRA_CHECK(options_.history >= 1, "PassTimer history must be at least one frame");
    ring_.resize(size_t(options_.latency) + 1);
}

void PassTimer::set_mode(TimingMode mode) {
    PENUMBRA_CHECK(!in_pass_, "set_mode inside a pass");
    options_.mode = mode;
    for (Slot& s : ring_) {
        s.used = 0;
        s.issued = false;
    }
    frame_ = 0;
    latest_.clear();
    history_.clear();
}

void PassTimer::begin(std::string_view name) {
    PENUMBRA_CHECK(!in_pass_, "PassTimer passes do not nest: end() the previous one first");
    Slot& s = ring_[frame_];
    if (s.used == s.passes.size()) s.passes.emplace_back();
    Pending& p = s.passes[s.used++];
    p.name.assign(name);
    in_pass_ = true;
    if (options_.mode == TimingMode::TimerQuery) {
        if (!p.query) p.query = Query::create(GL_TIME_ELAPSED);
        p.query.begin();
    } else {
        glFinish(); // the pass starts with an idle GPU
        pass_start_ms_ = now_ms();
    }
}

void PassTimer::end() {
    PENUMBRA_CHECK(in_pass_, "PassTimer::end() without begin()");
    Slot& s = ring_[frame_];
    Pending& p = s.passes[s.used - 1];
    if (options_.mode == TimingMode::TimerQuery) {
        p.query.end();
    } else {
        glFinish();
        p.wall_ms = now_ms() - pass_start_ms_;
    }
    s.issued = true;
    in_pass_ = false;
}

void PassTimer::end_frame() {
    PENUMBRA_CHECK(!in_pass_, "end_frame() inside a pass");
    if (options_.mode == TimingMode::Finish) {
        harvest(ring_[frame_]); // wall times are known now
        return;
    }
    frame_ = (frame_ + 1) % ring_.size();
    harvest(ring_[frame_]); // issued `latency` frames ago; about to be reused
}

void PassTimer::harvest(Slot& slot) {
    if (slot.issued) {
        std::vector<std::pair<std::string, double>> frame;
        frame.reserve(slot.used);
        bool ready = true;
        for (size_t i = 0; i < slot.used && ready; ++i) {
            Pending& p = slot.passes[i];
            if (options_.mode == TimingMode::Finish) {
                frame.emplace_back(p.name, p.wall_ms);
            } else if (auto ns = p.query.try_result()) {
                frame.emplace_back(p.name, double(*ns) * 1e-6);
            } else {
                ready = false; // never wait: drop this frame's figures
            }
        }
        if (ready) {
            complete(frame);
        } else {
            ++frames_dropped_;
            log::debug("gpu", "pass timings of a frame were not ready after {} frames; dropped",
                       options_.latency);
        }
    }
    slot.used = 0;
    slot.issued = false;
}

PassTimer::History& PassTimer::history_for(const std::string& name) {
    for (History& h : history_)
        if (h.name == name) return h;
    history_.push_back(History{name, {}});
    return history_.back();
}

void PassTimer::complete(const std::vector<std::pair<std::string, double>>& frame) {
    latest_ = frame;
    for (const auto& [name, ms] : frame) {
        History& h = history_for(name);
        h.values.push_back(ms);
        while (h.values.size() > size_t(options_.history))
            h.values.pop_front();
    }
    ++frames_completed_;
}

std::optional<double> PassTimer::median_ms(std::string_view name) const {
    for (const History& h : history_) {
        if (h.name != name || h.values.empty()) continue;
        std::vector<double> v(h.values.begin(), h.values.end());
        const size_t mid = v.size() / 2;
        std::nth_element(v.begin(), v.begin() + long(mid), v.end());
        double m = v[mid];
        if (v.size() % 2 == 0) m = 0.5 * (m + *std::max_element(v.begin(), v.begin() + long(mid)));
        return m;
    }
    return std::nullopt;
}

std::vector<PassTime> PassTimer::latest() const {
    std::vector<PassTime> out;
    out.reserve(latest_.size());
    for (const auto& [name, ms] : latest_) {
        PassTime t;
        t.name = name;
        t.ms = ms;
        t.source = std::string(source());
        t.median_ms = median_ms(name).value_or(ms);
        for (const History& h : history_)
            if (h.name == name) t.samples = int(h.values.size());
        out.push_back(std::move(t));
    }
    return out;
}

} // namespace penumbra::gpu
