// The level sidecar (game_level.json) and the replay format: the generated level loads and
// agrees with itself; broken files are errors that name the file and the field; replays round
// trip exactly and reject malformed lines with their line number.
#include "penumbra/game/level.hpp"
#include "penumbra/game/replay.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

namespace penumbra::game::test {
namespace {

const std::filesystem::path kContent = PENUMBRA_GAME_CONTENT;

TEST(GameLevel, GeneratedLevelLoads) {
    auto L = load_level(kContent / "game_level.json");
    ASSERT_TRUE(L) << L.error().message;
    const GameLevel& g = L->level;
    EXPECT_GE(L->light_names.size(), 2u);
    EXPECT_LE(L->light_names.size(), 4u);
    EXPECT_GE(g.light_count, 2u);
    EXPECT_GT(g.collider_count, 5u);
    EXPECT_GT(g.goal_radius, 0.0f);
    // Start and goal inside the bounds and far apart; the start is not inside a collider.
    for (GameVec3 p : {g.start, g.goal}) {
        EXPECT_GT(p.x, g.min_x);
        EXPECT_LT(p.x, g.max_x);
        EXPECT_GT(p.z, g.min_z);
        EXPECT_LT(p.z, g.max_z);
    }
    EXPECT_GT(std::abs(g.start.z - g.goal.z), 30.0f);
    for (uint32_t i = 0; i < g.collider_count; ++i) {
        const GameCollider& c = g.colliders[i];
        bool inside = g.start.x > c.min_x && g.start.x < c.max_x && g.start.z > c.min_z &&
                      g.start.z < c.max_z;
        EXPECT_FALSE(inside) << "collider " << i;
    }
    EXPECT_FALSE(L->terrain.heights.empty());
}

TEST(GameLevel, HeightfieldInterpolatesItsSamples) {
    Heightfield h;
    h.cells_x = 2, h.cells_z = 1, h.size_x = 4.0f, h.size_z = 2.0f;
    h.heights = {0, 1, 2, 3, 4, 5}; // row z = -1: 0 1 2; row z = +1: 3 4 5
    EXPECT_FLOAT_EQ(h.at(-2, -1), 0.0f);
    EXPECT_FLOAT_EQ(h.at(2, 1), 5.0f);
    EXPECT_FLOAT_EQ(h.at(0, -1), 1.0f);
    EXPECT_FLOAT_EQ(h.at(-1, 0), 2.0f);      // (0 + 1 + 3 + 4) / 4
    EXPECT_FLOAT_EQ(h.at(-100, -100), 0.0f); // clamped to the edge
    EXPECT_FLOAT_EQ(h.at(std::nanf(""), 0), 0.0f);
    Heightfield empty;
    EXPECT_EQ(empty.at(1, 1), 0.0f);
}

TEST(GameLevel, BrokenFilesNameTheFieldNeverCrash) {
    const std::string ok = R"({"start":[0,0,5],"start_yaw":0,"goal":[0,0,-5],"goal_radius":1,
        "bounds":[-5,-10,5,10],"lights":[{"centre":[0,3,0],"axes":[1,1],"bob":0,"omega":1,
        "phase":0,"radius":0.3,"intensity":10,"color":[1,1,1]}],"colliders":[[0,0,1,1]],
        "terrain":{"cells":[1,1],"size":[10,20],"heights":[0,0,0,0]}})";
    ASSERT_TRUE(parse_level(ok, "ok.json"));
    struct Case {
        std::string from, to, expect;
    };
    const Case cases[] = {
        {"\"goal_radius\":1", "\"goal_radius\":-1", "goal_radius"},
        {"\"start\":[0,0,5]", "\"start\":[0,5]", "start"},
        {"\"heights\":[0,0,0,0]", "\"heights\":[0,0,0]", "terrain.heights"},
        {"\"radius\":0.3", "\"radius\":\"big\"", "lights[0].radius"},
        {"[[0,0,1,1]]", "[[1,1,0,0]]", "colliders[0]"},
        {"\"bounds\":[-5,-10,5,10]", "\"bounds\":[5,-10,-5,10]", "bounds"},
        {"\"cells\":[1,1]", "\"cells\":[0,1]", "terrain.cells"},
    };
    for (const auto& c : cases) {
        std::string text = ok;
        auto at = text.find(c.from);
        ASSERT_NE(at, std::string::npos) << c.from;
        text.replace(at, c.from.size(), c.to);
        auto r = parse_level(text, "bad.json");
        ASSERT_FALSE(r) << c.to;
        EXPECT_NE(r.error().message.find("bad.json"), std::string::npos) << r.error().message;
        EXPECT_NE(r.error().message.find(c.expect), std::string::npos) << r.error().message;
    }
    EXPECT_FALSE(parse_level("{not json", "x.json"));
    EXPECT_FALSE(parse_level("[1,2]", "x.json"));
    auto missing = load_level("/nonexistent/level.json");
    ASSERT_FALSE(missing);
    EXPECT_EQ(missing.error().code, Errc::FileNotFound);
}

TEST(GameReplay, RoundTripsExactly) {
    ReplayRecorder rec(1.0 / 60.0);
    rec.config(0, {3, 1.0f, "wedges"});
    GameInput a{};
    a.move_x = 0.1f, a.move_y = -1.0f, a.look_x = 1.0f / 3.0f, a.look_y = -1e-7f, a.run = 1;
    GameInput b{};
    b.pause = 1, b.jump = 1, b.restart = 1, b.move_y = 0.7f;
    rec.step(0, a);
    rec.step(0, b);
    rec.step(2, a);
    rec.config(2, {2, 1.5f, "hard", false}); // after frame 2's steps: applies from frame 3
    rec.step(3, b);
    auto text = format_replay(rec.replay());
    auto r = parse_replay(text, "mem");
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->dt, 1.0 / 60.0);
    ASSERT_EQ(r->frames.size(), 3u);
    EXPECT_EQ(r->step_count(), 4u);
    EXPECT_EQ(r->frames[0].steps.size(), 2u);
    EXPECT_EQ(std::memcmp(&r->frames[0].steps[0], &a, sizeof a), 0);
    EXPECT_EQ(std::memcmp(&r->frames[0].steps[1], &b, sizeof b), 0);
    ASSERT_TRUE(r->frames[2].config);
    EXPECT_EQ(r->frames[2].frame, 3u);
    EXPECT_EQ(r->frames[2].config->light_count, 2);
    EXPECT_FLOAT_EQ(r->frames[2].config->radius_scale, 1.5f);
    EXPECT_TRUE(r->frames[0].config->falloff);
    EXPECT_FALSE(r->frames[2].config->falloff);
    EXPECT_EQ(format_replay(*r), text);
}

TEST(GameReplay, AConfigLineWithoutFalloffIsFromBeforeItAndReadsOff) {
    auto r = parse_replay("penumbra-game-replay 1\ndt 0.02\nc 0 2 1 0\nc 1 2 1 0 1\n", "old");
    ASSERT_TRUE(r) << r.error().message;
    ASSERT_EQ(r->frames.size(), 2u);
    EXPECT_FALSE(r->frames[0].config->falloff);
    EXPECT_TRUE(r->frames[1].config->falloff);
}

TEST(GameReplay, MethodsAreNamesAndOldNumbersReadAsTheirNames) {
    auto r = parse_replay("penumbra-game-replay 1\ndt 0.02\nc 0 2 1 0\nc 1 2 1 1\nc 2 2 1 2\n"
                          "c 3 2 1 wedges:falloff 1\n",
                          "old");
    ASSERT_TRUE(r) << r.error().message;
    ASSERT_EQ(r->frames.size(), 4u);
    EXPECT_EQ(r->frames[0].config->method, "wedges");
    EXPECT_EQ(r->frames[1].config->method, "hard");
    EXPECT_EQ(r->frames[2].config->method, "none");
    EXPECT_EQ(r->frames[3].config->method, "wedges:falloff");
    EXPECT_NE(format_replay(*r).find("c 1 2 1 hard 0"), std::string::npos) << format_replay(*r);
}

TEST(GameReplay, MalformedLinesAreErrorsWithTheirLine) {
    const std::string head = "penumbra-game-replay 1\ndt 0.02\n";
    const std::string bad[] = {
        "s 0 0 1 0 0 0 0 0\n",                        // one field short
        "s 0 0 2 0 0 0 0 0 0\n",                      // move out of range
        "s 0 nan 0 0 0 0 0 0 0\n",                    // not finite
        "x 0\n",                                      // unknown tag
        "s 5 0 0 0 0 0 0 0 0\ns 4 0 0 0 0 0 0 0 0\n", // frames go back
        "c 0 9 1 0\n",                                // too many lights
        "c 0 2 1 0 2\n",                              // falloff is 0 or 1
        "c 0 2 1 3\n",                                // no such numbered method
        "c 0 2 1 shadows\n",                          // no such method name
    };
    for (const auto& b : bad) {
        auto r = parse_replay(head + b, "bad.replay");
        ASSERT_FALSE(r) << b;
        EXPECT_NE(r.error().message.find("bad.replay:"), std::string::npos);
    }
    EXPECT_FALSE(parse_replay("hello\n", "x"));
    EXPECT_FALSE(parse_replay("penumbra-game-replay 1\ndt -1\n", "x"));
    EXPECT_TRUE(parse_replay(head + "# comment\n\ns 0 0 1 0 0 1 0 0 0\n", "x"));
}

} // namespace
} // namespace penumbra::game::test
