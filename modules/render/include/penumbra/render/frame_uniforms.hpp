// The per-frame uniform block (std140, binding 0), mirrored by content/shaders/frame.glsl.
#pragma once

#include "penumbra/core/limits.hpp"

#include <glm/glm.hpp>

namespace penumbra::render {

enum class VisibilityMode : int {
    None = 0,     // no shadow pass: every light fully visible
    Mix = 1,      // the paper's §7 single LI buffer, each light scaled by 255/n (layer 8)
    PerLight = 2, // one LI layer per light, each modulating only its own light
};

inline constexpr int kMixLayer = int(limits::kMaxLights); // LI array layer of the 255/n mix
inline constexpr int kLiLayers = int(limits::kMaxLights) + 1;

struct alignas(16) FrameUniforms {
    glm::mat4 view_proj;
    glm::mat4 inv_view_proj;
    glm::vec4 camera_pos; // xyz eye, w = near plane
    glm::vec4 viewport;   // w, h, 1/w, 1/h
    glm::vec4 ambient;
    glm::ivec4 counts; // lights, visibility mode, debug view, unused
    glm::vec4 light_pos_radius[limits::kMaxLights];
    glm::vec4 light_color[limits::kMaxLights];
};
static_assert(sizeof(FrameUniforms) == 64 * 2 + 16 * 4 + 32 * limits::kMaxLights);

} // namespace penumbra::render
