// A ground receiver for a model that brings none (a character on its own), so its shadows have
// somewhere to fall: the viewer adds one under the model's bounds. The ground receives every
// shadow and casts none (a quad facing up casts nothing the model would see anyway).
#pragma once

#include "penumbra/ecs/registry.hpp"
#include "penumbra/scene/bounds.hpp"

namespace penumbra::scene {

// Whether the registry's geometry already has a ground: one mesh that is flat (height under 5%
// of its width), spans at least 80% of the scene's width and depth, and lies at its bottom.
bool has_ground(ecs::Registry& reg);

// A WorldGeometry quad (Name "ground", no model: the renderer's default material) facing up,
// centred under `model` and a little below its lowest point, `size_factor` times its bounding
// radius on each side. Returns its entity.
ecs::Entity add_ground(ecs::Registry& reg, const Aabb& model, float size_factor = 3.0f);

} // namespace penumbra::scene
