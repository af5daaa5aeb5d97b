// The project's scenes: the paper's test scenes (Figures 12, 13, 14, 16), a grid of spheres with
// overlapping penumbrae, a crowd of skinned characters and a default scene for the viewer.
// Every scene has a camera node named "main", KHR_lights_punctual point lights with
// extras.radius, and only closed meshes (everything with a mesh casts and receives).
#pragma once

#include "penumbra/contentgen/humanoid.hpp"
#include "penumbra/core/error.hpp"
#include "penumbra/meshgen/gltf_writer.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace penumbra::contentgen {

struct SceneOptions {
    int crowd_count = 16;      // characters in crowd.gltf
    int landscape_cells = 220; // per side: 2 * 220^2 + skirt ~ 99k triangles (Figure 14)
    int sphere_segments = 24;  // around each sphere of grid_spheres.gltf
    uint32_t seed = 2002;      // terrain and crowd placement
    HumanoidOptions humanoid;
};

struct SceneInfo {
    std::string file;    // e.g. "fig13_cylinders.gltf"
    std::string summary; // one line for people
};

// Every scene write_all_scenes() writes, in order.
const std::vector<SceneInfo>& scene_catalog();

// Builds one scene of the catalog; Errc::InvalidArgument for an unknown name or bad options.
Result<meshgen::gltf::Writer> build_scene(std::string_view file, const SceneOptions& options = {});

// The standalone character file (humanoid.gltf): mesh, skin, joints, idle/walk/run; no camera.
meshgen::gltf::Writer build_humanoid_document(const HumanoidOptions& options = {});

} // namespace penumbra::contentgen
