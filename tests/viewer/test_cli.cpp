// penumbra-view end to end: --help, a headless screenshot per method (the ground under a box is
// darker with wedges than with none), a broken file named in a failed headless run.
#include "penumbra/assets/gltf.hpp"
#include "penumbra/core/file.hpp"
#include "penumbra/core/image.hpp"
#include "testing/paths.hpp"
#include "testing/requirement.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace fs = std::filesystem;
using namespace penumbra;

namespace {

int run(const std::string& args, std::string* out = nullptr) {
    const std::string cmd = std::string(PENUMBRA_VIEW_EXE) + " " + args + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return -1;
    std::string text;
    char buf[512];
    while (fgets(buf, sizeof buf, p))
        text += buf;
    const int status = pclose(p);
    if (out) *out = text;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

fs::path write_plinth(const fs::path& dir) {
    assets::Model m;
    assets::Primitive p;
    for (int i = 0; i < 8; ++i) {
        p.positions.push_back(
            {(i & 1) ? 0.4f : -0.4f, (i & 2) ? 1.5f : 0.0f, (i & 4) ? 0.4f : -0.4f});
        p.normals.push_back(glm::normalize(p.positions.back() - glm::vec3(0, 0.75f, 0)));
    }
    const uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                  {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (auto& f : faces)
        for (uint32_t i : {f[0], f[1], f[2], f[0], f[2], f[3]})
            p.indices.push_back(i);
    m.meshes.push_back({"plinth", {p}, {}});
    assets::Node n;
    n.name = "plinth";
    n.mesh = 0;
    m.nodes.push_back(n);
    m.roots = {0};
    const fs::path file = dir / "plinth.glb";
    EXPECT_TRUE(assets::save_gltf(m, file));
    return file;
}

TEST(ViewerCli, HelpListsTheScriptFlags) {
    std::string out;
    EXPECT_EQ(run("--help", &out), 0);
    for (const char* flag : {"--headless", "--screenshot", "--frames", "--size", "--method"})
        EXPECT_NE(out.find(flag), std::string::npos) << flag;
}

TEST(ViewerCli, HeadlessScreenshotsShowTheShadowOnTheGround) {
    const fs::path dir = test::scratch_dir();
    const fs::path file = write_plinth(dir);
    std::string out;
    const std::string common = file.string() + " --headless --size 128 96 --frames 2 --quiet";
    int rc = run(common + " --method wedges --screenshot " + (dir / "wedges.png").string(), &out);
    PENUMBRA_REQUIRE(rc != 1 || out.find("EGL") == std::string::npos, "a headless GL context", out);
    ASSERT_EQ(rc, 0) << out;
    ASSERT_EQ(run(common + " --method none --screenshot " + (dir / "none.png").string(), &out), 0)
        << out;
    auto a = read_png(dir / "wedges.png");
    auto b = read_png(dir / "none.png");
    ASSERT_TRUE(a && b);
    ASSERT_EQ(a->width, 128);
    size_t darker = 0;
    for (int y = 0; y < a->height; ++y)
        for (int x = 0; x < a->width; ++x)
            darker += b->at(x, y, 1) - a->at(x, y, 1) > 20;
    EXPECT_GT(darker, 30u);
}

TEST(ViewerCli, BrokenFileIsNamedAndTheHeadlessRunFails) {
    const fs::path broken = test::scratch_dir() / "broken.glb";
    ASSERT_TRUE(file::write_atomic(broken, "glTF not really"));
    std::string out;
    EXPECT_EQ(run(broken.string() + " --headless --screenshot /dev/null", &out), 1);
    EXPECT_NE(out.find("broken.glb"), std::string::npos) << out;
}

TEST(ViewerCli, UnknownMethodIsRefusedWithTheList) {
    std::string out;
    EXPECT_EQ(run("x.glb --headless --method soft", &out), 2);
    EXPECT_NE(out.find("wedges"), std::string::npos) << out;
}

} // namespace
