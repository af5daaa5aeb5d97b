// save_gltf then load_gltf gives back the same Model (floats bit-exact: they are stored as
// FLOAT; transforms up to float rounding of the quaternion).
#include "penumbra/assets/gltf.hpp"

#include "testing/paths.hpp"

#include <gtest/gtest.h>

using namespace penumbra;
using namespace penumbra::assets;

namespace {

void expect_same_transform(const Transform& a, const Transform& b) {
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(a.translation[i], b.translation[i], 1e-6f);
        EXPECT_NEAR(a.scale[i], b.scale[i], 1e-6f);
    }
    EXPECT_NEAR(std::abs(glm::dot(a.rotation, b.rotation)), 1.0f, 1e-6f);
}

void expect_same(const Model& a, const Model& b) {
    ASSERT_EQ(a.nodes.size(), b.nodes.size());
    for (size_t i = 0; i < a.nodes.size(); ++i) {
        const Node &x = a.nodes[i], &y = b.nodes[i];
        EXPECT_EQ(x.name, y.name);
        EXPECT_EQ(x.parent, y.parent);
        EXPECT_EQ(x.children, y.children);
        EXPECT_EQ(x.mesh, y.mesh);
        EXPECT_EQ(x.skin, y.skin);
        EXPECT_EQ(x.camera, y.camera);
        EXPECT_EQ(x.light, y.light);
        EXPECT_EQ(x.morph_weights, y.morph_weights);
        expect_same_transform(x.local, y.local);
    }
    EXPECT_EQ(a.roots, b.roots);
    ASSERT_EQ(a.meshes.size(), b.meshes.size());
    for (size_t m = 0; m < a.meshes.size(); ++m) {
        EXPECT_EQ(a.meshes[m].name, b.meshes[m].name);
        EXPECT_EQ(a.meshes[m].default_weights, b.meshes[m].default_weights);
        ASSERT_EQ(a.meshes[m].primitives.size(), b.meshes[m].primitives.size());
        for (size_t p = 0; p < a.meshes[m].primitives.size(); ++p) {
            const Primitive &x = a.meshes[m].primitives[p], &y = b.meshes[m].primitives[p];
            EXPECT_EQ(x.positions, y.positions);
            EXPECT_EQ(x.normals, y.normals);
            EXPECT_EQ(x.uvs, y.uvs);
            EXPECT_EQ(x.indices, y.indices);
            EXPECT_EQ(x.material, y.material);
            for (int s = 0; s < 2; ++s) {
                EXPECT_EQ(x.joints[s], y.joints[s]);
                EXPECT_EQ(x.weights[s], y.weights[s]);
            }
            ASSERT_EQ(x.morph_targets.size(), y.morph_targets.size());
            for (size_t t = 0; t < x.morph_targets.size(); ++t) {
                EXPECT_EQ(x.morph_targets[t].position_deltas, y.morph_targets[t].position_deltas);
                EXPECT_EQ(x.morph_targets[t].normal_deltas, y.morph_targets[t].normal_deltas);
            }
        }
    }
    ASSERT_EQ(a.materials.size(), b.materials.size());
    for (size_t i = 0; i < a.materials.size(); ++i) {
        const Material &x = a.materials[i], &y = b.materials[i];
        EXPECT_EQ(x.name, y.name);
        EXPECT_EQ(x.base_color, y.base_color);
        EXPECT_EQ(x.metallic, y.metallic);
        EXPECT_EQ(x.roughness, y.roughness);
        EXPECT_EQ(x.emissive, y.emissive);
        EXPECT_EQ(x.base_color_texture, y.base_color_texture);
        EXPECT_EQ(x.metallic_roughness_texture, y.metallic_roughness_texture);
        EXPECT_EQ(x.double_sided, y.double_sided);
    }
    ASSERT_EQ(a.textures.size(), b.textures.size());
    for (size_t i = 0; i < a.textures.size(); ++i) {
        EXPECT_EQ(a.textures[i].image, b.textures[i].image);
        EXPECT_EQ(a.textures[i].srgb, b.textures[i].srgb);
    }
    ASSERT_EQ(a.images.size(), b.images.size());
    for (size_t i = 0; i < a.images.size(); ++i) {
        EXPECT_EQ(a.images[i].width, b.images[i].width);
        EXPECT_EQ(a.images[i].height, b.images[i].height);
        EXPECT_TRUE(a.images[i].rgba8 == b.images[i].rgba8) << "image " << i << " pixels differ";
    }
    ASSERT_EQ(a.skins.size(), b.skins.size());
    for (size_t i = 0; i < a.skins.size(); ++i) {
        EXPECT_EQ(a.skins[i].joints, b.skins[i].joints);
        EXPECT_EQ(a.skins[i].inverse_bind, b.skins[i].inverse_bind);
        EXPECT_EQ(a.skins[i].skeleton, b.skins[i].skeleton);
    }
    ASSERT_EQ(a.animations.size(), b.animations.size());
    for (size_t i = 0; i < a.animations.size(); ++i) {
        const Animation &x = a.animations[i], &y = b.animations[i];
        EXPECT_EQ(x.name, y.name);
        EXPECT_EQ(x.duration, y.duration);
        ASSERT_EQ(x.samplers.size(), y.samplers.size());
        for (size_t s = 0; s < x.samplers.size(); ++s) {
            EXPECT_EQ(x.samplers[s].interpolation, y.samplers[s].interpolation);
            EXPECT_EQ(x.samplers[s].times, y.samplers[s].times);
            EXPECT_EQ(x.samplers[s].values, y.samplers[s].values);
            EXPECT_EQ(x.samplers[s].components, y.samplers[s].components);
        }
        ASSERT_EQ(x.channels.size(), y.channels.size());
        for (size_t c = 0; c < x.channels.size(); ++c) {
            EXPECT_EQ(x.channels[c].sampler, y.channels[c].sampler);
            EXPECT_EQ(x.channels[c].node, y.channels[c].node);
            EXPECT_EQ(x.channels[c].path, y.channels[c].path);
        }
    }
    ASSERT_EQ(a.cameras.size(), b.cameras.size());
    for (size_t i = 0; i < a.cameras.size(); ++i) {
        EXPECT_EQ(a.cameras[i].perspective, b.cameras[i].perspective);
        EXPECT_EQ(a.cameras[i].yfov, b.cameras[i].yfov);
        EXPECT_EQ(a.cameras[i].znear, b.cameras[i].znear);
        EXPECT_EQ(a.cameras[i].zfar, b.cameras[i].zfar);
    }
    ASSERT_EQ(a.lights.size(), b.lights.size());
    for (size_t i = 0; i < a.lights.size(); ++i) {
        EXPECT_EQ(a.lights[i].name, b.lights[i].name);
        EXPECT_EQ(a.lights[i].color, b.lights[i].color);
        EXPECT_EQ(a.lights[i].intensity, b.lights[i].intensity);
        EXPECT_EQ(a.lights[i].range, b.lights[i].range);
        EXPECT_EQ(a.lights[i].radius, b.lights[i].radius);
    }
}

Model round_trip(const Model& m, const std::filesystem::path& path) {
    Status s = save_gltf(m, path);
    EXPECT_TRUE(s) << (s ? "" : s.error().message);
    LoadReport report;
    auto back = load_gltf(path, {}, &report);
    EXPECT_TRUE(back) << (back ? "" : back.error().message);
    for (const std::string& w : report.warnings)
        ADD_FAILURE() << "warning on reload: " << w;
    return back ? std::move(back).value() : Model{};
}

Model load_shared(const std::string& rel) {
    auto m = load_gltf(test::shared_gltf(rel));
    EXPECT_TRUE(m) << m.error().message;
    return m ? std::move(m).value() : Model{};
}

TEST(AssetsRoundTrip, BoxThroughGlb) {
    PENUMBRA_REQUIRE_SHARED();
    Model box = load_shared("Box/Box.glb");
    Model back = round_trip(box, test::scratch_dir() / "box.glb");
    expect_same(box, back);
}

TEST(AssetsRoundTrip, CesiumManThroughGltfAndBin) {
    PENUMBRA_REQUIRE_SHARED();
    Model man = load_shared("CesiumMan/CesiumMan.glb");
    auto dir = test::scratch_dir();
    Model back = round_trip(man, dir / "man.gltf");
    EXPECT_TRUE(std::filesystem::exists(dir / "man.bin"));
    expect_same(man, back);
}

TEST(AssetsRoundTrip, SimpleMorphAndInterpolationTest) {
    PENUMBRA_REQUIRE_SHARED();
    for (const char* rel : {"SimpleMorph/SimpleMorph.gltf",
                            "InterpolationTest/InterpolationTest.glb", "Duck/Duck.glb"}) {
        SCOPED_TRACE(rel);
        Model m = load_shared(rel);
        expect_same(m, round_trip(m, test::scratch_dir() / "again.glb"));
    }
}

TEST(AssetsRoundTrip, HandBuiltModelWithLightsCamerasAndEightInfluences) {
    Model m;
    Primitive p;
    p.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    p.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    p.indices = {0, 1, 2};
    for (int s = 0; s < 2; ++s) {
        p.joints[s] = {glm::u16vec4(0, 1, 0, 1), glm::u16vec4(1, 0, 1, 0),
                       glm::u16vec4(0, 0, 0, 0)};
        p.weights[s] = {glm::vec4(0.125f), glm::vec4(0.125f), glm::vec4(0.125f)};
    }
    MorphTarget t;
    t.position_deltas = {{0, 0, 1}, {0, 0, 2}, {0, 0, 3}};
    p.morph_targets = {t, t, t};
    m.meshes.push_back({"tri", {p}, {0.1f, 0.2f, 0.3f}});
    Node root;
    root.name = "root";
    root.mesh = 0;
    root.skin = 0;
    root.children = {1, 2};
    root.morph_weights = {0.1f, 0.2f, 0.3f};
    Node lamp;
    lamp.name = "lamp";
    lamp.parent = 0;
    lamp.light = 0;
    lamp.local.translation = {0, 3, 0};
    Node eye;
    eye.name = "eye";
    eye.parent = 0;
    eye.camera = 0;
    eye.local.rotation = glm::angleAxis(0.5f, glm::vec3(0, 1, 0));
    m.nodes = {root, lamp, eye};
    m.roots = {0};
    m.skins.push_back({"skin", {1, 2}, {glm::mat4(1.0f), glm::mat4(2.0f)}, 0});
    m.lights.push_back({"lamp", {1.0f, 0.9f, 0.8f}, 15.0f, 0.0f, 0.25f});
    m.cameras.push_back({"eye", true, 0.7f, 0.1f, 0.0f, 1.0f, 1.0f});
    AnimationSampler weights;
    weights.interpolation = Interpolation::Step;
    weights.times = {0.0f, 1.0f};
    weights.values = {0, 0, 0, 1, 1, 1}; // 3 targets: would look like VEC3 if saved naively
    weights.components = 3;
    Animation anim;
    anim.name = "morph";
    anim.samplers = {weights};
    anim.channels = {{0, 0, ChannelPath::Weights}};
    anim.duration = 1.0f;
    m.animations.push_back(anim);

    expect_same(m, round_trip(m, test::scratch_dir() / "hand.glb"));
}

TEST(AssetsRoundTrip, UnknownExtensionIsInvalidArgument) {
    Status s = save_gltf(Model{}, test::scratch_dir() / "model.obj");
    ASSERT_FALSE(s);
    EXPECT_EQ(s.error().code, Errc::InvalidArgument);
}

TEST(AssetsRoundTrip, UnwritableDirectoryIsAnError) {
    Status s = save_gltf(Model{}, test::scratch_dir() / "no" / "such" / "dir" / "m.glb");
    ASSERT_FALSE(s);
    EXPECT_EQ(s.error().code, Errc::IoError);
}

} // namespace
