// Every generated file loads through the engine's own importer (runtime/assets) with no
// warnings, and arrives with the conventions intact: camera "main", light radii, skins, clips.
#include "penumbra/assets/gltf.hpp"
#include "penumbra/contentgen/scenes.hpp"
#include "penumbra/core/log.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

namespace fs = std::filesystem;

namespace {

std::vector<std::string> files() {
    std::vector<std::string> f = {"humanoid.gltf"};
    for (const auto& s : penumbra::contentgen::scene_catalog())
        f.push_back(s.file);
    return f;
}

class ToolsAssetsLoad : public ::testing::TestWithParam<std::string> {};

} // namespace

TEST_P(ToolsAssetsLoad, LoadsWithoutWarnings) {
    fs::path path = fs::path(PENUMBRA_GENERATED_CONTENT_DIR) / GetParam();
    ASSERT_TRUE(fs::exists(path)) << path << " missing: build the penumbra_content target";
    // Tests log errors only; let warnings through so the capture sees them.
    const auto level = penumbra::log::level();
    penumbra::log::set_level(penumbra::log::Level::Warn);
    penumbra::log::Capture capture;
    penumbra::assets::LoadReport report;
    auto model = penumbra::assets::load_gltf(path, {}, &report);
    penumbra::log::set_level(level);
    ASSERT_TRUE(model) << model.error().message;
    for (const auto& w : report.warnings)
        ADD_FAILURE() << w;
    EXPECT_EQ(capture.count(penumbra::log::Level::Warn), 0u);

    EXPECT_FALSE(model->meshes.empty());
    for (const auto& mesh : model->meshes)
        for (const auto& prim : mesh.primitives) {
            EXPECT_EQ(prim.normals.size(), prim.positions.size());
            EXPECT_EQ(prim.indices.size() % 3, 0u);
        }
    const bool scene = GetParam() != "humanoid.gltf";
    int main_cameras = 0;
    for (const auto& n : model->nodes)
        main_cameras += n.name == "main" && n.camera >= 0;
    EXPECT_EQ(main_cameras, scene ? 1 : 0);
    if (scene) {
        ASSERT_FALSE(model->lights.empty());
    }
    for (const auto& l : model->lights) {
        EXPECT_GE(l.radius, 0.1f);
        EXPECT_LE(l.radius, 1.0f);
    }
    if (!model->skins.empty()) {
        std::set<std::string> clips;
        for (const auto& a : model->animations)
            clips.insert(a.name);
        EXPECT_EQ(clips, (std::set<std::string>{"idle", "walk", "run"}));
        for (const auto& s : model->skins)
            EXPECT_EQ(s.joints.size(), 21u);
    }
}

INSTANTIATE_TEST_SUITE_P(All, ToolsAssetsLoad, ::testing::ValuesIn(files()), [](const auto& info) {
    return info.param.substr(0, info.param.find('.'));
});
