// The light-intensity (LI) evaluation of penumbra wedges [§4, Eq. 2-3, §5], written as the
// specification the GLSL LI pass ports line by line: small free functions, plain float math on
// glm vectors, no containers, out-parameters as references (GLSL `inout`).
//
// The quantity. LI at a point is how much of the light sphere the point sees: 1 lit, 0 umbra.
//
// The paper's form [§4 pseudocode]: along the segment E -> P, each wedge adds s(p_i) - s(p_f),
// p_f where the segment enters the wedge (E when inside), p_i = P when P is inside the wedge
// and the exit point otherwise; s = 1 on front planes and 0 on back planes [§5], and the values
// on a shared side plane cancel between the two wedges. That cancellation is what makes the sum
// independent of the path (and so of the camera), and it fails wherever two neighbours do not
// see the same crossing: where a wedge's own side planes cross (Fig. 6: large lights, far from
// the edge), around silhouette folds, and in float at every seam. Measured on closed casters,
// the paper's form disagrees with itself by up to a whole 1 between two paths to the same point.
//
// The form used here splits each wedge's effect into the hard shadow-volume quad it softens and
// a local correction, and is path independent by construction:
//     LI(P) = hard(P) + sum over wedges w containing P of ( s_w(P) - h_w(P) )
// hard(P) is the classic shadow-volume count (1 lit, 0 inside one volume, ...), h_w(P) is 1 on
// the lit side of w's quad plane and 0 on the other. The correction vanishes on the front plane
// (s = 1 = h) and on the back plane (s = 0 = h), so LI is continuous there, and across a shared
// side plane both wedges see the same h (side planes contain the light ray through their vertex,
// which both quads also contain) and the same s (C0, Eq. 3). Along a segment E -> P,
//     LI(P) = LI(E) + sum over wedges of wedge_contribution(w, E, P)
//     wedge_contribution = quad_crossing(w, E, P) + correction(w, P) - correction(w, E)
// which equals the paper's sum wherever its side-plane values do cancel (it is the §5 "skip
// shared side crossings" made exact by counting the hard crossing explicitly). The GPU needs
// even less: the LI buffer is cleared to hard(E) = li_clear_value(caps) and every wedge adds
// pixel_contribution(w, E, P) = quad_crossing + correction(P); correction(E) is folded into the
// clear value (see li_clear_value). The §5 fast paths remain: outside the wedge the correction
// is 0 without evaluating Eq. 3, and the front and back planes need no special value.
//
// Caps. A segment that passes THROUGH a caster crosses its light-facing surface (the shadow
// volume's cap) where the hard count drops by 1 without any quad being crossed. The renderer's
// segments never do (P is the first surface seen); a segment from the light centre to a
// shadowed point always does, so the point queries take the number of cap crossings
// (visibility.hpp counts them on the CPU). With radius 0 every wedge is its quad: the classic
// stencil shadow volume.
#pragma once

#include "penumbra/shadow/gpu_wedge.hpp"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>

namespace penumbra::shadow::li {

// Identifies the plane a clipped segment enters or leaves through (GLSL: int constants).
inline constexpr int kPlaneNone = -1; // the endpoint itself is inside the wedge
inline constexpr int kPlaneFront = 0;
inline constexpr int kPlaneBack = 1;
inline constexpr int kPlaneLeft = 2;
inline constexpr int kPlaneRight = 3;

inline float plane_distance(glm::vec4 plane, glm::vec3 p) {
    return glm::dot(glm::vec3(plane), p) + plane.w;
}

// [§4.2] Parker's approximation of the sinusoidal attenuation of a spherical light. It keeps 0
// and 1 fixed, so the front and back planes and telescoping are unchanged.
inline float falloff(float s) {
    return s * s * (3.0f - 2.0f * s);
}

inline float clamp01(float x) {
    return x < 0.0f ? 0.0f : (x > 1.0f ? 1.0f : x);
}

inline bool wedge_contains(const GpuWedge& w, glm::vec3 p) {
    return plane_distance(w.front, p) <= 0.0f && plane_distance(w.back, p) <= 0.0f &&
           plane_distance(w.left, p) <= 0.0f && plane_distance(w.right, p) <= 0.0f;
}

// Eq. 2-3 for a point inside the wedge (points outside are clamped onto it plane by plane).
//   s_l = t_lb / (t_lf + t_lb),  s_r = t_rb / (t_rf + t_rb)                       (Eq. 2)
//   s   = t_r / (t_r + t_l) * s_l + t_l / (t_r + t_l) * s_r                        (Eq. 3)
// over the least common denominator, so one division [§4.2, §5]:
//   s = (t_r * t_lb * (t_rf + t_rb) + t_l * t_rb * (t_lf + t_lb))
//       / ((t_l + t_r) * (t_lf + t_lb) * (t_rf + t_rb))
// Every t is a positive distance along a fixed direction: t_lf, t_lb along left_dir to the
// front and back planes, t_rf, t_rb along right_dir, t_l, t_r along edge_dir to the side planes.
inline float wedge_s(const GpuWedge& w, glm::vec3 p) {
    float f = glm::max(-plane_distance(w.front, p), 0.0f);
    float b = glm::max(-plane_distance(w.back, p), 0.0f);
    float l = glm::max(-plane_distance(w.left, p), 0.0f);
    float r = glm::max(-plane_distance(w.right, p), 0.0f);
    float t_lf = f * w.recip.x;
    float t_lb = b * w.recip.y;
    float t_rf = f * w.recip.z;
    float t_rb = b * w.recip.w;
    float t_l = l * w.left_dir.w;
    float t_r = r * w.right_dir.w;
    float den_l = t_lf + t_lb;
    float den_r = t_rf + t_rb;
    float den_side = t_l + t_r;
    float num = t_r * t_lb * den_r + t_l * t_rb * den_l;
    float den = den_side * den_l * den_r;
    if (den > 0.0f) return clamp01(num / den);
    // Degenerate points, all of measure zero: on the edge line itself (f = b = 0, any value is
    // as good as another: the caster is there) or on both side planes at once.
    if (den_l > 0.0f && den_r > 0.0f) return clamp01(0.5f * (t_lb / den_l + t_rb / den_r));
    return 0.5f;
}

// h_w: 1 on the lit side of the wedge's shadow-volume quad plane, 0 on the shadowed side.
inline float quad_side(const GpuWedge& w, glm::vec3 p) {
    return plane_distance(w.quad, p) > 0.0f ? 1.0f : 0.0f;
}

// The region where the wedge corrects the hard shadow: inside its four planes, and on the
// shadow side of its quad also inside its two inner cuts (which only exist next to corner fans,
// see gpu_wedge.hpp).
inline bool wedge_corrects(const GpuWedge& w, glm::vec3 p) {
    return wedge_contains(w, p) &&
           (plane_distance(w.quad, p) > 0.0f ||
            (plane_distance(w.cut_left, p) <= 0.0f && plane_distance(w.cut_right, p) <= 0.0f));
}

// The wedge's correction to the hard shadow at p: s(p) - h(p) where it corrects, 0 elsewhere
// (the §5 fast path: no Eq. 3 for points outside).
inline float wedge_correction(const GpuWedge& w, glm::vec3 p, bool use_falloff) {
    if (!wedge_corrects(w, p)) return 0.0f;
    float s = wedge_s(w, p);
    if (use_falloff) s = falloff(s);
    return s - quad_side(w, p);
}

// The hard shadow volume's count along E -> P through this wedge's quad: -1 when the segment
// crosses the quad from its lit side into the shadow volume, +1 the other way, 0 when it misses.
// The side test is the very predicate quad_side uses, so hard count and correction agree at
// every point. A zero-length (corner) wedge's quad is a ray: it is never crossed.
inline float quad_crossing(const GpuWedge& w, glm::vec3 e, glm::vec3 p) {
    float de = plane_distance(w.quad, e);
    float dp = plane_distance(w.quad, p);
    bool e_lit = de > 0.0f;
    if (e_lit == (dp > 0.0f)) return 0.0f;
    glm::vec3 x = e + (de / (de - dp)) * (p - e);
    if (plane_distance(w.left, x) > 0.0f || plane_distance(w.right, x) > 0.0f ||
        plane_distance(w.edge, x) > 0.0f)
        return 0.0f;
    return e_lit ? -1.0f : 1.0f;
}

// One wedge's contribution to LI along the segment E -> P (either end may be inside the
// wedge; nothing is clipped, so wedges crossing the near plane or containing the camera need no
// special case).
inline float wedge_contribution(const GpuWedge& w, glm::vec3 e, glm::vec3 p, bool use_falloff) {
    return quad_crossing(w, e, p) + wedge_correction(w, p, use_falloff) -
           wedge_correction(w, e, use_falloff);
}

// What the LI pass adds for one wedge at one pixel: camera E, visible scene point P. The camera
// term correction(w, E) lives in the clear value instead (li_clear_value).
inline float pixel_contribution(const GpuWedge& w, glm::vec3 e, glm::vec3 p, bool use_falloff) {
    return quad_crossing(w, e, p) + wedge_correction(w, p, use_falloff);
}

// The sum of all wedges' contributions along E -> P (the GLSL pass does one wedge per fragment
// and lets additive blending sum them).
inline float sum_contributions(const GpuWedge* wedges, uint32_t count, glm::vec3 e, glm::vec3 p,
                               bool use_falloff) {
    float sum = 0.0f;
    for (uint32_t i = 0; i < count; ++i)
        sum += wedge_contribution(wedges[i], e, p, use_falloff);
    return sum;
}

// LI at X, unclamped, from the light centre (lit: outside every wedge, on every quad plane, so
// it crosses no quad: only the corrections at X remain), given the number of light-facing
// caster triangles the segment centre -> X crosses.
inline float eye_visibility(const GpuWedge* wedges, uint32_t count, glm::vec3 x, int cap_crossings,
                            bool use_falloff) {
    float li = 1.0f - float(cap_crossings);
    for (uint32_t i = 0; i < count; ++i)
        li += wedge_correction(wedges[i], x, use_falloff);
    return li;
}

// The LI buffer's clear value for a camera whose segment from the light centre crosses
// `cap_crossings` caps: its hard shadow-volume count 1 - caps. It stays unclamped (a camera
// inside two overlapping umbras starts at -1, and a pixel leaving one of them must still read
// 0); the per-pixel clamp happens after all wedges.
inline float li_clear_value(int cap_crossings) {
    return 1.0f - float(cap_crossings);
}

// What one pixel of the LI pass computes: clear value, plus every wedge's pixel contribution,
// clamped.
inline float segment_visibility(const GpuWedge* wedges, uint32_t count, float clear_value,
                                glm::vec3 e, glm::vec3 p, bool use_falloff) {
    float li = clear_value;
    for (uint32_t i = 0; i < count; ++i)
        li += pixel_contribution(wedges[i], e, p, use_falloff);
    return clamp01(li);
}

// ---------------------------------------------------------------------------------------------
// The paper's entry/exit form, kept as the reference the form above is checked against (they
// agree wherever neighbouring wedges cancel at their shared side planes).

// Clips the parametric segment E + t*d, t in [t0, t1], against one plane (inside: distance <= 0)
// and records which plane the entry and the exit lie on. An empty result has t0 > t1.
inline void clip_segment_plane(glm::vec4 plane, int id, glm::vec3 e, glm::vec3 d, float& t0,
                               float& t1, int& enter, int& leave) {
    float dist = plane_distance(plane, e); // > 0: E is outside this plane
    float rate = glm::dot(glm::vec3(plane), d);
    if (rate < 0.0f) { // moving inwards: the crossing is an entry
        float t = -dist / rate;
        if (t > t0) {
            t0 = t;
            enter = id;
        }
    } else if (rate > 0.0f) { // moving outwards: the crossing is an exit
        float t = -dist / rate;
        if (t < t1) {
            t1 = t;
            leave = id;
        }
    } else if (dist > 0.0f) { // parallel to the plane and outside it: no intersection
        t0 = 1.0f;
        t1 = 0.0f;
    }
}

// The value of s at an endpoint of the clipped segment: a constant on the front and back planes
// [§5], Eq. 3 elsewhere; with skip_shared_sides, 0 on side planes (the paper's cancellation).
inline float paper_endpoint_s(const GpuWedge& w, int plane, glm::vec3 p, bool use_falloff,
                              bool skip_shared_sides) {
    if (plane == kPlaneFront) return 1.0f;
    if (plane == kPlaneBack) return 0.0f;
    if (skip_shared_sides && plane != kPlaneNone) return 0.0f;
    float s = wedge_s(w, p);
    return use_falloff ? falloff(s) : s;
}

// [§4 pseudocode, lines 4-10, without the factor 255] s(p_i) - s(p_f). A zero-thickness wedge
// (radius 0) still reports its crossing: t0 == t1 is not empty.
inline float wedge_contribution_paper(const GpuWedge& w, glm::vec3 e, glm::vec3 p, bool use_falloff,
                                      bool skip_shared_sides) {
    glm::vec3 d = p - e;
    float t0 = 0.0f;
    float t1 = 1.0f;
    int enter = kPlaneNone;
    int leave = kPlaneNone;
    clip_segment_plane(w.front, kPlaneFront, e, d, t0, t1, enter, leave);
    clip_segment_plane(w.back, kPlaneBack, e, d, t0, t1, enter, leave);
    clip_segment_plane(w.left, kPlaneLeft, e, d, t0, t1, enter, leave);
    clip_segment_plane(w.right, kPlaneRight, e, d, t0, t1, enter, leave);
    if (t0 > t1) return 0.0f;
    glm::vec3 p_f = enter == kPlaneNone ? e : e + t0 * d;
    glm::vec3 p_i = leave == kPlaneNone ? p : e + t1 * d;
    float s_f = paper_endpoint_s(w, enter, p_f, use_falloff, skip_shared_sides);
    float s_i = paper_endpoint_s(w, leave, p_i, use_falloff, skip_shared_sides);
    return s_i - s_f;
}

inline float sum_contributions_paper(const GpuWedge* wedges, uint32_t count, glm::vec3 e,
                                     glm::vec3 p, bool use_falloff, bool skip_shared_sides) {
    float sum = 0.0f;
    for (uint32_t i = 0; i < count; ++i)
        sum += wedge_contribution_paper(wedges[i], e, p, use_falloff, skip_shared_sides);
    return sum;
}

} // namespace penumbra::shadow::li
