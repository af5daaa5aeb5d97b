// penumbra-flythrough end to end: --help documents the flags, the --dump-li interface
// (item 8) writes its files for every available method, errors exit non-zero, a quick sweep
// writes its report.
#include "testing/paths.hpp"

#include "penumbra/core/file.hpp"
#include "penumbra/core/image.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <sys/wait.h>

using namespace penumbra;
namespace fs = std::filesystem;

namespace {

struct Output {
    int code = -1;
    std::string text;
};

Output run(const std::string& args) {
    std::string cmd = std::string(PENUMBRA_FLYTHROUGH_EXE) + " " + args + " 2>&1";
    Output o;
    if (FILE* p = popen(cmd.c_str(), "r")) {
        char buf[4096];
        size_t n;
        while ((n = fread(buf, 1, sizeof buf, p)) > 0)
            o.text.append(buf, n);
        int st = pclose(p);
        o.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    }
    return o;
}

fs::path generated(const char* name) {
    return fs::path(PENUMBRA_GENERATED_CONTENT_DIR) / name;
}

} // namespace

TEST(FlythroughCli, HelpDocumentsEveryFlag) {
    Output o = run("--help");
    EXPECT_EQ(o.code, 0);
    for (const char* flag :
         {"--scene", "--camera", "--path",    "--size",    "--frames",     "--warmup", "--repeats",
          "--dt",    "--method", "--methods", "--li-mode", "--lights",     "--radius", "--dump-li",
          "--out",   "--sweep",  "--suite",   "--window",  "--gpu-timing", "hh:N",     "pcss"})
        EXPECT_NE(o.text.find(flag), std::string::npos) << flag;
}

TEST(FlythroughCli, DumpLiInterfaceForEveryAvailableMethod) {
    fs::path scene = generated("fig16_two_lights.gltf");
    if (!fs::exists(scene)) GTEST_SKIP() << scene << " not generated";
    for (const char* m : {"wedges", "hard", "none"}) {
        fs::path dir = test::scratch_dir() / m;
        Output o = run(fmt::format("--scene {} --camera main --size 48 32 --frames 2 --dump-li {} "
                                   "--method {} --quiet",
                                   scene.string(), dir.string(), m));
        ASSERT_EQ(o.code, 0) << o.text;
        for (const char* f : {"light0.png", "light1.png", "mix.png"}) {
            auto img = read_png16_gray(dir / f);
            ASSERT_TRUE(img) << m << " " << f;
            EXPECT_EQ(img->width, 48);
            EXPECT_EQ(img->height, 32);
        }
        EXPECT_TRUE(read_png(dir / "mask.png", 1));
    }
}

TEST(FlythroughCli, ErrorsExitNonZeroWithAMessage) {
    Output o = run("--scene /nonexistent/x.gltf --quiet");
    EXPECT_NE(o.code, 0);
    EXPECT_NE(o.text.find("x.gltf"), std::string::npos) << o.text;
    o = run("--scene x.gltf --method bogus");
    EXPECT_NE(o.code, 0);
    EXPECT_NE(o.text.find("bogus"), std::string::npos) << o.text;
    o = run("--frames 3");
    EXPECT_NE(o.code, 0);
    EXPECT_NE(o.text.find("--scene is required"), std::string::npos) << o.text;
    fs::path bad = test::scratch_dir() / "bad.path";
    ASSERT_TRUE(file::write_text(bad, "penumbra-path 1\nkey 0 position 0 0 0\n"));
    o = run(fmt::format("--scene x.gltf --path {}", bad.string()));
    EXPECT_NE(o.code, 0);
    EXPECT_NE(o.text.find("bad.path:2: key: missing 'target"), std::string::npos) << o.text;
}

TEST(FlythroughCli, QuickTriangleSweepWritesItsReport) {
    fs::path out = test::scratch_dir();
    Output o =
        run(fmt::format("--sweep triangles --values 500,2000 --methods wedges,hard,hh:4,none "
                        "--frames 3 --ref-frames 1 --warmup 1 --size 64 64 --out {} --quiet "
                        "--path {}",
                        out.string(), (test::content_dir() / "paths" / "orbit.path").string()));
    ASSERT_EQ(o.code, 0) << o.text;
    auto summary = nlohmann::json::parse(*file::read_text(out / "summary.json"));
    EXPECT_EQ(summary["sweep"]["param"], "triangles");
    ASSERT_EQ(summary["runs"].size(), 8u) << o.text; // 2 points x 4 methods, side by side
    EXPECT_LT(summary["runs"][0]["counts"]["triangles"].get<double>(),
              summary["runs"][4]["counts"]["triangles"].get<double>());
    for (const auto& r : summary["runs"]) // the reference runs --ref-frames frames only
        EXPECT_EQ(r["frames"].get<int>(), r["method"] == "hh:4" ? 1 : 3) << r["method"];
    std::string html = *file::read_text(out / "report.html");
    EXPECT_NE(html.find("Sweep: triangles"), std::string::npos);
}

TEST(FlythroughCli, FillSweepRunsEachSwitch) {
    fs::path scene = generated("fig16_two_lights.gltf");
    if (!fs::exists(scene)) GTEST_SKIP() << scene << " not generated";
    fs::path out = test::scratch_dir();
    Output o = run(fmt::format("--sweep fill --methods wedges,hh:16 --frames 2 --ref-frames 1 "
                               "--warmup 0 --size 48 32 --scene {} --camera main --out {} --quiet",
                               scene.string(), out.string()));
    ASSERT_EQ(o.code, 0) << o.text;
    auto summary = nlohmann::json::parse(*file::read_text(out / "summary.json"));
    EXPECT_EQ(summary["sweep"]["param"], "fill");
    ASSERT_EQ(summary["runs"].size(), 12u) << o.text; // off, split, gate, half, copy, floor x 2
    std::vector<std::string> labels;
    for (const auto& r : summary["runs"])
        labels.push_back(r["label"].get<std::string>());
    EXPECT_EQ(labels[0], "fill=off");
    EXPECT_EQ(labels[2], "fill=split");
    EXPECT_EQ(labels[4], "fill=gate");
    EXPECT_EQ(labels[6], "fill=half");
    EXPECT_EQ(labels[8], "fill=copy");
    EXPECT_EQ(labels[10], "fill=floor");
    std::string html = *file::read_text(out / "report.html");
    EXPECT_NE(html.find("Sweep: fill"), std::string::npos);
    Output bad = run("--sweep fill --values 6 --quiet");
    EXPECT_NE(bad.code, 0);
    EXPECT_NE(bad.text.find("6 is not 0 (off)"), std::string::npos) << bad.text;
}

TEST(FlythroughCli, ExactStagesSweepRunsEachStage) {
    fs::path scene = generated("fig16_two_lights.gltf");
    if (!fs::exists(scene)) GTEST_SKIP() << scene << " not generated";
    fs::path out = test::scratch_dir();
    Output o = run(fmt::format("--sweep exact-stages --methods exact --frames 2 --warmup 0 "
                               "--size 48 32 --scene {} --camera main --out {} --quiet",
                               scene.string(), out.string()));
    ASSERT_EQ(o.code, 0) << o.text;
    auto summary = nlohmann::json::parse(*file::read_text(out / "summary.json"));
    EXPECT_EQ(summary["sweep"]["param"], "exact-stages");
    ASSERT_EQ(summary["runs"].size(), 4u) << o.text;
    const char* labels[] = {"exact-stages=all", "exact-stages=no-resolve",
                            "exact-stages=hull-raster", "exact-stages=hard-count"};
    for (size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(summary["runs"][i]["label"], labels[i]);
        // Lists are built where the list shader runs: all and no-resolve.
        EXPECT_EQ(summary["runs"][i]["counts"]["list_nodes"].get<double>() > 0.0, i < 2) << i;
    }
    Output bad = run("--sweep exact-stages --values 4 --quiet");
    EXPECT_NE(bad.code, 0);
    EXPECT_NE(bad.text.find("4 is not 0 (all)"), std::string::npos) << bad.text;
}
