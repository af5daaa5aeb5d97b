// FrameHistory's ring, and DebugUi drawing real panels headless (OpenGL3 backend alone) into a
// framebuffer: something is drawn where the window is, nothing elsewhere, no GL errors.
#include "penumbra/debug_ui/debug_ui.hpp"
#include "penumbra/debug_ui/panels.hpp"
#include "penumbra/gpu/gl.hpp"

#include "gpu/gl_fixture.hpp"

#include <imgui.h>

#include <gtest/gtest.h>

#include <vector>

namespace penumbra::debug_ui {
namespace {

TEST(DebugUiHistory, KeepsTheLastFramesOldestFirst) {
    FrameHistory h;
    EXPECT_EQ(h.size(), 0u);
    EXPECT_EQ(h.mean_ms(), 0.0);
    for (int i = 1; i <= int(FrameHistory::kSize) + 10; ++i)
        h.push(double(i));
    EXPECT_EQ(h.size(), FrameHistory::kSize);
    auto v = h.ordered();
    ASSERT_EQ(v.size(), FrameHistory::kSize);
    EXPECT_EQ(v.front(), 11.0f);
    EXPECT_EQ(v.back(), float(FrameHistory::kSize + 10));
    EXPECT_EQ(h.last_ms(), double(FrameHistory::kSize + 10));
    EXPECT_EQ(h.max_ms(), double(FrameHistory::kSize + 10));
    EXPECT_DOUBLE_EQ(h.mean_ms(), (11.0 + double(FrameHistory::kSize + 10)) / 2.0);
}

class DebugUiGl : public test::GlTest {};

TEST_F(DebugUiGl, DrawsPanelsHeadlessIntoTheBoundFramebuffer) {
    const int w = 320, h = 200;
    GLuint tex = 0, fbo = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &tex);
    glTextureStorage2D(tex, 1, GL_RGBA8, w, h);
    glCreateFramebuffers(1, &fbo);
    glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, tex, 0);
    ASSERT_EQ(glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, w, h);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);

    auto ui = DebugUi::create(nullptr);
    ASSERT_TRUE(ui) << ui.error().message;
    EXPECT_TRUE((*ui)->headless());
    EXPECT_FALSE(DebugUi::create(nullptr)) << "a second context must be refused";
    FrameHistory frames;
    for (int i = 0; i < 50; ++i)
        frames.push(10.0 + i % 7);
    ShadowControls controls;
    std::vector<CpuTime> cpu = {{"skinning", 0.5}};
    std::vector<gpu::PassTime> gpu = {{"li_light0", 3.0, "glFinish-wall", 3.0, 10}};
    std::vector<std::string> errors = {"forward.frag:12: error: syntax error"};
    for (int frame = 0; frame < 2; ++frame) { // ImGui lays windows out on the first frame
        glClear(GL_COLOR_BUFFER_BIT);
        (*ui)->begin_frame(w, h, 1.0 / 60.0);
        ImGui::SetNextWindowPos(ImVec2(0, 0));
        ImGui::SetNextWindowSize(ImVec2(160, float(h)));
        ImGui::Begin("debug");
        frame_stats_panel(frames);
        pass_times_panel(cpu, gpu);
        shadow_controls_panel(controls);
        shader_errors_panel(errors, true);
        ImGui::End();
        (*ui)->end_frame();
    }
    glFinish();
    std::vector<uint8_t> px(size_t(w * h * 4));
    glGetTextureImage(tex, 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(px.size()), px.data());
    auto lit = [&](int x0, int x1) {
        size_t n = 0;
        for (int y = 0; y < h; ++y)
            for (int x = x0; x < x1; ++x) {
                const uint8_t* p = &px[size_t((y * w + x) * 4)];
                n += (p[0] | p[1] | p[2]) != 0;
            }
        return n;
    };
    EXPECT_GT(lit(0, 160), size_t(160 * h / 4)); // the window's background and text
    EXPECT_EQ(lit(170, w), 0u);                  // nothing outside it
    ui->reset();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &tex);
}

} // namespace
} // namespace penumbra::debug_ui
