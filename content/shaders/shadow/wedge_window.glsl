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

// Ten vec4s: on llvmpipe a triangle's flat inputs cost per 4x4 block it touches, whether or not
// the depth test keeps a fragment, so Eq. 2-3's reciprocals are folded into the planes and the
// three planes through the eye, which hold every pixel's ray (no depth term in window space), are
// packed three floats each.
struct WindowWedge {
    // Window-space planes, outward like GpuWedge's; front scaled by recip.x, back by recip.y,
    // left by left_dir.w, right by right_dir.w, so their values are Eq. 2-3's t directly.
    vec4 front, back, left, right;
    vec4 quad, cut_left, cut_right; // window-space planes
    // The planes through E and the quad's side and edge lines, (a, b, d) of a·x + b·y + d, > 0
    // where E -> P leaves the quad past that boundary: left = cross0.xyz, right = (cross0.w,
    // cross1.xy), edge = (cross1.zw, cross2.x). cross2.y: recip.z / recip.x (t_rf = t_lf y), its
    // sign + when E is on the quad's lit side; cross2.z: recip.w / recip.y (t_rb = t_lb z).
    vec4 cross0, cross1, cross2;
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

WindowWedge window_wedge(GpuWedge w, vec3 e, mat4 window_to_world) {
    WindowWedge o;
    o.front = window_plane(w.front * w.recip.x, window_to_world);
    o.back = window_plane(w.back * w.recip.y, window_to_world);
    o.left = window_plane(w.left * w.left_dir.w, window_to_world);
    o.right = window_plane(w.right * w.right_dir.w, window_to_world);
    o.quad = window_plane(w.quad, window_to_world);
    o.cut_left = window_plane(w.cut_left, window_to_world);
    o.cut_right = window_plane(w.cut_right, window_to_world);
    vec4 l = window_plane(crossing_plane(w.quad, w.left, e), window_to_world);
    vec4 r = window_plane(crossing_plane(w.quad, w.right, e), window_to_world);
    vec4 g = window_plane(crossing_plane(w.quad, w.edge, e), window_to_world);
    // The reciprocals are positive (safe_recip): the sign can carry E's side of the quad.
    float e_side = plane_distance(w.quad, e) > 0.0 ? 1.0 : -1.0;
    o.cross0 = vec4(l.xyw, r.x);
    o.cross1 = vec4(r.yw, g.xy);
    o.cross2 = vec4(g.w, e_side * w.recip.z / w.recip.x, w.recip.w / w.recip.y, 0.0);
    return o;
}

float window_distance(vec4 plane, vec3 x) { return dot(plane.xyz, x) + plane.w; }

// The wedge's plane values at a window point, each evaluated once.
struct WindowPoint {
    float quad, front, back, left, right, cut_left, cut_right;
};

WindowPoint window_point(WindowWedge w, vec3 x) {
    WindowPoint d;
    d.quad = window_distance(w.quad, x);
    d.front = window_distance(w.front, x);
    d.back = window_distance(w.back, x);
    d.left = window_distance(w.left, x);
    d.right = window_distance(w.right, x);
    d.cut_left = window_distance(w.cut_left, x);
    d.cut_right = window_distance(w.cut_right, x);
    return d;
}

// wedge_corrects / wedge_correction / quad_crossing of wedge_eval.glsl at window point x, their
// cases chosen by selects: on llvmpipe an `if` runs its body under a mask whether or not a lane
// takes it, and the masks cost more than the arithmetic they would skip (3-5 % of the pass).
bool window_corrects(WindowPoint d) {
    return d.front <= 0.0 && d.back <= 0.0 && d.left <= 0.0 && d.right <= 0.0 &&
           (d.quad > 0.0 || (d.cut_left <= 0.0 && d.cut_right <= 0.0));
}

float window_correction(WindowWedge w, WindowPoint d, bool use_falloff) {
    // Inside, every distance is <= 0: Eq. 2-3's clamps at 0 do nothing.
    float s = wedge_s_t(-d.front, -d.back, -d.front * abs(w.cross2.y), -d.back * w.cross2.z,
                        -d.left, -d.right);
    if (use_falloff) s = falloff(s);
    return window_corrects(d) ? s - (d.quad > 0.0 ? 1.0 : 0.0) : 0.0;
}

float window_quad_crossing(WindowWedge w, WindowPoint d, vec3 x) {
    bool e_lit = w.cross2.y > 0.0;
    bool past_left = dot(w.cross0.xy, x.xy) + w.cross0.z > 0.0;
    bool past_right = dot(vec2(w.cross0.w, w.cross1.x), x.xy) + w.cross1.y > 0.0;
    bool past_edge = dot(w.cross1.zw, x.xy) + w.cross2.x > 0.0;
    bool crosses = e_lit != (d.quad > 0.0) && !past_left && !past_right && !past_edge;
    return crosses ? (e_lit ? -1.0 : 1.0) : 0.0;
}
