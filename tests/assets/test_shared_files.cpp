// Every sample file in ../shared/assets/gltf loads, with facts checked against the files
// themselves (vertex, joint, key and image counts read from their JSON).
#include "penumbra/assets/gltf.hpp"

#include "testing/paths.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace penumbra;
using namespace penumbra::assets;

namespace {

Model load_ok(const std::string& rel, LoadReport* report = nullptr, LoadOptions options = {}) {
    auto r = load_gltf(test::shared_gltf(rel), options, report);
    EXPECT_TRUE(r) << (r ? "" : r.error().message);
    return r ? std::move(r).value() : Model{};
}

// What every imported primitive guarantees to its consumers.
void expect_consistent(const Model& m) {
    for (const Mesh& mesh : m.meshes)
        for (const Primitive& p : mesh.primitives) {
            const size_t n = p.vertex_count();
            ASSERT_GT(n, 0u);
            EXPECT_EQ(p.indices.size() % 3, 0u);
            for (uint32_t i : p.indices)
                ASSERT_LT(i, n);
            EXPECT_EQ(p.normals.size(), n);
            for (const glm::vec3& nn : p.normals)
                ASSERT_NEAR(glm::length(nn), 1.0f, 1e-3f);
            EXPECT_TRUE(p.uvs.empty() || p.uvs.size() == n);
            for (size_t s = 0; s < p.influence_sets(); ++s) {
                ASSERT_EQ(p.joints[s].size(), n);
                ASSERT_EQ(p.weights[s].size(), n);
            }
            for (size_t v = 0; v < n && p.influence_sets() > 0; ++v) {
                float sum = 0;
                for (size_t s = 0; s < p.influence_sets(); ++s)
                    sum += p.weights[s][v].x + p.weights[s][v].y + p.weights[s][v].z +
                           p.weights[s][v].w;
                ASSERT_NEAR(sum, 1.0f, 1e-5f);
            }
            for (const MorphTarget& t : p.morph_targets) {
                EXPECT_TRUE(t.position_deltas.empty() || t.position_deltas.size() == n);
                EXPECT_TRUE(t.normal_deltas.empty() || t.normal_deltas.size() == n);
            }
            EXPECT_LT(p.material, int(m.materials.size()));
        }
    for (const Node& n : m.nodes) {
        EXPECT_LT(n.mesh, int(m.meshes.size()));
        EXPECT_LT(n.skin, int(m.skins.size()));
        if (n.mesh >= 0) {
            EXPECT_EQ(n.morph_weights.size(), m.meshes[n.mesh].default_weights.size());
        }
    }
    for (const Skin& s : m.skins) {
        EXPECT_EQ(s.inverse_bind.size(), s.joints.size());
    }
    for (const Image& img : m.images)
        EXPECT_EQ(img.rgba8.size(), size_t(img.width) * size_t(img.height) * 4);
    for (const Animation& a : m.animations) {
        for (const AnimationSampler& s : a.samplers) {
            for (size_t k = 1; k < s.times.size(); ++k)
                ASSERT_LT(s.times[k - 1], s.times[k]);
            size_t per =
                size_t(s.components) * (s.interpolation == Interpolation::CubicSpline ? 3 : 1);
            EXPECT_EQ(s.values.size(), s.times.size() * per);
            EXPECT_LE(s.times.back(), a.duration);
        }
        for (const AnimationChannel& c : a.channels) {
            EXPECT_GE(c.node, 0);
            EXPECT_LT(c.node, int(m.nodes.size()));
            EXPECT_LT(c.sampler, int(a.samplers.size()));
        }
    }
}

class AssetsEverySharedFile : public ::testing::TestWithParam<const char*> {};

TEST_P(AssetsEverySharedFile, LoadsAndIsConsistent) {
    PENUMBRA_REQUIRE_SHARED();
    LoadReport report;
    Model m = load_ok(GetParam(), &report);
    EXPECT_FALSE(m.meshes.empty());
    EXPECT_FALSE(m.roots.empty());
    expect_consistent(m);
    for (const std::string& w : report.warnings)
        ADD_FAILURE() << "unexpected warning: " << w;
}

INSTANTIATE_TEST_SUITE_P(
    Shared, AssetsEverySharedFile,
    ::testing::Values("Box/Box.glb", "BoxAnimated/BoxAnimated.glb", "CesiumMan/CesiumMan.glb",
                      "Duck/Duck.glb", "InterpolationTest/InterpolationTest.glb",
                      "RiggedFigure/RiggedFigure.glb", "RiggedSimple/RiggedSimple.glb",
                      "SimpleMorph/SimpleMorph.gltf", "SimpleSkin/SimpleSkin.gltf",
                      "Suzanne/Suzanne.gltf", "Torus/torus.gltf"),
    [](const auto& info) {
        std::string s = info.param;
        return s.substr(0, s.find('/'));
    });

TEST(AssetsSharedFiles, BoxMatrixNodeIsDecomposedAndWorldMatricesCompose) {
    PENUMBRA_REQUIRE_SHARED();
    Model m = load_ok("Box/Box.glb");
    ASSERT_EQ(m.nodes.size(), 2u);
    ASSERT_EQ(m.meshes.size(), 1u);
    const Primitive& p = m.meshes[0].primitives.at(0);
    EXPECT_EQ(p.vertex_count(), 24u);
    EXPECT_EQ(p.indices.size(), 36u);
    ASSERT_EQ(m.materials.size(), 1u);
    EXPECT_EQ(m.materials[0].name, "Red");
    EXPECT_NEAR(m.materials[0].base_color.r, 0.8f, 1e-6f);
    EXPECT_EQ(m.materials[0].metallic, 0.0f);
    EXPECT_EQ(m.roots, std::vector<int>{0});
    EXPECT_EQ(m.nodes[1].parent, 0);
    // Node 0's matrix in the file: column-major (1,0,0,0, 0,0,-1,0, 0,1,0,0, 0,0,0,1).
    const float file_matrix[16] = {1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1};
    auto world = world_matrices(m);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            EXPECT_NEAR(world[0][c][r], file_matrix[c * 4 + r], 1e-6f);
            EXPECT_NEAR(world[1][c][r], file_matrix[c * 4 + r], 1e-6f); // child has identity
        }
}

TEST(AssetsSharedFiles, BoxAnimatedHasTwoChannels) {
    PENUMBRA_REQUIRE_SHARED();
    Model m = load_ok("BoxAnimated/BoxAnimated.glb");
    ASSERT_EQ(m.meshes.size(), 2u);
    EXPECT_EQ(m.meshes[0].primitives[0].vertex_count(), 96u);
    EXPECT_EQ(m.meshes[1].primitives[0].vertex_count(), 224u);
    EXPECT_EQ(m.roots, (std::vector<int>{3, 0}));
    ASSERT_EQ(m.animations.size(), 1u);
    const Animation& a = m.animations[0];
    ASSERT_EQ(a.channels.size(), 2u);
    EXPECT_EQ(a.channels[0].path, ChannelPath::Rotation);
    EXPECT_EQ(a.channels[1].path, ChannelPath::Translation);
    EXPECT_EQ(a.samplers[a.channels[0].sampler].components, 4);
    EXPECT_EQ(a.samplers[a.channels[0].sampler].times.size(), 2u);
    EXPECT_EQ(a.samplers[a.channels[1].sampler].times.size(), 4u);
    EXPECT_NEAR(a.duration, 3.70833f, 1e-4f);
}

TEST(AssetsSharedFiles, CesiumManIsSkinnedAndTextured) {
    PENUMBRA_REQUIRE_SHARED();
    Model m = load_ok("CesiumMan/CesiumMan.glb");
    const Primitive& p = m.meshes.at(0).primitives.at(0);
    EXPECT_EQ(p.vertex_count(), 3273u);
    EXPECT_EQ(p.indices.size(), 14016u);
    EXPECT_EQ(p.uvs.size(), 3273u);
    EXPECT_EQ(p.influence_sets(), 1u);
    ASSERT_EQ(m.skins.size(), 1u);
    EXPECT_EQ(m.skins[0].joints.size(), 19u);
    EXPECT_EQ(m.skins[0].skeleton, 3);
    for (const auto& j : p.joints[0])
        for (int k = 0; k < 4; ++k)
            ASSERT_LT(j[k], 19);
    EXPECT_EQ(m.nodes[2].name, "Cesium_Man");
    EXPECT_EQ(m.nodes[2].skin, 0);
    ASSERT_EQ(m.animations.size(), 1u);
    EXPECT_EQ(m.animations[0].channels.size(), 57u);
    EXPECT_EQ(m.animations[0].samplers[0].times.size(), 48u);
    EXPECT_NEAR(m.animations[0].duration, 2.0f, 1e-4f);
    ASSERT_EQ(m.images.size(), 1u); // a JPEG in the .glb
    EXPECT_EQ(m.images[0].width, 1024);
    EXPECT_EQ(m.images[0].height, 1024);
    ASSERT_EQ(m.textures.size(), 1u);
    EXPECT_TRUE(m.textures[0].srgb);
    EXPECT_EQ(m.materials.at(0).base_color_texture, 0);
    // The inverse bind matrix of a joint inverts that joint's bind-pose world matrix; the
    // sample is exported in bind pose, so their product is the identity (to export precision).
    auto world = world_matrices(m);
    glm::mat4 mesh_world = world[2];
    for (size_t j = 0; j < m.skins[0].joints.size(); ++j) {
        glm::mat4 prod = glm::inverse(mesh_world) * world[size_t(m.skins[0].joints[j])] *
                         m.skins[0].inverse_bind[j];
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                EXPECT_NEAR(prod[c][r], c == r ? 1.0f : 0.0f, 2e-2f) << "joint " << j;
    }
}

TEST(AssetsSharedFiles, DuckHasACameraAndAPng) {
    PENUMBRA_REQUIRE_SHARED();
    Model m = load_ok("Duck/Duck.glb");
    EXPECT_EQ(m.meshes.at(0).primitives.at(0).vertex_count(), 2399u);
    EXPECT_EQ(m.meshes[0].primitives[0].indices.size(), 12636u);
    ASSERT_EQ(m.cameras.size(), 1u);
    EXPECT_TRUE(m.cameras[0].perspective);
    EXPECT_NEAR(m.cameras[0].yfov, 0.6605926f, 1e-6f);
    EXPECT_EQ(m.cameras[0].znear, 1.0f);
    EXPECT_EQ(m.cameras[0].zfar, 10000.0f);
    EXPECT_EQ(m.nodes.at(1).camera, 0);
    ASSERT_EQ(m.images.size(), 1u);
    EXPECT_EQ(m.images[0].width, 512);
    EXPECT_EQ(m.images[0].height, 512);
    // Node 0 scales by 0.01 (a uniform-scale matrix in the file).
    EXPECT_NEAR(m.nodes[0].local.scale.x, 0.01f, 1e-7f);
    EXPECT_NEAR(m.nodes[0].local.scale.z, 0.01f, 1e-7f);
}

TEST(AssetsSharedFiles, InterpolationTestKeepsEachInterpolation) {
    PENUMBRA_REQUIRE_SHARED();
    Model m = load_ok("InterpolationTest/InterpolationTest.glb");
    ASSERT_EQ(m.animations.size(), 9u);
    for (const Animation& a : m.animations) {
        ASSERT_EQ(a.samplers.size(), 1u);
        const AnimationSampler& s = a.samplers[0];
        EXPECT_EQ(s.times.size(), 5u);
        Interpolation expected = a.name.rfind("Step", 0) == 0     ? Interpolation::Step
                                 : a.name.rfind("Linear", 0) == 0 ? Interpolation::Linear
                                                                  : Interpolation::CubicSpline;
        EXPECT_EQ(s.interpolation, expected) << a.name;
        int comps = a.name.find("Rotation") != std::string::npos ? 4 : 3;
        EXPECT_EQ(s.components, comps) << a.name;
        EXPECT_EQ(s.values.size(),
                  5u * size_t(comps) * (expected == Interpolation::CubicSpline ? 3u : 1u));
    }
    // UNSIGNED_BYTE indices are widened.
    EXPECT_EQ(m.meshes.at(0).primitives.at(0).indices.size(), 36u);
    ASSERT_EQ(m.images.size(), 1u);
    EXPECT_EQ(m.images[0].width, 1000);
    EXPECT_EQ(m.images[0].height, 100);
}

TEST(AssetsSharedFiles, RiggedFigureAndRiggedSimple) {
    PENUMBRA_REQUIRE_SHARED();
    Model fig = load_ok("RiggedFigure/RiggedFigure.glb");
    EXPECT_EQ(fig.meshes.at(0).primitives.at(0).vertex_count(), 370u);
    EXPECT_EQ(fig.skins.at(0).joints.size(), 19u);
    EXPECT_EQ(fig.animations.at(0).channels.size(), 57u);
    Model simple = load_ok("RiggedSimple/RiggedSimple.glb");
    EXPECT_EQ(simple.meshes.at(0).primitives.at(0).vertex_count(), 160u);
    EXPECT_EQ(simple.skins.at(0).joints.size(), 2u);
    ASSERT_EQ(simple.animations.size(), 1u);
    EXPECT_EQ(simple.animations[0].channels.size(), 3u);
    EXPECT_EQ(simple.animations[0].samplers[0].times.size(), 50u);
}

TEST(AssetsSharedFiles, SimpleMorphHasTwoTargetsAndAWeightsChannel) {
    PENUMBRA_REQUIRE_SHARED();
    Model m = load_ok("SimpleMorph/SimpleMorph.gltf");
    const Primitive& p = m.meshes.at(0).primitives.at(0);
    EXPECT_EQ(p.vertex_count(), 3u);
    ASSERT_EQ(p.morph_targets.size(), 2u);
    // Target 0's POSITION deltas, from the file's accessor 2 (max [0,1,0], min [-1,0,0]).
    ASSERT_EQ(p.morph_targets[0].position_deltas.size(), 3u);
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (auto d : p.morph_targets[0].position_deltas) {
        lo = glm::min(lo, d);
        hi = glm::max(hi, d);
    }
    EXPECT_EQ(lo, glm::vec3(-1, 0, 0));
    EXPECT_EQ(hi, glm::vec3(0, 1, 0));
    EXPECT_EQ(m.meshes[0].default_weights, (std::vector<float>{0.5f, 0.5f}));
    EXPECT_EQ(m.nodes.at(0).morph_weights, (std::vector<float>{0.5f, 0.5f}));
    const Animation& a = m.animations.at(0);
    ASSERT_EQ(a.channels.size(), 1u);
    EXPECT_EQ(a.channels[0].path, ChannelPath::Weights);
    EXPECT_EQ(a.samplers[0].components, 2);
    EXPECT_EQ(a.samplers[0].times.size(), 5u);
    EXPECT_EQ(a.samplers[0].values.size(), 10u);
    EXPECT_EQ(a.duration, 4.0f);
}

TEST(AssetsSharedFiles, SimpleSkinGetsGeneratedNormalsUnlessDisabled) {
    PENUMBRA_REQUIRE_SHARED();
    Model m = load_ok("SimpleSkin/SimpleSkin.gltf");
    const Primitive& p = m.meshes.at(0).primitives.at(0);
    EXPECT_EQ(p.vertex_count(), 10u);
    EXPECT_EQ(p.indices.size(), 24u);
    ASSERT_EQ(p.normals.size(), 10u); // the file has none: generated
    // The strip lies in the z = 0 plane, so every normal is +-z.
    for (auto n : p.normals)
        EXPECT_NEAR(std::abs(n.z), 1.0f, 1e-5f);
    EXPECT_EQ(m.skins.at(0).joints, (std::vector<int>{1, 2}));
    EXPECT_EQ(m.nodes[0].skin, 0);

    LoadOptions no_normals;
    no_normals.generate_normals = false;
    Model bare = load_ok("SimpleSkin/SimpleSkin.gltf", nullptr, no_normals);
    EXPECT_TRUE(bare.meshes.at(0).primitives.at(0).normals.empty());
}

TEST(AssetsSharedFiles, SuzanneReadsExternalBufferAndImages) {
    PENUMBRA_REQUIRE_SHARED();
    Model m = load_ok("Suzanne/Suzanne.gltf");
    EXPECT_EQ(m.meshes.at(0).primitives.at(0).vertex_count(), 11808u);
    ASSERT_EQ(m.images.size(), 2u);
    for (const Image& img : m.images) {
        EXPECT_EQ(img.width, 1024);
        EXPECT_EQ(img.height, 1024);
        EXPECT_EQ(img.rgba8.size(), 1024u * 1024u * 4u);
    }
    const Material& mat = m.materials.at(0);
    ASSERT_GE(mat.base_color_texture, 0);
    ASSERT_GE(mat.metallic_roughness_texture, 0);
    EXPECT_TRUE(m.textures[mat.base_color_texture].srgb);
    EXPECT_FALSE(m.textures[mat.metallic_roughness_texture].srgb);

    LoadOptions no_images;
    no_images.load_images = false;
    Model light = load_ok("Suzanne/Suzanne.gltf", nullptr, no_images);
    ASSERT_EQ(light.images.size(), 2u);
    EXPECT_TRUE(light.images[0].rgba8.empty());
    EXPECT_EQ(light.images[0].width, 1024); // from the PNG header
}

TEST(AssetsSharedFiles, TorusCounts) {
    PENUMBRA_REQUIRE_SHARED();
    Model m = load_ok("Torus/torus.gltf");
    EXPECT_EQ(m.meshes.at(0).primitives.at(0).vertex_count(), 1666u);
    EXPECT_EQ(m.meshes[0].primitives[0].indices.size(), 9216u);
    EXPECT_TRUE(m.materials.empty());
    EXPECT_EQ(m.meshes[0].primitives[0].material, -1);
}

} // namespace
