// Animation hints from glTF node extras: what parse_clip_hints keeps, what it warns about, and
// the .glb container (the JSON chunk is read; the binary chunk is never looked at).
#include <penumbra/core/file.hpp>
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
    {"name": "h", "extras": {"clip": "run", "phase": -0.25}}
  ]
})";

TEST(NodeExtras, KeepsClipHintsAndWarnsAboutBadOnes) {
    std::vector<std::string> warnings;
    auto hints = parse_clip_hints(kDoc, "doc.gltf", &warnings);
    ASSERT_TRUE(hints.has_value()) << hints.error().message;
    ASSERT_EQ(hints->size(), 5u);
    const auto& h = *hints;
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
    ASSERT_EQ(warnings.size(), 2u); // node 4's clip, node 5's phase
    EXPECT_NE(warnings[0].find("doc.gltf: node 4"), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[1].find("doc.gltf: node 5"), std::string::npos) << warnings[1];
}

TEST(NodeExtras, NotJsonIsAParseErrorNamingTheFile) {
    auto hints = parse_clip_hints("{\"nodes\": [", "broken.gltf");
    ASSERT_FALSE(hints.has_value());
    EXPECT_EQ(hints.error().code, Errc::ParseError);
    EXPECT_NE(hints.error().message.find("broken.gltf"), std::string::npos);
    EXPECT_FALSE(parse_clip_hints("[1, 2]", "array.gltf").has_value());
    auto none = parse_clip_hints(R"({"asset": {"version": "2.0"}})", "empty.gltf");
    ASSERT_TRUE(none.has_value());
    EXPECT_TRUE(none->empty());
}

void put32(std::string& s, uint32_t v) {
    char b[4];
    std::memcpy(b, &v, 4);
    s.append(b, 4);
}

TEST(NodeExtras, ReadsTheJsonChunkOfAGlb) {
    std::string json = kDoc;
    while (json.size() % 4)
        json += ' ';
    const std::string bin(8, '\0');
    std::string glb = "glTF";
    put32(glb, 2);
    put32(glb, uint32_t(12 + 8 + json.size() + 8 + bin.size()));
    put32(glb, uint32_t(json.size()));
    put32(glb, 0x4E4F534Au); // JSON
    glb += json;
    put32(glb, uint32_t(bin.size()));
    put32(glb, 0x004E4942u); // BIN
    glb += bin;
    const auto dir = test::scratch_dir();
    ASSERT_TRUE(file::write_atomic(dir / "doc.glb", glb).has_value());
    auto hints = read_clip_hints(dir / "doc.glb");
    ASSERT_TRUE(hints.has_value()) << hints.error().message;
    EXPECT_EQ(hints->size(), 5u);

    // A JSON chunk that claims to run past the file.
    std::string cut = glb.substr(0, 12 + 8 + 10);
    ASSERT_TRUE(file::write_atomic(dir / "cut.glb", cut).has_value());
    auto bad = read_clip_hints(dir / "cut.glb");
    ASSERT_FALSE(bad.has_value());
    EXPECT_NE(bad.error().message.find("cut.glb"), std::string::npos);
    EXPECT_FALSE(read_clip_hints(dir / "missing.gltf").has_value());
}

} // namespace
