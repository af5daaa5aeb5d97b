#include "gpu/gl_fixture.hpp"

#include "penumbra/core/log.hpp"
#include "testing/requirement.hpp"

#include <memory>

namespace penumbra::test {
namespace {

struct GlState {
    bool tried = false;
    std::unique_ptr<platform::Context> context;
    std::string reason;
};

GlState& state() {
    static GlState s;
    return s;
}

class GlEnvironment : public ::testing::Environment {
public:
    void TearDown() override { state().context.reset(); }
};

[[maybe_unused]] ::testing::Environment* const g_env =
    ::testing::AddGlobalTestEnvironment(new GlEnvironment);

} // namespace

platform::Context* gl_context() {
    GlState& s = state();
    if (!s.tried) {
        s.tried = true;
        platform::ContextDesc desc;
        desc.headless = true;
        desc.width = 64;
        desc.height = 64;
        auto ctx = platform::Context::create(desc);
        if (ctx) {
            s.context = std::move(*ctx);
            gpu::install_debug_output();
        } else {
            s.reason = ctx.error().message;
        }
    }
    return s.context.get();
}

const std::string& gl_unavailable_reason() {
    gl_context();
    return state().reason;
}

void GlTest::SetUp() {
    PENUMBRA_REQUIRE(gl_context(), "a headless GL context", gl_unavailable_reason());
    active_ = true;
    errors_before_ = gpu::debug_error_count();
}

void GlTest::TearDown() {
    if (!active_) return;
    glFinish();
    if (!errors_expected_) {
        EXPECT_EQ(gpu::debug_error_count(), errors_before_)
            << "GL debug output reported errors during this test (see the 'gl' log lines)";
    }
    while (glGetError() != GL_NO_ERROR) {
    }
}

} // namespace penumbra::test
