// The GL test fixture: one headless EGL context for the whole binary (created on first use,
// destroyed by a gtest Environment before exit), KHR_debug routed to the log, and a check after
// every test that it produced no GL errors. A test that provokes errors on purpose calls
// expect_gl_errors(). Without EGL the tests skip with the reason, or fail in CI
// (testing/requirement.hpp).
#pragma once

#include "penumbra/gpu/debug.hpp"
#include "penumbra/platform/context.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

namespace penumbra::test {

// The shared context, or nullptr (then gl_unavailable_reason() says why).
platform::Context* gl_context();
const std::string& gl_unavailable_reason();

class GlTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
    // This test provokes GL errors on purpose: do not fail it for them.
    void expect_gl_errors() { errors_expected_ = true; }
    platform::Context& ctx() { return *gl_context(); }
    // False after SetUp skipped or failed the test: a derived SetUp returns at once then.
    bool gl_ready() const { return active_; }

private:
    uint64_t errors_before_ = 0;
    bool errors_expected_ = false;
    bool active_ = false;
};

} // namespace penumbra::test
