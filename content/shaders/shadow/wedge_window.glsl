// The LI pass's per-fragment form of wedge_eval.glsl. The vertex shader moves every plane a
// fragment needs to window space, so it is evaluated on x = (gl_FragCoord.xy, scene depth, 1)
// with three multiply-adds and the fragment never reconstructs its world position (on llvmpipe
// the inverse view-projection's sixteen uniform loads per fragment cost more than the wedge).
// A window-space plane's value is the world distance times 1/clip_w, positive for every
// visible point: signs are unchanged and Eq. 2-3 is homogeneous of degree 0 in the distances,
// so the results are wedge_eval.glsl's up to rounding. The quad crossing needs no segment-plane
// intersection either: E -> P crosses the quad exactly when P is on the far side of its plane and
// inside the three planes through E and the quad's boundary lines (its edge and the two sides).
#pragma once
#include "wedge_eval.glsl"

// Eleven vec4s: on llvmpipe a triangle's flat inputs cost per 4x4 block it touches, whether or
// not the depth test keeps a fragment, so Eq. 2-3's reciprocals are folded into the planes.
struct WindowWedge {
    // Window-space planes, outward like GpuWedge's; front scaled by recip.x, back by recip.y,
    // left by left_dir.w, right by right_dir.w, so their values are Eq. 2-3's t directly.
    vec4 front, back, left, right;
    vec4 quad, cut_left, cut_right;          // window-space planes
    vec4 cross_left, cross_right, cross_edge; // > 0: E -> P leaves the quad past that boundary
    // x: recip.z / recip.x (t_rf = t_lf x), its sign + when E is on the quad's lit side;
    // y: recip.w / recip.y (t_rb = t_lb y); z, w: the pass's k (255 or 255/n) and the mix 255/n.
    vec4 extra;
};

// World plane -> window space: the plane as a row vector times window_to_world.
vec4 window_plane(vec4 plane, mat4 window_to_world) { return plane * window_to_world; }

// The plane through the eye E and the line where `quad` meets `side` (both world planes),
// signed > 0 where E -> P crosses the quad's plane beyond that line: the member of the pencil
// dq(E)·side − ds(E)·quad vanishes at E, and on the quad's plane its sign is dq(E)'s times side's.
vec4 crossing_plane(vec4 quad, vec4 side, vec3 e) {
    float dq = plane_distance(quad, e), ds = plane_distance(side, e);
    return (dq > 0.0 ? 1.0 : -1.0) * (dq * side - ds * quad);
}

WindowWedge window_wedge(GpuWedge w, vec3 e, mat4 window_to_world, float scale,
                         float mix_scale) {
    WindowWedge o;
    o.front = window_plane(w.front * w.recip.x, window_to_world);
    o.back = window_plane(w.back * w.recip.y, window_to_world);
    o.left = window_plane(w.left * w.left_dir.w, window_to_world);
    o.right = window_plane(w.right * w.right_dir.w, window_to_world);
    o.quad = window_plane(w.quad, window_to_world);
    o.cut_left = window_plane(w.cut_left, window_to_world);
    o.cut_right = window_plane(w.cut_right, window_to_world);
    o.cross_left = window_plane(crossing_plane(w.quad, w.left, e), window_to_world);
    o.cross_right = window_plane(crossing_plane(w.quad, w.right, e), window_to_world);
    o.cross_edge = window_plane(crossing_plane(w.quad, w.edge, e), window_to_world);
    // The reciprocals are positive (safe_recip): the sign can carry E's side of the quad.
    float e_side = plane_distance(w.quad, e) > 0.0 ? 1.0 : -1.0;
    o.extra = vec4(e_side * w.recip.z / w.recip.x, w.recip.w / w.recip.y, scale, mix_scale);
    return o;
}

float window_distance(vec4 plane, vec3 x) { return dot(plane.xyz, x) + plane.w; }

// wedge_corrects / wedge_correction / quad_crossing of wedge_eval.glsl at window point x.
bool window_corrects(WindowWedge w, vec3 x) {
    return window_distance(w.front, x) <= 0.0 && window_distance(w.back, x) <= 0.0 &&
           window_distance(w.left, x) <= 0.0 && window_distance(w.right, x) <= 0.0 &&
           (window_distance(w.quad, x) > 0.0 ||
            (window_distance(w.cut_left, x) <= 0.0 && window_distance(w.cut_right, x) <= 0.0));
}

float window_correction(WindowWedge w, vec3 x, bool use_falloff) {
    if (!window_corrects(w, x)) return 0.0;
    // Inside, every distance is <= 0: Eq. 2-3's clamps at 0 do nothing.
    float t_lf = -window_distance(w.front, x), t_lb = -window_distance(w.back, x);
    float s = wedge_s_t(t_lf, t_lb, t_lf * abs(w.extra.x), t_lb * w.extra.y,
                        -window_distance(w.left, x), -window_distance(w.right, x));
    if (use_falloff) s = falloff(s);
    return s - (window_distance(w.quad, x) > 0.0 ? 1.0 : 0.0);
}

float window_quad_crossing(WindowWedge w, vec3 x) {
    bool e_lit = w.extra.x > 0.0;
    if (e_lit == (window_distance(w.quad, x) > 0.0)) return 0.0;
    if (window_distance(w.cross_left, x) > 0.0 || window_distance(w.cross_right, x) > 0.0 ||
        window_distance(w.cross_edge, x) > 0.0)
        return 0.0;
    return e_lit ? -1.0 : 1.0;
}
