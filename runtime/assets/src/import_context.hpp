// Internal: the state one load_gltf call threads through its import steps (the parsed tinygltf
// document, the file name every message starts with, the warnings collected so far), and the
// step functions themselves. Steps run in order: materials, meshes, scene, animations.
#pragma once

#include "penumbra/assets/gltf.hpp"
#include "penumbra/core/error.hpp"

#include <fmt/format.h>
#include <tiny_gltf.h>

#include <string>
#include <utility>
#include <vector>

namespace penumbra::assets::detail {

struct ImageLoaderState;

struct ImportContext {
    const tinygltf::Model& gm;
    std::string file; // as given by the caller; starts every message
    LoadOptions options;
    std::vector<std::string> warnings;

    template <class... Args>
    void warn(fmt::format_string<Args...> f, Args&&... a) {
        warnings.push_back(file + ": " + fmt::format(f, std::forward<Args>(a)...));
    }
    template <class... Args>
    Error error(Errc code, fmt::format_string<Args...> f, Args&&... a) const {
        return Error{code, file + ": " + fmt::format(f, std::forward<Args>(a)...)};
    }

    // "node 3 'Hips'", "mesh 0 'Cube'", ... for messages (the name only when the file has one).
    std::string node_label(int i) const;
    std::string mesh_label(int i) const;
    std::string animation_label(int i) const;
};

Status import_materials(ImportContext& ctx, const ImageLoaderState& images, Model& model);
Status import_meshes(ImportContext& ctx, Model& model);
Status import_scene(ImportContext& ctx, Model& model); // cameras, lights, nodes, skins
Status import_animations(ImportContext& ctx, Model& model);

// Renormalises the skin weights of a primitive so that each vertex's influences sum to 1
// (negative or non-finite weights become 0; a vertex with no weight left is bound to joint 0
// with weight 1). Warns once per primitive, naming `where`.
void normalise_skin_weights(ImportContext& ctx, Primitive& prim, const std::string& where);

} // namespace penumbra::assets::detail
