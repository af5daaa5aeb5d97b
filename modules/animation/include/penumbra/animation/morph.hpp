// Morph targets: position and normal deltas weighted by the node's morph weights, applied to a
// primitive before skinning (glTF 2.0 section 3.7.2.2: p = base + sum_i w_i * delta_i).
#pragma once

#include <penumbra/assets/model.hpp>

#include <glm/glm.hpp>

#include <span>

namespace penumbra::animation {

// Writes the morphed positions (and normals, when out_normals is not empty and the primitive
// has normals; they are left unnormalised, skinning normalises) into caller-provided spans of
// vertex_count() entries. Missing weights count as 0, extra weights are ignored; targets
// without deltas for an attribute leave it alone.
void apply_morph(const assets::Primitive& primitive, std::span<const float> weights,
                 std::span<glm::vec3> out_positions, std::span<glm::vec3> out_normals);

} // namespace penumbra::animation
