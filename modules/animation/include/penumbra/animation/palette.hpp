// Joint palettes: the matrices that carry each joint's bind-space vertices into world space.
//
// glTF 2.0 (section 3.7.3, "Skins"): joint matrix i = world(joint node i) * inverseBind[i].
// The transform of the skinned mesh's own node is ignored: skinned vertices go straight to
// world space (the node only places the skin through its joints, if they are its children).
#pragma once

#include <penumbra/assets/model.hpp>

#include <glm/glm.hpp>

#include <span>

namespace penumbra::animation {

// out[i] = world[skin.joints[i]] * skin.inverse_bind[i] (identity when the skin has none).
// out.size() >= skin.joints.size(); world holds every node's world matrix.
void joint_matrices(const assets::Skin& skin, std::span<const glm::mat4> world,
                    std::span<glm::mat4> out);

} // namespace penumbra::animation
