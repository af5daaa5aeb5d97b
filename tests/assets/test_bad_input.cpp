// Broken files: each is a data error naming the file (or a warning plus the repair a viewer
// would make), never a crash or an out-of-bounds read. Each broken file is written by its test.
#include "gltf_builder.hpp"

#include "penumbra/assets/gltf.hpp"
#include "penumbra/core/file.hpp"
#include "penumbra/core/log.hpp"

#include "testing/paths.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace penumbra;
using namespace penumbra::assets;
using test::GltfBuilder;

namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN();

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

bool any_warning(const LoadReport& r, const std::string& part) {
    for (const std::string& w : r.warnings)
        if (contains(w, part)) return true;
    return false;
}

std::string all(const LoadReport& r) {
    std::string s;
    for (const std::string& w : r.warnings)
        s += w + "\n";
    return s;
}

// Loads `path` and expects an error with `code` whose message names the file and has `part`.
void expect_error(const std::filesystem::path& path, Errc code, const std::string& part) {
    auto m = load_gltf(path);
    ASSERT_FALSE(m) << "loaded although broken: " << path;
    EXPECT_EQ(m.error().code, code) << errc_name(m.error().code) << ": " << m.error().message;
    EXPECT_TRUE(contains(m.error().message, path.string())) << m.error().message;
    EXPECT_TRUE(contains(m.error().message, part))
        << "'" << part << "' not in " << m.error().message;
}

std::vector<uint8_t> shared_bytes(const std::string& rel) {
    auto bytes = file::read_binary(test::shared_gltf(rel));
    EXPECT_TRUE(bytes);
    return bytes ? *bytes : std::vector<uint8_t>{};
}

std::filesystem::path write_bytes(const std::filesystem::path& path,
                                  const std::vector<uint8_t>& bytes, size_t n) {
    EXPECT_TRUE(file::write_text(path, std::string(bytes.begin(), bytes.begin() + long(n))));
    return path;
}

// A triangle skinned by a one-joint skin; joints / weights given per vertex.
GltfBuilder skinned_triangle(const std::vector<uint8_t>& joints,
                             const std::vector<float>& weights) {
    GltfBuilder b = test::triangle_scene();
    int j = b.u8s(joints, "VEC4");
    int w = b.floats(weights, "VEC4");
    auto& attrs = b.doc["meshes"][0]["primitives"][0]["attributes"];
    attrs["JOINTS_0"] = j;
    attrs["WEIGHTS_0"] = w;
    b.doc["nodes"][0]["skin"] = 0;
    b.node(nlohmann::json::object()); // node 1: the joint
    b.doc["skins"] = nlohmann::json::array({{{"joints", {1}}}});
    b.scene({0, 1});
    return b;
}

// A translation animation of node 0 with the given key times and values.
GltfBuilder animated_triangle(const std::vector<float>& times, const std::vector<float>& values,
                              int node = 0) {
    GltfBuilder b = test::triangle_scene();
    int in = b.floats(times, "SCALAR");
    int out = b.floats(values, "VEC3");
    b.doc["animations"] = nlohmann::json::array(
        {{{"name", "Wobble"},
          {"samplers", {{{"input", in}, {"output", out}}}},
          {"channels",
           {{{"sampler", 0}, {"target", {{"node", node}, {"path", "translation"}}}}}}}});
    return b;
}

TEST(AssetsBadInput, TruncatedGlbIsAParseError) {
    PENUMBRA_REQUIRE_SHARED();
    auto bytes = shared_bytes("Box/Box.glb");
    auto path = write_bytes(test::scratch_dir() / "Box_truncated.glb", bytes, bytes.size() / 2);
    expect_error(path, Errc::ParseError, "truncated");
}

TEST(AssetsBadInput, EveryTruncationOfAGlbIsAnError) {
    PENUMBRA_REQUIRE_SHARED();
    auto bytes = shared_bytes("Box/Box.glb");
    auto path = test::scratch_dir() / "cut.glb";
    for (size_t n = 0; n < bytes.size(); n += 3) {
        write_bytes(path, bytes, n);
        auto m = load_gltf(path);
        ASSERT_FALSE(m) << "a " << n << "-byte prefix loaded";
        EXPECT_TRUE(contains(m.error().message, path.string()));
    }
}

// Deterministic byte corruption of a real .glb: any outcome but a crash (or an ASan report) is
// fine, and a file that still loads must still keep the Model's promises.
TEST(AssetsBadInput, CorruptedGlbBytesNeverCrash) {
    PENUMBRA_REQUIRE_SHARED();
    const auto original = shared_bytes("BoxAnimated/BoxAnimated.glb");
    auto path = test::scratch_dir() / "corrupt.glb";
    uint32_t state = 12345;
    auto next = [&] { return state = state * 1664525u + 1013904223u; };
    int loaded = 0;
    for (int trial = 0; trial < 300; ++trial) {
        auto bytes = original;
        int flips = 1 + int(next() % 4);
        for (int f = 0; f < flips; ++f) {
            // Mostly the JSON chunk (offsets, counts), sometimes anywhere.
            size_t limit = (next() % 4) ? std::min<size_t>(bytes.size(), 1800) : bytes.size();
            bytes[next() % limit] = uint8_t(next() >> 24);
        }
        write_bytes(path, bytes, bytes.size());
        auto m = load_gltf(path);
        if (!m) continue;
        ++loaded;
        for (const Mesh& mesh : m->meshes)
            for (const Primitive& p : mesh.primitives)
                for (uint32_t i : p.indices)
                    ASSERT_LT(i, p.vertex_count());
    }
    EXPECT_LT(loaded, 300); // the corruption did break something
}

TEST(AssetsBadInput, MalformedJsonIsAParseError) {
    auto path = test::scratch_dir() / "broken.gltf";
    ASSERT_TRUE(file::write_text(path, R"({"asset": {"version": "2.0"}, "nodes": [ {"mesh": 0 )"));
    expect_error(path, Errc::ParseError, "");
}

TEST(AssetsBadInput, MissingFileIsFileNotFound) {
    auto path = test::scratch_dir() / "nowhere.gltf";
    expect_error(path, Errc::FileNotFound, "not found");
}

TEST(AssetsBadInput, MissingBufferFileIsFileNotFound) {
    GltfBuilder b = test::triangle_scene();
    auto dir = test::scratch_dir();
    auto path = b.write(dir, "external.gltf", true, "geometry.bin");
    std::filesystem::remove(dir / "geometry.bin");
    expect_error(path, Errc::FileNotFound, "geometry.bin");
}

TEST(AssetsBadInput, AccessorPastItsBufferViewIsOutOfBounds) {
    GltfBuilder b = test::triangle_scene();
    b.doc["accessors"][0]["count"] = 4; // the view holds 3 VEC3 floats
    auto& attrs = b.doc["meshes"][0]["primitives"][0]["attributes"];
    ASSERT_EQ(attrs["POSITION"], 0);
    auto path = b.write(test::scratch_dir(), "oob.gltf");
    expect_error(path, Errc::OutOfBounds, "accessor 0 (mesh 0 primitive 0 POSITION)");
}

TEST(AssetsBadInput, AccessorOffsetPastItsBufferViewIsOutOfBounds) {
    GltfBuilder b = test::triangle_scene();
    b.doc["accessors"][0]["byteOffset"] = 4;
    expect_error(b.write(test::scratch_dir(), "oob.gltf"), Errc::OutOfBounds, "accessor 0");
}

TEST(AssetsBadInput, BufferViewPastItsBufferIsOutOfBounds) {
    GltfBuilder b = test::triangle_scene();
    b.doc["bufferViews"][0]["byteOffset"] = 1000;
    expect_error(b.write(test::scratch_dir(), "oob.gltf"), Errc::OutOfBounds, "buffer view 0");
}

TEST(AssetsBadInput, HugeAccessorCountIsOutOfBoundsNotAnAllocation) {
    GltfBuilder b = test::triangle_scene();
    b.doc["accessors"][0]["count"] = uint64_t(1) << 61;
    expect_error(b.write(test::scratch_dir(), "oob.gltf"), Errc::OutOfBounds, "accessor 0");
}

TEST(AssetsBadInput, IndexPastTheVertexCountIsOutOfBounds) {
    GltfBuilder b;
    int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    int idx = b.u16s({0, 1, 3}, "SCALAR");
    b.mesh({{"POSITION", pos}}, idx);
    b.node({{"mesh", 0}});
    b.scene({0});
    expect_error(b.write(test::scratch_dir(), "index.gltf"), Errc::OutOfBounds,
                 "index 3 at position 2 is not below the vertex count 3");
}

TEST(AssetsBadInput, DisallowedComponentTypeIsInvalidData) {
    GltfBuilder b;
    int pos = b.u16s({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3"); // POSITION must be FLOAT
    b.mesh({{"POSITION", pos}});
    b.node({{"mesh", 0}});
    b.scene({0});
    expect_error(b.write(test::scratch_dir(), "type.gltf"), Errc::InvalidData,
                 "component type UNSIGNED_SHORT");
}

TEST(AssetsBadInput, AttributeCountMismatchIsInvalidData) {
    GltfBuilder b = test::triangle_scene();
    int nrm = b.floats({0, 0, 1, 0, 0, 1}, "VEC3"); // 2 normals for 3 vertices
    b.doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = nrm;
    expect_error(b.write(test::scratch_dir(), "count.gltf"), Errc::InvalidData,
                 "has 2 elements, expected 3");
}

TEST(AssetsBadInput, NaNPositionIsInvalidDataNamingTheAccessor) {
    GltfBuilder b;
    int pos = b.floats({0, 0, 0, kNaN, 0, 0, 0, 1, 0}, "VEC3");
    b.mesh({{"POSITION", pos}});
    b.node({{"mesh", 0}});
    b.scene({0});
    expect_error(b.write(test::scratch_dir(), "nan.gltf"), Errc::InvalidData,
                 "accessor 0 (mesh 0 primitive 0 POSITION) has a non-finite value");
}

TEST(AssetsBadInput, JointPastTheSkinIsRepairedWithAWarning) {
    // Vertex 1 names joint 3 of a one-joint skin, with half its weight.
    GltfBuilder b = skinned_triangle({0, 0, 0, 0, 0, 3, 0, 0, 0, 0, 0, 0},
                                     {1, 0, 0, 0, 0.5f, 0.5f, 0, 0, 1, 0, 0, 0});
    LoadReport report;
    auto path = b.write(test::scratch_dir(), "joint.gltf");
    auto m = load_gltf(path, {}, &report);
    ASSERT_TRUE(m) << m.error().message;
    EXPECT_TRUE(any_warning(report, "joint indices >= 1 (largest 3)")) << all(report);
    EXPECT_TRUE(contains(report.warnings.at(0), path.string()));
    const Primitive& p = m->meshes[0].primitives[0];
    EXPECT_EQ(p.joints[0][1], glm::u16vec4(0, 0, 0, 0));
    EXPECT_EQ(p.weights[0][1], glm::vec4(1, 0, 0, 0)); // the remaining half, renormalised
    EXPECT_EQ(m->nodes[0].skin, 0);
}

TEST(AssetsBadInput, WeightsNotSummingToOneAreRenormalisedWithAWarning) {
    GltfBuilder b =
        skinned_triangle(std::vector<uint8_t>(12, 0), {0.5f, 0.25f, 0, 0, 1, 0, 0, 0, 2, 2, 0, 0});
    b.doc["skins"][0]["joints"] = {1, 1};
    LoadReport report;
    auto m = load_gltf(b.write(test::scratch_dir(), "weights.gltf"), {}, &report);
    ASSERT_TRUE(m) << m.error().message;
    EXPECT_TRUE(any_warning(report, "2 vertices have skin weights that do not sum to 1"))
        << all(report);
    const auto& w = m->meshes[0].primitives[0].weights[0];
    EXPECT_NEAR(w[0].x, 2.0f / 3.0f, 1e-6f);
    EXPECT_NEAR(w[0].y, 1.0f / 3.0f, 1e-6f);
    EXPECT_EQ(w[1], glm::vec4(1, 0, 0, 0));
    EXPECT_EQ(w[2], glm::vec4(0.5f, 0.5f, 0, 0));
}

TEST(AssetsBadInput, AllZeroWeightsBindToJointZero) {
    GltfBuilder b = skinned_triangle({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
                                     {1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0});
    LoadReport report;
    auto m = load_gltf(b.write(test::scratch_dir(), "zero.gltf"), {}, &report);
    ASSERT_TRUE(m) << m.error().message;
    EXPECT_TRUE(any_warning(report, "1 vertices have all-zero skin weights")) << all(report);
    EXPECT_EQ(m->meshes[0].primitives[0].weights[0][1], glm::vec4(1, 0, 0, 0));
    EXPECT_EQ(m->meshes[0].primitives[0].joints[0][1], glm::u16vec4(0));
}

TEST(AssetsBadInput, SkinOnAMeshWithoutJointsIsDrawnUnskinned) {
    GltfBuilder b = test::triangle_scene();
    b.doc["nodes"][0]["skin"] = 0;
    b.node(nlohmann::json::object());
    b.doc["skins"] = nlohmann::json::array({{{"joints", {1}}}});
    LoadReport report;
    auto m = load_gltf(b.write(test::scratch_dir(), "unskinned.gltf"), {}, &report);
    ASSERT_TRUE(m) << m.error().message;
    EXPECT_TRUE(any_warning(report, "drawn unskinned")) << all(report);
    EXPECT_EQ(m->nodes[0].skin, -1);
    EXPECT_EQ(m->skins.size(), 1u);
}

TEST(AssetsBadInput, NaNKeyframeIsInvalidDataNamingTheAnimation) {
    GltfBuilder b = animated_triangle({0, 1}, {0, 0, 0, 1, kNaN, 1});
    expect_error(b.write(test::scratch_dir(), "nan_key.gltf"), Errc::InvalidData,
                 "animation 0 'Wobble' sampler 0 output) has a non-finite value");
}

TEST(AssetsBadInput, NaNKeyTimeIsInvalidData) {
    GltfBuilder b = animated_triangle({0, kNaN}, {0, 0, 0, 1, 1, 1});
    expect_error(b.write(test::scratch_dir(), "nan_time.gltf"), Errc::InvalidData,
                 "sampler 0 input");
}

TEST(AssetsBadInput, UnsortedKeyTimesAreSortedWithAWarning) {
    GltfBuilder b = animated_triangle({0, 2, 1, 1}, {0, 0, 0, 2, 2, 2, 1, 1, 1, 5, 5, 5});
    LoadReport report;
    auto m = load_gltf(b.write(test::scratch_dir(), "unsorted.gltf"), {}, &report);
    ASSERT_TRUE(m) << m.error().message;
    EXPECT_TRUE(any_warning(report, "not strictly increasing; sorted, 1 repeated times dropped"))
        << all(report);
    const AnimationSampler& s = m->animations[0].samplers[0];
    EXPECT_EQ(s.times, (std::vector<float>{0, 1, 2}));
    // Of the two keys at t = 1, the later one (5,5,5) is kept.
    EXPECT_EQ(s.values, (std::vector<float>{0, 0, 0, 5, 5, 5, 2, 2, 2}));
}

TEST(AssetsBadInput, ChannelTargetingAMissingNodeIsInvalidData) {
    GltfBuilder b = animated_triangle({0, 1}, {0, 0, 0, 1, 1, 1}, 7);
    expect_error(b.write(test::scratch_dir(), "target.gltf"), Errc::InvalidData,
                 "channel 0 targets node 7, which does not exist");
}

TEST(AssetsBadInput, OutputCountNotMatchingKeysIsInvalidData) {
    GltfBuilder b = animated_triangle({0, 1, 2}, {0, 0, 0, 1, 1, 1});
    expect_error(b.write(test::scratch_dir(), "keys.gltf"), Errc::InvalidData,
                 "3 keyframe times but 6 output values");
}

TEST(AssetsBadInput, NodeCycleIsInvalidDataNamingANode) {
    GltfBuilder b = test::triangle_scene();
    b.doc["nodes"][0]["name"] = "Hips";
    b.doc["nodes"][0]["children"] = {1};
    b.node({{"name", "Spine"}, {"children", {2}}});
    b.node({{"name", "Neck"}, {"children", {1}}}); // 1 -> 2 -> 1
    auto path = b.write(test::scratch_dir(), "cycle.gltf");
    auto m = load_gltf(path);
    ASSERT_FALSE(m);
    // Node 1 is both child of 0 and of 2: the two-parents check fires first.
    EXPECT_EQ(m.error().code, Errc::InvalidData);
    EXPECT_TRUE(contains(m.error().message, "node 1 'Spine' has two parents")) << m.error().message;

    // A pure cycle (no node with two parents) is found by the cycle check.
    GltfBuilder c = test::triangle_scene();
    c.node({{"name", "A"}, {"children", {2}}});
    c.node({{"name", "B"}, {"children", {1}}});
    expect_error(c.write(test::scratch_dir(), "cycle2.gltf"), Errc::InvalidData,
                 "the node hierarchy has a cycle through node");
}

TEST(AssetsBadInput, NodeThatIsItsOwnChildIsACycle) {
    GltfBuilder b = test::triangle_scene();
    b.doc["nodes"][0]["children"] = {0};
    expect_error(b.write(test::scratch_dir(), "self.gltf"), Errc::InvalidData,
                 "cycle through node 0");
}

TEST(AssetsBadInput, ChildIndexOutOfRangeIsInvalidData) {
    GltfBuilder b = test::triangle_scene();
    b.doc["nodes"][0]["children"] = {5};
    expect_error(b.write(test::scratch_dir(), "child.gltf"), Errc::InvalidData,
                 "node 0 has child 5, which does not exist");
}

TEST(AssetsBadInput, UndecodableImageIsReplacedWithAWarning) {
    GltfBuilder b = test::triangle_scene();
    b.doc["images"] = nlohmann::json::array(
        {{{"uri", "data:image/png;base64," + test::base64({1, 2, 3, 4, 5, 6, 7, 8})}}});
    b.doc["textures"] = nlohmann::json::array({{{"source", 0}}});
    LoadReport report;
    auto m = load_gltf(b.write(test::scratch_dir(), "image.gltf"), {}, &report);
    ASSERT_TRUE(m) << m.error().message;
    EXPECT_TRUE(any_warning(report, "image 0 cannot be decoded")) << all(report);
    ASSERT_EQ(m->images.size(), 1u);
    EXPECT_EQ(m->images[0].width, 1);
    EXPECT_EQ(m->images[0].rgba8, (std::vector<uint8_t>{255, 255, 255, 255}));
}

TEST(AssetsBadInput, MissingImageFileIsReplacedWithAWarning) {
    GltfBuilder b = test::triangle_scene();
    b.doc["images"] = nlohmann::json::array({{{"uri", "missing.png"}}});
    LoadReport report;
    auto m = load_gltf(b.write(test::scratch_dir(), "image.gltf"), {}, &report);
    ASSERT_TRUE(m) << m.error().message;
    EXPECT_TRUE(any_warning(report, "could not be read")) << all(report);
    EXPECT_EQ(m->images.at(0).width, 1);
}

TEST(AssetsBadInput, ImageBufferViewPastItsBufferIsOutOfBounds) {
    GltfBuilder b = test::triangle_scene();
    std::vector<uint8_t> junk(16, 7);
    int v = b.view(junk);
    b.doc["bufferViews"][v]["byteLength"] = 4096;
    b.doc["images"] = nlohmann::json::array({{{"bufferView", v}, {"mimeType", "image/png"}}});
    expect_error(b.write(test::scratch_dir(), "image.gltf"), Errc::OutOfBounds,
                 "image 0 uses buffer view");
}

TEST(AssetsBadInput, MeshReferenceOutOfRangeIsInvalidData) {
    GltfBuilder b = test::triangle_scene();
    b.doc["nodes"][0]["mesh"] = 3;
    expect_error(b.write(test::scratch_dir(), "ref.gltf"), Errc::InvalidData,
                 "node 0 refers to mesh 3");
}

TEST(AssetsBadInput, WarningsAreLoggedOnTheAssetsChannel) {
    GltfBuilder b =
        skinned_triangle(std::vector<uint8_t>(12, 0), {0.5f, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0});
    auto path = b.write(test::scratch_dir(), "log.gltf");
    penumbra::log::Level saved = penumbra::log::level();
    penumbra::log::set_level(penumbra::log::Level::Warn);
    penumbra::log::Capture capture;
    LoadReport report;
    auto m = load_gltf(path, {}, &report);
    penumbra::log::set_level(saved);
    ASSERT_TRUE(m);
    ASSERT_FALSE(report.warnings.empty());
    bool logged = false;
    for (const penumbra::log::Record& r : capture.records())
        if (r.channel == "assets" && r.level == penumbra::log::Level::Warn &&
            r.message == report.warnings[0])
            logged = true;
    EXPECT_TRUE(logged);
}

} // namespace

namespace {

TEST(AssetsBadInput, RequiredUnsupportedExtensionIsUnsupported) {
    GltfBuilder b = test::triangle_scene();
    b.doc["extensionsUsed"] = {"KHR_draco_mesh_compression", "KHR_materials_unlit"};
    b.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    expect_error(b.write(test::scratch_dir(), "draco.gltf"), Errc::Unsupported,
                 "requires extension KHR_draco_mesh_compression");

    b.doc.erase("extensionsRequired");
    LoadReport report;
    auto m = load_gltf(b.write(test::scratch_dir(), "unlit.gltf"), {}, &report);
    ASSERT_TRUE(m) << m.error().message;
    EXPECT_TRUE(any_warning(report, "not supported (ignored): KHR_draco_mesh_compression, "
                                    "KHR_materials_unlit"))
        << all(report);
}

} // namespace
