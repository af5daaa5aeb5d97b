#include "penumbra/core/check.hpp"
#include "penumbra/core/error.hpp"

#include <gtest/gtest.h>

using namespace penumbra;

TEST(Check, ViolationThrowsUnderTestHandler) {
    EXPECT_THROW(PENUMBRA_CHECK(1 + 1 == 3, "arithmetic"), ContractViolation);
    EXPECT_NO_THROW(PENUMBRA_CHECK(true, "fine"));
    try {
        PENUMBRA_CHECK(false, "the message");
    } catch (const ContractViolation& e) {
        EXPECT_NE(std::string(e.what()).find("the message"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("test_check.cpp"), std::string::npos);
    }
}

TEST(Check, ResultCarriesValueOrError) {
    Result<int> ok = 5;
    ASSERT_TRUE(ok);
    EXPECT_EQ(*ok, 5);
    Result<int> bad = Error::make(Errc::ParseError, "{}: line {}: bad", "a.txt", 3);
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().code, Errc::ParseError);
    EXPECT_EQ(bad.error().message, "a.txt: line 3: bad");
    EXPECT_EQ(errc_name(Errc::ShaderCompile), "shader compile error");
    Status s;
    EXPECT_TRUE(s);
    Status f = Error{Errc::IoError, "x"};
    EXPECT_FALSE(f);
}
