// The shared shadow-method parser (penumbra/shadow/method.hpp): every name both tools
// accept, the hh:N bounds, and errors that quote the bad string and list the valid ones. No GL.
#include "penumbra/shadow/method.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace penumbra;
using namespace penumbra::shadow;

TEST(ShadowMethod, ParsesEveryNameAndRoundTripsItsSpelling) {
    for (const char* name : {"wedges", "wedges:falloff", "hard", "pcss", "none", "hh:1", "hh:256",
                             "hh:1024", "hh:4096"}) {
        auto m = parse_shadow_method(name);
        ASSERT_TRUE(m) << name << ": " << m.error().message;
        EXPECT_EQ(m->name(), name);
        auto again = parse_shadow_method(m->name());
        ASSERT_TRUE(again);
        EXPECT_EQ(*again, *m);
    }
}

TEST(ShadowMethod, ParsedValuesHaveTheirKindAndParameters) {
    EXPECT_EQ(parse_shadow_method("wedges")->kind, MethodKind::Wedges);
    EXPECT_FALSE(parse_shadow_method("wedges")->falloff);
    EXPECT_EQ(parse_shadow_method("wedges:falloff")->kind, MethodKind::Wedges);
    EXPECT_TRUE(parse_shadow_method("wedges:falloff")->falloff);
    EXPECT_EQ(parse_shadow_method("hard")->kind, MethodKind::Hard);
    EXPECT_EQ(parse_shadow_method("pcss")->kind, MethodKind::Pcss);
    EXPECT_EQ(parse_shadow_method("none")->kind, MethodKind::None);
    auto hh = parse_shadow_method("hh:64");
    ASSERT_TRUE(hh);
    EXPECT_EQ(hh->kind, MethodKind::HeckbertHerf);
    EXPECT_EQ(hh->samples, 64);
    EXPECT_FALSE(hh->falloff);
    // Leading zeros are a number like any other; the canonical spelling drops them.
    EXPECT_EQ(parse_shadow_method("hh:0064")->name(), "hh:64");
}

TEST(ShadowMethod, HhSampleCountBounds) {
    const int max = kMaxHhSamples;
    EXPECT_TRUE(parse_shadow_method("hh:1"));
    EXPECT_TRUE(parse_shadow_method("hh:" + std::to_string(max)));
    for (const std::string& bad : {std::string("hh:0"), "hh:" + std::to_string(max + 1),
                                   std::string("hh:-1"), std::string("hh:99999999999999999999")}) {
        auto m = parse_shadow_method(bad);
        ASSERT_FALSE(m) << bad;
        EXPECT_EQ(m.error().code, Errc::InvalidArgument);
        EXPECT_NE(m.error().message.find("'" + bad + "'"), std::string::npos) << m.error().message;
        EXPECT_NE(m.error().message.find("1.." + std::to_string(max)), std::string::npos)
            << m.error().message;
    }
    // A tool's own, lower cap (the flythrough's 1024) is honoured and named in the message.
    EXPECT_TRUE(parse_shadow_method("hh:1024", 1024));
    auto over = parse_shadow_method("hh:1025", 1024);
    ASSERT_FALSE(over);
    EXPECT_NE(over.error().message.find("1..1024"), std::string::npos) << over.error().message;
}

TEST(ShadowMethod, BadStringsGiveErrorsNamingTheStringAndTheValidNames) {
    for (const char* bad :
         {"", "wedge", "WEDGES", "HARD", "wedges:", "wedges:fallof", "falloff", "hh",
          "hh:", "hh:12x", "hh:+4", "hh: 4", "hh:0x10", " pcss", "pcss ", "shadowmap"}) {
        auto m = parse_shadow_method(bad);
        ASSERT_FALSE(m) << "'" << bad << "'";
        EXPECT_EQ(m.error().code, Errc::InvalidArgument);
        const std::string& msg = m.error().message;
        EXPECT_NE(msg.find(std::string("'") + bad + "'"), std::string::npos) << msg;
        if (std::string_view(bad).starts_with("hh:"))
            EXPECT_NE(msg.find("hh:N"), std::string::npos) << msg;
        else
            EXPECT_NE(msg.find(kShadowMethodNames), std::string::npos) << msg;
    }
}

TEST(ShadowMethod, ValidNamesListMentionsEveryMethodKind) {
    // A new MethodKind must be added to the list users see in errors.
    for (MethodKind k : {MethodKind::Wedges, MethodKind::Hard, MethodKind::HeckbertHerf,
                         MethodKind::Pcss, MethodKind::None}) {
        ShadowMethod m{.kind = k, .samples = 8};
        std::string spelled = k == MethodKind::HeckbertHerf ? "hh:N" : m.name();
        EXPECT_NE(kShadowMethodNames.find(spelled), std::string_view::npos) << spelled;
    }
    EXPECT_NE(kShadowMethodNames.find("wedges:falloff"), std::string_view::npos);
}
