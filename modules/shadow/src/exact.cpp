// The exact method's CPU half: potential silhouette edges, the depth-complexity model of V, its
// ray-cast reference and the edges' influence regions for the GPU pass's lists.
#include "penumbra/shadow/exact.hpp"

#include "penumbra/shadow/frame.hpp"
#include "penumbra/shadow/hull.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace penumbra::shadow {

namespace {

// +1: the triangle faces every point of the sphere; -1: none; 0: some.
int sphere_facing(glm::vec4 plane, const ShadowLight& light) {
    const float len = glm::length(glm::vec3(plane));
    if (!(len > 0.0f)) return -1; // zero area: never an occluder
    const float d = glm::dot(glm::vec3(plane), light.centre) + plane.w;
    if (d > light.radius * len) return 1;
    if (d < -light.radius * len) return -1;
    return 0;
}

glm::vec4 unit_plane(const TrianglePlanes& planes, uint32_t t) {
    const glm::vec3 n(planes.nx[t], planes.ny[t], planes.nz[t]);
    const float len = glm::length(n);
    if (!(len > 0.0f)) return glm::vec4(0.0f);
    return glm::vec4(n / len, planes.d[t] / len);
}

float plane_at(glm::vec4 plane, glm::vec3 p) {
    return glm::dot(glm::vec3(plane), p) + plane.w;
}

float cross2(glm::vec2 a, glm::vec2 b) {
    return a.x * b.y - a.y * b.x;
}

// How far behind its plane, as a fraction of the light's distance, a triangle must be to face
// away from a point (exact_eval.glsl: kExactBehind).
constexpr float kBehindEpsilon = 1e-5f;

// The frame samples are laid out in: w towards the light's centre, t1 and t2 across it. A fixed
// reference direction (x, or z where w is close to x) makes it turn smoothly with w.
struct LightFrame {
    glm::vec3 w, t1, t2;
    float distance = 0.0f;
    float tan_theta = 0.0f; // the light disk's radius in the gnomonic plane at unit distance
    float theta = 0.0f;
};

// Two unit directions square to unit w and to each other, from the fixed reference direction.
void across(glm::vec3 w, glm::vec3& t1, glm::vec3& t2) {
    const glm::vec3 ref = std::abs(w.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1);
    t1 = glm::normalize(ref - glm::dot(ref, w) * w);
    t2 = glm::cross(w, t1);
}

bool light_frame(glm::vec3 p, const ShadowLight& light, LightFrame& f) {
    const glm::vec3 rel = light.centre - p;
    f.distance = glm::length(rel);
    if (!(f.distance > light.radius * 1.000001f) || light.radius <= 0.0f) return false;
    f.w = rel / f.distance;
    across(f.w, f.t1, f.t2);
    const float s = light.radius / f.distance;
    f.theta = std::asin(s);
    f.tan_theta = s / std::sqrt(1.0f - s * s);
    return true;
}

// One edge seen from p in unit-disk coordinates (the light's disk has radius 1).
struct ProjectedEdge {
    glm::vec2 x0, x1;
    float orientation = 0.0f; // sign of cross2(x0, x1)
    int delta = 0;            // the change of D for samples behind the edge
    bool full = false;        // both ends outside the disk: a full chord
    float line_distance = 0;  // the edge line's distance from the disk's centre
};

// False when the edge does not change any sample's count at p.
//
// Why -k·o. Seen from p, a triangle T traversing the edge a -> b lies on the left of the directed
// projected line a' -> b' when it faces p (its winding is kept), on the right when not; one
// traversing b -> a the other way round. The path from the centre's projection to a sample q'
// that crosses the segment a'b' leaves the side of the centre, so D changes by (occluders on q's
// side) - (occluders on the centre's side). Only triangles facing away from p occlude (they face
// the samples behind them), and for those the sums give -k·o with k = β_fwd - β_back and o the
// side of the centre, sign(cross(a', b')) (in the light's frame at p, (t1, t2, w) right-handed).
bool project_edge(const GpuExactEdge& e, glm::vec3 p, const LightFrame& f, ProjectedEdge& out) {
    // A triangle faces away from p only beyond a hair behind its plane: p on a surface (a pixel's
    // point) stays in front of its own triangle whatever the rounding of its reconstruction.
    const float eps = -kBehindEpsilon * f.distance;
    const int k = int(plane_at(e.plane_fwd, p) < eps) - int(plane_at(e.plane_back, p) < eps);
    if (k == 0) return false;
    glm::vec3 r0 = glm::vec3(e.a) - p, r1 = glm::vec3(e.b) - p;
    float z0 = glm::dot(r0, f.w), z1 = glm::dot(r1, f.w);
    // Only what lies between p and the light occludes it: clip to depths (zmin, distance).
    const float zmin = 1e-5f * f.distance, zmax = f.distance;
    auto clip = [&](float lo, bool keep_above) {
        const bool in0 = keep_above ? z0 >= lo : z0 <= lo, in1 = keep_above ? z1 >= lo : z1 <= lo;
        if (!in0 && !in1) return false;
        if (in0 != in1) {
            const float s = (lo - z0) / (z1 - z0);
            const glm::vec3 x = r0 + s * (r1 - r0);
            (in0 ? r1 : r0) = x;
            (in0 ? z1 : z0) = lo;
        }
        return true;
    };
    if (!clip(zmin, true) || !clip(zmax, false)) return false;
    const float scale0 = 1.0f / (z0 * f.tan_theta), scale1 = 1.0f / (z1 * f.tan_theta);
    out.x0 = glm::vec2(glm::dot(r0, f.t1), glm::dot(r0, f.t2)) * scale0;
    out.x1 = glm::vec2(glm::dot(r1, f.t1), glm::dot(r1, f.t2)) * scale1;
    const glm::vec2 d = out.x1 - out.x0;
    const float len2 = glm::dot(d, d);
    const float t = len2 > 0.0f ? std::clamp(-glm::dot(out.x0, d) / len2, 0.0f, 1.0f) : 0.0f;
    const glm::vec2 nearest = out.x0 + t * d;
    if (glm::dot(nearest, nearest) >= 1.0f) return false; // misses the light
    const float c = cross2(out.x0, out.x1);
    if (c == 0.0f) return false; // its plane holds the axis: a measure-zero set of samples
    out.orientation = c > 0.0f ? 1.0f : -1.0f;
    out.delta = -k * int(out.orientation);
    out.full = glm::dot(out.x0, out.x0) > 1.0f && glm::dot(out.x1, out.x1) > 1.0f;
    out.line_distance = std::abs(c) / std::sqrt(len2);
    return true;
}

// The path from the disk's centre to g crosses the projected edge.
bool behind(const ProjectedEdge& e, glm::vec2 g) {
    const float o = e.orientation;
    return o * cross2(e.x0, g) >= 0.0f && o * cross2(g, e.x1) >= 0.0f &&
           o * cross2(e.x1 - e.x0, g - e.x0) < 0.0f;
}

// Solid-angle weight of unit-disk sample g: dΩ = dA / (1 + |x|²)^(3/2) in the gnomonic plane.
float sample_weight(glm::vec2 g, float tan_theta) {
    const float q = 1.0f + tan_theta * tan_theta * glm::dot(g, g);
    return 1.0f / (q * std::sqrt(q));
}

glm::vec3 sample_direction(const LightFrame& f, glm::vec2 g) {
    return glm::normalize(f.w + f.tan_theta * (g.x * f.t1 + g.y * f.t2));
}

} // namespace

void potential_silhouette_edges(const MeshAdjacency& adj, std::span<const glm::vec3> positions,
                                const TrianglePlanes& planes, const ShadowLight& light,
                                std::vector<GpuExactEdge>& out) {
    auto facing = [&](uint32_t t) {
        return t >= adj.triangle_count ? -1 : sphere_facing(unit_plane(planes, t), light);
    };
    auto plane = [&](uint32_t t) {
        return t >= adj.triangle_count ? glm::vec4(0.0f) : unit_plane(planes, t);
    };
    auto point = [&](uint32_t welded) {
        return glm::vec4(positions[adj.position_index(welded)], 0);
    };
    for (size_t e = 0; e < adj.edge_v0.size(); ++e) {
        const uint32_t tf = adj.edge_tri_fwd[e], tb = adj.edge_tri_back[e];
        const int ff = facing(tf), fb = facing(tb);
        if (ff == fb && ff != 0) continue; // both face the whole light the same way
        out.push_back({point(adj.edge_v0[e]), point(adj.edge_v1[e]), plane(tf), plane(tb)});
    }
    for (const GeneralEdge& g : adj.general_edges)
        for (uint32_t i = 0; i < g.count; ++i) {
            const EdgeIncidence& inc = adj.general_incidence[g.first + i];
            if (facing(inc.triangle) < 0) continue; // never an occluder of this light
            const glm::vec4 pl = plane(inc.triangle);
            out.push_back({point(g.v0), point(g.v1), inc.forward ? pl : glm::vec4(0.0f),
                           inc.forward ? glm::vec4(0.0f) : pl});
        }
}

glm::vec2 exact_disk_sample(int k, int n) {
    constexpr double kGolden = 2.399963229728653; // π (3 - √5)
    const double r = std::sqrt((double(k) + 0.5) / double(n));
    const double phi = double(k) * kGolden;
    return glm::vec2(float(r * std::cos(phi)), float(r * std::sin(phi)));
}

double exact_segment_fraction(double delta, double theta) {
    if (!(delta < theta)) return 0.0;
    if (theta < kExactPlanarTheta) {
        // The flat disk's segment, to O(theta^2): the cap formula below is a difference of
        // nearly equal terms there, and 1 - cos(theta) rounds to 0 (a NaN for tiny lights).
        const double x = std::clamp(std::tan(delta) / std::tan(theta), 0.0, 1.0);
        return std::clamp((std::acos(x) - x * std::sqrt(1.0 - x * x)) / std::numbers::pi, 0.0, 0.5);
    }
    const double s = std::sin(0.5 * theta);
    const double cap = 4.0 * std::numbers::pi * s * s; // 2 pi (1 - cos theta)
    const double seg =
        2.0 *
        (std::acos(std::clamp(std::sin(delta) / std::sin(theta), -1.0, 1.0)) -
         std::cos(theta) * std::acos(std::clamp(std::tan(delta) / std::tan(theta), -1.0, 1.0)));
    return std::clamp(seg / cap, 0.0, 0.5);
}

float exact_visibility(glm::vec3 p, const ShadowLight& light, std::span<const GpuExactEdge> edges,
                       int h, const ExactOptions& options) {
    LightFrame f;
    if (!light_frame(p, light, f)) return h <= 0 ? 1.0f : 0.0f;
    const int n = std::clamp(options.samples, kExactMinSamples, kExactMaxSamples);
    int counts[kExactMaxSamples];
    std::fill(counts, counts + n, h);
    int crossing = 0;
    ProjectedEdge e, only;
    for (const GpuExactEdge& edge : edges) {
        if (!project_edge(edge, p, f, e)) continue;
        ++crossing;
        only = e;
        for (int k = 0; k < n; ++k)
            if (behind(e, exact_disk_sample(k, n))) counts[k] += e.delta;
    }
    // No depth complexity is below zero: where a count is, h was (the hard count's quads graze
    // the surface at a terminator and may miss it), and every sample is lifted until none is.
    if (crossing == 0) return h <= 0 ? 1.0f : 0.0f;
    if (options.closed_form && crossing == 1 && only.full) {
        const double frac =
            exact_segment_fraction(std::atan(only.line_distance * f.tan_theta), f.theta);
        const int low = std::min(h, h + only.delta), hh = low < 0 ? h - low : h;
        return float((hh == 0 ? 1.0 - frac : 0.0) + (hh + only.delta == 0 ? frac : 0.0));
    }
    const int low = *std::min_element(counts, counts + n);
    if (low < 0)
        for (int k = 0; k < n; ++k)
            counts[k] -= low;
    double lit = 0.0, total = 0.0;
    for (int k = 0; k < n; ++k) {
        const float wk = sample_weight(exact_disk_sample(k, n), f.tan_theta);
        total += wk;
        if (counts[k] == 0) lit += wk;
    }
    return float(lit / total);
}

namespace {

// Segment p -> q (open) against a triangle (Möller-Trumbore, double).
bool segment_hits_triangle(glm::dvec3 p, glm::dvec3 q, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
    const glm::dvec3 d = q - p, e1 = b - a, e2 = c - a;
    const glm::dvec3 pv = glm::cross(d, e2);
    const double det = glm::dot(e1, pv);
    if (det == 0.0) return false;
    const double inv = 1.0 / det;
    const glm::dvec3 tv = p - a;
    const double u = glm::dot(tv, pv) * inv;
    if (u < 0.0 || u > 1.0) return false;
    const glm::dvec3 qv = glm::cross(tv, e1);
    const double v = glm::dot(d, qv) * inv;
    if (v < 0.0 || u + v > 1.0) return false;
    const double t = glm::dot(e2, qv) * inv;
    return t > 0.0 && t < 1.0;
}

} // namespace

float exact_visibility_reference(glm::vec3 p, const ShadowLight& light,
                                 std::span<const ShadowCaster> casters, int samples) {
    LightFrame f;
    if (!light_frame(p, light, f)) return 1.0f;
    const int n = std::clamp(samples, kExactMinSamples, kExactMaxSamples);
    double lit = 0.0, total = 0.0;
    for (int k = 0; k < n; ++k) {
        const glm::vec2 g = exact_disk_sample(k, n);
        const glm::vec3 dir = sample_direction(f, g);
        // First hit of the ray p + t·dir on the sphere.
        const glm::vec3 oc = p - light.centre;
        const float b = glm::dot(oc, dir), c = glm::dot(oc, oc) - light.radius * light.radius;
        const float t = -b - std::sqrt(std::max(b * b - c, 0.0f));
        const glm::vec3 q = p + t * dir;
        bool visible = true;
        for (const ShadowCaster& caster : casters) {
            const MeshAdjacency& adj = *caster.adjacency;
            for (uint32_t tri = 0; tri < adj.triangle_count && visible; ++tri) {
                const glm::vec3 A = caster.positions[adj.triangles[3 * tri]];
                const glm::vec3 B = caster.positions[adj.triangles[3 * tri + 1]];
                const glm::vec3 C = caster.positions[adj.triangles[3 * tri + 2]];
                if (plane_at(triangle_plane(A, B, C), q) <= 0.0f) continue; // not facing q
                if (segment_hits_triangle(p, q, A, B, C)) visible = false;
            }
            if (!visible) break;
        }
        const float wk = sample_weight(g, f.tan_theta);
        total += wk;
        if (visible) lit += wk;
    }
    return float(lit / total);
}

bool exact_influence_wedge(glm::vec3 a, glm::vec3 b, const ShadowLight& light, Wedge& w) {
    const glm::vec3 c = light.centre;
    const glm::vec3 along = b - a;
    const float len = glm::length(along);
    if (!(len > 0.0f)) return false;
    w.a = a, w.b = b;
    w.edge_dir = along / len;
    const glm::vec3 n = glm::cross(a - c, w.edge_dir);
    const float line_distance = glm::length(n);
    if (!(line_distance > light.radius * 1.001f)) return false;
    w.quad_normal = n / line_distance;
    // The planes through the edge's line tangent to the sphere: the plane through the line and c
    // turned by asin(r / d) about the line, d the line's distance from c. They pass through
    // c ∓ r'·n with r' = r·d / sqrt(d² - r²) (the paper's wedges use c ∓ r·n, turned by only
    // atan(r / d): not conservative).
    const float grow =
        line_distance / std::sqrt(line_distance * line_distance - light.radius * light.radius);
    const float reach = light.radius * grow;
    const glm::vec3 f = c - reach * w.quad_normal, bk = c + reach * w.quad_normal;
    const glm::vec3 nf = glm::normalize(glm::cross(a - f, w.edge_dir));
    const glm::vec3 nb = glm::normalize(glm::cross(w.edge_dir, a - bk));
    w.front = glm::vec4(nf, -glm::dot(nf, a));
    w.back = glm::vec4(nb, -glm::dot(nb, a));
    auto side = [&](glm::vec3 x, glm::vec3 toward_other, glm::vec4& plane) {
        const glm::vec3 ax = x - c;
        const float dist = glm::length(ax);
        const glm::vec3 axis = ax / dist;
        const float s = light.radius / dist, co = std::sqrt(std::max(1.0f - s * s, 0.0f));
        const glm::vec3 perp = -(toward_other - glm::dot(toward_other, axis) * axis);
        const float pl = glm::length(perp);
        if (!(pl > 1e-6f)) return false;
        const glm::vec3 m = co * (perp / pl) - s * axis;
        if (!(glm::dot(m, toward_other) < -1e-6f)) return false;
        plane = glm::vec4(m, -glm::dot(m, x));
        return true;
    };
    // No such plane at an end the edge leaves towards the light: nothing bounds that side.
    if (!side(a, w.edge_dir, w.left)) w.left = kNoCut;
    if (!side(b, -w.edge_dir, w.right)) w.right = kNoCut;
    return true;
}

namespace {

bool has_plane(glm::vec4 plane) {
    return glm::vec3(plane) != glm::vec3(0.0f);
}

// The influence hull of one edge cut to the receivers' box; false when it stays unbounded. Where
// an end has no side plane, the box itself cut by the planes that exist.
bool influence_hull(const GpuExactEdge& e, const ShadowLight& light, glm::vec3 lo, glm::vec3 hi,
                    Wedge& w, WedgeHull& hull) {
    if (!glm::all(glm::lessThanEqual(lo, hi))) return false;
    if (!exact_influence_wedge(glm::vec3(e.a), glm::vec3(e.b), light, w)) return false;
    if (has_plane(w.left) && has_plane(w.right)) {
        if (!build_wedge_hull(w, hull) || !clip_hull_to_box(hull, lo, hi)) return false;
    } else {
        box_hull(lo, hi, hull);
        glm::vec4 planes[4];
        size_t n = 0;
        for (const glm::vec4& plane : {w.front, w.back, w.left, w.right})
            if (has_plane(plane)) planes[n++] = plane;
        // A cut that cannot be made leaves the box (cut_hull: Failed), still a bound.
        if (cut_hull(hull, std::span<const glm::vec4>(planes, n)) == HullCut::Empty) return false;
    }
    for (uint32_t v = 0; v < hull.vertex_count; ++v)
        if (hull.vertices[v].w == 0.0f) return false;
    return hull.triangle_count > 0;
}

} // namespace

void exact_box_ndc(glm::vec3 lo, glm::vec3 hi, const glm::mat4& view_proj, glm::vec2& ndc_min,
                   glm::vec2& ndc_max) {
    constexpr float kNearW = 1e-4f;
    glm::vec4 clip[8];
    for (int i = 0; i < 8; ++i)
        clip[i] = view_proj * glm::vec4((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y,
                                        (i & 4) ? hi.z : lo.z, 1.0f);
    ndc_min = glm::vec2(1e30f), ndc_max = glm::vec2(-1e30f);
    auto add = [&](glm::vec4 c) {
        const glm::vec2 ndc = glm::vec2(c) / c.w;
        ndc_min = glm::min(ndc_min, ndc);
        ndc_max = glm::max(ndc_max, ndc);
    };
    for (int i = 0; i < 8; ++i) {
        if (clip[i].w > kNearW) add(clip[i]);
        for (int axis = 1; axis < 8; axis <<= 1) { // the box edge to the corner one bit up
            const int j = i | axis;
            if (j == i) continue;
            const float wi = clip[i].w - kNearW, wj = clip[j].w - kNearW;
            if ((wi > 0.0f) != (wj > 0.0f)) add(clip[i] + (wi / (wi - wj)) * (clip[j] - clip[i]));
        }
    }
}

void exact_box_depth(glm::vec3 lo, glm::vec3 hi, const glm::mat4& view_proj, float& near,
                     float& far) {
    // Depth is znear / w_view (monotone in w), so the box's extremes are at corners.
    near = 0.0f, far = 1.0f;
    for (int i = 0; i < 8; ++i) {
        const glm::vec4 c = view_proj * glm::vec4((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y,
                                                  (i & 4) ? hi.z : lo.z, 1.0f);
        const float z = c.w > 0.0f ? std::min(c.z / c.w, 1.0f) : 1.0f;
        near = std::max(near, z), far = std::min(far, z);
    }
}

bool exact_region_box(const GpuExactEdge& edge, const ShadowLight& light, glm::vec3 rlo,
                      glm::vec3 rhi, glm::vec3& lo, glm::vec3& hi) {
    if (!glm::all(glm::lessThanEqual(rlo, rhi))) return false;
    const glm::vec3 a(edge.a), b(edge.b), c = light.centre;
    const glm::vec3 ab = b - a;
    const float len2 = glm::dot(ab, ab);
    const float s = len2 > 0.0f ? std::clamp(glm::dot(c - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
    const float gap = glm::length(a + s * ab - c) - light.radius;
    if (!(gap > 1e-4f * light.radius + 1e-6f)) return false; // through the light
    float far = 0.0f;
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 k((i & 1) ? rhi.x : rlo.x, (i & 2) ? rhi.y : rlo.y,
                          (i & 4) ? rhi.z : rlo.z);
        far = std::max({far, glm::length(k - a), glm::length(k - b)});
    }
    const float t = far / gap;
    lo = glm::min(glm::min(a, b), glm::min(a + t * (a - c), b + t * (b - c)));
    hi = glm::max(glm::max(a, b), glm::max(a + t * (a - c), b + t * (b - c)));
    lo = glm::max(lo - t * light.radius, rlo);
    hi = glm::min(hi + t * light.radius, rhi);
    return true;
}

namespace {

// For an edge whose line passes through the light (no plane through it is tangent to the
// sphere): the box [lo, hi] cut to a square pyramid around the cone every point where the edge
// can change a sample lies in. From a point p, the edge covers light point l when some edge point
// e lies between them: p = e + t(e - l), t >= 0. With a the end from which b points away from the
// centre c, e - a and every a - l lie in the circular cone of directions around u = (a - c)/|a - c|
// with half-angle max(asin(r/|a - c|), angle(b - a, u)); a convex cone holds the sums, so every
// such p lies in that cone from apex a. Each pyramid face is tangent to it along a generator.
// False (the caller keeps a screen rectangle) where the cone is too wide or the hull comes out
// empty.
bool through_light_hull(const GpuExactEdge& e, const ShadowLight& light, glm::vec3 lo, glm::vec3 hi,
                        float margin, WedgeHull& hull, glm::vec4 (&faces)[4]) {
    glm::vec3 a(e.a), b(e.b);
    const glm::vec3 c = light.centre;
    if (glm::dot(b - a, a - c) < 0.0f) std::swap(a, b);
    const float d = glm::length(a - c);
    if (!(d > light.radius * 1.0001f)) return false;
    const glm::vec3 u = (a - c) / d;
    float theta = std::asin(std::min(light.radius / d, 1.0f));
    const float len = glm::length(b - a);
    if (len > 0.0f) {
        const float cos_ab = glm::dot(b - a, u) / len;
        if (!(cos_ab > 0.0f)) return false;
        theta = std::max(theta, std::acos(std::min(cos_ab, 1.0f)));
    }
    if (!(theta < 1.396f)) return false; // 80 degrees: wider, the pyramid is no tighter
    glm::vec3 t1, t2;
    across(u, t1, t2);
    box_hull(lo - margin, hi + margin, hull);
    const glm::vec3 sides[4] = {t1, -t1, t2, -t2};
    for (int k = 0; k < 4; ++k) {
        const glm::vec3 n = -std::sin(theta) * u + std::cos(theta) * sides[k];
        faces[k] = glm::vec4(n, -glm::dot(n, a) - margin); // moved out by the margin
    }
    // A cut that cannot be made leaves the hull larger (cut_hull: Failed), still a bound.
    if (cut_hull(hull, faces) == HullCut::Empty) return false;
    return hull.triangle_count > 0;
}

// Grows [lo, hi] by the hull's (finite) vertices.
void grow_box(const WedgeHull& hull, glm::vec3& lo, glm::vec3& hi) {
    for (uint32_t v = 0; v < hull.vertex_count; ++v) {
        lo = glm::min(lo, glm::vec3(hull.vertices[v]));
        hi = glm::max(hi, glm::vec3(hull.vertices[v]));
    }
}

void append_hull(const WedgeHull& hull, uint32_t edge, uint32_t facing,
                 std::vector<GpuWedgeVertex>& vertices, std::vector<uint32_t>& indices) {
    const uint32_t base = uint32_t(vertices.size());
    for (uint32_t v = 0; v < hull.vertex_count; ++v)
        vertices.push_back({.position = hull.vertices[v], .wedge = edge, .facing = facing});
    for (uint32_t t = 0; t < hull.triangle_count; ++t)
        for (int k = 0; k < 3; ++k)
            indices.push_back(base + hull.triangles[t][k]);
}

// The edge counts only where one of its triangles faces away from p and the other not
// (exact_visibility's k): the hull cut to each of the two such dihedral pieces, {fwd(p) < 0 <=
// back(p)} and {back(p) < 0 <= fwd(p)}, each plane moved out by the margin. A zero plane (an
// open edge) is never negative: only the first piece, cut by fwd alone. Where a cut cannot be
// made the hull goes once, whole: two uncut pieces would overlap, and a point in both would
// count the edge twice. A ray can still cross both pieces (they meet along the edge's line), so
// each piece's vertices carry the k it is for (GpuWedgeVertex::facing): the list pass counts a
// point from the piece of its own k only. Grows [lo, hi] by what it appends.
void append_dihedral_pieces(const WedgeHull& hull, const GpuExactEdge& e, float margin,
                            uint32_t edge, std::vector<GpuWedgeVertex>& vertices,
                            std::vector<uint32_t>& indices, glm::vec3& lo, glm::vec3& hi) {
    const glm::vec4 grow(0.0f, 0.0f, 0.0f, -margin);
    WedgeHull pieces[2];
    uint32_t facings[2];
    int count = 0;
    for (int side = 0; side < 2; ++side) {
        const glm::vec4 behind = side == 0 ? e.plane_fwd : e.plane_back;
        const glm::vec4 facing = side == 0 ? e.plane_back : e.plane_fwd;
        if (glm::vec3(behind) == glm::vec3(0.0f)) continue; // never negative
        glm::vec4 cuts[2] = {behind + grow, -facing + grow};
        const size_t planes = glm::vec3(facing) == glm::vec3(0.0f) ? 1 : 2;
        pieces[count] = hull;
        const HullCut r = cut_hull(pieces[count], std::span<const glm::vec4>(cuts, planes));
        if (r == HullCut::Empty) continue;
        if (r == HullCut::Failed) {
            append_hull(hull, edge, kAnyFacing, vertices, indices);
            grow_box(hull, lo, hi);
            return;
        }
        // side 0 holds the points where fwd alone is negative: k = +1; side 1, k = -1.
        facings[count] = side == 0 ? kFacingPlus : kFacingMinus;
        if (pieces[count].triangle_count > 0) ++count;
    }
    for (int k = 0; k < count; ++k) {
        append_hull(pieces[k], edge, facings[k], vertices, indices);
        grow_box(pieces[k], lo, hi);
    }
}

// The edge's region as the list pass draws it: the hull whole, or its dihedral pieces. Whole, a
// convex hull gives each pixel one fragment per edge; the pieces hold fewer points but cost
// about three times the triangles, and llvmpipe pays per triangle more than per fragment.
void append_region(const WedgeHull& hull, const GpuExactEdge& e, float margin, uint32_t edge,
                   bool dihedral_pieces, std::vector<GpuWedgeVertex>& vertices,
                   std::vector<uint32_t>& indices, glm::vec3& lo, glm::vec3& hi) {
    if (dihedral_pieces) {
        append_dihedral_pieces(hull, e, margin, edge, vertices, indices, lo, hi);
        return;
    }
    append_hull(hull, edge, kAnyFacing, vertices, indices);
    grow_box(hull, lo, hi);
}

} // namespace

void build_exact_hulls(std::span<const GpuExactEdge> edges, const ShadowLight& light,
                       glm::vec3 receivers_min, glm::vec3 receivers_max, glm::vec3 eye,
                       float near_radius, bool dihedral_pieces, ExactHulls& out) {
    Wedge w;
    WedgeHull hull;
    // Planes moved outwards by this much: points on a triangle's own plane (its surface) stay in.
    const float margin = 1e-4f * glm::length(receivers_max - receivers_min);
    for (size_t i = 0; i < edges.size(); ++i) {
        const GpuExactEdge& e = edges[i];
        if (!influence_hull(e, light, receivers_min, receivers_max, w, hull)) {
            glm::vec3 lo, hi;
            glm::vec4 faces[4];
            const bool boxed = exact_region_box(e, light, receivers_min, receivers_max, lo, hi);
            if (boxed && through_light_hull(e, light, lo, hi, margin, hull, faces)) {
                bool near = glm::all(glm::lessThanEqual(lo - near_radius - margin, eye)) &&
                            glm::all(glm::lessThanEqual(eye, hi + near_radius + margin));
                for (const glm::vec4& f : faces)
                    near = near && plane_at(f, eye) <= near_radius;
                glm::vec3 box_lo(INFINITY), box_hi(-INFINITY);
                append_region(hull, e, margin, uint32_t(i), dihedral_pieces, out.vertices,
                              near ? out.near_indices : out.far_indices, box_lo, box_hi);
                out.boxes.insert(out.boxes.end(),
                                 {glm::vec4(box_lo, 0.0f), glm::vec4(box_hi, 0.0f)});
                continue;
            }
            out.unbounded.push_back(uint32_t(i));
            if (boxed)
                out.boxes.insert(out.boxes.end(), {glm::vec4(lo, 0.0f), glm::vec4(hi, 0.0f)});
            else
                out.boxes.insert(out.boxes.end(), {glm::vec4(0, 0, 0, 1), glm::vec4(0.0f)});
            continue;
        }
        glm::vec3 box_lo(INFINITY), box_hi(-INFINITY);
        const bool near =
            plane_at(w.front, eye) <= near_radius && plane_at(w.back, eye) <= near_radius &&
            plane_at(w.left, eye) <= near_radius && plane_at(w.right, eye) <= near_radius;
        std::vector<uint32_t>& idx = near ? out.near_indices : out.far_indices;
        append_region(hull, e, margin, uint32_t(i), dihedral_pieces, out.vertices, idx, box_lo,
                      box_hi);
        out.boxes.insert(out.boxes.end(), {glm::vec4(box_lo, 0.0f), glm::vec4(box_hi, 0.0f)});
    }
}

} // namespace penumbra::shadow
