// Block-letter outlines for extruded logos (the paper's "EG" in Figure 12). Only letters whose
// outline is one simple polygon without holes are provided: C, E, G, L, T, U (holes would need
// bridge edges in the triangulator, which nothing here needs yet).
#pragma once

#include "penumbra/core/error.hpp"
#include "penumbra/meshgen/mesh.hpp"

#include <glm/glm.hpp>

#include <string_view>
#include <vector>

namespace penumbra::meshgen {

struct Glyph {
    std::vector<glm::vec2> outline; // counter-clockwise, cap height 1, baseline y = 0, x >= 0
    float advance = 0.0f;           // width of the letter (the gap is added by extrude_text)
};

// Unsupported letters give Errc::Unsupported naming the letter.
Result<Glyph> glyph(char letter);

// Extruded text centred on the origin in x and y, standing in the xy plane (readable from +z),
// extruded along z. Each letter is its own closed component of the returned mesh.
Result<Mesh> extrude_text(std::string_view text, float cap_height, float depth,
                          float letter_gap = 0.15f);

} // namespace penumbra::meshgen
