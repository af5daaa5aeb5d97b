// A small hand-built scene for render tests: a ground plane, a box and a UV sphere (closed,
// welded), two spherical lights and a camera named "main". Built in code so render tests need
// no files beyond the shaders.
#pragma once

#include "penumbra/assets/model.hpp"

#include <memory>

namespace penumbra::test {

struct FixtureOptions {
    float light_radius = 0.3f;
    int lights = 2;
    bool textured_ground = true;
};

std::shared_ptr<assets::Model> make_test_scene(const FixtureOptions& options = {});

// Appends the quad o, o + u, o + u + v, o + v (counter-clockwise seen from cross(u, v)), its
// normal and unit uvs.
void add_quad(assets::Primitive& p, glm::vec3 o, glm::vec3 u, glm::vec3 v);

} // namespace penumbra::test
