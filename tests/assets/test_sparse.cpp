// Sparse accessors (glTF 3.6.2.3), which tinygltf 2.7 parses but does not apply: substituted
// values must reach positions, normals, morph deltas and animation outputs alike.
#include "gltf_builder.hpp"

#include "penumbra/assets/gltf.hpp"

#include "testing/paths.hpp"

#include <gtest/gtest.h>

using namespace penumbra;
using namespace penumbra::assets;
using test::GltfBuilder;

namespace {

// Adds a sparse block to accessor `acc`: indices (u16 or u8) and values (floats).
template <class I>
void make_sparse(GltfBuilder& b, int acc, const std::vector<I>& indices,
                 const std::vector<float>& values) {
    int iv = b.view(indices);
    int vv = b.view(values);
    b.doc["accessors"][acc]["sparse"] = {
        {"count", indices.size()},
        {"indices",
         {{"bufferView", iv}, {"componentType", sizeof(I) == 1 ? test::kU8 : test::kU16}}},
        {"values", {{"bufferView", vv}}}};
}

// A quad (4 vertices, 2 triangles) whose POSITION accessor is `pos`.
GltfBuilder quad(std::vector<float> positions) {
    GltfBuilder b;
    int pos = b.floats(positions, "VEC3");
    int idx = b.u16s({0, 1, 2, 0, 2, 3}, "SCALAR");
    b.mesh({{"POSITION", pos}}, idx);
    b.node({{"mesh", 0}});
    b.scene({0});
    return b;
}

TEST(AssetsSparse, PositionsGetSubstitutedValues) {
    GltfBuilder b = quad({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
    make_sparse<uint16_t>(b, 0, {1, 3}, {5, 6, 7, -1, -2, -3});
    auto m = load_gltf(b.write(test::scratch_dir(), "sparse.gltf"));
    ASSERT_TRUE(m) << m.error().message;
    const auto& p = m->meshes[0].primitives[0].positions;
    ASSERT_EQ(p.size(), 4u);
    EXPECT_EQ(p[0], glm::vec3(0, 0, 0));
    EXPECT_EQ(p[1], glm::vec3(5, 6, 7));
    EXPECT_EQ(p[2], glm::vec3(1, 1, 0));
    EXPECT_EQ(p[3], glm::vec3(-1, -2, -3));
}

TEST(AssetsSparse, NormalsAndMorphDeltasWithoutBufferViewStartAtZero) {
    GltfBuilder b = quad({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
    // NORMAL: all +z from a buffer view, vertex 2 replaced by +x.
    int nrm = b.floats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
    make_sparse<uint8_t>(b, nrm, {2}, {1, 0, 0});
    // Morph target POSITION with no buffer view: zeros, then vertex 3 moved by (0, 0, 5).
    int delta = b.accessor(-1, test::kFloat, "VEC3", 4);
    make_sparse<uint8_t>(b, delta, {3}, {0, 0, 5});
    auto& prim = b.doc["meshes"][0]["primitives"][0];
    prim["attributes"]["NORMAL"] = nrm;
    prim["targets"] = nlohmann::json::array({{{"POSITION", delta}}});
    b.doc["meshes"][0]["weights"] = {0.25};

    auto m = load_gltf(b.write(test::scratch_dir(), "sparse.gltf"));
    ASSERT_TRUE(m) << m.error().message;
    const Primitive& p = m->meshes[0].primitives[0];
    EXPECT_EQ(p.normals[0], glm::vec3(0, 0, 1));
    EXPECT_EQ(p.normals[2], glm::vec3(1, 0, 0));
    ASSERT_EQ(p.morph_targets.size(), 1u);
    const auto& d = p.morph_targets[0].position_deltas;
    ASSERT_EQ(d.size(), 4u);
    EXPECT_EQ(d[0], glm::vec3(0));
    EXPECT_EQ(d[2], glm::vec3(0));
    EXPECT_EQ(d[3], glm::vec3(0, 0, 5));
    EXPECT_EQ(m->nodes[0].morph_weights, std::vector<float>{0.25f});
}

TEST(AssetsSparse, AnimationOutputsAndInputs) {
    GltfBuilder b = quad({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
    int times = b.floats({0, 1, 2}, "SCALAR");
    make_sparse<uint8_t>(b, times, {2}, {3}); // last key moves from t=2 to t=3
    int values = b.floats({0, 0, 0, 1, 1, 1, 2, 2, 2}, "VEC3");
    make_sparse<uint16_t>(b, values, {0, 1}, {9, 8, 7, 6, 5, 4});
    b.doc["animations"] = nlohmann::json::array(
        {{{"samplers", {{{"input", times}, {"output", values}}}},
          {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}}}});
    auto m = load_gltf(b.write(test::scratch_dir(), "sparse.gltf"));
    ASSERT_TRUE(m) << m.error().message;
    const AnimationSampler& s = m->animations.at(0).samplers.at(0);
    EXPECT_EQ(s.times, (std::vector<float>{0, 1, 3}));
    EXPECT_EQ(s.values, (std::vector<float>{9, 8, 7, 6, 5, 4, 2, 2, 2}));
    EXPECT_EQ(m->animations[0].duration, 3.0f);
}

TEST(AssetsSparse, IndexPastTheCountIsOutOfBounds) {
    GltfBuilder b = quad({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
    make_sparse<uint16_t>(b, 0, {4}, {1, 2, 3}); // the accessor has 4 elements: 0..3
    auto path = b.write(test::scratch_dir(), "bad_sparse.gltf");
    auto m = load_gltf(path);
    ASSERT_FALSE(m);
    EXPECT_EQ(m.error().code, Errc::OutOfBounds);
    EXPECT_NE(m.error().message.find(path.string()), std::string::npos);
    EXPECT_NE(m.error().message.find("sparse index 4"), std::string::npos) << m.error().message;
}

TEST(AssetsSparse, ValuesPastTheirBufferViewAreOutOfBounds) {
    GltfBuilder b = quad({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
    make_sparse<uint16_t>(b, 0, {1, 2}, {1, 2, 3}); // two indices but one value
    auto m = load_gltf(b.write(test::scratch_dir(), "bad_sparse.gltf"));
    ASSERT_FALSE(m);
    EXPECT_EQ(m.error().code, Errc::OutOfBounds);
    EXPECT_NE(m.error().message.find("sparse values"), std::string::npos) << m.error().message;
}

TEST(AssetsSparse, CountLargerThanTheAccessorIsInvalid) {
    GltfBuilder b = quad({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
    make_sparse<uint16_t>(b, 0, {0, 1, 2, 3, 3}, std::vector<float>(15, 1.0f));
    auto m = load_gltf(b.write(test::scratch_dir(), "bad_sparse.gltf"));
    ASSERT_FALSE(m);
    EXPECT_EQ(m.error().code, Errc::InvalidData);
}

} // namespace
