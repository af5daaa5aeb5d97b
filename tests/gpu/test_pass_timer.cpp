// PassTimer: both modes give labelled figures that measure the pass (a sleep reads at least its
// length, a pass that draws more than nothing), the timer-query ring reads frames `latency`
// later without waiting, medians cover the history.
#include "gpu/gl_fixture.hpp"
#include "penumbra/core/check.hpp"
#include "penumbra/gpu/framebuffer.hpp"
#include "penumbra/gpu/pass_timer.hpp"
#include "penumbra/gpu/texture.hpp"

#include <chrono>
#include <thread>

namespace penumbra::gpu {
namespace {

class GpuPassTimer : public test::GlTest {
protected:
    void SetUp() override {
        test::GlTest::SetUp();
        if (!gl_ready()) return;
        color_ = Texture::create_2d(GL_RGBA8, 256, 256);
        fb_ = Framebuffer::create();
        fb_.attach_color(0, color_);
    }
    // Some real work per pass: clears of a 256² target.
    void work(int clears) {
        for (int i = 0; i < clears; ++i)
            fb_.clear_color(0, glm::vec4(float(i) / clears));
    }
    void frame(PassTimer& t) {
        t.begin("depth");
        work(2);
        t.end();
        t.begin("shade");
        work(4);
        t.end();
        t.end_frame();
    }
    Texture color_;
    Framebuffer fb_;
};

TEST_F(GpuPassTimer, FinishModeIsImmediateAndLabelled) {
    PassTimer t(TimingMode::Finish);
    EXPECT_TRUE(t.latest().empty());
    frame(t);
    auto times = t.latest();
    ASSERT_EQ(times.size(), 2u);
    EXPECT_EQ(times[0].name, "depth");
    EXPECT_EQ(times[1].name, "shade");
    for (const PassTime& p : times) {
        EXPECT_EQ(p.source, "glFinish-wall");
        EXPECT_GT(p.ms, 0.0); // clears, then glFinish: never free
        EXPECT_EQ(p.samples, 1);
    }
    for (int i = 0; i < 4; ++i)
        frame(t);
    EXPECT_EQ(t.frames_completed(), 5u);
    ASSERT_TRUE(t.median_ms("shade"));
    EXPECT_GT(*t.median_ms("shade"), 0.0);
    EXPECT_EQ(t.latest()[1].samples, 5);
    EXPECT_FALSE(t.median_ms("absent"));
}

// The wall clock between the pass's two glFinish calls: a pass that sleeps reads at least the
// sleep (and not a unit off: well under a second).
TEST_F(GpuPassTimer, FinishModeReadsAtLeastTheTimeThePassTook) {
    PassTimer t(TimingMode::Finish);
    t.begin("sleep");
    work(1);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    t.end();
    t.end_frame();
    ASSERT_EQ(t.latest().size(), 1u);
    EXPECT_GE(t.latest()[0].ms, 20.0);
    EXPECT_LT(t.latest()[0].ms, 1000.0);
}

TEST_F(GpuPassTimer, TimerQueryModeReadsLatencyFramesLater) {
    PassTimerOptions opt;
    opt.mode = TimingMode::TimerQuery;
    opt.latency = 3;
    PassTimer t(opt);
    // Frames 0..2: nothing can be read yet, by design.
    for (int i = 0; i < 3; ++i) {
        frame(t);
        glFinish(); // makes every result available, so no frame is dropped below
        EXPECT_TRUE(t.latest().empty()) << "frame " << i;
    }
    frame(t); // the end of frame 3 reads frame 0
    auto times = t.latest();
    ASSERT_EQ(times.size(), 2u);
    EXPECT_EQ(times[0].name, "depth");
    EXPECT_EQ(times[0].source, "timer-query");
    EXPECT_GT(times[0].ms, 0.0); // the pass clears a 256² target twice
    EXPECT_EQ(t.frames_completed(), 1u);
    for (int i = 0; i < 10; ++i) {
        frame(t);
        glFinish();
    }
    EXPECT_EQ(t.frames_completed(), 11u);
    EXPECT_EQ(t.frames_dropped(), 0u);
    EXPECT_EQ(t.source(), "timer-query");
}

TEST_F(GpuPassTimer, HistoryIsBounded) {
    PassTimerOptions opt;
    opt.mode = TimingMode::Finish;
    opt.history = 4;
    PassTimer t(opt);
    for (int i = 0; i < 10; ++i)
        frame(t);
    EXPECT_EQ(t.latest()[0].samples, 4);
}

TEST_F(GpuPassTimer, SwitchingModeResets) {
    PassTimer t(TimingMode::Finish);
    frame(t);
    ASSERT_FALSE(t.latest().empty());
    t.set_mode(TimingMode::TimerQuery);
    EXPECT_TRUE(t.latest().empty());
    EXPECT_FALSE(t.median_ms("depth"));
    for (int i = 0; i < 5; ++i) {
        frame(t);
        glFinish();
    }
    ASSERT_FALSE(t.latest().empty());
    EXPECT_EQ(t.latest()[0].source, "timer-query");
}

TEST_F(GpuPassTimer, MisuseIsAContractViolation) {
    PassTimer t;
    t.begin("a");
    EXPECT_THROW(t.begin("b"), ContractViolation); // GL_TIME_ELAPSED cannot nest
    EXPECT_THROW(t.end_frame(), ContractViolation);
    t.end();
    EXPECT_THROW(t.end(), ContractViolation);
    t.end_frame();
}

TEST(PassTimerSource, Names) {
    EXPECT_EQ(timing_source(TimingMode::TimerQuery), "timer-query");
    EXPECT_EQ(timing_source(TimingMode::Finish), "glFinish-wall");
}

} // namespace
} // namespace penumbra::gpu
