// Contexts: headless EGL (skips with the reason when EGL is missing, fails in CI), errors for
// impossible requests, and a real GLFW window in a child process under xvfb-run (skipped
// without it, failed in CI: testing/requirement.hpp).
#include "penumbra/platform/context.hpp"
#include "penumbra/platform/glfw.hpp"
#include "testing/requirement.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace penumbra::platform {
namespace {

std::unique_ptr<Context> headless_or_skip_reason(std::string& reason, int w = 32, int h = 16) {
    ContextDesc d;
    d.width = w;
    d.height = h;
    auto c = Context::create(d);
    if (!c) {
        EXPECT_EQ(c.error().code, Errc::ContextUnavailable) << c.error().message;
        reason = c.error().message;
        return nullptr;
    }
    return std::move(*c);
}

#define REQUIRE_HEADLESS(var, ...)                                                                 \
    std::string skip_reason_;                                                                      \
    auto var = headless_or_skip_reason(skip_reason_, ##__VA_ARGS__);                               \
    PENUMBRA_REQUIRE(var, "a headless GL context", skip_reason_)

TEST(PlatformContext, HeadlessIsGl45Core) {
    REQUIRE_HEADLESS(ctx, 320, 200);
    EXPECT_TRUE(ctx->headless());
    EXPECT_EQ(ctx->glfw_window(), nullptr);
    EXPECT_EQ(ctx->framebuffer_size(), glm::ivec2(320, 200));
    EXPECT_FALSE(ctx->renderer_string().empty());
    EXPECT_FALSE(ctx->version_string().empty());
    GLint major = 0, minor = 0, profile = 0, flags = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    glGetIntegerv(GL_CONTEXT_FLAGS, &flags);
    EXPECT_GE(major * 10 + minor, 45);
    EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
    EXPECT_TRUE(flags & GL_CONTEXT_FLAG_DEBUG_BIT); // desc.debug defaults to true
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(PlatformContext, HeadlessLoopCallsAreHarmless) {
    REQUIRE_HEADLESS(ctx);
    ctx->poll_events();
    ctx->swap_buffers();
    ctx->set_vsync(false);
    ctx->set_fullscreen(true);
    EXPECT_FALSE(ctx->fullscreen());
    EXPECT_FALSE(ctx->should_close());
    ctx->request_close();
    EXPECT_TRUE(ctx->should_close());
    EXPECT_FALSE(ctx->input().key_down(GLFW_KEY_W));
}

TEST(PlatformContext, TwoHeadlessContextsShareADisplaySafely) {
    REQUIRE_HEADLESS(a);
    std::string reason;
    auto b = headless_or_skip_reason(reason);
    ASSERT_TRUE(b) << reason;
    a.reset(); // must not terminate the display under b
    b->make_current();
    EXPECT_FALSE(b->renderer_string().empty());
    GLuint buf = 0;
    glCreateBuffers(1, &buf);
    EXPECT_NE(buf, 0u);
    glDeleteBuffers(1, &buf);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(PlatformContext, NonPositiveSizeIsInvalid) {
    ContextDesc d;
    d.width = 0;
    auto c = Context::create(d);
    ASSERT_FALSE(c);
    EXPECT_EQ(c.error().code, Errc::InvalidArgument);
}

// Unsets an environment variable for a scope.
class ScopedUnset {
public:
    explicit ScopedUnset(const char* name) : name_(name) {
        if (const char* v = std::getenv(name)) old_ = v;
        unsetenv(name);
    }
    ~ScopedUnset() {
        if (old_) setenv(name_, old_->c_str(), 1);
    }

private:
    const char* name_;
    std::optional<std::string> old_;
};

TEST(PlatformContext, WindowWithoutDisplayIsNoDisplay) {
    ScopedUnset display("DISPLAY"), wayland("WAYLAND_DISPLAY");
    ContextDesc d;
    d.headless = false;
    auto c = Context::create(d);
    ASSERT_FALSE(c);
    EXPECT_EQ(c.error().code, Errc::NoDisplay);
    EXPECT_NE(c.error().message.find("headless"), std::string::npos) << c.error().message;
}

// Runs only in the child under xvfb-run (disabled in normal runs): a real window.
TEST(PlatformWindowChild, DISABLED_WindowUnderXvfb) {
    if (!std::getenv("PENUMBRA_WINDOW_CHILD")) GTEST_SKIP() << "runs only as the xvfb child";
    ContextDesc d;
    d.headless = false;
    d.width = 320;
    d.height = 240;
    d.title = "penumbra test";
    auto c = Context::create(d);
    ASSERT_TRUE(c) << c.error().message;
    Context& ctx = **c;
    EXPECT_FALSE(ctx.headless());
    ASSERT_NE(ctx.glfw_window(), nullptr);
    EXPECT_EQ(ctx.framebuffer_size(), glm::ivec2(320, 240));
    EXPECT_FALSE(ctx.renderer_string().empty());
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    EXPECT_GE(major * 10 + minor, 45);
    for (int i = 0; i < 3; ++i) {
        ctx.poll_events();
        glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        ctx.swap_buffers();
    }
    ctx.set_vsync(false);
    ctx.set_fullscreen(true);
    ctx.poll_events();
    ctx.set_fullscreen(false);
    ctx.poll_events();
    EXPECT_FALSE(ctx.fullscreen());
    EXPECT_FALSE(ctx.should_close());
    glfwSetWindowShouldClose(ctx.glfw_window(), GLFW_TRUE);
    ctx.poll_events();
    EXPECT_TRUE(ctx.should_close());
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(PlatformContext, WindowUnderXvfbChildProcess) {
    PENUMBRA_REQUIRE(std::system("command -v xvfb-run >/dev/null 2>&1") == 0, "xvfb-run",
                     "not installed");
    const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
    // Under ASan the X/GLX driver stack leaks a few strdup'd strings from a module it dlcloses
    // (so LSan can neither name nor suppress them); leak checking is off in this child only.
    const std::string cmd = "PENUMBRA_WINDOW_CHILD=1 ASAN_OPTIONS=detect_leaks=0 "
                            "xvfb-run -a -s '-screen 0 800x600x24' '" +
                            self +
                            "' --gtest_also_run_disabled_tests "
                            "--gtest_filter=PlatformWindowChild.DISABLED_WindowUnderXvfb 2>&1";
    FILE* pipe = popen(cmd.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string out;
    std::array<char, 512> buf;
    while (size_t n = fread(buf.data(), 1, buf.size(), pipe))
        out.append(buf.data(), n);
    const int status = pclose(pipe);
    EXPECT_EQ(status, 0) << out;
    EXPECT_NE(out.find("[  PASSED  ] 1 test"), std::string::npos) << out;
    EXPECT_EQ(out.find("SKIPPED"), std::string::npos) << out;
}

} // namespace
} // namespace penumbra::platform
