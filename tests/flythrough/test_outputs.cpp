// Output writers on hand-made runs: CSV columns and rows, summary keys, self-contained HTML.
#include "outputs.hpp"
#include "report.hpp"

#include <gtest/gtest.h>

#include <sstream>

using namespace penumbra::flythrough;

namespace {

RunResult fake_run(const std::string& method, int frames, double base) {
    RunResult r;
    r.label = "scene";
    r.scene = "scene.gltf";
    r.method = method;
    r.width = r.height = 64;
    r.lights = 1;
    r.gpu_source = "glFinish-wall";
    for (int i = 0; i < frames; ++i) {
        FrameRecord f;
        f.index = i;
        f.time = i * 0.5;
        f.frame_ms = base + i;
        f.cpu_ms = {{"silhouettes", 0.1}, {"wedges", 0.2 * i}, {"shadow_wall", 0.3}};
        f.gpu_ms = {
            {"depth", 1.0}, {method == "hard" ? "sv_light0" : "li_mix", 2.0 + i}, {"shading", 3.0}};
        f.triangles = 100;
        f.wedges = 7;
        r.frames.push_back(f);
    }
    r.thumbnails.push_back({0.0, "start <b>", 1, 1, {0x89, 'P', 'N', 'G'}});
    return r;
}

size_t count(const std::string& s, const std::string& needle) {
    size_t n = 0;
    for (size_t at = s.find(needle); at != std::string::npos; at = s.find(needle, at + 1))
        ++n;
    return n;
}

} // namespace

TEST(FlythroughOutputs, CsvHasOneRowPerFrameAndEveryPassColumn) {
    std::vector<RunResult> runs = {fake_run("wedges", 5, 10), fake_run("hard", 3, 20)};
    std::string csv = frames_csv(runs);
    EXPECT_EQ(count(csv, "\n"), 1u + 5u + 3u);
    std::string header = csv.substr(0, csv.find('\n'));
    EXPECT_NE(header.find("gpu_li_mix_ms"), std::string::npos);
    EXPECT_NE(header.find("gpu_sv_light0_ms"), std::string::npos);
    // Every row has as many fields as the header.
    std::stringstream ss(csv);
    std::string line;
    size_t fields = count(header, ",");
    while (std::getline(ss, line))
        EXPECT_EQ(count(line, ","), fields) << line;
}

TEST(FlythroughOutputs, SummaryMediansAndShape) {
    penumbra::flythrough::SystemInfo info;
    info.renderer = "test renderer";
    auto one = summary_json({fake_run("wedges", 5, 10)}, info, std::nullopt);
    for (const char* key : {"frame_ms", "stages_ms", "gpu_ms", "method", "frames", "renderer",
                            "mesa_version", "cpu", "build_type", "git_revision", "runs"})
        EXPECT_TRUE(one.contains(key)) << key;
    EXPECT_DOUBLE_EQ(one["frame_ms"]["median"].get<double>(), 12.0);
    EXPECT_DOUBLE_EQ(one["stages_ms"]["wedges"].get<double>(), 0.4);
    EXPECT_DOUBLE_EQ(one["gpu_ms"]["li_mix"].get<double>(), 4.0);
    EXPECT_DOUBLE_EQ(one["shadow_gpu_ms"].get<double>(), 4.0);
    EXPECT_EQ(one["frames"].get<int>(), 5);
    auto two = summary_json({fake_run("wedges", 2, 1), fake_run("hard", 2, 1)}, info,
                            SweepInfo{"lights", {1, 1}});
    EXPECT_FALSE(two.contains("frame_ms")); // several runs: only under "runs"
    ASSERT_EQ(two["runs"].size(), 2u);
    EXPECT_EQ(two["runs"][1]["lights"].get<double>(), 1.0);
    EXPECT_EQ(two["sweep"]["param"], "lights");
}

TEST(FlythroughOutputs, ReportIsSelfContained) {
    penumbra::flythrough::SystemInfo info;
    std::vector<RunResult> runs = {fake_run("wedges", 5, 10), fake_run("hard", 5, 8)};
    auto summary = summary_json(runs, info, std::nullopt);
    std::string html = report_html(runs, summary, std::nullopt, "T <1>");
    EXPECT_NE(html.find("<title>T &lt;1&gt;</title>"), std::string::npos);
    EXPECT_GE(count(html, "<svg"), 2u); // frame time along the path + stage breakdown
    EXPECT_EQ(count(html, "<svg"), count(html, "</svg>"));
    EXPECT_EQ(count(html, "data:image/png;base64,"), 2u);
    EXPECT_NE(html.find("start &lt;b&gt;"), std::string::npos);
    EXPECT_EQ(html.find("<script"), std::string::npos);
    EXPECT_EQ(html.find("src='http"), std::string::npos); // nothing external
    EXPECT_EQ(html.find("href="), std::string::npos);
    EXPECT_NE(html.find("glFinish-wall"), std::string::npos);
}

TEST(FlythroughOutputs, FrameTimePlotTakesALogAxisWhenAReferenceDwarfsTheRest) {
    penumbra::flythrough::SystemInfo info;
    std::vector<RunResult> near = {fake_run("wedges", 5, 10), fake_run("hard", 5, 8)};
    std::string html = report_html(near, summary_json(near, info, std::nullopt), std::nullopt, "");
    EXPECT_EQ(html.find("frame ms (log)"), std::string::npos);
    std::vector<RunResult> far = {fake_run("wedges", 5, 10), fake_run("hh:128", 5, 900)};
    html = report_html(far, summary_json(far, info, std::nullopt), std::nullopt, "");
    EXPECT_NE(html.find("frame ms (log)"), std::string::npos);
}

// The sweep's plots follow the same rule: hh:N beside the real-time methods takes a log axis.
TEST(FlythroughOutputs, SweepPlotsTakeALogAxisWhenAReferenceDwarfsTheRest) {
    penumbra::flythrough::SystemInfo info;
    for (double ref_ms : {12.0, 900.0}) {
        std::vector<RunResult> runs;
        SweepInfo sweep{"lights", {}};
        for (double v : {1.0, 2.0})
            for (auto [m, ms] : {std::pair{"wedges", 10.0}, std::pair{"hh:128", ref_ms}}) {
                runs.push_back(fake_run(m, 3, ms * v));
                runs.back().label = "lights=" + std::to_string(int(v));
                sweep.values.push_back(v);
            }
        std::string html = report_html(runs, summary_json(runs, info, sweep), sweep, "");
        const size_t sweep_at = html.find("Sweep: lights");
        ASSERT_NE(sweep_at, std::string::npos);
        const size_t log_at = html.find("ms (log)", sweep_at);
        const size_t first_scene = html.find("<h2>lights=", sweep_at);
        const bool logged = log_at < first_scene;
        EXPECT_EQ(logged, ref_ms > 100.0) << ref_ms;
    }
}

TEST(FlythroughOutputs, Base64MatchesRfc4648Vectors) {
    auto b = [](const std::string& s) { return base64(std::vector<uint8_t>(s.begin(), s.end())); };
    EXPECT_EQ(b(""), "");
    EXPECT_EQ(b("f"), "Zg==");
    EXPECT_EQ(b("fo"), "Zm8=");
    EXPECT_EQ(b("foo"), "Zm9v");
    EXPECT_EQ(b("foob"), "Zm9vYg==");
    EXPECT_EQ(b("fooba"), "Zm9vYmE=");
    EXPECT_EQ(b("foobar"), "Zm9vYmFy");
}

TEST(FlythroughOutputs, SweepReportPlotsEveryCost) {
    penumbra::flythrough::SystemInfo info;
    std::vector<RunResult> runs;
    SweepInfo sweep{"triangles", {}};
    for (double v : {1000.0, 10000.0})
        for (const char* m : {"wedges", "hard"}) {
            runs.push_back(fake_run(m, 3, v / 1000));
            runs.back().label = "triangles=" + std::to_string(int(v));
            sweep.values.push_back(v);
        }
    auto summary = summary_json(runs, info, sweep);
    std::string html = report_html(runs, summary, sweep, "sweep");
    EXPECT_NE(html.find("Sweep: triangles"), std::string::npos);
    EXPECT_GE(count(html, "<svg"), 3u + 2u * 2u);
    EXPECT_NE(html.find("wedges / hard"), std::string::npos);
}
