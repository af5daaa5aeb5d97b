// penumbra-gen-level: writes the sample game's level (game_level.gltf + .bin + .json).
#include "level_gen.hpp"

#include "penumbra/contentgen/scenes.hpp"

#include "penumbra/core/file.hpp"
#include "penumbra/core/log.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>

int main(int argc, char** argv) {
    CLI::App app{"Writes the Penumbra sample game level as glTF 2.0 plus a JSON sidecar"};
    std::filesystem::path out = "content";
    penumbra::level::LevelOptions opt;
    app.add_option("-o,--out", out, "output folder");
    app.add_option("--seed", opt.seed, "terrain seed");
    CLI11_PARSE(app, argc, argv);
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    auto level = penumbra::level::build_level(opt);
    if (auto s = level.gltf.write(out / "game_level.gltf"); !s) {
        std::fprintf(stderr, "penumbra-gen-level: %s\n", s.error().message.c_str());
        return 1;
    }
    if (auto s = penumbra::file::write_atomic(out / "game_level.json", level.data.dump(1)); !s) {
        std::fprintf(stderr, "penumbra-gen-level: %s\n", s.error().message.c_str());
        return 1;
    }
    // The game's character: the project humanoid at its lowest detail (a third of the
    // triangles, so a third of the wedges of the default one).
    penumbra::contentgen::HumanoidOptions hero;
    hero.detail = 1;
    if (auto s = penumbra::contentgen::build_humanoid_document(hero).write(out / "game_hero.gltf");
        !s) {
        std::fprintf(stderr, "penumbra-gen-level: %s\n", s.error().message.c_str());
        return 1;
    }
    penumbra::log::info("content", "{}: {} triangles", (out / "game_level.gltf").string(),
                        level.gltf.scene_triangle_count());
    return 0;
}
