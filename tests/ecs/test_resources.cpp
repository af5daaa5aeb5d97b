// Resources: one instance per type, owned by the registry.
#include "components.hpp"

#include <gtest/gtest.h>

#include <mutex>
#include <string>
#include <vector>

using penumbra::ContractViolation;
using penumbra::ecs::Registry;

namespace {

struct Settings {
    std::string name;
    int level = 0;
};

struct Noisy {
    std::vector<std::string>* log;
    std::string name;
    ~Noisy() { log->push_back(name); }
};
struct OtherNoisy : Noisy {};

} // namespace

TEST(EcsResources, SetGetTry) {
    Registry reg;
    EXPECT_EQ(reg.try_resource<Settings>(), nullptr);
    EXPECT_THROW(reg.resource<Settings>(), ContractViolation);
    Settings& s = reg.set_resource<Settings>("easy", 1);
    EXPECT_EQ(&reg.resource<Settings>(), &s);
    EXPECT_EQ(reg.try_resource<Settings>(), &s);
    reg.resource<Settings>().level = 3;
    const Registry& c = reg;
    EXPECT_EQ(c.resource<Settings>().level, 3);
    EXPECT_EQ(c.try_resource<int>(), nullptr);
}

TEST(EcsResources, SetAgainReplaces) {
    std::vector<std::string> log; // outlives the registry, whose Noisy logs into it
    Registry reg;
    reg.set_resource<Noisy>(&log, "first");
    Noisy& second = reg.set_resource<Noisy>(&log, "second");
    EXPECT_EQ(log, std::vector<std::string>{"first"}) << "the old instance is destroyed";
    EXPECT_EQ(&reg.resource<Noisy>(), &second);
}

TEST(EcsResources, DestroyedInReverseOrderOfFirstSet) {
    std::vector<std::string> log;
    {
        Registry reg;
        reg.set_resource<Noisy>(&log, "a");
        reg.set_resource<OtherNoisy>(OtherNoisy{{&log, "b"}});
        log.clear(); // OtherNoisy's temporary logged on the way in
    }
    EXPECT_EQ(log, (std::vector<std::string>{"b", "a"}));
}

TEST(EcsResources, ClearKeepsResourcesAndNonMovableTypesWork) {
    Registry reg;
    reg.set_resource<std::mutex>();
    reg.set_resource<int>(5);
    reg.emplace<ecs_test::Health>(reg.create());
    reg.clear();
    EXPECT_EQ(reg.resource<int>(), 5);
    std::lock_guard lock(reg.resource<std::mutex>());
}
