// A strict, independent reader for the generators' glTF output: re-parses the JSON, decodes every
// accessor from the .bin with bounds checks and lists every way the file breaks the glTF 2.0 spec
// or DESIGN.md's conventions (camera "main", lights with extras.radius in [0.1, 1]). It shares no
// code with the writer, so a writer bug cannot hide itself.
#pragma once

#include "penumbra/meshgen/mesh.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace penumbra::test {

struct CheckedPrimitive {
    meshgen::Mesh mesh; // positions, normals, indices as decoded
    std::vector<glm::u16vec4> joints;
    std::vector<glm::vec4> weights;
};

struct CheckedGltf {
    nlohmann::json doc;
    std::vector<uint8_t> bin;
    std::vector<std::vector<CheckedPrimitive>> meshes; // per glTF mesh, per primitive
    std::vector<std::string> problems;                 // empty when the file is valid
};

struct CheckOptions {
    bool require_camera_and_light = true; // scenes: yes; the standalone humanoid: no
};

CheckedGltf check_gltf(const std::filesystem::path& gltf, const CheckOptions& options = {});

} // namespace penumbra::test
