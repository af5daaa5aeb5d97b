// The real executable, headless, replaying inputs made by an autopilot that walks the generated
// level from the start to the gate around the props (a grid search over the colliders). The
// autopilot runs the same logic against a scripted host (everything lit, or everything dark) and
// records its trajectory; the executable's outcome must agree with it where the shadows cannot
// matter (position along the route, the all-lit run with shadows off) and lie between the two
// bounds where they do (energy burned with penumbra-wedge shadows).
#include "game_test_util.hpp"

#include "penumbra/game/level.hpp"
#include "penumbra/game/replay.hpp"
#include "testing/paths.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <queue>

namespace penumbra::game::test {
namespace {

namespace fs = std::filesystem;
const fs::path kContent = PENUMBRA_GAME_CONTENT;
constexpr int kStepsPerFrame = 4; // several steps between renders, as a slow frame has

// Breadth-first search on a 0.5 m grid; cells closer than `clearance` to a collider are blocked.
std::vector<GameVec3> plan_route(const GameLevel& L, float clearance) {
    const float cell = 0.5f;
    int nx = int((L.max_x - L.min_x) / cell) + 1, nz = int((L.max_z - L.min_z) / cell) + 1;
    auto centre = [&](int i, int j) {
        return GameVec3{L.min_x + float(i) * cell, 0.0f, L.min_z + float(j) * cell};
    };
    std::vector<char> blocked(size_t(nx * nz), 0);
    for (int j = 0; j < nz; ++j)
        for (int i = 0; i < nx; ++i) {
            GameVec3 c = centre(i, j);
            for (uint32_t k = 0; k < L.collider_count; ++k) {
                const GameCollider& b = L.colliders[k];
                float dx = std::max({b.min_x - c.x, 0.0f, c.x - b.max_x});
                float dz = std::max({b.min_z - c.z, 0.0f, c.z - b.max_z});
                if (dx * dx + dz * dz < clearance * clearance) blocked[size_t(j * nx + i)] = 1;
            }
        }
    auto index = [&](GameVec3 p) {
        int i = std::clamp(int(std::lround((p.x - L.min_x) / cell)), 0, nx - 1);
        int j = std::clamp(int(std::lround((p.z - L.min_z) / cell)), 0, nz - 1);
        return j * nx + i;
    };
    int from = index(L.start), to = index(L.goal);
    std::vector<int> prev(size_t(nx * nz), -1);
    std::queue<int> q;
    q.push(from);
    prev[size_t(from)] = from;
    while (!q.empty() && prev[size_t(to)] < 0) {
        int c = q.front();
        q.pop();
        int ci = c % nx, cj = c / nx;
        for (auto [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
            int i = ci + di, j = cj + dj;
            if (i < 0 || j < 0 || i >= nx || j >= nz) continue;
            int n = j * nx + i;
            if (blocked[size_t(n)] || prev[size_t(n)] >= 0) continue;
            prev[size_t(n)] = c;
            q.push(n);
        }
    }
    std::vector<GameVec3> route;
    if (prev[size_t(to)] < 0) return route;
    for (int c = to; c != from; c = prev[size_t(c)])
        route.push_back(centre(c % nx, c / nx));
    std::reverse(route.begin(), route.end());
    return route;
}

struct AutoRun {
    Replay replay;
    std::vector<GameState> trajectory; // state after each step (index = steps - 1)
};

// Drives the logic along the route with a scripted host and records the inputs.
AutoRun autopilot(const LevelData& level, float visibility, int max_steps) {
    FakeWorld w;
    w.visibility = visibility;
    w.ground_fn = [&](float x, float z) { return level.terrain.at(x, z); };
    GameLevel L = level.level;
    L.light_count = 3;
    GameState s = w.new_state(L);
    auto route = plan_route(s.level, s.tuning.player_radius + 0.35f);
    AutoRun run;
    run.replay.dt = w.dt;
    if (route.empty()) return run;
    size_t next = 0;
    for (int i = 0; i < max_steps && s.phase == kGamePlaying; ++i) {
        const GameVec3& p = s.player.position;
        while (next + 1 < route.size() && dist({p.x, 0, p.z}, route[next]) < 1.2f)
            ++next;
        float dx = route[next].x - p.x, dz = route[next].z - p.z;
        float len = std::max(1e-4f, std::sqrt(dx * dx + dz * dz));
        GameInput in{};
        // Camera yaw stays 0: world (dx, dz) = (move_x, -move_y).
        in.move_x = dx / len;
        in.move_y = -dz / len;
        in.run = 1;
        uint64_t frame = uint64_t(i / kStepsPerFrame);
        if (run.replay.frames.empty() || run.replay.frames.back().frame != frame)
            run.replay.frames.push_back({frame, {}, {}});
        run.replay.frames.back().steps.push_back(in);
        w.step(s, in);
        run.trajectory.push_back(s);
    }
    return run;
}

nlohmann::json play(const fs::path& replay, const std::string& extra, const fs::path& dir,
                    const std::string& tag) {
    fs::path state = dir / (tag + ".json"), log = dir / (tag + ".log");
    std::string cmd = std::string("\"") + PENUMBRA_GAME_EXE + "\" --headless --quiet --width 192 " +
                      "--height 108 --replay \"" + replay.string() + "\" --state-out \"" +
                      state.string() + "\" " + extra + " > \"" + log.string() + "\" 2>&1";
    int rc = std::system(cmd.c_str());
    EXPECT_EQ(rc, 0) << cmd << "\nsee " << log;
    std::ifstream in(state);
    if (!in) return {};
    return nlohmann::json::parse(in, nullptr, false);
}

class GameHeadless : public ::testing::Test {
protected:
    void SetUp() override {
        auto l = load_level(kContent / "game_level.json");
        ASSERT_TRUE(l) << l.error().message;
        level_ = std::move(*l);
        dir_ = penumbra::test::scratch_dir();
    }
    LevelData level_;
    fs::path dir_;
};

TEST_F(GameHeadless, RouteExistsAndDarkAutopilotWins) {
    AutoRun dark = autopilot(level_, 0.0f, 6000);
    ASSERT_FALSE(dark.trajectory.empty()) << "no route from the start to the gate";
    EXPECT_EQ(dark.trajectory.back().phase, kGameWon);
}

TEST_F(GameHeadless, ShadowsOffReplayMatchesTheAllLitRun) {
    // Shadows off: the host reports every light fully visible, exactly the lit autopilot's host.
    AutoRun lit = autopilot(level_, 1.0f, 6000);
    ASSERT_FALSE(lit.trajectory.empty());
    const GameState& end = lit.trajectory.back();
    fs::path file = dir_ / "lit.replay";
    ASSERT_TRUE(save_replay(file, lit.replay));
    auto j = play(file, "--method none", dir_, "none");
    ASSERT_TRUE(j.is_object());
    EXPECT_EQ(j["phase"], penumbra_game_logic_api()->phase_name(end.phase));
    EXPECT_EQ(j["steps"].get<uint64_t>(), end.steps);
    EXPECT_NEAR(j["energy"].get<float>(), end.player.energy, 1e-3f);
    EXPECT_NEAR(j["position"][0].get<float>(), end.player.position.x, 1e-4f);
    EXPECT_NEAR(j["position"][2].get<float>(), end.player.position.z, 1e-4f);
}

// The shadowed replay for each method the game plays with shadows (its logic reads the point
// query of the method's own model: wedges, or exact's depth complexity).
class GameShadowed : public GameHeadless, public ::testing::WithParamInterface<const char*> {};

TEST_P(GameShadowed, ReplayIsBoundedAndRepeatable) {
    const std::string method = GetParam();
    AutoRun dark = autopilot(level_, 0.0f, 6000);
    ASSERT_FALSE(dark.trajectory.empty());
    fs::path file = dir_ / "route.replay";
    ASSERT_TRUE(save_replay(file, dark.replay));
    auto a = play(file, "--method " + method, dir_, method + "_a");
    auto b = play(file, "--method " + method, dir_, method + "_b");
    ASSERT_TRUE(a.is_object() && b.is_object());
    // Repeatable: the same replay gives the same outcome.
    for (const char* k : {"phase", "energy", "burned", "position", "steps", "time"})
        EXPECT_EQ(a[k], b[k]) << k;

    // Position: the movement does not depend on light, so the run is on the autopilot's
    // trajectory at the step it stopped at (at the gate, or where it burned out).
    uint64_t steps = a["steps"].get<uint64_t>();
    ASSERT_GE(steps, 1u);
    ASSERT_LE(steps, dark.trajectory.size());
    const GameState& at = dark.trajectory[steps - 1];
    EXPECT_NEAR(a["position"][0].get<float>(), at.player.position.x, 1e-4f);
    EXPECT_NEAR(a["position"][2].get<float>(), at.player.position.z, 1e-4f);

    // Energy: the lights' visibility lies in [0, 1], so what burned lies between the all-dark
    // run (0) and the all-lit run along the same path; shadows made it strictly less than the
    // all-lit bound, and some light got through.
    FakeWorld lit_world;
    lit_world.visibility = 1.0f;
    lit_world.ground_fn = [&](float x, float z) { return level_.terrain.at(x, z); };
    GameLevel L = level_.level;
    L.light_count = 3;
    GameState lit = lit_world.new_state(L);
    lit.tuning.energy_max = 1e9f; // an upper bound that never burns out
    lit.player.energy = 1e9f;
    size_t i = 0;
    for (const auto& f : dark.replay.frames)
        for (const auto& in : f.steps)
            if (i++ < steps) lit_world.step(lit, in);
    float burned = a["burned"].get<float>();
    EXPECT_GT(burned, 0.0f);
    EXPECT_LT(burned, 0.95f * lit.burned);
    std::string phase = a["phase"];
    if (phase == "lost") {
        EXPECT_EQ(a["energy"].get<float>(), 0.0f);
    } else {
        EXPECT_EQ(phase, "won");
        EXPECT_LT(a["distance_to_goal"].get<float>(), level_.level.goal_radius);
        EXPECT_GT(a["energy"].get<float>(), 0.0f);
    }
}

INSTANTIATE_TEST_SUITE_P(Methods, GameShadowed, ::testing::Values("wedges", "exact"));

} // namespace
} // namespace penumbra::game::test

namespace penumbra::game::test {
namespace {

TEST(GameExecutable, NoDisplayIsAClearErrorNotACrash) {
    fs::path log = penumbra::test::scratch_dir() / "nodisplay.log";
    std::string cmd = std::string("env -u DISPLAY -u WAYLAND_DISPLAY \"") + PENUMBRA_GAME_EXE +
                      "\" > \"" + log.string() + "\" 2>&1";
    int rc = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(rc));
    EXPECT_EQ(WEXITSTATUS(rc), 3);
    std::ifstream in(log);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("no display"), std::string::npos) << text;
    EXPECT_NE(text.find("--headless --replay"), std::string::npos) << text;
}

TEST(GameExecutable, RecordingReplaysToTheSameState) {
    fs::path dir = penumbra::test::scratch_dir();
    fs::path rec = dir / "rec.replay";
    std::string base =
        std::string("\"") + PENUMBRA_GAME_EXE + "\" --headless --quiet --width 128 --height 72 ";
    std::string a = base + "--frames 40 --record \"" + rec.string() + "\" --state-out \"" +
                    (dir / "a.json").string() + "\" > \"" + (dir / "a.log").string() + "\" 2>&1";
    ASSERT_EQ(std::system(a.c_str()), 0) << a;
    auto r = load_replay(rec);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->step_count(), 40u); // headless: one step per frame
    std::string b = base + "--replay \"" + rec.string() + "\" --state-out \"" +
                    (dir / "b.json").string() + "\" > \"" + (dir / "b.log").string() + "\" 2>&1";
    ASSERT_EQ(std::system(b.c_str()), 0) << b;
    std::ifstream ia(dir / "a.json"), ib(dir / "b.json");
    auto ja = nlohmann::json::parse(ia, nullptr, false),
         jb = nlohmann::json::parse(ib, nullptr, false);
    ASSERT_TRUE(ja.is_object() && jb.is_object());
    for (const char* k : {"phase", "energy", "burned", "position", "steps", "time"})
        EXPECT_EQ(ja[k], jb[k]) << k;
    EXPECT_GT(ja["burned"].get<float>(), 0.0f); // the orbs reach the start: the run did burn
}

} // namespace
} // namespace penumbra::game::test
