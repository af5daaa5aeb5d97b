// A short session along a camera path on the procedural scene (headless GL, llvmpipe): per-frame
// records, thumbnails at the marks, every method side by side, and the written outputs' shape.
#include "outputs.hpp"
#include "session.hpp"

#include "testing/paths.hpp"
#include "testing/requirement.hpp"

#include "penumbra/core/file.hpp"
#include "penumbra/core/image.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <sstream>

using namespace penumbra;
using namespace penumbra::flythrough;
namespace fs = std::filesystem;

namespace {

const char* kPath = R"(penumbra-path 1
space bounds
duration 1
key 0 position 0.9 0.6 0.9 target 0 0 0
key 1 position -0.9 0.5 0.9 target 0 0 0
light 0 0 radius 0.2
light 0 1 radius 0.4
mark 0 first
mark 1 last
)";

class FlythroughSession : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        SessionOptions o;
        o.width = o.height = 64;
        o.content_dir = test::content_dir();
        o.progress = false;
        auto s = Session::create(o);
        if (s)
            session_ = std::move(*s).release();
        else
            error_ = s.error().message;
    }
    static void TearDownTestSuite() {
        delete session_;
        session_ = nullptr;
    }
    void SetUp() override { PENUMBRA_REQUIRE(session_, "a headless GL context", error_); }
    static RunSpec spec(const char* method) {
        RunSpec s;
        s.label = "procedural";
        s.procedural_triangles = 2000;
        s.path = *scene::parse_camera_path(kPath, "test.path");
        s.method = *parse_method(method);
        s.width = s.height = 64;
        s.frames = 5;
        s.warmup = 1;
        s.thumbnail_width = 32;
        return s;
    }
    static Session* session_;
    static std::string error_;
};
Session* FlythroughSession::session_ = nullptr;
std::string FlythroughSession::error_;

} // namespace

TEST_F(FlythroughSession, RecordsEveryMeasuredFrame) {
    RunSpec s = spec("wedges");
    s.repeats = 2;
    auto r = session_->run(s);
    ASSERT_TRUE(r) << r.error().message;
    ASSERT_EQ(r->frames.size(), 10u);
    EXPECT_DOUBLE_EQ(r->dt, 0.25); // the 1 s path over 5 frames
    EXPECT_DOUBLE_EQ(r->frames[4].time, 1.0);
    EXPECT_EQ(r->frames[5].repeat, 1);
    EXPECT_EQ(r->gpu_source, "glFinish-wall");
    for (const auto& f : r->frames) {
        EXPECT_GT(f.frame_ms, 0.0);
        EXPECT_GT(f.triangles, 1500u); // ~2000-triangle sphere + ground
        EXPECT_GT(f.silhouette_edges, 0u);
        EXPECT_GT(f.wedges, 0u);
        std::set<std::string> passes;
        for (const auto& [n, ms] : f.gpu_ms) {
            passes.insert(n);
            EXPECT_GE(ms, 0.0);
        }
        EXPECT_TRUE(passes.count("depth") && passes.count("shading") && passes.count("li_mix"));
        for (const char* st :
             {"animation", "skinning", "silhouettes", "wedges", "upload", "submit"})
            EXPECT_TRUE(f.cpu_ms.count(st)) << st;
    }
    ASSERT_EQ(r->thumbnails.size(), 2u); // one per mark, first repeat only
    EXPECT_EQ(r->thumbnails[0].label, "first");
    EXPECT_EQ(r->thumbnails[1].label, "last");
    EXPECT_EQ(r->thumbnails[0].width, 32);
    ASSERT_GT(r->thumbnails[0].png.size(), 8u);
    EXPECT_EQ(r->thumbnails[0].png[1], 'P');
}

TEST_F(FlythroughSession, MethodsSideBySideAndOutputsHaveTheirShape) {
    std::vector<RunResult> runs;
    for (const char* m : {"wedges", "hard", "none"}) {
        auto r = session_->run(spec(m));
        ASSERT_TRUE(r) << m << ": " << r.error().message;
        runs.push_back(std::move(*r));
    }
    EXPECT_EQ(runs[2].frames[0].wedges, 0u); // none builds nothing
    bool hard_pass = false;
    for (const auto& [n, ms] : runs[1].frames[0].gpu_ms)
        hard_pass |= n.rfind("sv_light", 0) == 0;
    EXPECT_TRUE(hard_pass);

    fs::path out = test::scratch_dir();
    ASSERT_TRUE(write_outputs(out, runs, session_->system_info(), std::nullopt, "test"));
    auto summary = nlohmann::json::parse(*file::read_text(out / "summary.json"));
    ASSERT_EQ(summary["runs"].size(), 3u);
    EXPECT_FALSE(summary["renderer"].get<std::string>().empty());
    EXPECT_FALSE(summary["git_revision"].get<std::string>().empty());
    for (const auto& r : summary["runs"]) {
        for (const char* k : {"mean", "median", "p95", "p99"})
            EXPECT_GT(r["frame_ms"][k].get<double>(), 0.0) << k;
        EXPECT_EQ(r["frames"].get<int>(), 5);
        EXPECT_TRUE(r["gpu_ms"].contains("depth"));
    }
    std::string csv = *file::read_text(out / "frames.csv");
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 3 * 5);
    std::string html = *file::read_text(out / "report.html");
    EXPECT_NE(html.find("<svg"), std::string::npos);
    EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);
}

TEST_F(FlythroughSession, DumpLiWorksForMethodNone) {
    RunSpec s = spec("none");
    s.frames = 1;
    s.dump_li = test::scratch_dir() / "li";
    auto r = session_->run(s);
    ASSERT_TRUE(r) << r.error().message;
    auto mask = read_png(s.dump_li / "mask.png", 1);
    auto mix = read_png16_gray(s.dump_li / "mix.png");
    auto light0 = read_png16_gray(s.dump_li / "light0.png");
    ASSERT_TRUE(mask && mix && light0);
    size_t hit = 0;
    for (size_t i = 0; i < mask->pixels.size(); ++i)
        if (mask->pixels[i]) {
            ++hit;
            EXPECT_EQ(light0->pixels[i], 65535);
            EXPECT_EQ(mix->pixels[i], 65535);
        }
    EXPECT_GT(hit, 0u);
}

// Every method the parser knows (methods.hpp) runs through a short session, renders its frames
// and leaves an LI that fits it (--dump-li after the last frame, over the receiver pixels): none
// is lit everywhere; every other method has lit and umbra pixels, and about as much of the view
// below half lit as the reference (hh) has; the soft methods have a penumbra between, the hard
// volumes next to none. Measured at 96x96: about 90 % lit, 4-8 % umbra, 3-4 % penumbra.
TEST_F(FlythroughSession, EveryMethodRendersFramesAndASensibleLi) {
    struct Case {
        const char* name;
        bool shadows, soft;
    };
    const Case cases[] = {{"hh:16", true, true},          {"wedges", true, true},
                          {"wedges:falloff", true, true}, {"hard", true, false},
                          {"pcss", true, true},           {"none", false, false}};
    const fs::path dir = test::scratch_dir();
    double reference_dark = -1.0; // hh's share of receiver pixels below half lit
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        // The generated default scene from its own camera, with its own lights (the test
        // path's bounds-space radius would make the light larger than the casters).
        RunSpec s = spec(c.name);
        s.procedural_triangles = 0;
        s.scene = fs::path(PENUMBRA_GENERATED_CONTENT_DIR) / "default.gltf";
        s.path.reset();
        s.width = s.height = 96;
        s.frames = 2;
        std::string sub = c.name;
        std::replace(sub.begin(), sub.end(), ':', '_');
        s.dump_li = dir / sub;
        auto r = session_->run(s);
        ASSERT_TRUE(r) << r.error().message;
        EXPECT_EQ(r->method, c.name);
        ASSERT_EQ(r->frames.size(), 2u);
        for (const auto& f : r->frames)
            EXPECT_GT(f.frame_ms, 0.0);
        auto mask = read_png(s.dump_li / "mask.png", 1);
        auto li = read_png16_gray(s.dump_li / "light0.png");
        ASSERT_TRUE(mask && li);
        size_t receivers = 0, lit = 0, dark = 0, between = 0, below_half = 0;
        for (size_t i = 0; i < mask->pixels.size(); ++i) {
            if (!mask->pixels[i]) continue;
            ++receivers;
            const double v = li->pixels[i] / 65535.0;
            lit += v > 0.99;
            dark += v < 0.01;
            between += v >= 0.01 && v <= 0.99;
            below_half += v < 0.5;
        }
        const double n = double(receivers);
        std::printf("[ methods ] %-15s %zu receiver px: lit %.3f, umbra %.3f, between %.3f\n",
                    c.name, receivers, lit / n, dark / n, between / n);
        ASSERT_GT(receivers, 1000u);
        if (!c.shadows) {
            EXPECT_EQ(lit, receivers);
            continue;
        }
        EXPECT_GT(lit / n, 0.5);
        EXPECT_GT(dark / n, 0.02);
        if (c.soft)
            EXPECT_GT(between / n, 0.01);
        else
            EXPECT_LT(between / n, 0.005);
        if (reference_dark < 0.0)
            reference_dark = below_half / n;
        else
            EXPECT_NEAR(below_half / n, reference_dark, 0.5 * reference_dark);
    }
}

TEST_F(FlythroughSession, MissingSceneIsAnError) {
    RunSpec s = spec("wedges");
    s.procedural_triangles = 0;
    s.scene = "/nonexistent/scene.gltf";
    auto r = session_->run(s);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("scene.gltf"), std::string::npos);
}
