// The glTF writer: fields, sizes and min/max as the spec wants, read back by the independent
// checker and by tinygltf.
#include "gltf_check.hpp"
#include "testing/paths.hpp"

#include "penumbra/core/file.hpp"
#include "penumbra/meshgen/gltf_writer.hpp"
#include "penumbra/meshgen/primitives.hpp"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

namespace gltf = penumbra::meshgen::gltf;
using penumbra::meshgen::box;
using penumbra::test::check_gltf;

namespace {

gltf::Writer small_scene() {
    gltf::Writer w("test");
    int mat = w.add_material({"grey", glm::vec4(0.5f, 0.5f, 0.5f, 1.0f), 0.0f, 0.5f, glm::vec3(0)});
    int mesh = w.add_mesh("box", box({1.0f, 0.5f, 0.25f}), mat);
    gltf::Node n;
    n.name = "box";
    n.mesh = mesh;
    n.translation = {0.0f, 0.5f, 0.0f};
    w.add_root(w.add_node(n));
    gltf::Node cam;
    cam.name = "main";
    cam.camera = w.add_camera({"main", 0.7f, 0.1f, 100.0f});
    cam.translation = {0, 2, 5};
    cam.rotation = gltf::look_at(cam.translation, {0, 0, 0});
    w.add_root(w.add_node(cam));
    gltf::Node light;
    light.name = "lamp";
    light.light = w.add_light({"lamp", {1, 0.5f, 0.25f}, 20.0f, 0.3f});
    light.translation = {1, 4, 1};
    w.add_root(w.add_node(light));
    return w;
}

} // namespace

TEST(ToolsGltfWriter, JsonHasRequiredFields) {
    auto w = small_scene();
    auto j = w.to_json("x.bin");
    EXPECT_EQ(j["asset"]["version"], "2.0");
    EXPECT_EQ(j["scene"], 0);
    EXPECT_EQ(j["scenes"][0]["nodes"].size(), 3u);
    EXPECT_EQ(j["buffers"][0]["uri"], "x.bin");
    EXPECT_EQ(j["buffers"][0]["byteLength"], w.binary().size());
    EXPECT_EQ(w.binary().size() % 4, 0u);
    EXPECT_EQ(j["extensionsUsed"][0], "KHR_lights_punctual");
    const auto& light = j["extensions"]["KHR_lights_punctual"]["lights"][0];
    EXPECT_EQ(light["type"], "point");
    EXPECT_DOUBLE_EQ(light["extras"]["radius"].get<double>(), 0.3);
    EXPECT_EQ(j["nodes"][2]["extensions"]["KHR_lights_punctual"]["light"], 0);
    EXPECT_EQ(j["cameras"][0]["type"], "perspective");
    EXPECT_DOUBLE_EQ(j["cameras"][0]["perspective"]["yfov"].get<double>(), 0.7);
    // POSITION min/max are the box's extents.
    int pos = j["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
    EXPECT_EQ(j["accessors"][pos]["min"], nlohmann::json({-1.0, -0.5, -0.25}));
    EXPECT_EQ(j["accessors"][pos]["max"], nlohmann::json({1.0, 0.5, 0.25}));
    EXPECT_EQ(w.scene_triangle_count(), box({1.0f, 0.5f, 0.25f}).triangle_count());
}

TEST(ToolsGltfWriter, NumbersAreShortest) {
    EXPECT_EQ(gltf::json_number(0.1f), 0.1);
    EXPECT_EQ(gltf::json_number(-0.0f), 0.0);
    EXPECT_EQ(float(gltf::json_number(1.0f / 3.0f)), 1.0f / 3.0f);
    EXPECT_EQ(nlohmann::json(gltf::json_number(0.3f)).dump(), "0.3");
}

TEST(ToolsGltfWriter, LookAtPointsMinusZAtTheTarget) {
    glm::vec3 eye{3, 4, 5}, target{-1, 0, 2};
    glm::quat q = gltf::look_at(eye, target);
    glm::vec3 forward = q * glm::vec3(0, 0, -1);
    EXPECT_NEAR(glm::dot(forward, glm::normalize(target - eye)), 1.0f, 1e-5f);
    glm::vec3 up = q * glm::vec3(0, 1, 0);
    EXPECT_GT(up.y, 0.0f);
    EXPECT_NEAR(glm::dot(up, forward), 0.0f, 1e-5f);
}

TEST(ToolsGltfWriter, WritesFilesTheCheckerAndTinygltfAccept) {
    auto dir = penumbra::test::scratch_dir();
    auto w = small_scene();
    ASSERT_TRUE(w.write(dir / "small.gltf"));
    ASSERT_TRUE(std::filesystem::exists(dir / "small.bin"));
    auto checked = check_gltf(dir / "small.gltf");
    for (const auto& p : checked.problems)
        ADD_FAILURE() << p;
    ASSERT_EQ(checked.meshes.size(), 1u);
    EXPECT_EQ(checked.meshes[0][0].mesh.positions, box({1.0f, 0.5f, 0.25f}).positions);

    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    EXPECT_TRUE(loader.LoadASCIIFromFile(&model, &err, &warn, (dir / "small.gltf").string()));
    EXPECT_EQ(err, "");
    EXPECT_EQ(warn, "");
    ASSERT_EQ(model.lights.size(), 1u);
    EXPECT_DOUBLE_EQ(model.lights[0].extras.Get("radius").GetNumberAsDouble(), 0.3);
}

TEST(ToolsGltfWriter, WriteErrorsAreStatuses) {
    auto dir = penumbra::test::scratch_dir();
    auto w = small_scene();
    auto wrong_ext = w.write(dir / "small.glb");
    ASSERT_FALSE(wrong_ext);
    EXPECT_EQ(wrong_ext.error().code, penumbra::Errc::InvalidArgument);
    // A folder that cannot be created because a file is in the way.
    ASSERT_TRUE(penumbra::file::write_text(dir / "blocker", "x"));
    auto blocked = w.write(dir / "blocker" / "small.gltf");
    ASSERT_FALSE(blocked);
    EXPECT_EQ(blocked.error().code, penumbra::Errc::IoError);
    EXPECT_NE(blocked.error().message.find("blocker"), std::string::npos);
}

TEST(ToolsGltfWriter, CheckerCatchesBrokenFiles) {
    // The checker is what the scene tests trust: it must fail on a truncated buffer and on a
    // POSITION min/max that lies.
    auto dir = penumbra::test::scratch_dir();
    auto w = small_scene();
    auto j = w.to_json("bad.bin");
    const auto& bin = w.binary();
    ASSERT_TRUE(penumbra::file::write_text(
        dir / "bad.bin",
        std::string_view(reinterpret_cast<const char*>(bin.data()), bin.size() / 2)));
    ASSERT_TRUE(penumbra::file::write_text(dir / "bad.gltf", j.dump()));
    EXPECT_FALSE(check_gltf(dir / "bad.gltf").problems.empty());

    ASSERT_TRUE(penumbra::file::write_text(
        dir / "bad.bin", std::string_view(reinterpret_cast<const char*>(bin.data()), bin.size())));
    int pos = j["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
    j["accessors"][pos]["max"][0] = 2.0;
    ASSERT_TRUE(penumbra::file::write_text(dir / "bad.gltf", j.dump()));
    auto problems = check_gltf(dir / "bad.gltf").problems;
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_NE(problems[0].find("min/max"), std::string::npos);

    j["accessors"][pos]["max"][0] = 1.0;
    j["nodes"][1].erase("camera");
    ASSERT_TRUE(penumbra::file::write_text(dir / "bad.gltf", j.dump()));
    problems = check_gltf(dir / "bad.gltf").problems;
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_NE(problems[0].find("main"), std::string::npos);
}
