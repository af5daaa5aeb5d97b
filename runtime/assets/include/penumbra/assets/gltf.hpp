// glTF 2.0 import and export: the only door between files and the engine-native Model
// (model.hpp). Import validates everything a consumer would otherwise have to re-check: every
// accessor read is bounds-checked, sparse accessors are applied, integer attributes are decoded,
// and a broken file gives an Error naming the file and the problem, never a crash. Problems a
// viewer would repair (weights that do not sum to 1, unsorted key times, ...) are repaired and
// reported as warnings in LoadReport (and logged on channel "assets").
//
// Not done: KHR extensions other than KHR_lights_punctual, TANGENT / TEXCOORD_1 / COLOR_0,
// normal / occlusion / emissive textures, samplers (wrap and filter modes), Draco, quantization.
#pragma once

#include "penumbra/assets/model.hpp"
#include "penumbra/core/error.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace penumbra::assets {

struct LoadOptions {
    // Decode images to RGBA8. When false, Image keeps its name and size (read from the image
    // header when it can be) but rgba8 stays empty: for tools that only need geometry.
    bool load_images = true;
    // Area-weighted vertex normals for primitives that have none (or whose normals are broken).
    // When false such primitives keep an empty normals array.
    bool generate_normals = true;
};

struct LoadReport {
    std::vector<std::string> warnings; // each names the file; also logged (channel "assets")
};

// Loads a .gltf (embedded data-URI or external buffers) or .glb file. The format is chosen by the
// file's first bytes, not by its extension.
Result<Model> load_gltf(const std::filesystem::path& file, const LoadOptions& options = {},
                        LoadReport* report = nullptr);

// World matrix of every node, indexed like Model::nodes, computed parents first from
// Node::local. Nodes outside the default scene are computed from their own root the same way.
std::vector<glm::mat4> world_matrices(const Model& model);

// Node indices ordered so that every parent precedes its children: the default scene's roots and
// their subtrees first, then any other subtrees.
std::vector<int> parents_first_order(const Model& model);

// Writes a Model as .glb (one binary file) or .gltf plus <stem>.bin beside it, chosen by the
// extension. Images are stored as PNG inside the buffer; an image without pixels is written as a
// 1x1 white placeholder. Lights go out as KHR_lights_punctual with extras.radius; node extras are
// written back (nulls left out). A node whose extras text is not JSON is an InvalidArgument.
Status save_gltf(const Model& model, const std::filesystem::path& file);

} // namespace penumbra::assets
