// Camera maths shared by the renderer, the shadow pass and tools. Penumbra uses reversed-Z with
// an infinite far plane: clip control [0,1], depth 1 at the near plane and 0 at infinity, a
// D32F buffer cleared to 0 with depth func GREATER (why: modules/scene/README.md).
#pragma once

#include "penumbra/scene/bounds.hpp"

#include <glm/glm.hpp>

namespace penumbra::scene {

struct CameraParams {
    float yfov = 0.8f; // vertical field of view of the W×H image, radians (DESIGN)
    float znear = 0.05f;
};

struct CameraView {
    glm::mat4 view{1.0f};
    glm::mat4 proj{1.0f};
    glm::mat4 view_proj{1.0f};
    glm::mat4 inv_view_proj{1.0f};
    glm::vec3 position{0.0f};
    glm::vec3 forward{0.0f, 0.0f, -1.0f};
    float znear = 0.05f;
    float yfov = 0.8f;
    int width = 1, height = 1;
};

// Reversed-Z infinite perspective for clip control GL_ZERO_TO_ONE: z_ndc = znear / -z_view.
glm::mat4 perspective_reversed_infinite(float yfov, float aspect, float znear);

// From the camera node's world matrix (glTF cameras look down their local -Z, +Y up).
CameraView make_view(const glm::mat4& camera_world, const CameraParams& params, int width,
                     int height);
// Looking from eye at target with +Y up (a fallback up when looking straight up or down).
CameraView look_at(glm::vec3 eye, glm::vec3 target, const CameraParams& params, int width,
                   int height);

// The distance from the eye to the near plane's corners: no geometry closer than this is drawn,
// so the shadow passes treat anything within it as possibly around the eye.
float near_radius(const CameraView& view);

// A camera that frames `bounds` from a pleasant three-quarter view (for scenes without the named
// camera, DESIGN's conventions).
CameraView frame_bounds(const Aabb& bounds, const CameraParams& params, int width, int height);

} // namespace penumbra::scene
