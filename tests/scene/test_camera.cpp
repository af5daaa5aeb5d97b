// scene::near_radius: the distance from the eye to the near plane's corners, against the corner
// reconstructed through the inverse view-projection (reversed-Z: the near plane is NDC z = 1).
#include "penumbra/scene/camera.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>

using namespace penumbra;

namespace {

float farthest_near_corner(const scene::CameraView& v) {
    float d = 0.0f;
    for (float x : {-1.0f, 1.0f})
        for (float y : {-1.0f, 1.0f}) {
            const glm::vec4 w = v.inv_view_proj * glm::vec4(x, y, 1.0f, 1.0f);
            d = std::max(d, glm::length(glm::vec3(w) / w.w - v.position));
        }
    return d;
}

TEST(SceneCamera, NearRadiusReachesTheNearPlaneCorners) {
    for (float yfov : {0.3f, 0.8f, 1.6f})
        for (auto [w, h] : {std::pair{512, 512}, {1280, 720}, {360, 640}, {1, 1}})
            for (float znear : {0.01f, 0.1f, 2.0f}) {
                const auto v = scene::look_at({1, 2, 3}, {0, 0, 0}, {yfov, znear}, w, h);
                const float r = scene::near_radius(v);
                EXPECT_NEAR(r, farthest_near_corner(v), 2e-4f * r)
                    << "yfov " << yfov << " " << w << "x" << h << " znear " << znear;
                EXPECT_GT(r, znear); // the corners are farther than the plane's centre
            }
}

} // namespace
