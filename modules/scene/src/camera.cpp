#include "penumbra/scene/camera.hpp"

#include "penumbra/scene/orbit.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace penumbra::scene {

glm::mat4 perspective_reversed_infinite(float yfov, float aspect, float znear) {
    float f = 1.0f / std::tan(yfov * 0.5f);
    glm::mat4 m(0.0f);
    m[0][0] = f / aspect;
    m[1][1] = f;
    m[2][3] = -1.0f; // w_clip = -z_view
    m[3][2] = znear; // z_clip = znear, so z_ndc = znear / -z_view: 1 at the near plane, 0 at ∞
    return m;
}

namespace {

CameraView finish(const glm::mat4& world, const CameraParams& params, int width, int height) {
    CameraView v;
    v.width = std::max(width, 1);
    v.height = std::max(height, 1);
    v.view = glm::inverse(world);
    v.proj =
        perspective_reversed_infinite(params.yfov, float(v.width) / float(v.height), params.znear);
    v.view_proj = v.proj * v.view;
    v.inv_view_proj = glm::inverse(v.view_proj);
    v.position = glm::vec3(world[3]);
    v.forward = -glm::normalize(glm::vec3(world[2]));
    v.znear = params.znear;
    v.yfov = params.yfov;
    return v;
}

} // namespace

CameraView make_view(const glm::mat4& camera_world, const CameraParams& params, int width,
                     int height) {
    // Remove scale from the node matrix: a camera's view must be rigid.
    glm::mat4 w = camera_world;
    for (int i = 0; i < 3; ++i) {
        glm::vec3 axis(w[i]);
        float len = glm::length(axis);
        if (len > 0.0f) w[i] = glm::vec4(axis / len, 0.0f);
    }
    return finish(w, params, width, height);
}

CameraView look_at(glm::vec3 eye, glm::vec3 target, const CameraParams& params, int width,
                   int height) {
    glm::vec3 fwd = target - eye;
    if (glm::length(fwd) < 1e-6f) fwd = {0.0f, 0.0f, -1.0f};
    fwd = glm::normalize(fwd);
    glm::vec3 up(0.0f, 1.0f, 0.0f);
    if (std::abs(glm::dot(fwd, up)) > 0.999f) up = {0.0f, 0.0f, -1.0f};
    glm::mat4 view = glm::lookAt(eye, eye + fwd, up);
    return finish(glm::inverse(view), params, width, height);
}

CameraView frame_bounds(const Aabb& bounds, const CameraParams& params, int width, int height) {
    return orbit_view(frame_orbit(bounds, params, width, height), params, width, height);
}

float near_radius(const CameraView& view) {
    const float t = std::tan(view.yfov * 0.5f);
    const int w = view.width, h = std::max(1, view.height);
    return view.znear * std::sqrt(1.0f + t * t * (1.0f + float(w * w) / float(h * h)));
}

} // namespace penumbra::scene
