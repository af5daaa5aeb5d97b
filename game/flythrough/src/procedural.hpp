// Scenes generated in-process for the triangle-count sweep: a ground slab and one floating
// sphere caster with about N triangles under one spherical light, with a camera named "main".
// Built with game/tools' meshgen (welded, closed) straight into WorldGeometry: no glTF round trip.
#pragma once

#include "penumbra/ecs/registry.hpp"

namespace penumbra::flythrough {

struct ProceduralScene {
    size_t caster_triangles = 0;
    float light_radius = 0.3f;
};

// Adds the entities to `reg`; returns the caster's actual triangle count.
size_t build_procedural_scene(ecs::Registry& reg, const ProceduralScene& desc);

} // namespace penumbra::flythrough
