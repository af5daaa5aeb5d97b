// The LI evaluation of penumbra wedges [§4, Eq. 2-3, §5]: a port of
// modules/shadow/include/penumbra/shadow/li_eval.hpp, function by function and value for value
// (the specification; tests compare the two).
// Planes are (n, d) with n pointing out of the wedge: inside means every distance <= 0.
#pragma once

struct GpuWedge {
    vec4 front, back, left, right; // planes
    vec4 quad, edge;               // the hard shadow-volume quad's plane and its edge plane
    vec4 cut_left, cut_right;      // inner cuts next to corner fans
    vec4 left_dir;                 // xyz side direction, w = 1/|dot(left.n, edge_dir)|
    vec4 right_dir;                // xyz side direction, w = 1/|dot(right.n, edge_dir)|
    vec4 edge_dir;                 // xyz unit edge direction, w = kind
    vec4 recip;                    // 1/|front.n·left_dir|, 1/|back.n·left_dir|,
                                   // 1/|front.n·right_dir|, 1/|back.n·right_dir|
};

const int PLANE_NONE = -1;
const int PLANE_FRONT = 0;
const int PLANE_BACK = 1;
const int PLANE_LEFT = 2;
const int PLANE_RIGHT = 3;

float plane_distance(vec4 plane, vec3 p) { return dot(plane.xyz, p) + plane.w; }

// [§4.2] s' = 3s^2 - 2s^3 (Parker et al.)
float falloff(float s) { return s * s * (3.0 - 2.0 * s); }

// Eq. 2-3 over the least common denominator: one division per evaluation [§5]; every t is a
// plane distance (f, b, l, r: front, back, left, right, each clamped at 0 inside) times a
// reciprocal precomputed per wedge (recip as GpuWedge's, side = left_dir.w, right_dir.w). The
// result is homogeneous of degree 0 in the distances: scaled by a common positive factor (the
// window-space planes of wedge_window.glsl) it does not change.
float wedge_s_t(float t_lf, float t_lb, float t_rf, float t_rb, float t_l, float t_r) {
    float den_l = t_lf + t_lb;
    float den_r = t_rf + t_rb;
    float den_side = t_l + t_r;
    float num = t_r * t_lb * den_r + t_l * t_rb * den_l;
    float den = den_side * den_l * den_r;
    // li_eval.hpp's three cases by selects: on llvmpipe an `if` runs both sides under masks
    // anyway, and the masks cost more than the arithmetic.
    float s = clamp(num / den, 0.0, 1.0);
    float s_line = clamp(0.5 * (t_lb / den_l + t_rb / den_r), 0.0, 1.0);
    return den > 0.0 ? s : (den_l > 0.0 && den_r > 0.0 ? s_line : 0.5);
}

float wedge_s_from(float f, float b, float l, float r, vec4 recip, vec2 side) {
    return wedge_s_t(f * recip.x, b * recip.y, f * recip.z, b * recip.w, l * side.x, r * side.y);
}

float wedge_s(GpuWedge w, vec3 p) {
    return wedge_s_from(max(-plane_distance(w.front, p), 0.0), max(-plane_distance(w.back, p), 0.0),
                        max(-plane_distance(w.left, p), 0.0), max(-plane_distance(w.right, p), 0.0),
                        w.recip, vec2(w.left_dir.w, w.right_dir.w));
}

bool wedge_contains(GpuWedge w, vec3 p) {
    return plane_distance(w.front, p) <= 0.0 && plane_distance(w.back, p) <= 0.0 &&
           plane_distance(w.left, p) <= 0.0 && plane_distance(w.right, p) <= 0.0;
}

// 1 on the lit side of the wedge's shadow-volume quad plane, 0 on the shadowed side.
float quad_side(GpuWedge w, vec3 p) { return plane_distance(w.quad, p) > 0.0 ? 1.0 : 0.0; }

// Where the wedge corrects the hard shadow: inside its four planes and, on the shadow side of
// its quad, inside its inner cuts.
bool wedge_corrects(GpuWedge w, vec3 p) {
    return wedge_contains(w, p) &&
           (plane_distance(w.quad, p) > 0.0 ||
            (plane_distance(w.cut_left, p) <= 0.0 && plane_distance(w.cut_right, p) <= 0.0));
}

// s(p) - h(p) where the wedge corrects, 0 elsewhere (§5: Eq. 3 only for points inside).
float wedge_correction(GpuWedge w, vec3 p, bool use_falloff) {
    if (!wedge_corrects(w, p)) return 0.0;
    float s = wedge_s(w, p);
    if (use_falloff) s = falloff(s);
    return s - quad_side(w, p);
}

// The hard shadow volume's count along E -> P through this wedge's quad: -1 into the volume,
// +1 out of it, 0 when the segment misses the quad.
float quad_crossing(GpuWedge w, vec3 e, vec3 p) {
    float de = plane_distance(w.quad, e);
    float dp = plane_distance(w.quad, p);
    bool e_lit = de > 0.0;
    if (e_lit == (dp > 0.0)) return 0.0;
    vec3 x = e + (de / (de - dp)) * (p - e);
    if (plane_distance(w.left, x) > 0.0 || plane_distance(w.right, x) > 0.0 ||
        plane_distance(w.edge, x) > 0.0)
        return 0.0;
    return e_lit ? -1.0 : 1.0;
}

// What the LI pass adds for one wedge at one pixel (camera E, scene point P); the camera's own
// terms live in the clear value.
float pixel_contribution(GpuWedge w, vec3 e, vec3 p, bool use_falloff) {
    return quad_crossing(w, e, p) + wedge_correction(w, p, use_falloff);
}

// ---- The paper's entry/exit form (§4 pseudocode), kept as the reference ----
// [§5] constants on the front (1) and back (0) planes; Eq. 3 elsewhere.
float wedge_endpoint_s(GpuWedge w, int plane, vec3 p, bool use_falloff) {
    if (plane == PLANE_FRONT) return 1.0;
    if (plane == PLANE_BACK) return 0.0;
    float s = wedge_s(w, p);
    return use_falloff ? falloff(s) : s;
}

void clip_segment_plane(vec4 plane, int id, vec3 e, vec3 d, inout float t0, inout float t1,
                        inout int enter, inout int leave) {
    float dist = plane_distance(plane, e);
    float rate = dot(plane.xyz, d);
    if (rate < 0.0) {
        float t = -dist / rate;
        if (t > t0) { t0 = t; enter = id; }
    } else if (rate > 0.0) {
        float t = -dist / rate;
        if (t < t1) { t1 = t; leave = id; }
    } else if (dist > 0.0) {
        t0 = 1.0;
        t1 = 0.0;
    }
}

// One wedge's contribution along the segment E -> P [§4 pseudocode lines 4-10, before x255]:
// the paper's form; pixel_contribution above is what the pass uses (no sliver leaks).
// s(p_i) - s(p_f), the segment clipped analytically (camera inside the wedge, near plane: no
// special case).
float wedge_contribution_paper(GpuWedge w, vec3 e, vec3 p, bool use_falloff) {
    vec3 d = p - e;
    float t0 = 0.0;
    float t1 = 1.0;
    int enter = PLANE_NONE;
    int leave = PLANE_NONE;
    clip_segment_plane(w.front, PLANE_FRONT, e, d, t0, t1, enter, leave);
    clip_segment_plane(w.back, PLANE_BACK, e, d, t0, t1, enter, leave);
    clip_segment_plane(w.left, PLANE_LEFT, e, d, t0, t1, enter, leave);
    clip_segment_plane(w.right, PLANE_RIGHT, e, d, t0, t1, enter, leave);
    if (t0 > t1) return 0.0;
    vec3 p_f = enter == PLANE_NONE ? e : e + t0 * d;
    vec3 p_i = leave == PLANE_NONE ? p : e + t1 * d;
    return wedge_endpoint_s(w, leave, p_i, use_falloff) - wedge_endpoint_s(w, enter, p_f, use_falloff);
}
