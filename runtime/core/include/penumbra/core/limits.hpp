// Engine-wide hard limits, each with the reason for its value. Module-specific limits live in
// the module (for example the shadow module's wedge budget).
#pragma once

#include <cstddef>

namespace penumbra::limits {

// Lights shaded per frame. The paper's single LI buffer scales each light by 255/n; per-light
// LI keeps one R32F layer per light, so 8 layers of 512x512 cost 8 MiB and one blend each.
inline constexpr size_t kMaxLights = 8;

// Joints per skin. RiggedFigure has 19, CesiumMan 19, our humanoid about 20; 256 leaves room for
// production rigs while keeping joint indices in a byte for the fast skinning path.
inline constexpr size_t kMaxJoints = 256;

// Influences per vertex: glTF JOINTS_0/WEIGHTS_0 and JOINTS_1/WEIGHTS_1 give at most 8.
inline constexpr size_t kMaxInfluences = 8;

} // namespace penumbra::limits
