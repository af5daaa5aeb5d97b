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

} // namespace penumbra::test
