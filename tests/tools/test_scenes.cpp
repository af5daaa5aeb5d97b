// The generated files: valid glTF (independent checker and tinygltf), closed meshes, the
// conventions other tools rely on, what each scene is for, and byte-for-byte determinism.
#include "gltf_check.hpp"
#include "testing/paths.hpp"

#include "penumbra/contentgen/scenes.hpp"
#include "penumbra/core/file.hpp"
#include "penumbra/meshgen/topology.hpp"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <map>
#include <set>

#include <unistd.h>

namespace cg = penumbra::contentgen;
namespace fs = std::filesystem;
using nlohmann::json;
using penumbra::test::check_gltf;
using penumbra::test::CheckedGltf;

namespace {

std::vector<std::string> all_files() {
    std::vector<std::string> files = {"humanoid.gltf"};
    for (const auto& s : cg::scene_catalog())
        files.push_back(s.file);
    return files;
}

penumbra::Status write_one(const fs::path& dir, const std::string& file) {
    if (file == "humanoid.gltf") return cg::build_humanoid_document().write(dir / file);
    auto doc = cg::build_scene(file);
    if (!doc) return doc.error();
    return doc->write(dir / file);
}

// Each file is generated on first use into a folder private to this process (ctest runs every
// test in its own process, possibly in parallel) and removed when the suite ends.
class ToolsScenes : public ::testing::TestWithParam<std::string> {
public:
    static fs::path dir() {
        static const fs::path d = penumbra::test::binary_dir() / "test-scratch" /
                                  ("ToolsScenes-" + std::to_string(::getpid()));
        return d;
    }
    static fs::path generated(const std::string& file) {
        // Both suites on this fixture (the parameterised one and the TEST_F one) tear the
        // folder down when they end, so existence is the test, not a memo.
        if (!fs::exists(dir() / file)) {
            fs::create_directories(dir());
            auto s = write_one(dir(), file);
            EXPECT_TRUE(s) << s.error().message;
        }
        return dir() / file;
    }
    static void TearDownTestSuite() {
        std::error_code ec;
        fs::remove_all(dir(), ec);
    }
    static const CheckedGltf& checked(const std::string& file) {
        static std::map<std::string, CheckedGltf> cache;
        auto it = cache.find(file);
        if (it == cache.end()) {
            penumbra::test::CheckOptions opt;
            opt.require_camera_and_light = file != "humanoid.gltf";
            it = cache.emplace(file, check_gltf(generated(file), opt)).first;
        }
        return it->second;
    }
};

std::vector<uint8_t> bytes(const fs::path& p) {
    auto r = penumbra::file::read_binary(p);
    EXPECT_TRUE(r) << p;
    return r ? std::move(r).value() : std::vector<uint8_t>{};
}

int node_named(const json& doc, const std::string& name) {
    for (size_t i = 0; i < doc["nodes"].size(); ++i)
        if (doc["nodes"][i].value("name", "") == name) return int(i);
    return -1;
}

glm::vec3 translation(const json& node) {
    if (!node.contains("translation")) return glm::vec3(0.0f);
    return {node["translation"][0], node["translation"][1], node["translation"][2]};
}

} // namespace

TEST_P(ToolsScenes, IsValidGltf) {
    const auto& c = checked(GetParam());
    for (const auto& p : c.problems)
        ADD_FAILURE() << GetParam() << ": " << p;
    EXPECT_FALSE(c.meshes.empty());
}

TEST_P(ToolsScenes, EveryMeshIsWatertight) {
    const auto& c = checked(GetParam());
    for (size_t m = 0; m < c.meshes.size(); ++m)
        for (const auto& prim : c.meshes[m]) {
            auto r = penumbra::meshgen::analyse(prim.mesh);
            EXPECT_TRUE(r.watertight())
                << GetParam() << " mesh " << c.doc["meshes"][m].value("name", "") << ": open "
                << r.open_edges << ", non-manifold " << r.nonmanifold_edges << ", misoriented "
                << r.misoriented_edges << ", duplicates " << r.duplicate_positions
                << ", degenerate " << r.degenerate_triangles << ", volume " << r.signed_volume;
        }
}

TEST_P(ToolsScenes, TinygltfLoadsWithoutWarnings) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    EXPECT_TRUE(loader.LoadASCIIFromFile(&model, &err, &warn, generated(GetParam()).string()));
    EXPECT_EQ(err, "");
    EXPECT_EQ(warn, "");
    EXPECT_EQ(model.meshes.size(), checked(GetParam()).meshes.size());
}

TEST_P(ToolsScenes, BuildTimeContentIsTheSameBytes) {
    // penumbra_content ran the executables at build time; they must write what the library
    // writes here (determinism across processes).
    fs::path built = fs::path(PENUMBRA_GENERATED_CONTENT_DIR) / GetParam();
    ASSERT_TRUE(fs::exists(built)) << built << " missing: build the penumbra_content target";
    EXPECT_EQ(bytes(built), bytes(generated(GetParam())));
    fs::path bin = built;
    bin.replace_extension(".bin");
    fs::path here = dir() / GetParam();
    here.replace_extension(".bin");
    EXPECT_EQ(bytes(bin), bytes(here));
}

INSTANTIATE_TEST_SUITE_P(All, ToolsScenes, ::testing::ValuesIn(all_files()), [](const auto& info) {
    std::string n = info.param.substr(0, info.param.find('.'));
    return n;
});

TEST(ToolsScenesDeterminism, GeneratingTwiceGivesTheSameBytes) {
    auto root = penumbra::test::scratch_dir();
    auto a = root / "a", b = root / "b";
    for (const auto& f : all_files()) {
        SCOPED_TRACE(f);
        ASSERT_TRUE(write_one(a, f));
        ASSERT_TRUE(write_one(b, f));
        EXPECT_EQ(bytes(a / f), bytes(b / f));
        fs::path bin = fs::path(f).replace_extension(".bin");
        auto ba = bytes(a / bin);
        EXPECT_FALSE(ba.empty());
        EXPECT_EQ(ba, bytes(b / bin));
    }
}

TEST(ToolsScenesCatalog, UnknownSceneAndBadOptionsAreErrors) {
    auto unknown = cg::build_scene("nope.gltf");
    ASSERT_FALSE(unknown);
    EXPECT_EQ(unknown.error().code, penumbra::Errc::InvalidArgument);
    EXPECT_NE(unknown.error().message.find("nope.gltf"), std::string::npos);
    cg::SceneOptions bad;
    bad.crowd_count = 0;
    EXPECT_FALSE(cg::build_scene("crowd.gltf", bad));
    bad = {};
    bad.landscape_cells = 1;
    EXPECT_FALSE(cg::build_scene("fig14_landscape.gltf", bad));
    EXPECT_EQ(cg::scene_catalog().size(), 7u);
}

TEST_F(ToolsScenes, LandscapeHasAbout100kTriangles) {
    const auto& c = checked("fig14_landscape.gltf");
    int land = node_named(c.doc, "landscape");
    ASSERT_GE(land, 0);
    size_t tris =
        c.meshes[c.doc["nodes"][size_t(land)]["mesh"].get<size_t>()][0].mesh.triangle_count();
    EXPECT_GT(tris, 95000u);
    EXPECT_LT(tris, 105000u);
    // The "@" floats above every point of the terrain.
    int at = node_named(c.doc, "at_sign");
    ASSERT_GE(at, 0);
    const auto& terrain = c.meshes[c.doc["nodes"][size_t(land)]["mesh"].get<size_t>()][0].mesh;
    float top = penumbra::meshgen::bounds(terrain).max.y;
    EXPECT_GT(translation(c.doc["nodes"][size_t(at)]).y, top + 2.0f);
}

TEST_F(ToolsScenes, CylindersShadowEachOther) {
    // Figure 13: the segment from the light to the left cylinder's axis passes through the
    // right cylinder (radius 0.3), at a height the right cylinder covers.
    const auto& c = checked("fig13_cylinders.gltf");
    glm::vec3 light = translation(c.doc["nodes"][size_t(node_named(c.doc, "light"))]);
    glm::vec3 left = translation(c.doc["nodes"][size_t(node_named(c.doc, "cylinder_left"))]);
    glm::vec3 right = translation(c.doc["nodes"][size_t(node_named(c.doc, "cylinder_right"))]);
    glm::vec3 target = left + glm::vec3(0.0f, 0.6f, 0.0f);
    glm::vec2 a{light.x, light.z}, b{target.x, target.z}, p{right.x, right.z};
    float t = glm::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0f, 1.0f);
    EXPECT_LT(glm::distance(a + t * (b - a), p), 0.3f);
    float y = light.y + t * (target.y - light.y);
    EXPECT_GT(y, 0.0f);
    EXPECT_LT(y, 1.4f);
    EXPECT_LT(light.y, 2.0f) << "a low light";
}

TEST_F(ToolsScenes, TwoLightsOfDifferentColours) {
    const auto& lights =
        checked("fig16_two_lights.gltf").doc["extensions"]["KHR_lights_punctual"]["lights"];
    ASSERT_EQ(lights.size(), 2u);
    EXPECT_NE(lights[0]["color"], lights[1]["color"]);
    EXPECT_EQ(checked("default.gltf").doc["extensions"]["KHR_lights_punctual"]["lights"].size(),
              2u);
}

TEST_F(ToolsScenes, GridHas81Spheres) {
    const auto& doc = checked("grid_spheres.gltf").doc;
    std::set<std::pair<float, float>> cells;
    for (const auto& n : doc["nodes"])
        if (n.value("name", "").rfind("sphere_", 0) == 0) {
            glm::vec3 t = translation(n);
            cells.insert({t.x, t.z});
        }
    EXPECT_EQ(cells.size(), 81u);
}

TEST_F(ToolsScenes, CrowdCharactersAnimateIndependently) {
    const auto& doc = checked("crowd.gltf").doc;
    ASSERT_EQ(doc["skins"].size(), 16u);
    std::set<int> joints;
    for (const auto& s : doc["skins"])
        for (const auto& j : s["joints"])
            EXPECT_TRUE(joints.insert(j.get<int>()).second);
    EXPECT_EQ(joints.size(), 16u * 21u) << "each character has its own joint nodes";
    EXPECT_EQ(doc["meshes"].size(), 2u) << "ground + one shared humanoid mesh";
    std::set<std::string> names;
    for (const auto& a : doc["animations"]) {
        names.insert(a["name"].get<std::string>());
        EXPECT_EQ(a["channels"].size(), 16u * 22u); // 21 rotations + hips translation each
    }
    EXPECT_EQ(names, (std::set<std::string>{"idle", "walk", "run"}));
    int with_clip = 0;
    for (const auto& n : doc["nodes"])
        if (n.contains("extras") && n["extras"].contains("clip")) ++with_clip;
    EXPECT_EQ(with_clip, 16);

    cg::SceneOptions five;
    five.crowd_count = 5;
    auto small = cg::build_scene("crowd.gltf", five);
    ASSERT_TRUE(small);
    EXPECT_EQ(small->to_json("x.bin")["skins"].size(), 5u);
}

TEST_F(ToolsScenes, DefaultSceneHasTheAnimatedHumanoid) {
    const auto& doc = checked("default.gltf").doc;
    int skinned = 0;
    for (const auto& n : doc["nodes"])
        skinned += n.contains("skin");
    EXPECT_EQ(skinned, 1);
    EXPECT_EQ(doc["animations"].size(), 3u);
    EXPECT_GE(node_named(doc, "main"), 0);
    const auto& humanoid = checked("humanoid.gltf").doc;
    EXPECT_FALSE(humanoid.contains("cameras"));
    EXPECT_EQ(humanoid["skins"][0]["joints"].size(), 21u);
}
