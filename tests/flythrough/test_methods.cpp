// The shadow-method parser: the one place method names are understood.
#include "methods.hpp"

#include <gtest/gtest.h>

using namespace penumbra;
using namespace penumbra::flythrough;

TEST(FlythroughMethods, ParsesEveryName) {
    for (const char* name : {"wedges", "hard", "pcss", "none", "hh:1", "hh:128", "hh:1024"}) {
        auto m = parse_method(name);
        ASSERT_TRUE(m) << name << ": " << m.error().message;
        EXPECT_EQ(m->name(), name);
    }
    EXPECT_EQ(parse_method("hh:64")->kind, MethodKind::HeckbertHerf);
    EXPECT_EQ(parse_method("hh:64")->samples, 64);
}

TEST(FlythroughMethods, RejectsUnknownWithClearError) {
    for (const char* bad : {"", "wedge", "HARD", "hh", "hh:", "hh:0", "hh:1025", "hh:12x", "hh:-3",
                            "pcss ", "shadowmap"}) {
        auto m = parse_method(bad);
        ASSERT_FALSE(m) << bad;
        EXPECT_EQ(m.error().code, Errc::InvalidArgument);
        EXPECT_NE(m.error().message.find(std::string("'") + bad + "'"), std::string::npos)
            << m.error().message;
    }
}
