// The exact method's per-point edge test, a port of modules/shadow/src/exact.cpp (the model;
// tests compare the two): the light's frame at a scene point and one potential silhouette edge
// projected from it into the light's unit disk.
#pragma once

struct ExactEdge {
    vec4 a, b, plane_fwd, plane_back;
};

// w towards the light's centre, t1 and t2 across it; the light disk's radius in the gnomonic
// plane at unit distance is tan_theta.
struct LightFrame {
    vec3 w, t1, t2;
    float dist, tan_theta, sin_theta;
};

bool light_frame(vec3 p, vec4 light, out LightFrame f) {
    vec3 rel = light.xyz - p;
    f.dist = length(rel);
    if (!(f.dist > light.w * 1.000001) || light.w <= 0.0) return false;
    f.w = rel / f.dist;
    vec3 ref = abs(f.w.x) < 0.9 ? vec3(1, 0, 0) : vec3(0, 0, 1);
    f.t1 = normalize(ref - dot(ref, f.w) * f.w);
    f.t2 = cross(f.w, f.t1);
    f.sin_theta = light.w / f.dist;
    f.tan_theta = f.sin_theta / sqrt(1.0 - f.sin_theta * f.sin_theta);
    return true;
}

// The scene point a pixel shows. Not lifted off its surface: a lift towards the eye moves the
// point out of the hard volume where its quads graze the surface (a terminator), and measured
// against the reference it doubles the error there (README "exact").
// `window_to_world` is frame.glsl's (the list pass gets it as a flat input).
vec3 exact_point(mat4 window_to_world, vec2 frag, float depth) {
    return world_from_window(window_to_world, frag, depth);
}

// How far behind its plane, as a fraction of the light's distance, a triangle must be to face
// away from a point.
const float kExactBehind = 1e-5;

float cross2(vec2 a, vec2 b) { return a.x * b.y - a.y * b.x; }

struct ProjectedEdge {
    vec2 x0, x1;
    float o;       // sign of cross2(x0, x1)
    int k;         // beta_fwd - beta_back: which triangle faces away from p
    int delta;     // the change of D for samples behind the edge (-k o)
    bool full;     // both ends outside the disk: a full chord
    float line_distance;
};

// One entry of a pixel's list: the edge's index in the light's edges and the next node
// (kExactEnd ends the list). Two words: llvmpipe stores each word of a node in its own loop over
// the lanes, run for every fragment whether or not it pushes, so the resolve projects the edge
// again instead of reading its projection from here.
const uint kExactEnd = 0xffffffffu;
struct ExactNode {
    uint edge;
    uint link;
};

// False when the edge changes no sample's count at p: not a silhouette from p (k = 0), not
// between p and the light, or its projection misses the light.
bool exact_project(ExactEdge e, vec3 p, LightFrame f, out ProjectedEdge q) {
    // A triangle faces away from p only beyond a hair behind its plane: p on a surface stays in
    // front of its own triangle (exact.cpp: kBehindEpsilon).
    float eps = -kExactBehind * f.dist;
    int k = int(dot(e.plane_fwd.xyz, p) + e.plane_fwd.w < eps) -
            int(dot(e.plane_back.xyz, p) + e.plane_back.w < eps);
    if (k == 0) return false;
    vec3 r0 = e.a.xyz - p, r1 = e.b.xyz - p;
    float z0 = dot(r0, f.w), z1 = dot(r1, f.w);
    float zmin = 1e-5 * f.dist;
    if (z0 < zmin && z1 < zmin) return false;
    if (z0 < zmin || z1 < zmin) {
        vec3 x = r0 + ((zmin - z0) / (z1 - z0)) * (r1 - r0);
        if (z0 < zmin) { r0 = x; z0 = zmin; } else { r1 = x; z1 = zmin; }
    }
    if (z0 > f.dist && z1 > f.dist) return false;
    if (z0 > f.dist || z1 > f.dist) {
        vec3 x = r0 + ((f.dist - z0) / (z1 - z0)) * (r1 - r0);
        if (z0 > f.dist) { r0 = x; z0 = f.dist; } else { r1 = x; z1 = f.dist; }
    }
    q.x0 = vec2(dot(r0, f.t1), dot(r0, f.t2)) / (z0 * f.tan_theta);
    q.x1 = vec2(dot(r1, f.t1), dot(r1, f.t2)) / (z1 * f.tan_theta);
    vec2 d = q.x1 - q.x0;
    float len2 = dot(d, d);
    float t = len2 > 0.0 ? clamp(-dot(q.x0, d) / len2, 0.0, 1.0) : 0.0;
    vec2 nearest = q.x0 + t * d;
    if (dot(nearest, nearest) >= 1.0) return false;
    float c = cross2(q.x0, q.x1);
    if (c == 0.0) return false; // its plane holds the axis: a measure-zero set of samples
    q.o = c > 0.0 ? 1.0 : -1.0;
    q.k = k;
    q.delta = -k * int(q.o);
    q.full = dot(q.x0, q.x0) > 1.0 && dot(q.x1, q.x1) > 1.0;
    q.line_distance = abs(c) / sqrt(len2);
    return true;
}
