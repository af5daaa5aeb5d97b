// Camera paths: every error names file + line + problem; interpolation passes through keys, is
// continuous, reproduces linear motion; random and truncated inputs never crash; the shipped
// content/paths files parse.
#include "penumbra/scene/camera_path.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

using namespace penumbra;
using namespace penumbra::scene;

namespace {

const char* kGood = R"(# a test path
penumbra-path 1
interpolation catmull-rom
duration 4
key 0 position 0 1 5 target 0 0 0 fov 45
key 1 position 5 1 0 target 0 0 0
key 2.5 position 0 2 -5 target 0 0.5 0 fov 60
key 4 position -5 1 0 target 0 0 0
light 0 0 position 0 5 0 radius 0.2
light 0 4 position 2 5 0 radius 0.6
animation 0 1
animation 4 0.5
mark 2 halfway there
)";

Result<CameraPath> parse(const std::string& text) {
    return parse_camera_path(text, "t.path");
}

std::string error_of(const std::string& text) {
    auto r = parse(text);
    EXPECT_FALSE(r) << text;
    return r ? std::string() : r.error().message;
}

} // namespace

TEST(CameraPath, ParsesEveryDirective) {
    auto r = parse(kGood);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->keys.size(), 4u);
    EXPECT_EQ(r->interpolation, PathInterpolation::CatmullRom);
    EXPECT_EQ(r->orientation, PathOrientation::Target);
    EXPECT_DOUBLE_EQ(r->duration, 4.0);
    ASSERT_TRUE(r->keys[0].yfov);
    EXPECT_NEAR(*r->keys[0].yfov, 45.0f * 3.14159265f / 180.0f, 1e-6f);
    EXPECT_FALSE(r->keys[1].yfov);
    ASSERT_EQ(r->lights.size(), 1u);
    EXPECT_EQ(r->lights[0].position.size(), 2u);
    EXPECT_EQ(r->lights[0].radius.size(), 2u);
    ASSERT_EQ(r->marks.size(), 1u);
    EXPECT_EQ(r->marks[0].label, "halfway there");
    EXPECT_NEAR(r->animation_rate(2.0), 0.75f, 1e-6f);
    EXPECT_NEAR(*r->light_radius(0, 2.0), 0.4f, 1e-6f);
    EXPECT_FALSE(r->light_radius(1, 2.0));
}

TEST(CameraPath, DurationDefaultsToLastKey) {
    auto r = parse("penumbra-path 1\nkey 0 position 0 0 1 target 0 0 0\n"
                   "key 3 position 1 0 1 target 0 0 0\n");
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_DOUBLE_EQ(r->duration, 3.0);
}

TEST(CameraPath, ErrorsNameFileLineAndProblem) {
    struct Case {
        std::string text, needle;
    };
    std::vector<Case> cases = {
        {"", "t.path: empty"},
        {"key 0 position 0 0 0 target 0 0 1\n", "t.path:1: expected the header"},
        {"penumbra-path 2\n", "t.path:1: penumbra-path version: 2 is outside"},
        {"penumbra-path 1\n", "no 'key' lines"},
        {"penumbra-path 1\nfrobnicate 3\n", "t.path:2: unknown directive 'frobnicate'"},
        {"penumbra-path 1\nkey 0 position 0 0 x target 0 0 1\n",
         "t.path:2: key position: 'x' is not a number"},
        {"penumbra-path 1\nkey 0 position 0 0\n", "t.path:2: key position: expected a number"},
        {"penumbra-path 1\nkey 0 position 0 0 target 0 0 1\n",
         "t.path:2: key position: 'target' is not a number"},
        {"penumbra-path 1\nkey 0 position 0 0 0\n", "t.path:2: key: missing 'target"},
        {"penumbra-path 1\nkey 0 target 0 0 0\n", "t.path:2: key: missing 'position"},
        {"penumbra-path 1\nkey 0 position 0 0 0 target 0 0 0\n", "target equals position"},
        {"penumbra-path 1\nkey 1 position 0 0 0 target 0 0 1\nkey 1 position 0 0 0 target 0 0 1\n",
         "t.path:3: key: time 1 is not after"},
        {"penumbra-path 1\nkey -1 position 0 0 0 target 0 0 1\n", "t.path:2: key time: time -1"},
        {"penumbra-path 1\nkey 0 position 0 0 0 target 0 0 1 fov 190\n", "t.path:2: key fov"},
        {"penumbra-path 1\nkey 0 position 0 0 0 rotation 0 0 0 2\n", "not unit length"},
        {"penumbra-path 1\nkey 0 position 0 0 0 target 0 0 1\nkey 1 position 0 0 0 rotation 0 0 "
         "0 1\n",
         "t.path:3: key: 'rotation' mixed"},
        {"penumbra-path 1\nkey 0 position 0 0 0 target 0 0 1 speed 3\n",
         "t.path:2: key: unknown field 'speed'"},
        {"penumbra-path 1\nkey 0 position nan 0 0 target 0 0 1\n", "not finite"},
        {"penumbra-path 1\nkey 0 position 1e30 0 0 target 0 0 1\n", "out of range"},
        {"penumbra-path 1\nlight 9 0 radius 1\n", "t.path:2: light index: 9 is outside"},
        {"penumbra-path 1\nlight 0 0\n", "t.path:2: light: give"},
        {"penumbra-path 1\nlight 0 0 radius -1\n", "t.path:2: light radius: -1 is negative"},
        {"penumbra-path 1\ninterpolation cubic\n", "t.path:2: interpolation: 'cubic'"},
        {"penumbra-path 1\nduration 0\n", "t.path:2: duration: must be positive"},
        {"penumbra-path 1\ninterpolation linear extra\n", "unexpected 'extra'"},
        {"penumbra-path 1\nkey 0 position 0 0 0 target 0 0 1\nmark 5 late\n",
         "mark 'late' at 5 s is after the path's end"},
    };
    for (const auto& c : cases) {
        std::string msg = error_of(c.text);
        EXPECT_NE(msg.find(c.needle), std::string::npos)
            << "input:\n"
            << c.text << "\nmessage: " << msg << "\nexpected to contain: " << c.needle;
    }
}

TEST(CameraPath, SamplesPassThroughKeys) {
    auto r = parse(kGood);
    ASSERT_TRUE(r);
    for (const auto& k : r->keys) {
        CameraPose p = r->sample(k.time);
        EXPECT_NEAR(glm::length(p.position - k.position), 0.0f, 1e-4f) << k.time;
        glm::vec3 fwd = p.rotation * glm::vec3(0, 0, -1);
        glm::vec3 want = glm::normalize(k.target - k.position);
        EXPECT_NEAR(glm::dot(fwd, want), 1.0f, 1e-4f) << k.time;
    }
    // Clamped outside the keys.
    EXPECT_NEAR(glm::length(r->sample(-3).position - r->keys.front().position), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(r->sample(99).position - r->keys.back().position), 0.0f, 1e-5f);
}

TEST(CameraPath, CatmullRomIsContinuousAndC1) {
    auto r = parse(kGood);
    ASSERT_TRUE(r);
    // Velocity just before and just after an interior key agree (C1); positions have no jumps.
    for (size_t i = 1; i + 1 < r->keys.size(); ++i) {
        double t = r->keys[i].time, h = 1e-3;
        glm::vec3 v_before = (r->sample(t).position - r->sample(t - h).position) / float(h);
        glm::vec3 v_after = (r->sample(t + h).position - r->sample(t).position) / float(h);
        EXPECT_LT(glm::length(v_before - v_after), 0.05f * (1.0f + glm::length(v_after)));
    }
    glm::vec3 prev = r->sample(0).position;
    for (int s = 1; s <= 4000; ++s) {
        glm::vec3 p = r->sample(s * 0.001).position;
        EXPECT_LT(glm::length(p - prev), 0.05f) << s;
        prev = p;
    }
}

TEST(CameraPath, ReproducesLinearMotionExactly) {
    // Unevenly spaced keys on a straight line at constant speed: Catmull-Rom (non-uniform form)
    // and linear both return the exact point at every time.
    std::vector<Vec3Key> keys = {
        {0.0, {0, 0, 0}}, {0.5, {1, 0, 0}}, {2.0, {4, 0, 0}}, {2.25, {4.5, 0, 0}}};
    for (auto mode : {PathInterpolation::CatmullRom, PathInterpolation::Linear})
        for (double t = 0.0; t <= 2.25; t += 0.01)
            EXPECT_NEAR(interpolate(keys, t, mode).x, float(2.0 * t), 1e-4f) << t;
}

TEST(CameraPath, RotationKeysSlerp) {
    auto r = parse("penumbra-path 1\n"
                   "key 0 position 0 0 0 rotation 0 0 0 1\n"
                   "key 1 position 0 0 0 rotation 0 0.7071068 0 0.7071068\n");
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->orientation, PathOrientation::Rotation);
    glm::vec3 fwd = r->sample(0.5).rotation * glm::vec3(0, 0, -1);
    // Halfway through a 90° yaw about +Y: 45°.
    EXPECT_NEAR(fwd.x, -std::sqrt(0.5f), 1e-4f);
    EXPECT_NEAR(fwd.z, -std::sqrt(0.5f), 1e-4f);
}

TEST(CameraPath, SingleKeyIsStill) {
    auto r = parse("penumbra-path 1\nkey 0 position 1 2 3 target 0 0 0\n");
    ASSERT_TRUE(r);
    EXPECT_NEAR(glm::length(r->sample(5).position - glm::vec3(1, 2, 3)), 0.0f, 1e-6f);
    glm::mat4 m = r->sample(0).world();
    EXPECT_NEAR(m[3].x, 1.0f, 1e-6f);
}

TEST(CameraPath, LooksStraightDownWithoutNaN) {
    auto r = parse("penumbra-path 1\nkey 0 position 0 5 0 target 0 0 0\n");
    ASSERT_TRUE(r);
    glm::quat q = r->sample(0).rotation;
    for (int i = 0; i < 4; ++i)
        EXPECT_TRUE(std::isfinite(q[i]));
    EXPECT_NEAR((q * glm::vec3(0, 0, -1)).y, -1.0f, 1e-4f);
}

TEST(CameraPath, SizeLimits) {
    CameraPathLimits limits;
    limits.max_bytes = 64;
    auto r = parse_camera_path(std::string(100, '#'), "big.path", limits);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("big.path"), std::string::npos);
    limits = {};
    limits.max_keys = 2;
    r = parse_camera_path("penumbra-path 1\nkey 0 position 0 0 0 target 0 0 1\n"
                          "key 1 position 0 0 0 target 0 0 1\nkey 2 position 0 0 0 target 0 0 1\n",
                          "k.path", limits);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("k.path:4: key: more than 2 keys"), std::string::npos);
}

TEST(CameraPath, RandomAndTruncatedInputNeverCrash) {
    // Every prefix of a valid file, and random mutations of it, either parse or give an error
    // that names the file; a parsed result samples to finite values.
    std::string good = kGood;
    std::mt19937 rng(1234);
    auto check = [](const std::string& text) {
        auto r = parse_camera_path(text, "fuzz.path");
        if (!r) {
            EXPECT_EQ(r.error().message.rfind("fuzz.path", 0), 0u) << r.error().message;
            return;
        }
        for (double t = -1.0; t <= r->duration + 1.0; t += 0.37) {
            CameraPose p = r->sample(t);
            for (int i = 0; i < 3; ++i)
                EXPECT_TRUE(std::isfinite(p.position[i]));
            for (int i = 0; i < 4; ++i)
                EXPECT_TRUE(std::isfinite(p.rotation[i]));
        }
    };
    for (size_t n = 0; n <= good.size(); ++n)
        check(good.substr(0, n));
    const std::string alphabet = " \t\n#-+.e0123456789abkeypositiontargetfovlight\r\x01\xff";
    for (int iter = 0; iter < 3000; ++iter) {
        std::string s = good;
        int edits = 1 + int(rng() % 4);
        for (int e = 0; e < edits; ++e) {
            size_t at = rng() % (s.size() + 1);
            switch (rng() % 3) {
            case 0:
                s.insert(s.begin() + at, alphabet[rng() % alphabet.size()]);
                break;
            case 1:
                if (at < s.size()) s.erase(at, 1 + rng() % 8);
                break;
            default:
                if (at < s.size()) s[at] = alphabet[rng() % alphabet.size()];
            }
        }
        check(s);
    }
    std::string noise(2000, '\0');
    for (auto& c : noise)
        c = char(rng() % 256);
    check(noise);
    check("penumbra-path 1\n" + noise);
}

TEST(CameraPath, ShippedPathsParse) {
    namespace fs = std::filesystem;
    fs::path dir = fs::path(PENUMBRA_SOURCE_DIR) / "content" / "paths";
    if (!fs::exists(dir)) GTEST_SKIP() << dir << " not found";
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        if (e.path().extension() != ".path") continue;
        auto r = load_camera_path(e.path());
        EXPECT_TRUE(r) << (r ? "" : r.error().message);
        ++n;
    }
    EXPECT_GT(n, 0);
}

TEST(CameraPath, MissingFileNamesIt) {
    auto r = load_camera_path("/nonexistent/dir/x.path");
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("x.path"), std::string::npos);
}

TEST(CameraPath, BoundsSpaceMapsToWorld) {
    auto r = parse("penumbra-path 1\nspace bounds\nkey 0 position 0 0 2 target 0 0 0\n"
                   "light 0 0 position 0 1 0 radius 0.1\n");
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->space, PathSpace::Bounds);
    CameraPath w = r->to_world({10, 0, 0}, 3.0f);
    EXPECT_EQ(w.space, PathSpace::World);
    EXPECT_NEAR(glm::length(w.sample(0).position - glm::vec3(10, 0, 6)), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(*w.light_position(0, 0) - glm::vec3(10, 3, 0)), 0.0f, 1e-5f);
    EXPECT_NEAR(*w.light_radius(0, 0), 0.3f, 1e-6f);
    EXPECT_NE(error_of("penumbra-path 1\nspace galaxy\n").find("t.path:2: space: 'galaxy'"),
              std::string::npos);
}
