// Closed props for the paper's scenes: a teapot-like receiver, the "@" caster of Figure 14 and
// the "EG" logo of Figure 12. Each is several closed components in one mesh (they overlap where
// parts meet; no boolean union), so each stays a valid shadow caster.
#pragma once

#include "penumbra/core/error.hpp"
#include "penumbra/meshgen/mesh.hpp"

namespace penumbra::contentgen {

// About 0.85 tall and 1.6 wide (spout to handle), standing on y = 0, spout towards +x.
meshgen::Mesh teapot(int segments = 32);

// An "@" lying in the xz plane, about 3.8 across, centred at the origin.
meshgen::Mesh at_sign(int segments = 48);

// "EG" extruded, centred, standing in the xy plane readable from +z.
Result<meshgen::Mesh> eg_logo(float cap_height = 0.7f, float depth = 0.18f);

} // namespace penumbra::contentgen
