// CPU point queries of the wedge model: how much of a light a point sees, for the game's
// visibility queries, for the renderer's LI clear value when the camera is in shadow, and for
// tests. They evaluate li_eval.hpp exactly as the GPU does and add what the GPU never needs:
// the cap crossings of a segment that passes through a caster (see li_eval.hpp). Each query is
// linear in the caster's triangles (a ray against every light-facing triangle) plus the wedges.
#pragma once

#include "penumbra/shadow/frame.hpp"
#include "penumbra/shadow/li_eval.hpp"

#include <glm/vec3.hpp>

#include <span>

namespace penumbra::shadow {

// Signed number of the caster's caps that the open segment from -> to crosses: +1 for each
// crossed from the light's side to the other, -1 the other way. The caps are the light-facing
// triangles (lit[t] != 0), or, when the light centre is inside the closed caster
// (`light_inside`, enclosure.hpp), the triangles facing away from it, reversed. A segment from the
// light centre only ever crosses caps from the light's side. A segment that misses the caster's
// bounds (when it has them) crosses none.
int cap_crossings(const ShadowCaster& caster, std::span<const uint8_t> lit, bool light_inside,
                  glm::vec3 from, glm::vec3 to);

// Sum over every caster of a light's output.
int cap_crossings(const LightShadow& light, std::span<const ShadowCaster> casters, glm::vec3 from,
                  glm::vec3 to);

// LI at p, unclamped: 1 - caps + the wedges' corrections at p, the caps counted along the
// segment from the light centre (through which every quad plane passes, so the caps and the
// wedges' hard/soft split agree on which side of a shadow boundary p is). Pass the camera position
// to get the LI buffer's clear value (keep it unclamped: see li::li_clear_value).
float eye_visibility(const LightShadow& light, std::span<const ShadowCaster> casters, glm::vec3 p,
                     bool falloff);

// The fraction of the light p sees, in [0, 1] (eye_visibility clamped): the game's query.
float point_visibility(const LightShadow& light, std::span<const ShadowCaster> casters, glm::vec3 p,
                       bool falloff);

// LI at p reached from a point e whose LI is li_e: li_e + contributions along e -> p - caps
// crossed on the way. Unclamped. With e the camera and p a visible surface point this is what
// the LI pass computes per pixel (no caps can lie in between).
float path_visibility(const LightShadow& light, std::span<const ShadowCaster> casters, float li_e,
                      glm::vec3 e, glm::vec3 p, bool falloff);

} // namespace penumbra::shadow
