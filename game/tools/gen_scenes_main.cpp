// penumbra-gen-scenes: writes the paper's test scenes and the project's own (see README.md).
#include "penumbra/contentgen/scenes.hpp"
#include "penumbra/core/log.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>

int main(int argc, char** argv) {
    namespace cg = penumbra::contentgen;
    CLI::App app{"Writes Penumbra's test scenes as glTF 2.0 (.gltf + .bin)"};
    std::filesystem::path out = "content";
    std::vector<std::string> only;
    bool list = false;
    cg::SceneOptions opt;
    app.add_option("-o,--out", out, "output folder");
    app.add_option("--only", only, "write only these scenes (file names, e.g. crowd.gltf)");
    app.add_flag("--list", list, "print the scene names and exit");
    app.add_option("--crowd", opt.crowd_count, "characters in crowd.gltf")
        ->check(CLI::Range(1, 1024));
    app.add_option("--landscape-cells", opt.landscape_cells,
                   "landscape cells per side (220: about 100k triangles)")
        ->check(CLI::Range(2, 2048));
    app.add_option("--sphere-segments", opt.sphere_segments, "segments around each grid sphere")
        ->check(CLI::Range(6, 128));
    app.add_option("--seed", opt.seed, "terrain and crowd seed");
    app.add_option("--humanoid-detail", opt.humanoid.detail, "humanoid mesh density 1-3")
        ->check(CLI::Range(1, 3));
    CLI11_PARSE(app, argc, argv);

    if (list) {
        for (const auto& s : cg::scene_catalog())
            fmt::print("{}\t{}\n", s.file, s.summary);
        return 0;
    }
    std::vector<std::string> files = only;
    if (files.empty())
        for (const auto& s : cg::scene_catalog())
            files.push_back(s.file);
    for (const auto& file : files) {
        auto doc = cg::build_scene(file, opt);
        if (!doc) {
            penumbra::log::error("content", "{}", doc.error().message);
            return 1;
        }
        auto path = out / file;
        if (auto s = doc->write(path); !s) {
            penumbra::log::error("content", "{}", s.error().message);
            return 1;
        }
        penumbra::log::info("content", "{}: {} triangles", path.string(),
                            doc->scene_triangle_count());
    }
    return 0;
}
