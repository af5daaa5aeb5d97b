// What a test needs from the machine (a headless GL context, xvfb-run): on a developer's machine
// without it the test skips with the reason; in CI (the environment variable CI set and not
// empty), where scripts/bootstrap installed everything, a missing requirement is a broken setup
// and the test fails. Otherwise a broken driver would turn every GL test into a skip and the run
// green. GlRequirement.HeadlessContextExists (tests/gpu) is the one test whose log explains a
// missing GL context at length; every other GL test fails with one line naming the reason.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <string_view>

namespace penumbra::test {

// CI is set and not empty.
bool in_ci();

// One line for a requirement missing in CI.
std::string missing_in_ci(std::string_view what, std::string_view reason);

} // namespace penumbra::test

// Skips the test (or, in CI, fails it) when `ok` is false. Use in a test body or SetUp.
#define PENUMBRA_REQUIRE(ok, what, reason)                                                         \
    do {                                                                                           \
        if (!(ok)) {                                                                               \
            if (::penumbra::test::in_ci())                                                         \
                GTEST_FAIL() << ::penumbra::test::missing_in_ci((what), (reason));                 \
            else                                                                                   \
                GTEST_SKIP() << (what) << " missing: " << (reason);                                \
        }                                                                                          \
    } while (0)
