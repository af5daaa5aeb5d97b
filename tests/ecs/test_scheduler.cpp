// Scheduler: phases, ordering, errors, running.
#include "penumbra/ecs/ecs.hpp"

#include "penumbra/core/log.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using penumbra::Errc;
using penumbra::ecs::Registry;
using penumbra::ecs::Scheduler;
using penumbra::ecs::SystemDesc;

namespace {

struct Trace {
    std::vector<std::string> ran;
};

SystemDesc sys(std::string name, std::string phase, std::vector<std::string> after = {},
               std::vector<std::string> before = {}) {
    SystemDesc d;
    d.name = name;
    d.phase = std::move(phase);
    d.after = std::move(after);
    d.before = std::move(before);
    d.fn = [name](Registry& reg, double) { reg.resource<Trace>().ran.push_back(name); };
    return d;
}

} // namespace

TEST(EcsScheduler, PhasesRunInOrderAddedAndTiesKeepInsertionOrder) {
    Scheduler s;
    s.add_phase("input");
    s.add_phase("update");
    s.add_phase("render");
    ASSERT_TRUE(s.add_system(sys("draw", "render")));
    ASSERT_TRUE(s.add_system(sys("move", "update")));
    ASSERT_TRUE(s.add_system(sys("keys", "input")));
    ASSERT_TRUE(s.add_system(sys("ai", "update")));
    ASSERT_TRUE(s.build());
    EXPECT_EQ(s.order(), (std::vector<std::string>{"keys", "move", "ai", "draw"}));
    Registry reg;
    reg.set_resource<Trace>();
    s.run(reg, 0.016);
    EXPECT_EQ(reg.resource<Trace>().ran, s.order());
}

TEST(EcsScheduler, AfterAndBeforeAreRespected) {
    Scheduler s;
    s.add_phase("update");
    ASSERT_TRUE(s.add_system(sys("render_prep", "update", {"physics", "animation"})));
    ASSERT_TRUE(s.add_system(sys("physics", "update", {"input"})));
    ASSERT_TRUE(s.add_system(sys("animation", "update", {}, {"physics"})));
    ASSERT_TRUE(s.add_system(sys("input", "update", {}, {"animation"})));
    ASSERT_TRUE(s.build());
    EXPECT_EQ(s.order(),
              (std::vector<std::string>{"input", "animation", "physics", "render_prep"}));
}

TEST(EcsScheduler, CycleIsReportedWithItsSystems) {
    Scheduler s;
    s.add_phase("update");
    ASSERT_TRUE(s.add_system(sys("free", "update")));
    ASSERT_TRUE(s.add_system(sys("a", "update", {"c"})));
    ASSERT_TRUE(s.add_system(sys("b", "update", {"a"})));
    ASSERT_TRUE(s.add_system(sys("c", "update", {"b"})));
    ASSERT_TRUE(s.add_system(sys("d", "update", {"c"})));
    const auto st = s.build();
    ASSERT_FALSE(st);
    EXPECT_EQ(st.error().code, Errc::InvalidData);
    const std::string& m = st.error().message;
    EXPECT_NE(m.find("phase 'update'"), std::string::npos) << m;
    // The cycle is a -> b -> c -> a, starting at any of its members.
    const bool named = m.find("a -> b -> c -> a") != std::string::npos ||
                       m.find("b -> c -> a -> b") != std::string::npos ||
                       m.find("c -> a -> b -> c") != std::string::npos;
    EXPECT_TRUE(named) << m;
    EXPECT_NE(m.find("left unordered: a, b, c, d"), std::string::npos) << m;
    EXPECT_TRUE(s.order().empty());
}

TEST(EcsScheduler, SelfCycle) {
    Scheduler s;
    s.add_phase("p");
    ASSERT_TRUE(s.add_system(sys("loop", "p", {"loop"})));
    const auto st = s.build();
    ASSERT_FALSE(st);
    EXPECT_NE(st.error().message.find("loop -> loop"), std::string::npos) << st.error().message;
}

TEST(EcsScheduler, UnknownNamesAreErrors) {
    Scheduler s;
    s.add_phase("update");
    s.add_phase("render");
    ASSERT_TRUE(s.add_system(sys("draw", "render")));
    ASSERT_TRUE(s.add_system(sys("move", "update", {"ghost"})));
    ASSERT_TRUE(s.add_system(sys("late", "update", {}, {"draw"})));
    const auto st = s.build();
    ASSERT_FALSE(st);
    EXPECT_EQ(st.error().code, Errc::InvalidData);
    const std::string& m = st.error().message;
    EXPECT_NE(m.find("'move'"), std::string::npos) << m;
    EXPECT_NE(m.find("unknown system 'ghost'"), std::string::npos) << m;
    EXPECT_NE(m.find("'draw', which is in phase 'render'"), std::string::npos) << m;
}

TEST(EcsScheduler, AddSystemErrors) {
    Scheduler s;
    s.add_phase("update");
    auto st = s.add_system(sys("x", "nowhere"));
    ASSERT_FALSE(st);
    EXPECT_EQ(st.error().code, Errc::InvalidArgument);
    EXPECT_NE(st.error().message.find("unknown phase 'nowhere'"), std::string::npos);
    ASSERT_TRUE(s.add_system(sys("x", "update")));
    EXPECT_FALSE(s.add_system(sys("x", "update"))) << "duplicate name";
    EXPECT_FALSE(s.add_system(sys("", "update"))) << "no name";
    SystemDesc no_fn = sys("y", "update");
    no_fn.fn = nullptr;
    EXPECT_FALSE(s.add_system(no_fn));
    EXPECT_THROW(s.add_phase("update"), penumbra::ContractViolation);
}

TEST(EcsScheduler, RemoveSystem) {
    Scheduler s;
    s.add_phase("update");
    ASSERT_TRUE(s.add_system(sys("a", "update")));
    ASSERT_TRUE(s.add_system(sys("b", "update", {"a"})));
    const auto missing = s.remove_system("zzz");
    ASSERT_FALSE(missing);
    EXPECT_EQ(missing.error().code, Errc::InvalidArgument);
    ASSERT_TRUE(s.remove_system("b"));
    EXPECT_FALSE(s.has_system("b"));
    EXPECT_EQ(s.order(), std::vector<std::string>{"a"});
}

// A build failure in run() is logged once and nothing runs until the systems change.
TEST(EcsScheduler, RunWithBrokenOrderRunsNothingAndLogsOnce) {
    penumbra::log::Capture capture;
    Scheduler s;
    s.add_phase("update");
    ASSERT_TRUE(s.add_system(sys("a", "update")));
    ASSERT_TRUE(s.add_system(sys("b", "update", {"a"})));
    Registry reg;
    reg.set_resource<Trace>();
    s.run(reg, 0.0);
    EXPECT_EQ(reg.resource<Trace>().ran, (std::vector<std::string>{"a", "b"}));
    ASSERT_TRUE(s.remove_system("a")); // b now names an unknown system
    reg.resource<Trace>().ran.clear();
    s.run(reg, 0.0);
    s.run(reg, 0.0);
    EXPECT_TRUE(reg.resource<Trace>().ran.empty());
    EXPECT_EQ(capture.count(penumbra::log::Level::Error), 1u);
    EXPECT_TRUE(capture.contains("unknown system 'a'", penumbra::log::Level::Error));
    ASSERT_TRUE(s.add_system(sys("a", "update")));
    s.run(reg, 0.0);
    EXPECT_EQ(reg.resource<Trace>().ran, (std::vector<std::string>{"a", "b"}));
}

TEST(EcsScheduler, DtReachesSystemsAndDisabledSystemsAreSkipped) {
    Scheduler s({.time_systems = true});
    s.add_phase("update");
    double seen = 0;
    SystemDesc d;
    d.name = "integrate";
    d.phase = "update";
    d.fn = [&](Registry&, double dt) { seen += dt; };
    ASSERT_TRUE(s.add_system(d));
    ASSERT_TRUE(s.add_system(sys("other", "update")));
    Registry reg;
    reg.set_resource<Trace>();
    s.run(reg, 0.5);
    ASSERT_TRUE(s.set_enabled("integrate", false));
    s.run(reg, 0.25);
    EXPECT_EQ(seen, 0.5);
    EXPECT_EQ(reg.resource<Trace>().ran.size(), 2u);
    EXPECT_FALSE(s.set_enabled("nope", true));
    const auto t = s.timings();
    ASSERT_EQ(t.size(), 2u);
    EXPECT_EQ(t[0].name, "integrate");
    EXPECT_EQ(t[0].phase, "update");
    EXPECT_EQ(t[0].ms, 0.0) << "disabled in the last run";
    EXPECT_GE(t[1].ms, 0.0);
}

TEST(EcsScheduler, ChangingSystemsInsideRunIsAContractViolation) {
    Scheduler s;
    s.add_phase("update");
    SystemDesc d;
    d.name = "meddler";
    d.phase = "update";
    d.fn = [&](Registry&, double) { (void)s.remove_system("meddler"); };
    ASSERT_TRUE(s.add_system(d));
    Registry reg;
    EXPECT_THROW(s.run(reg, 0.0), penumbra::ContractViolation);
    EXPECT_TRUE(s.has_system("meddler"));
}
