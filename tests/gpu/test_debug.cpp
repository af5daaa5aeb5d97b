// KHR_debug routing and glGetError checks.
#include "gpu/gl_fixture.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/gpu/debug.hpp"

namespace penumbra::gpu {
namespace {

using GpuDebug = test::GlTest;

TEST_F(GpuDebug, ContextIsADebugContext) {
    GLint flags = 0;
    glGetIntegerv(GL_CONTEXT_FLAGS, &flags);
    EXPECT_TRUE(flags & GL_CONTEXT_FLAG_DEBUG_BIT);
    EXPECT_TRUE(glIsEnabled(GL_DEBUG_OUTPUT));
}

TEST_F(GpuDebug, DeliberateErrorIsCountedAndLogged) {
    expect_gl_errors();
    log::Capture capture;
    const uint64_t before = debug_error_count();
    glEnable(GLenum(0xDEAD)); // GL_INVALID_ENUM
    EXPECT_EQ(debug_error_count(), before + 1);
    bool found = false;
    for (const log::Record& r : capture.records())
        if (r.channel == "gl" && r.level == log::Level::Error) found = true;
    EXPECT_TRUE(found) << "no Error record on channel 'gl'";
    // glGetError sees the same error once.
    EXPECT_FALSE(check_gl_error("after glEnable(0xDEAD)"));
    EXPECT_TRUE(capture.contains("GL_INVALID_ENUM", log::Level::Error));
    EXPECT_TRUE(check_gl_error("clean"));
}

TEST_F(GpuDebug, NormalCallsProduceNoErrors) {
    const uint64_t before = debug_error_count();
    GLuint b = 0;
    glCreateBuffers(1, &b);
    glNamedBufferStorage(b, 16, nullptr, GL_DYNAMIC_STORAGE_BIT);
    glDeleteBuffers(1, &b);
    EXPECT_EQ(debug_error_count(), before);
    EXPECT_TRUE(check_gl_error("buffer"));
}

TEST_F(GpuDebug, GroupsAndLabelsAreNotErrors) {
    {
        DebugGroup g("shadow pass");
        GLuint b = 0;
        glCreateBuffers(1, &b);
        label(GL_BUFFER, b, "wedges");
        glDeleteBuffers(1, &b);
    }
    EXPECT_TRUE(check_gl_error("groups"));
}

TEST(GpuDebugNames, ErrorNames) {
    EXPECT_EQ(gl_error_name(GL_INVALID_OPERATION), "GL_INVALID_OPERATION");
    EXPECT_EQ(gl_error_name(GL_OUT_OF_MEMORY), "GL_OUT_OF_MEMORY");
}

} // namespace
} // namespace penumbra::gpu
