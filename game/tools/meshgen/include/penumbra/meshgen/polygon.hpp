// 2D simple-polygon helpers for extruded shapes (letters, logos): signed area, ear-clipping
// triangulation that tolerates collinear vertices, and support points beside sharp corners.
#pragma once

#include "penumbra/core/error.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace penumbra::meshgen {

// Positive for counter-clockwise polygons.
float polygon_area(const std::vector<glm::vec2>& polygon);

// Triangulates a simple counter-clockwise polygon without holes by ear clipping (O(n^2), the
// inputs are glyph outlines of at most a few hundred points). Returned indices refer to the
// input, three per triangle, counter-clockwise; no triangle is degenerate, even where the
// outline has collinear points. InvalidArgument when no ear can be found (self-intersecting,
// clockwise or degenerate input).
Result<std::vector<uint32_t>> triangulate_polygon(const std::vector<glm::vec2>& polygon);

// Inserts a point `distance` before and after every corner that turns by more than
// `min_turn_degrees`, so an extrusion gets thin flat strips beside its sharp vertical edges.
std::vector<glm::vec2> insert_corner_supports(const std::vector<glm::vec2>& polygon, float distance,
                                              float min_turn_degrees = 30.0f);

} // namespace penumbra::meshgen
