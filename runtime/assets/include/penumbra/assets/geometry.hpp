// Small geometry helpers the importer uses and content generators may reuse: normal generation,
// strip/fan triangulation and TRS decomposition. Pure functions, no file access.
#pragma once

#include "penumbra/assets/model.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace penumbra::assets {

// Area-weighted vertex normals: each triangle adds its (unnormalised) face normal, whose length
// is twice its area, to its three vertices. Vertices no triangle touches get (0, 0, 1). Indices
// must be < positions.size() (a contract: the importer checks files before calling).
std::vector<glm::vec3> area_weighted_normals(std::span<const glm::vec3> positions,
                                             std::span<const uint32_t> indices);

// Triangle lists from GL_TRIANGLE_STRIP / GL_TRIANGLE_FAN index sequences, with the winding the
// glTF spec gives (3.7.2.1): strip triangle i is (i, i+1+i%2, i+2-i%2), fan triangle i is
// (0, i+1, i+2).
std::vector<uint32_t> triangulate_strip(std::span<const uint32_t> strip);
std::vector<uint32_t> triangulate_fan(std::span<const uint32_t> fan);

// Splits an affine matrix into TRS (zero scales allowed; a mirror becomes a negative x scale).
// Returns nullopt when the matrix is not finite, or has shear or projection that TRS cannot
// express: the recomposed matrix differs by more than `tolerance` times the largest entry. With
// an infinite tolerance it returns the nearest TRS it finds for any finite matrix.
std::optional<Transform> decompose_trs(const glm::mat4& m, float tolerance = 1e-4f);

} // namespace penumbra::assets
