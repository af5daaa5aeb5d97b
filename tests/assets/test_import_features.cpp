// Import features beyond the sample files: strips and fans, skipped points, integer attribute
// decoding, eight influences, lights with radii, cameras, matrices, scenes, texture colour
// spaces, .glb details. Each file is written by its test.
#include "gltf_builder.hpp"

#include "penumbra/assets/gltf.hpp"
#include "penumbra/core/file.hpp"

#include "testing/paths.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>

using namespace penumbra;
using namespace penumbra::assets;
using test::GltfBuilder;

namespace {

bool any_warning(const LoadReport& r, const std::string& part) {
    for (const std::string& w : r.warnings)
        if (w.find(part) != std::string::npos) return true;
    return false;
}

Model load_ok(const GltfBuilder& b, LoadReport* report = nullptr, LoadOptions options = {}) {
    auto m = load_gltf(b.write(test::scratch_dir(), "scene.gltf"), options, report);
    EXPECT_TRUE(m) << m.error().message;
    return m ? std::move(m).value() : Model{};
}

GltfBuilder strip_scene(int mode) {
    GltfBuilder b;
    int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, "VEC3");
    b.mesh({{"POSITION", pos}}, -1, mode);
    b.node({{"mesh", 0}});
    b.scene({0});
    return b;
}

TEST(AssetsImport, TriangleStripIsConvertedKeepingTheWinding) {
    Model m = load_ok(strip_scene(5));
    const Primitive& p = m.meshes.at(0).primitives.at(0);
    EXPECT_EQ(p.indices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2}));
    for (auto n : p.normals)
        EXPECT_NEAR(n.z, 1.0f, 1e-6f); // both triangles face +z
}

TEST(AssetsImport, TriangleFanIsConverted) {
    Model m = load_ok(strip_scene(6));
    EXPECT_EQ(m.meshes.at(0).primitives.at(0).indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
}

TEST(AssetsImport, NonIndexedTrianglesGetSequentialIndices) {
    LoadReport report; // 4 vertices: one triangle, one vertex left over
    Model again = load_ok(strip_scene(-1), &report);
    EXPECT_EQ(again.meshes.at(0).primitives.at(0).indices, (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_TRUE(any_warning(report, "not a multiple of 3"));
}

TEST(AssetsImport, PointsAndLinesAreSkippedWithAWarning) {
    GltfBuilder b = test::triangle_scene();
    auto prim = b.doc["meshes"][0]["primitives"][0];
    prim["mode"] = 1; // LINES
    b.doc["meshes"][0]["primitives"].push_back(prim);
    prim["mode"] = 0; // POINTS
    b.doc["meshes"][0]["primitives"].push_back(prim);
    LoadReport report;
    Model m = load_ok(b, &report);
    EXPECT_EQ(m.meshes.at(0).primitives.size(), 1u);
    EXPECT_TRUE(any_warning(report, "primitive 1 is LINES"));
    EXPECT_TRUE(any_warning(report, "primitive 2 is POINTS"));
}

TEST(AssetsImport, NormalisedIntegerAttributesAreDecoded) {
    GltfBuilder b = test::triangle_scene();
    int uv = b.u16s({0, 0, 65535, 0, 0, 32768}, "VEC2", true);
    int joints = b.u16s({0, 1, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0}, "VEC4");
    int weights = b.u8s({255, 0, 0, 0, 128, 127, 0, 0, 51, 204, 0, 0}, "VEC4", true);
    int idx = b.u8s({0, 1, 2}, "SCALAR");
    auto& prim = b.doc["meshes"][0]["primitives"][0];
    prim["attributes"]["TEXCOORD_0"] = uv;
    prim["attributes"]["JOINTS_0"] = joints;
    prim["attributes"]["WEIGHTS_0"] = weights;
    prim["indices"] = idx;
    b.doc["nodes"][0]["skin"] = 0;
    b.node(nlohmann::json::object());
    b.node(nlohmann::json::object());
    b.doc["skins"] = nlohmann::json::array({{{"joints", {1, 2}}}});
    LoadReport report;
    Model m = load_ok(b, &report);
    const Primitive& p = m.meshes.at(0).primitives.at(0);
    EXPECT_EQ(p.uvs[1], glm::vec2(1, 0));
    EXPECT_NEAR(p.uvs[2].y, 32768.0f / 65535.0f, 1e-7f);
    EXPECT_EQ(p.joints[0][1], glm::u16vec4(1, 0, 0, 0));
    EXPECT_EQ(p.weights[0][0], glm::vec4(1, 0, 0, 0));
    EXPECT_NEAR(p.weights[0][1].x, 128.0f / 255.0f, 1e-6f);
    EXPECT_NEAR(p.weights[0][2].y, 0.8f, 1e-6f);
    EXPECT_EQ(p.indices, (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_TRUE(report.warnings.empty()) << report.warnings.front();
}

TEST(AssetsImport, WeightsWithoutTheNormalizedFlagAreReadAsNormalisedWithAWarning) {
    GltfBuilder b = test::triangle_scene();
    int joints = b.u8s(std::vector<uint8_t>(12, 0), "VEC4");
    int weights = b.u8s({255, 0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0}, "VEC4", false);
    auto& prim = b.doc["meshes"][0]["primitives"][0];
    prim["attributes"]["JOINTS_0"] = joints;
    prim["attributes"]["WEIGHTS_0"] = weights;
    LoadReport report;
    Model m = load_ok(b, &report);
    EXPECT_TRUE(any_warning(report, "should be normalized"));
    EXPECT_EQ(m.meshes.at(0).primitives.at(0).weights[0][0], glm::vec4(1, 0, 0, 0));
}

TEST(AssetsImport, EightInfluencesAreNormalisedTogether) {
    GltfBuilder b = test::triangle_scene();
    std::vector<float> w0 = {0.25f, 0.25f, 0, 0, 1, 0, 0, 0, 0.1f, 0.1f, 0.1f, 0.1f};
    std::vector<float> w1 = {0.25f, 0.25f, 0, 0, 0, 0, 0, 0, 0.1f, 0.1f, 0.1f, 0.1f};
    auto& attrs = b.doc["meshes"][0]["primitives"][0]["attributes"];
    attrs["JOINTS_0"] = b.u8s({0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3}, "VEC4");
    attrs["WEIGHTS_0"] = b.floats(w0, "VEC4");
    attrs["JOINTS_1"] = b.u8s({4, 5, 6, 7, 4, 5, 6, 7, 4, 5, 6, 7}, "VEC4");
    attrs["WEIGHTS_1"] = b.floats(w1, "VEC4");
    LoadReport report;
    Model m = load_ok(b, &report);
    const Primitive& p = m.meshes.at(0).primitives.at(0);
    ASSERT_EQ(p.influence_sets(), 2u);
    EXPECT_EQ(p.joints[1][0], glm::u16vec4(4, 5, 6, 7));
    EXPECT_EQ(p.weights[0][0], glm::vec4(0.25f, 0.25f, 0, 0)); // already sums to 1
    // Vertex 2 sums to 0.8 over both sets: each weight becomes 0.125, with a warning.
    EXPECT_NEAR(p.weights[0][2].x, 0.125f, 1e-6f);
    EXPECT_NEAR(p.weights[1][2].w, 0.125f, 1e-6f);
    EXPECT_TRUE(any_warning(report, "1 vertices have skin weights that do not sum to 1"));
}

TEST(AssetsImport, PointLightRadiusComesFromTheLightOrItsNode) {
    GltfBuilder b = test::triangle_scene();
    b.doc["extensionsUsed"] = {"KHR_lights_punctual"};
    b.doc["extensions"]["KHR_lights_punctual"]["lights"] = {
        {{"name", "Key"},
         {"type", "point"},
         {"color", {1.0, 0.5, 0.25}},
         {"intensity", 20.0},
         {"extras", {{"radius", 0.3}}}},
        {{"name", "Fill"}, {"type", "spot"}, {"spot", {{"outerConeAngle", 0.5}}}}};
    b.node({{"name", "KeyNode"}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    b.node({{"name", "FillA"},
            {"translation", {1, 2, 3}},
            {"extras", {{"radius", 0.5}}},
            {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
    b.node({{"name", "FillB"},
            {"extras", {{"radius", 0.75}}},
            {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
    b.scene({0, 1, 2, 3});
    LoadReport report;
    Model m = load_ok(b, &report);
    ASSERT_EQ(m.lights.size(), 3u); // FillB's different radius needs its own copy
    EXPECT_EQ(m.lights[0].name, "Key");
    EXPECT_EQ(m.lights[0].color, glm::vec3(1.0f, 0.5f, 0.25f));
    EXPECT_EQ(m.lights[0].intensity, 20.0f);
    EXPECT_NEAR(m.lights[0].radius, 0.3f, 1e-7f);
    EXPECT_EQ(m.nodes[1].light, 0);
    EXPECT_EQ(m.nodes[2].light, 1);
    EXPECT_EQ(m.lights[1].radius, 0.5f);
    EXPECT_EQ(m.nodes[3].light, 2);
    EXPECT_EQ(m.lights[2].radius, 0.75f);
    EXPECT_EQ(m.lights[2].name, "Fill");
    EXPECT_TRUE(any_warning(report, "light 1 'Fill' is a spot light; imported as a point light"));
    EXPECT_EQ(m.nodes[2].local.translation, glm::vec3(1, 2, 3));
}

TEST(AssetsImport, CamerasPerspectiveAndOrthographic) {
    GltfBuilder b = test::triangle_scene();
    b.doc["cameras"] = {
        {{"type", "perspective"},
         {"name", "Main"},
         {"perspective", {{"yfov", 0.9}, {"znear", 0.1}, {"aspectRatio", 2.0}}}},
        {{"type", "orthographic"},
         {"orthographic", {{"xmag", 2.0}, {"ymag", 3.0}, {"znear", 0.5}, {"zfar", 50.0}}}}};
    b.node({{"name", "MainCam"}, {"camera", 0}});
    b.node({{"camera", 1}});
    b.scene({0, 1, 2});
    Model m = load_ok(b);
    ASSERT_EQ(m.cameras.size(), 2u);
    EXPECT_TRUE(m.cameras[0].perspective);
    EXPECT_EQ(m.cameras[0].name, "Main");
    EXPECT_NEAR(m.cameras[0].yfov, 0.9f, 1e-7f);
    EXPECT_NEAR(m.cameras[0].znear, 0.1f, 1e-7f);
    EXPECT_EQ(m.cameras[0].zfar, 0.0f); // absent: infinite
    EXPECT_FALSE(m.cameras[1].perspective);
    EXPECT_EQ(m.cameras[1].xmag, 2.0f);
    EXPECT_EQ(m.cameras[1].ymag, 3.0f);
    EXPECT_EQ(m.cameras[1].zfar, 50.0f);
    EXPECT_EQ(m.nodes[1].camera, 0);
}

TEST(AssetsImport, MatrixNodesAreDecomposedAndShearIsWarned) {
    Transform t;
    t.translation = {1, -2, 3};
    t.rotation = glm::angleAxis(0.7f, glm::normalize(glm::vec3(1, 2, 3)));
    t.scale = {2, 0.5f, 1.5f};
    glm::mat4 mat = t.matrix();
    std::vector<double> m16, shear16;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            m16.push_back(mat[c][r]);
    shear16 = {1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; // x += 0.5 y
    GltfBuilder b = test::triangle_scene();
    b.doc["nodes"][0]["matrix"] = m16;
    b.node({{"matrix", shear16}});
    b.scene({0, 1});
    LoadReport report;
    Model m = load_ok(b, &report);
    const Transform& got = m.nodes[0].local;
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(got.translation[i], t.translation[i], 1e-5f);
        EXPECT_NEAR(got.scale[i], t.scale[i], 1e-5f);
    }
    EXPECT_NEAR(std::abs(glm::dot(got.rotation, t.rotation)), 1.0f, 1e-5f);
    EXPECT_TRUE(any_warning(report, "node 1 has a matrix with shear"));
}

TEST(AssetsImport, RotationIsNormalisedAndReadAsXyzw) {
    GltfBuilder b = test::triangle_scene();
    b.doc["nodes"][0]["rotation"] = {0.0, 0.0, 2.0, 0.0}; // 180 degrees about z, length 2
    LoadReport report;
    Model m = load_ok(b, &report);
    const glm::quat q = m.nodes[0].local.rotation;
    EXPECT_NEAR(q.z, 1.0f, 1e-7f);
    EXPECT_NEAR(q.w, 0.0f, 1e-7f);
    EXPECT_TRUE(any_warning(report, "rotation of length 2"));
}

TEST(AssetsImport, WithoutScenesTheRootsAreTheParentlessNodes) {
    GltfBuilder b = test::triangle_scene();
    b.doc.erase("scenes");
    b.doc.erase("scene");
    b.doc["nodes"][0]["children"] = {2};
    b.node(nlohmann::json::object());
    b.node(nlohmann::json::object());
    Model m = load_ok(b);
    EXPECT_EQ(m.roots, (std::vector<int>{0, 1}));
    EXPECT_EQ(m.nodes[2].parent, 0);
}

TEST(AssetsImport, WorldMatricesFollowTheHierarchy) {
    GltfBuilder b = test::triangle_scene();
    b.doc["nodes"][0]["translation"] = {1, 0, 0};
    b.doc["nodes"][0]["scale"] = {2, 2, 2};
    b.doc["nodes"][0]["children"] = {1};
    b.node({{"translation", {0, 1, 0}}, {"children", {2}}});
    b.node({{"rotation", {0, 0, 0.70710678, 0.70710678}}});
    Model m = load_ok(b);
    auto world = world_matrices(m);
    ASSERT_EQ(world.size(), 3u);
    glm::vec4 origin2 = world[2] * glm::vec4(0, 0, 0, 1);
    EXPECT_NEAR(origin2.x, 1.0f, 1e-6f); // 1 + 2 * 0
    EXPECT_NEAR(origin2.y, 2.0f, 1e-6f); // 2 * 1
    glm::vec4 x_axis = world[2] * glm::vec4(1, 0, 0, 0);
    EXPECT_NEAR(x_axis.y, 2.0f, 1e-6f); // rotated onto +y, scaled by 2
    auto order = parents_first_order(m);
    EXPECT_EQ(order, (std::vector<int>{0, 1, 2}));
}

TEST(AssetsImport, TextureUsedAsColourAndDataIsSplitByColourSpace) {
    GltfBuilder b = test::triangle_scene();
    const std::vector<uint8_t> png = test::png(2, 1, {10, 20, 30, 255, 40, 50, 60, 128});
    int v = b.view(png);
    b.doc["images"] =
        nlohmann::json::array({{{"bufferView", v}, {"mimeType", "image/png"}, {"name", "tiny"}}});
    b.doc["textures"] = nlohmann::json::array({{{"source", 0}}});
    b.doc["materials"] = nlohmann::json::array({{{"name", "Both"},
                                                 {"pbrMetallicRoughness",
                                                  {{"baseColorTexture", {{"index", 0}}},
                                                   {"metallicRoughnessTexture", {{"index", 0}}},
                                                   {"baseColorFactor", {0.5, 0.25, 1.0, 1.0}},
                                                   {"metallicFactor", 0.2},
                                                   {"roughnessFactor", 0.6}}},
                                                 {"emissiveFactor", {1.0, 0.0, 0.5}},
                                                 {"doubleSided", true}}});
    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
    Model m = load_ok(b);
    ASSERT_EQ(m.images.size(), 1u);
    EXPECT_EQ(m.images[0].name, "tiny");
    EXPECT_EQ(m.images[0].width, 2);
    EXPECT_EQ(m.images[0].rgba8, (std::vector<uint8_t>{10, 20, 30, 255, 40, 50, 60, 128}));
    ASSERT_EQ(m.textures.size(), 2u);
    const Material& mat = m.materials.at(0);
    EXPECT_TRUE(m.textures[mat.base_color_texture].srgb);
    EXPECT_FALSE(m.textures[mat.metallic_roughness_texture].srgb);
    EXPECT_EQ(m.textures[0].image, m.textures[1].image);
    EXPECT_EQ(mat.base_color, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
    EXPECT_NEAR(mat.metallic, 0.2f, 1e-7f);
    EXPECT_NEAR(mat.roughness, 0.6f, 1e-7f);
    EXPECT_EQ(mat.emissive, glm::vec3(1.0f, 0.0f, 0.5f));
    EXPECT_TRUE(mat.double_sided);
    EXPECT_EQ(m.meshes[0].primitives[0].material, 0);
}

TEST(AssetsImport, CubicSplineRotationFromNormalisedShorts) {
    GltfBuilder b = test::triangle_scene();
    int in = b.floats({0, 1}, "SCALAR");
    // Two keys of (in-tangent, value, out-tangent), each x,y,z,w as SHORT normalized.
    std::vector<int16_t> out = {0, 0, 0, 0, 0, 0, 0,      32767, 0, 0, 0, 0,
                                0, 0, 0, 0, 0, 0, -32767, 0,     0, 0, 0, 0};
    int ov = b.view(out);
    int oa = b.accessor(ov, test::kI16, "VEC4", 6, 0, true);
    b.doc["animations"] = nlohmann::json::array(
        {{{"samplers", {{{"input", in}, {"output", oa}, {"interpolation", "CUBICSPLINE"}}}},
          {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "rotation"}}}}}}}});
    Model m = load_ok(b);
    const AnimationSampler& s = m.animations.at(0).samplers.at(0);
    EXPECT_EQ(s.interpolation, Interpolation::CubicSpline);
    EXPECT_EQ(s.components, 4);
    ASSERT_EQ(s.values.size(), 24u);
    EXPECT_EQ(s.values[7], 1.0f);   // key 0 value w
    EXPECT_EQ(s.values[18], -1.0f); // key 1 value z
}

TEST(AssetsImport, GlbWithTrailingBytesLoadsWithAWarning) {
    PENUMBRA_REQUIRE_SHARED();
    auto bytes = file::read_binary(test::shared_gltf("Box/Box.glb"));
    ASSERT_TRUE(bytes);
    std::string data(bytes->begin(), bytes->end());
    data += std::string(8, '\0');
    auto path = test::scratch_dir() / "padded.glb";
    ASSERT_TRUE(file::write_text(path, data));
    LoadReport report;
    auto m = load_gltf(path, {}, &report);
    ASSERT_TRUE(m) << m.error().message;
    EXPECT_TRUE(any_warning(report, "8 bytes after the end"));
}

TEST(AssetsImport, ExternalBufferNextToTheFile) {
    GltfBuilder b = test::triangle_scene();
    auto dir = test::scratch_dir();
    auto m = load_gltf(b.write(dir, "external.gltf", true, "tri.bin"));
    ASSERT_TRUE(m) << m.error().message;
    EXPECT_EQ(m->meshes.at(0).primitives.at(0).positions.at(1), glm::vec3(1, 0, 0));
}

TEST(AssetsImport, InverseBindMatrixCountMustMatchTheJoints) {
    GltfBuilder b = test::triangle_scene();
    b.node(nlohmann::json::object());
    b.node(nlohmann::json::object());
    std::vector<float> one(16, 0.0f);
    one[0] = one[5] = one[10] = one[15] = 1.0f;
    int ibm = b.floats(one, "MAT4");
    b.doc["skins"] = nlohmann::json::array({{{"joints", {1, 2}}, {"inverseBindMatrices", ibm}}});
    auto path = b.write(test::scratch_dir(), "ibm.gltf");
    auto m = load_gltf(path);
    ASSERT_FALSE(m);
    EXPECT_EQ(m.error().code, Errc::InvalidData);
    EXPECT_NE(m.error().message.find("inverseBindMatrices) has 1 elements, expected 2"),
              std::string::npos)
        << m.error().message;
}

} // namespace
