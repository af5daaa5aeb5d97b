// Animation hints from glTF node extras, read from what the importer keeps (assets::Node::extras):
// what clip_hints keeps and what it warns about (naming the file and the node), the same through a
// .glb, and instantiate() putting AnimationHint components on the node entities.
#include <penumbra/assets/gltf.hpp>
#include <penumbra/core/file.hpp>
#include <penumbra/scene/components.hpp>
#include <penumbra/scene/instantiate.hpp>
#include <penumbra/scene/node_extras.hpp>

#include "testing/paths.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace {

using namespace penumbra;
using namespace penumbra::scene;

const char* const kDoc = R"({
  "asset": {"version": "2.0"},
  "nodes": [
    {"name": "a", "extras": {"clip": "walk", "phase": 0.25}},
    {"name": "b", "extras": {"clip": "idle"}},
    {"name": "c", "extras": {"radius": 0.5}},
    {"name": "d"},
    {"name": "e", "extras": {"clip": 3}},
    {"name": "f", "extras": {"clip": "run", "phase": "late"}},
    {"name": "g", "extras": {"clip": "run", "phase": 1.75}},
    {"name": "h", "extras": {"clip": "run", "phase": -0.25}},
    {"name": "i", "extras": ["clip", "walk"]}
  ]
})";

void put32(std::string& s, uint32_t v) {
    char b[4];
    std::memcpy(b, &v, 4);
    s.append(b, 4);
}

// kDoc as a .glb holding only its JSON chunk (the document has no buffers).
std::string as_glb(std::string json) {
    while (json.size() % 4)
        json += ' ';
    std::string glb = "glTF";
    put32(glb, 2);
    put32(glb, uint32_t(12 + 8 + json.size()));
    put32(glb, uint32_t(json.size()));
    put32(glb, 0x4E4F534Au); // JSON
    return glb + json;
}

std::shared_ptr<const assets::Model> load(const std::filesystem::path& file,
                                          const std::string& bytes) {
    EXPECT_TRUE(file::write_text(file, bytes).has_value());
    auto m = assets::load_gltf(file);
    EXPECT_TRUE(m.has_value()) << m.error().message;
    return m ? std::make_shared<const assets::Model>(std::move(*m)) : nullptr;
}

void expect_doc_hints(const assets::Model& model, const std::string& file) {
    std::vector<std::string> warnings;
    const auto h = clip_hints(model, &warnings);
    ASSERT_EQ(h.size(), 5u);
    EXPECT_EQ(h[0].node, 0);
    EXPECT_EQ(h[0].clip, "walk");
    EXPECT_FLOAT_EQ(h[0].phase, 0.25f);
    EXPECT_EQ(h[1].node, 1);
    EXPECT_EQ(h[1].clip, "idle");
    EXPECT_EQ(h[1].phase, 0.0f);
    EXPECT_EQ(h[2].node, 5); // a phase that is not a number: 0
    EXPECT_EQ(h[2].phase, 0.0f);
    EXPECT_EQ(h[3].node, 6); // phases wrap into [0, 1)
    EXPECT_FLOAT_EQ(h[3].phase, 0.75f);
    EXPECT_EQ(h[4].node, 7);
    EXPECT_FLOAT_EQ(h[4].phase, 0.75f);
    ASSERT_EQ(warnings.size(), 2u); // node 4's clip, node 5's phase; node 8's array is no hint
    EXPECT_NE(warnings[0].find(file + ": node 4 'e'"), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[0].find("extras.clip"), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[1].find(file + ": node 5 'f'"), std::string::npos) << warnings[1];
    EXPECT_NE(warnings[1].find("extras.phase"), std::string::npos) << warnings[1];
}

TEST(NodeExtras, KeepsClipHintsAndWarnsAboutBadOnes) {
    const auto file = test::scratch_dir() / "doc.gltf";
    auto model = load(file, kDoc);
    ASSERT_TRUE(model);
    expect_doc_hints(*model, file.string());
}

TEST(NodeExtras, HintsFromAGlb) {
    const auto file = test::scratch_dir() / "doc.glb";
    auto model = load(file, as_glb(kDoc));
    ASSERT_TRUE(model);
    expect_doc_hints(*model, file.string());
}

TEST(NodeExtras, InstantiateAttachesTheHints) {
    auto model = load(test::scratch_dir() / "doc.gltf", kDoc);
    ASSERT_TRUE(model);
    ecs::Registry reg;
    const ecs::Entity root = instantiate(reg, model);
    const auto& inst = reg.get<SceneInstance>(root);
    ASSERT_EQ(inst.nodes.size(), 9u);
    EXPECT_EQ(reg.count<AnimationHint>(), 5u);
    for (int n : {2, 3, 4, 8})
        EXPECT_FALSE(reg.has<AnimationHint>(inst.nodes[size_t(n)])) << "node " << n;
    const auto& a = reg.get<AnimationHint>(inst.nodes[0]);
    EXPECT_EQ(a.clip, "walk");
    EXPECT_FLOAT_EQ(a.phase, 0.25f);
    const auto& g = reg.get<AnimationHint>(inst.nodes[6]);
    EXPECT_EQ(g.clip, "run");
    EXPECT_FLOAT_EQ(g.phase, 0.75f);

    // Switched off, the file's hints are ignored.
    ecs::Registry off;
    instantiate(off, model, {.animation_hints = false});
    EXPECT_EQ(off.count<AnimationHint>(), 0u);
}

TEST(NodeExtras, HintOutsideTheDefaultSceneIsSkipped) {
    std::string doc = kDoc;
    doc.insert(doc.rfind('}'), R"(, "scenes": [{"nodes": [1, 3]}], "scene": 0)");
    auto model = load(test::scratch_dir() / "scene.gltf", doc);
    ASSERT_TRUE(model);
    ecs::Registry reg;
    const ecs::Entity root = instantiate(reg, model);
    const auto& inst = reg.get<SceneInstance>(root);
    EXPECT_EQ(reg.count<AnimationHint>(), 1u);
    EXPECT_EQ(reg.get<AnimationHint>(inst.nodes[1]).clip, "idle");
}

TEST(NodeExtras, ExtrasThatAreNotJsonLoseOnlyTheirHint) {
    // Only a Model written in code can hold such text; the importer's is always JSON.
    auto model = std::make_shared<assets::Model>();
    model->source = "coded.gltf";
    model->nodes.resize(2);
    model->nodes[0].name = "broken";
    model->nodes[0].extras = R"({"clip": "walk", )";
    model->nodes[1].extras = R"({"clip": "idle"})";
    model->roots = {0, 1};
    std::vector<std::string> warnings;
    const auto h = clip_hints(*model, &warnings);
    ASSERT_EQ(h.size(), 1u);
    EXPECT_EQ(h[0].node, 1);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("coded.gltf: node 0 'broken'"), std::string::npos) << warnings[0];
    ecs::Registry reg;
    instantiate(reg, model);
    EXPECT_EQ(reg.count<AnimationHint>(), 1u);
}

} // namespace
