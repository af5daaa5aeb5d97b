// The game's rules through its C table, with a scripted host (visibility and ground chosen by
// the test): movement, collisions, jumps, energy in light / penumbra / umbra, win, lose, pause,
// restart, light paths, determinism.
#include "game_test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace penumbra::game::test {
namespace {

TEST(GameLogic, TableIsVersioned) {
    const GameLogicApi* api = penumbra_game_logic_api();
    ASSERT_NE(api, nullptr);
    EXPECT_EQ(api->abi_version, PENUMBRA_GAME_LOGIC_ABI);
    EXPECT_EQ(api->state_size, sizeof(GameState));
    EXPECT_STREQ(api->phase_name(kGameWon), "won");
    EXPECT_STREQ(api->phase_name(99), "unknown");
}

TEST(GameLogic, ResetPutsPlayerOnStartWithFullEnergy) {
    FakeWorld w;
    w.ground = 1.5f;
    GameState s = w.new_state();
    EXPECT_EQ(s.phase, kGamePlaying);
    EXPECT_FLOAT_EQ(s.player.position.x, s.level.start.x);
    EXPECT_FLOAT_EQ(s.player.position.z, s.level.start.z);
    EXPECT_FLOAT_EQ(s.player.position.y, 1.5f); // on the ground the host reports
    EXPECT_FLOAT_EQ(s.player.energy, s.tuning.energy_max);
    EXPECT_EQ(s.steps, 0u);
}

TEST(GameLogic, WalksForwardRelativeToCameraAndRunsFaster) {
    FakeWorld w;
    w.visibility = 0.0f;
    GameState walk = w.new_state(), run = w.new_state();
    GameInput fw = forward(), fr = forward(true);
    for (int i = 0; i < 120; ++i) {
        w.step(walk, fw);
        w.step(run, fr);
    }
    // Camera yaw 0 looks down -z: forward is -z.
    float walked = walk.level.start.z - walk.player.position.z;
    float ran = run.level.start.z - run.player.position.z;
    EXPECT_NEAR(walk.player.position.x, walk.level.start.x, 1e-4f);
    EXPECT_GT(walked, 0.8f * walk.tuning.walk_speed * 2.0f);
    EXPECT_LE(walked, walk.tuning.walk_speed * 2.0f + 1e-3f);
    EXPECT_NEAR(walk.player.speed, walk.tuning.walk_speed, 1e-2f);
    EXPECT_GT(ran, 1.8f * walked);
    // Turned to face the way it walks.
    EXPECT_NEAR(walk.player.yaw, 0.0f, 1e-3f);

    // Turning the camera by 90 degrees to the left makes "forward" -x.
    GameState side = w.new_state();
    GameInput turn{};
    turn.look_x = -0.5f * 3.14159265f;
    w.step(side, turn);
    for (int i = 0; i < 60; ++i)
        w.step(side, fw);
    EXPECT_LT(side.player.position.x, side.level.start.x - 1.0f);
    EXPECT_NEAR(side.player.position.z, side.level.start.z, 1e-3f);
}

TEST(GameLogic, CollidersStopThePlayer) {
    FakeWorld w;
    w.visibility = 0.0f;
    GameState s = w.new_state();
    // A wall 2 m ahead across the path.
    s.level.colliders[0] = {-3.0f, s.level.start.z - 2.5f, 3.0f, s.level.start.z - 2.0f};
    s.level.collider_count = 1;
    for (int i = 0; i < 240; ++i)
        w.step(s, forward(true));
    EXPECT_GE(s.player.position.z, s.level.start.z - 2.0f + s.tuning.player_radius - 1e-3f);
    EXPECT_LT(s.player.speed, 0.1f); // the velocity into the wall was removed
}

TEST(GameLogic, StaysInsideTheBounds) {
    FakeWorld w;
    w.visibility = 0.0f;
    GameState s = w.new_state();
    for (int i = 0; i < 600; ++i)
        w.step(s, forward(true));
    EXPECT_GE(s.player.position.z, s.level.min_z);
}

TEST(GameLogic, JumpsAndLands) {
    FakeWorld w;
    w.visibility = 0.0f;
    GameState s = w.new_state();
    GameInput j{};
    j.jump = 1;
    w.step(s, j);
    float peak = s.player.position.y;
    GameInput none{};
    for (int i = 0; i < 120; ++i) {
        w.step(s, none);
        peak = std::max(peak, s.player.position.y);
    }
    float expected = s.tuning.jump_speed * s.tuning.jump_speed / (2.0f * s.tuning.gravity);
    EXPECT_NEAR(peak - w.ground, expected, 0.1f);
    EXPECT_FLOAT_EQ(s.player.position.y, w.ground);
    EXPECT_TRUE(s.player.grounded);
}

TEST(GameLogic, LightBurnsPenumbraBurnsLessUmbraRecharges) {
    auto burned_after = [](float visibility) {
        FakeWorld w;
        w.visibility = visibility;
        GameState s = w.new_state();
        for (int i = 0; i < 30; ++i)
            w.step(s, GameInput{});
        return s;
    };
    GameState lit = burned_after(1.0f), half = burned_after(0.5f), dark = burned_after(0.0f);
    EXPECT_GT(lit.burned, 0.0f);
    EXPECT_NEAR(half.burned, 0.5f * lit.burned, 1e-3f * lit.burned);
    EXPECT_EQ(dark.burned, 0.0f);
    EXPECT_LT(lit.player.energy, half.player.energy);
    EXPECT_FLOAT_EQ(dark.player.energy, dark.tuning.energy_max);
    // Exposure is the visibility times the inverse-square irradiance of each active light.
    const GameLight& l = lit.level.lights[0];
    GameVec3 p = lit.player.position;
    float dx = l.position.x - p.x, dy = l.position.y - (p.y + 1.1f), dz = l.position.z - p.z;
    float d2 = dx * dx + dy * dy + dz * dz;
    // Irradiance at the chest, 1.1 m up, not at the visibility query pushed 0.45 m towards the
    // orb (logic.cpp's kChestHeight, kSampleOffset): the same float expression, so only
    // rounding may differ. The pushed point would read (d / (d - 0.45))^2 brighter.
    const float d = std::sqrt(d2);
    ASSERT_GT(d, 2.0f * 0.45f); // far enough for the query to be pushed
    EXPECT_FLOAT_EQ(l.exposure, l.intensity / d2);
    const float pushed = l.intensity / ((d - 0.45f) * (d - 0.45f));
    EXPECT_GT(std::abs(pushed - l.exposure), 0.05f * l.exposure); // the check tells them apart

    // In shadow after burning: energy comes back at the recharge rate.
    FakeWorld w;
    w.visibility = 1.0f;
    GameState s = w.new_state();
    s.tuning.burn_rate = 2.0f; // burn some, do not burn out
    for (int i = 0; i < 300; ++i)
        w.step(s, GameInput{});
    float low = s.player.energy;
    ASSERT_LT(low, s.tuning.energy_max - s.tuning.recharge_rate - 1.0f);
    w.visibility = 0.0f;
    for (int i = 0; i < 60; ++i)
        w.step(s, GameInput{});
    EXPECT_NEAR(s.player.energy - low, s.tuning.recharge_rate * 1.0f, 0.05f);
}

TEST(GameLogic, QueriesTheLightsFromTheirSideOfTheBody) {
    FakeWorld w;
    GameState s = w.new_state();
    w.queries.clear();
    w.step(s, GameInput{});
    ASSERT_EQ(w.queries.size(), s.level.light_count);
    for (const auto& q : w.queries) {
        const GameLight& l = s.level.lights[q.light];
        GameVec3 chest{s.player.position.x, s.player.position.y + 1.1f, s.player.position.z};
        // The query point is closer to the light than the chest: outside the character's own
        // closed mesh on the light's side.
        EXPECT_LT(dist(q.p, l.position), dist(chest, l.position) - 0.3f);
    }
    // Inactive lights are never queried and expose nothing.
    s.level.light_count = 1;
    w.queries.clear();
    w.step(s, GameInput{});
    ASSERT_EQ(w.queries.size(), 1u);
    EXPECT_EQ(s.level.lights[1].exposure, 0.0f);
}

TEST(GameLogic, LightsFollowTheirEllipses) {
    FakeWorld w;
    GameState s = w.new_state();
    for (int i = 0; i < 90; ++i)
        w.step(s, GameInput{});
    for (uint32_t k = 0; k < s.level.light_count; ++k) {
        const GameLight& l = s.level.lights[k];
        double a = l.omega * s.time + l.phase;
        EXPECT_NEAR(l.position.x, l.centre.x + l.axis_x * std::cos(a), 1e-3);
        EXPECT_NEAR(l.position.z, l.centre.z + l.axis_z * std::sin(a), 1e-3);
        EXPECT_NEAR(l.position.y, l.centre.y + l.bob * std::sin(2.0 * a), 1e-3);
    }
}

TEST(GameLogic, LosesWhenEnergyRunsOutAndThenIgnoresInput) {
    FakeWorld w;
    w.visibility = 1.0f;
    GameState s = w.new_state();
    int steps = 0;
    while (s.phase == kGamePlaying && steps < 100000) {
        w.step(s, GameInput{});
        ++steps;
    }
    EXPECT_EQ(s.phase, kGameLost);
    EXPECT_EQ(s.player.energy, 0.0f);
    GameVec3 at = s.player.position;
    for (int i = 0; i < 30; ++i)
        w.step(s, forward(true));
    EXPECT_EQ(dist(at, s.player.position), 0.0f);
}

TEST(GameLogic, WinsAtTheGoal) {
    FakeWorld w;
    w.visibility = 0.0f;
    GameState s = w.new_state();
    s.level.goal = {s.level.start.x, 0.0f, s.level.start.z - 6.0f};
    int steps = 0;
    while (s.phase == kGamePlaying && steps < 1000) {
        w.step(s, forward(true));
        ++steps;
    }
    EXPECT_EQ(s.phase, kGameWon);
    EXPECT_LT(std::abs(s.player.position.z - s.level.goal.z), s.level.goal_radius + 0.2f);
}

TEST(GameLogic, PauseFreezesEverythingAndResumes) {
    FakeWorld w;
    GameState s = w.new_state();
    w.step(s, forward());
    GameInput p{};
    p.pause = 1;
    w.step(s, p);
    EXPECT_EQ(s.phase, kGamePaused);
    GameState frozen = s;
    for (int i = 0; i < 30; ++i)
        w.step(s, forward(true));
    EXPECT_EQ(std::memcmp(&frozen, &s, sizeof s), 0);
    w.step(s, p);
    EXPECT_EQ(s.phase, kGamePlaying);
    uint64_t before = s.steps;
    w.step(s, forward());
    EXPECT_EQ(s.steps, before + 1);
}

TEST(GameLogic, RestartResetsTheRun) {
    FakeWorld w;
    w.visibility = 1.0f;
    GameState s = w.new_state();
    for (int i = 0; i < 100; ++i)
        w.step(s, forward(true));
    GameInput r{};
    r.restart = 1;
    w.step(s, r);
    EXPECT_EQ(s.restarts, 1u);
    EXPECT_EQ(s.phase, kGamePlaying);
    EXPECT_EQ(s.time, 0.0);
    EXPECT_FLOAT_EQ(s.player.energy, s.tuning.energy_max);
    EXPECT_FLOAT_EQ(s.player.position.z, s.level.start.z);
}

TEST(GameLogic, SameInputsGiveTheSameStateBitForBit) {
    auto play = [] {
        FakeWorld w;
        w.visibility_fn = [](uint32_t k, GameVec3 p) {
            return 0.5f + 0.5f * std::sin(p.x * 1.3f + p.z * 0.7f + float(k));
        };
        GameState s = w.new_state();
        for (int i = 0; i < 400; ++i) {
            GameInput in = forward(i % 90 < 60);
            in.move_x = std::sin(float(i) * 0.05f);
            in.look_x = 0.01f * std::cos(float(i) * 0.02f);
            in.jump = i % 97 == 0;
            w.step(s, in);
        }
        return s;
    };
    GameState a = play(), b = play();
    EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0);
}

TEST(GameLogic, BadHostValuesAreContained) {
    FakeWorld w;
    w.visibility = std::nanf("");
    GameState s = w.new_state();
    for (int i = 0; i < 10; ++i)
        w.step(s, forward());
    EXPECT_TRUE(std::isfinite(s.player.energy));
    GameInput wild = forward();
    wild.move_x = 1e30f;
    wild.move_y = -1e30f;
    w.step(s, wild);
    EXPECT_TRUE(std::isfinite(s.player.position.x));
    EXPECT_LE(s.player.speed, s.tuning.walk_speed + 1e-3f);
}

} // namespace
} // namespace penumbra::game::test
