// Is a light centre inside a closed caster? It decides which triangles cap the light's shadow
// volume [§3], for the wedges' LI count, the hard volumes and the Heckbert/Herf reference alike.
//
// Outside every caster, a ray from the light enters a solid through a light-facing triangle
// before it can leave one, so the light-facing triangles are the caps and the count of their
// crossings says "in shadow". From inside a closed caster the ray first *leaves* the solid,
// through a triangle that faces away from the light, and the light-facing set may be empty (a
// convex caster): the classic volume is then empty and the whole world lit. There the caps are
// the triangles facing away, reversed (each crossing counts +1 like a light-facing one outside).
// The silhouette needs no change: on a closed surface the boundary of the reversed far set is
// the boundary of the light-facing set, edge for edge and direction for direction, so the wedges
// are the same and only the caps (the LI buffer's clear value, the stencil volume's caps) change.
//
// Closed here means watertight and consistently oriented: no open, non-manifold or inconsistent
// edge (AdjacencyStats). An open caster has no inside; its light-facing caps stay. The test uses
// the light's centre, as the silhouette does (the paper's approximation, §3): a light sphere that
// straddles the surface counts as inside exactly when its centre is.
#pragma once

#include "penumbra/shadow/adjacency.hpp"
#include "penumbra/shadow/silhouette.hpp"

#include <glm/vec3.hpp>

#include <span>

namespace penumbra::shadow {

// Watertight and consistently oriented (see above).
bool is_closed(const MeshAdjacency& adjacency);

// Fast: the winding number of the surface around p from one ray along +x, each triangle's
// crossing signed by its orientation; exact edge functions with a top-left tie rule, so a ray
// through an edge or a vertex counts once (watertight). Any mesh; meaningful for closed ones.
int winding_number(const MeshAdjacency& adjacency, std::span<const glm::vec3> positions,
                   glm::vec3 p);

// Reference: the generalized winding number, the sum of the triangles' signed solid angles seen
// from p over 4π (Van Oosterom & Strackee), in double, rounded. Slow and simple.
int winding_number_reference(const MeshAdjacency& adjacency, std::span<const glm::vec3> positions,
                             glm::vec3 p);

// The caps test: the caster is closed, p lies in its bounding box and the surface winds
// positively around it (an inside-out caster, winding -1, keeps its light-facing caps).
bool light_inside_closed(const MeshAdjacency& adjacency, std::span<const glm::vec3> positions,
                         glm::vec3 p);
// The same with this frame's planes, whose bounds spare the pass over the positions.
bool light_inside_closed(const MeshAdjacency& adjacency, std::span<const glm::vec3> positions,
                         const TrianglePlanes& planes, glm::vec3 p);

} // namespace penumbra::shadow
