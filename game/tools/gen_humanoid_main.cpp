// penumbra-gen-humanoid: writes the procedural skinned humanoid (humanoid.gltf + .bin).
#include "penumbra/contentgen/scenes.hpp"
#include "penumbra/core/log.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>

int main(int argc, char** argv) {
    CLI::App app{"Writes the procedural skinned humanoid (idle, walk, run) as glTF 2.0"};
    std::filesystem::path out = "content";
    penumbra::contentgen::HumanoidOptions opt;
    app.add_option("-o,--out", out, "output folder (humanoid.gltf and humanoid.bin)");
    app.add_option("--detail", opt.detail, "mesh density 1-3 (2: about 5k triangles)")
        ->check(CLI::Range(1, 3));
    CLI11_PARSE(app, argc, argv);

    auto doc = penumbra::contentgen::build_humanoid_document(opt);
    auto path = out / "humanoid.gltf";
    if (auto s = doc.write(path); !s) {
        penumbra::log::error("content", "{}", s.error().message);
        return 1;
    }
    penumbra::log::info("content", "{}: {} triangles", path.string(), doc.scene_triangle_count());
    return 0;
}
