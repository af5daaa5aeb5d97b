// Per-character clips end to end: a two-character glTF file whose node extras ask character A
// for "walk" and B for "idle" at a phase is saved, loaded through scene::load_scene_file (which
// reads the extras) and played by add_default_animators + animate. A's joints must move as walk,
// B's as idle at the phase-offset time, walk's channels into B must never reach B, and the node
// outside both characters keeps today's behaviour (clip 0). The expected poses come from the
// double-precision oracle (gltf_double.hpp), not from the module under test.
#include <penumbra/animation/animation_system.hpp>
#include <penumbra/assets/gltf.hpp>
#include <penumbra/core/file.hpp>
#include <penumbra/scene/components.hpp>
#include <penumbra/scene/instantiate.hpp>
#include <penumbra/scene/scene_file.hpp>

#include "gltf_double.hpp"
#include "testing/paths.hpp"
#include "two_characters.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <set>

namespace {

using namespace penumbra;
using namespace penumbra::animation;

// Saves the model as dir/name (.gltf) and writes `extras` (node index → object) into its JSON.
std::filesystem::path write_with_extras(const std::filesystem::path& dir, const assets::Model& m,
                                        const std::string& name,
                                        const std::map<int, nlohmann::json>& extras) {
    const auto file = dir / name;
    EXPECT_TRUE(assets::save_gltf(m, file).has_value());
    auto text = file::read_text(file);
    EXPECT_TRUE(text.has_value());
    nlohmann::json doc = nlohmann::json::parse(*text);
    for (const auto& [node, value] : extras)
        doc["nodes"][size_t(node)]["extras"] = value;
    EXPECT_TRUE(file::write_text(file, doc.dump(1)).has_value());
    return file;
}

void expect_trs(ecs::Registry& reg, const scene::SceneInstance& inst, int node,
                const test::dbl::Pose& want, const std::string& what) {
    const assets::Transform& got = reg.get<scene::LocalTransform>(inst.nodes[size_t(node)]).value;
    const test::dbl::Trs& w = want.local[size_t(node)];
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(got.translation[k], w.t[k], 1e-5) << what << " node " << node;
        EXPECT_NEAR(got.scale[k], w.s[k], 1e-5) << what << " node " << node;
    }
    // q and -q are one rotation.
    const double dot = std::abs(double(got.rotation.w) * w.r.w + double(got.rotation.x) * w.r.x +
                                double(got.rotation.y) * w.r.y + double(got.rotation.z) * w.r.z);
    EXPECT_NEAR(dot, 1.0, 1e-6) << what << " node " << node;
}

struct Played {
    ecs::Registry reg;
    scene::LoadedScene scene;
    const scene::SceneInstance* inst = nullptr;
};

void load_and_play(Played& p, const std::filesystem::path& file, int steps, float dt) {
    auto loaded = scene::load_scene_file(p.reg, file, "main", {});
    ASSERT_TRUE(loaded.has_value()) << loaded.error().message;
    p.scene = std::move(*loaded);
    p.inst = &p.reg.get<scene::SceneInstance>(p.scene.instance);
    add_default_animators(p.reg);
    for (int i = 0; i < steps; ++i) {
        animate(p.reg, dt);
        scene::update_world_transforms(p.reg);
    }
}

TEST(CrowdClips, EachCharacterPlaysItsOwnClipFromItsPhase) {
    const auto c = test::two_characters();
    const auto dir = test::scratch_dir();
    const float phase = 0.25f;
    const auto file = write_with_extras(dir, c.model, "two.gltf",
                                        {{c.a_root, {{"clip", "walk"}, {"phase", 0.0}}},
                                         {c.b_root, {{"clip", "idle"}, {"phase", phase}}}});
    Played p;
    const int steps = 7;
    const float dt = 0.1f;
    load_and_play(p, file, steps, dt);
    ASSERT_NE(p.inst, nullptr);

    // One animator per character, on its root's entity, plus one for the prop (clip 0).
    EXPECT_EQ(p.reg.count<Animator>(), 3u);
    const Animator* a = p.reg.try_get<Animator>(p.inst->nodes[size_t(c.a_root)]);
    const Animator* b = p.reg.try_get<Animator>(p.inst->nodes[size_t(c.b_root)]);
    const Animator* rest = p.reg.try_get<Animator>(p.scene.instance);
    ASSERT_TRUE(a && b && rest);
    EXPECT_EQ(a->clips[0].animation, c.walk);
    EXPECT_EQ(b->clips[0].animation, c.idle);
    EXPECT_EQ(rest->clips[0].animation, 0);

    const double t = double(steps) * double(dt);
    const double idle_duration = c.model.animations[size_t(c.idle)].duration;
    const double walk_duration = c.model.animations[size_t(c.walk)].duration;
    const auto walk = test::dbl::sample_pose(c.model, c.walk, std::fmod(t, walk_duration));
    const auto idle_b = test::dbl::sample_pose(c.model, c.idle,
                                               std::fmod(phase * idle_duration + t, idle_duration));
    const auto idle_rest = test::dbl::sample_pose(c.model, c.idle, std::fmod(t, idle_duration));
    for (int n : {c.a_root, c.a_hip, c.a_knee})
        expect_trs(p.reg, *p.inst, n, walk, "A walks");
    for (int n : {c.b_root, c.b_hip, c.b_knee})
        expect_trs(p.reg, *p.inst, n, idle_b, "B idles at its phase");
    expect_trs(p.reg, *p.inst, c.prop, idle_rest, "the prop plays clip 0");
    // Walk scales B's knee by 3; B idles, so it must keep scale 1.
    EXPECT_EQ(p.reg.get<scene::LocalTransform>(p.inst->nodes[size_t(c.b_knee)]).value.scale,
              glm::vec3(1.0f));
}

TEST(CrowdClips, AnimatorsNeverBindChannelsOutsideTheirCharacter) {
    const auto c = test::two_characters();
    const auto dir = test::scratch_dir();
    const auto file = write_with_extras(
        dir, c.model, "two.gltf",
        {{c.a_root, {{"clip", "walk"}}}, {c.b_root, {{"clip", "idle"}, {"phase", 0.5}}}});
    Played p;
    load_and_play(p, file, 1, 0.1f);
    ASSERT_NE(p.inst, nullptr);
    struct Expect {
        int root;
        std::vector<int> nodes;
    };
    for (const Expect& e : {Expect{c.a_root, {c.a_root, c.a_hip, c.a_knee}},
                            Expect{c.b_root, {c.b_root, c.b_hip, c.b_knee}}}) {
        const Animator& an = p.reg.get<Animator>(p.inst->nodes[size_t(e.root)]);
        EXPECT_EQ(an.scope.nodes, e.nodes);
        ASSERT_EQ(an.bindings.size(), 1u);
        const auto& channels = c.model.animations[size_t(an.clips[0].animation)].channels;
        EXPECT_FALSE(an.bindings[0].channels.empty());
        for (int ch : an.bindings[0].channels) {
            const int node = channels[size_t(ch)].node;
            EXPECT_NE(std::find(e.nodes.begin(), e.nodes.end(), node), e.nodes.end())
                << "animator of node " << e.root << " bound a channel into node " << node;
        }
    }
    // The rest animator drives neither character.
    const Animator& rest = p.reg.get<Animator>(p.scene.instance);
    for (int n : {c.a_root, c.a_hip, c.a_knee, c.b_root, c.b_hip, c.b_knee})
        EXPECT_EQ(rest.scope.slot_of(n), -1) << "node " << n;
}

TEST(CrowdClips, SkinnedMeshesFollowTheirOwnCharacter) {
    // A walks and B idles, against both idling: A's triangle moves, B's does not.
    const auto c = test::two_characters();
    const auto dir = test::scratch_dir();
    const auto mixed =
        write_with_extras(dir, c.model, "mixed.gltf",
                          {{c.a_root, {{"clip", "walk"}}}, {c.b_root, {{"clip", "idle"}}}});
    const auto idle =
        write_with_extras(dir, c.model, "idle.gltf",
                          {{c.a_root, {{"clip", "idle"}}}, {c.b_root, {{"clip", "idle"}}}});
    auto positions = [&](const std::filesystem::path& f, int mesh_node) {
        Played p;
        load_and_play(p, f, 3, 0.1f);
        JobSystem jobs(1);
        SkinningSystem skinning;
        skinning.update(p.reg, jobs);
        std::vector<glm::vec3> out;
        p.reg.view<scene::DeformedMesh, scene::WorldGeometry>().each(
            [&](scene::DeformedMesh& d, scene::WorldGeometry& g) {
                if (d.node == mesh_node) out = g.positions;
            });
        return out;
    };
    const auto a_mixed = positions(mixed, c.a_mesh), a_idle = positions(idle, c.a_mesh);
    const auto b_mixed = positions(mixed, c.b_mesh), b_idle = positions(idle, c.b_mesh);
    ASSERT_EQ(a_mixed.size(), 3u);
    ASSERT_EQ(b_mixed.size(), 3u);
    EXPECT_NE(a_mixed, a_idle);
    EXPECT_EQ(b_mixed, b_idle);
}

TEST(CrowdClips, WithoutHintsEveryonePlaysClipZero) {
    const auto c = test::two_characters();
    const auto dir = test::scratch_dir();
    const auto file = write_with_extras(dir, c.model, "plain.gltf", {});
    Played p;
    load_and_play(p, file, 5, 0.1f);
    ASSERT_NE(p.inst, nullptr);
    EXPECT_EQ(p.reg.count<Animator>(), 1u);
    const Animator& a = p.reg.get<Animator>(p.scene.instance);
    EXPECT_TRUE(a.nodes.empty());
    const auto idle = test::dbl::sample_pose(c.model, 0, 0.5);
    for (int n : {c.a_hip, c.a_knee, c.b_hip, c.b_knee, c.prop})
        expect_trs(p.reg, *p.inst, n, idle, "clip 0 for everyone");
    add_default_animators(p.reg); // a second call adds nothing
    EXPECT_EQ(p.reg.count<Animator>(), 1u);
}

TEST(CrowdClips, UnknownClipFallsBackToClipZero) {
    const auto c = test::two_characters();
    const auto dir = test::scratch_dir();
    const auto file = write_with_extras(
        dir, c.model, "unknown.gltf",
        {{c.a_root, {{"clip", "dance"}}}, {c.b_root, {{"clip", "walk"}, {"phase", 0.5}}}});
    Played p;
    load_and_play(p, file, 2, 0.1f);
    ASSERT_NE(p.inst, nullptr);
    EXPECT_FALSE(p.reg.has<Animator>(p.inst->nodes[size_t(c.a_root)]));
    const auto idle = test::dbl::sample_pose(c.model, c.idle, 0.2);
    const auto walk = test::dbl::sample_pose(c.model, c.walk, 0.7);
    for (int n : {c.a_hip, c.a_knee})
        expect_trs(p.reg, *p.inst, n, idle, "A: unknown clip, plays clip 0");
    for (int n : {c.b_hip, c.b_knee})
        expect_trs(p.reg, *p.inst, n, walk, "B walks from half its cycle");
    add_default_animators(p.reg); // a second call adds nothing
    EXPECT_EQ(p.reg.count<Animator>(), 2u);
}

// The generated scenes (target penumbra_content; skipped when not built): the crowd mixes its
// clips and phases, and the default scene's hero walks.
TEST(CrowdClips, GeneratedCrowdVariesAndTheHeroWalks) {
    const auto crowd = test::binary_dir() / "content" / "crowd.gltf";
    const auto def = test::binary_dir() / "content" / "default.gltf";
    if (!std::filesystem::exists(crowd) || !std::filesystem::exists(def))
        GTEST_SKIP() << "build penumbra_content for " << crowd;
    Played p;
    load_and_play(p, crowd, 1, 0.0f);
    ASSERT_NE(p.inst, nullptr);
    std::set<int> clips;
    std::set<float> times;
    size_t characters = 0;
    p.reg.view<Animator>().each([&](ecs::Entity e, Animator& a) {
        if (e == p.scene.instance) return;
        ++characters;
        clips.insert(a.clips[0].animation);
        times.insert(a.clips[0].time);
    });
    EXPECT_GE(characters, 3u);
    EXPECT_EQ(clips.size(), std::min<size_t>(3, characters)) << "idle, walk and run all play";
    EXPECT_GT(times.size(), characters / 2) << "phases differ";

    Played d;
    load_and_play(d, def, 1, 0.0f);
    ASSERT_NE(d.inst, nullptr);
    bool hero_walks = false;
    d.reg.view<Animator>().each([&](Animator& a) {
        hero_walks |= a.clips[0].animation == find_animation(*d.inst->model, "walk");
    });
    EXPECT_TRUE(hero_walks);
}

} // namespace
