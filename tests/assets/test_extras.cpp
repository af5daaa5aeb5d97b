// Node extras kept by the importer (Node::extras, node_extras()): every JSON value a file can put
// there survives import from .gltf and .glb, nodes without extras have none, extras never fail a
// load, and save_gltf writes them back. Each file is written by its test.
#include "gltf_builder.hpp"

#include "penumbra/assets/extras.hpp"
#include "penumbra/assets/gltf.hpp"
#include "penumbra/core/check.hpp"
#include "penumbra/core/file.hpp"

#include "testing/paths.hpp"

#include <gtest/gtest.h>

#include <cstring>

using namespace penumbra;
using namespace penumbra::assets;
using nlohmann::json;
using test::GltfBuilder;

namespace {

// A triangle on node 0 plus five mesh-less nodes carrying extras of every kind (node 1 none).
GltfBuilder extras_scene() {
    GltfBuilder b = test::triangle_scene();
    b.doc["nodes"][0]["extras"] = {{"clip", "walk"}, {"phase", 0.25}};
    b.node({{"name", "plain"}});
    b.node({{"name", "nested"},
            {"extras",
             {{"tags", {"hero", "blue"}},
              {"stats", {{"hp", 120}, {"big", 5000000000LL}, {"alive", true}}},
              {"nothing", nullptr},
              {"empty", json::object()}}}});
    b.node({{"name", "array"}, {"extras", {1, 2.5, "three"}}});
    b.node({{"name", "string"}, {"extras", "just text: \"quoted\" \u00e9"}});
    b.node({{"name", "number"}, {"extras", -7}});
    b.doc["scenes"][0]["nodes"] = {0, 1, 2, 3, 4, 5};
    return b;
}

void put32(std::string& s, uint32_t v) {
    char b[4];
    std::memcpy(b, &v, 4);
    s.append(b, 4);
}

// The builder's document as a .glb: JSON chunk, then its buffer as the BIN chunk.
std::filesystem::path write_glb(const GltfBuilder& b, const std::string& name) {
    json d = b.doc;
    d["buffers"] = json::array({{{"byteLength", b.bin.size()}}});
    std::string text = d.dump();
    while (text.size() % 4)
        text += ' ';
    std::string bin(b.bin.begin(), b.bin.end());
    while (bin.size() % 4)
        bin += '\0';
    std::string glb = "glTF";
    put32(glb, 2);
    put32(glb, uint32_t(12 + 8 + text.size() + 8 + bin.size()));
    put32(glb, uint32_t(text.size()));
    put32(glb, 0x4E4F534Au); // JSON
    glb += text;
    put32(glb, uint32_t(bin.size()));
    put32(glb, 0x004E4942u); // BIN
    glb += bin;
    const auto path = test::scratch_dir() / name;
    EXPECT_TRUE(file::write_text(path, glb).has_value());
    return path;
}

json extras_of(const Model& m, int node) {
    auto e = node_extras(m, node);
    EXPECT_TRUE(e.has_value()) << e.error().message;
    return e ? *e : json();
}

// What the file's nodes held, as the importer should hand it back.
void expect_file_extras(const Model& m, const GltfBuilder& b) {
    ASSERT_EQ(m.nodes.size(), 6u);
    for (int i : {0, 2, 3, 4, 5})
        EXPECT_EQ(extras_of(m, i), b.doc["nodes"][size_t(i)]["extras"]) << "node " << i;
    EXPECT_TRUE(m.nodes[1].extras.empty());
    EXPECT_TRUE(extras_of(m, 1).is_null());
    // Integers stay integers (tinygltf::Value would have narrowed 5e9 to int) and nulls stay.
    const json nested = extras_of(m, 2);
    EXPECT_EQ(nested["stats"]["big"].get<int64_t>(), 5000000000LL);
    EXPECT_TRUE(nested["stats"]["hp"].is_number_integer());
    EXPECT_TRUE(nested.contains("nothing") && nested["nothing"].is_null());
    EXPECT_EQ(extras_of(m, 0)["clip"], "walk");
}

TEST(AssetsExtras, NodeExtrasSurviveImportFromGltf) {
    const GltfBuilder b = extras_scene();
    auto m = load_gltf(b.write(test::scratch_dir(), "extras.gltf"));
    ASSERT_TRUE(m) << m.error().message;
    expect_file_extras(*m, b);
    // The triangle still imports as usual next to its extras.
    EXPECT_EQ(m->meshes.at(0).primitives.at(0).positions.size(), 3u);
}

TEST(AssetsExtras, NodeExtrasSurviveImportFromGlb) {
    const GltfBuilder b = extras_scene();
    auto m = load_gltf(write_glb(b, "extras.glb"));
    ASSERT_TRUE(m) << m.error().message;
    expect_file_extras(*m, b);
    EXPECT_EQ(m->meshes.at(0).primitives.at(0).positions.size(), 3u);
}

TEST(AssetsExtras, ExtrasNeverFailALoadAndNeverWarn) {
    // Extras are the application's business: odd values are kept, not judged.
    GltfBuilder b = test::triangle_scene();
    b.doc["nodes"][0]["extras"] = nullptr;
    b.node({{"extras", json::object()}});
    b.node({{"extras", {{"clip", 3}, {"phase", "late"}, {"radius", -1}}}});
    LoadReport report;
    auto m = load_gltf(b.write(test::scratch_dir(), "odd.gltf"), {}, &report);
    ASSERT_TRUE(m) << m.error().message;
    EXPECT_TRUE(report.warnings.empty()) << report.warnings.front();
    EXPECT_TRUE(extras_of(*m, 0).is_null());
    EXPECT_EQ(extras_of(*m, 1), json::object());
    EXPECT_EQ(extras_of(*m, 2)["phase"], "late");
}

TEST(AssetsExtras, LightNodeKeepsItsExtrasBesideTheRadius) {
    GltfBuilder b = test::triangle_scene();
    b.doc["extensionsUsed"] = {"KHR_lights_punctual"};
    b.doc["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}}};
    b.node({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}},
            {"extras", {{"radius", 0.5}, {"flicker", true}}}});
    auto m = load_gltf(b.write(test::scratch_dir(), "light.gltf"));
    ASSERT_TRUE(m) << m.error().message;
    ASSERT_EQ(m->lights.size(), 1u);
    EXPECT_FLOAT_EQ(m->lights[0].radius, 0.5f);
    EXPECT_EQ(extras_of(*m, 1)["flicker"], true);
}

TEST(AssetsExtras, NotJsonFromCodeIsAParseErrorNamingFileAndNode) {
    Model m;
    m.source = "made_in_code.gltf";
    m.nodes.resize(2);
    m.nodes[1].name = "hero";
    m.nodes[1].extras = "{\"clip\": ";
    auto e = node_extras(m, 1);
    ASSERT_FALSE(e.has_value());
    EXPECT_EQ(e.error().code, Errc::ParseError);
    EXPECT_NE(e.error().message.find("made_in_code.gltf: node 1 'hero'"), std::string::npos)
        << e.error().message;
    EXPECT_THROW((void)node_extras(m, 2), ContractViolation);
    EXPECT_THROW((void)node_extras(m, -1), ContractViolation);

    // save_gltf refuses to write it rather than dropping it.
    m.roots = {0, 1};
    auto s = save_gltf(m, test::scratch_dir() / "bad_extras.glb");
    ASSERT_FALSE(s.has_value());
    EXPECT_NE(s.error().message.find("node 1 'hero'"), std::string::npos) << s.error().message;
}

TEST(AssetsExtras, SaveWritesNodeExtrasBack) {
    const GltfBuilder b = extras_scene();
    const auto dir = test::scratch_dir();
    auto m = load_gltf(b.write(dir, "to_save.gltf"));
    ASSERT_TRUE(m) << m.error().message;
    for (const char* name : {"saved.glb", "saved.gltf"}) {
        const auto path = dir / name;
        ASSERT_TRUE(save_gltf(*m, path).has_value()) << name;
        auto back = load_gltf(path);
        ASSERT_TRUE(back) << back.error().message;
        ASSERT_EQ(back->nodes.size(), m->nodes.size());
        for (int i : {0, 3, 4, 5})
            EXPECT_EQ(extras_of(*back, i), extras_of(*m, i)) << name << " node " << i;
        EXPECT_TRUE(back->nodes[1].extras.empty()) << name;
        // tinygltf's writer leaves nulls out, writes an empty object as null, and has 32-bit
        // integers (larger ones go out as doubles, exact to 2^53): the rest is kept.
        json want = extras_of(*m, 2);
        want.erase("nothing");
        want["empty"] = nullptr;
        json got = extras_of(*back, 2);
        EXPECT_EQ(got["tags"], want["tags"]) << name;
        EXPECT_EQ(got["stats"]["hp"], 120) << name;
        EXPECT_EQ(got["stats"]["big"].get<double>(), 5e9) << name;
        EXPECT_EQ(got["stats"]["alive"], true) << name;
        EXPECT_FALSE(got.contains("nothing")) << name;
    }
}

} // namespace
