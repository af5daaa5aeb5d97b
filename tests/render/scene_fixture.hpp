// A small hand-built scene for render tests: a ground plane, a box and a UV sphere (closed,
// welded), two spherical lights and a camera named "main". Built in code so render tests need
// no files beyond the shaders.
#pragma once

#include "penumbra/assets/model.hpp"
#include "penumbra/ecs/registry.hpp"
#include "penumbra/render/renderer.hpp"
#include "penumbra/scene/camera.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace penumbra::test {

struct FixtureOptions {
    float light_radius = 0.3f;
    int lights = 2;
    bool textured_ground = true;
};

std::shared_ptr<assets::Model> make_test_scene(const FixtureOptions& options = {});

// The view of the fixture's camera "main" (near plane 0.1) at w x h.
scene::CameraView fixture_view(ecs::Registry& reg, int w, int h);

// A w x h renderer on the project's shaders, no hot reload, the rest of `options` as given; null
// (and a test failure) when it cannot be made.
std::unique_ptr<render::Renderer> fixture_renderer(int w, int h,
                                                   render::RendererOptions options = {});

// The world position of pixel i (top row first) of a Renderer::read_depth image seen through
// `view`, or nothing where no surface was drawn.
std::optional<glm::vec3> pixel_world(const scene::CameraView& view, const std::vector<float>& depth,
                                     size_t i);

// The analytic-edge scene: ground y = 0 (x, z in [-80, 80]); a flat occluder at y =
// occluder_height over x in [-60, 0], z in [-60, 4] (straight edges along z at x = 0 and along x
// at z = 4); one spherical light at `light`. Both meshes use `material`.
std::shared_ptr<assets::Model> make_edge_scene(glm::vec3 light, float radius, float intensity,
                                               const assets::Material& material,
                                               float occluder_height = 5.0f);

// Appends the quad o, o + u, o + u + v, o + v (counter-clockwise seen from cross(u, v)), its
// normal and unit uvs.
void add_quad(assets::Primitive& p, glm::vec3 o, glm::vec3 u, glm::vec3 v);

} // namespace penumbra::test
