// Wedge construction [§4.1, §8, Fig. 5-7]. Geometry is computed in double (side planes come
// from intersections of nearly coincident planes) and stored in float, the precision the GPU
// evaluates; everything derived from the stored planes (reciprocals, hulls) is computed from the
// float values so it matches what the shader sees.
#include "penumbra/shadow/wedge.hpp"

#include "penumbra/core/check.hpp"
#include "penumbra/shadow/li_eval.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>

namespace penumbra::shadow {

using detail::WedgeElement;
using detail::WedgeJoint;
using glm::dvec3;
using glm::dvec4;

WedgeStats& WedgeStats::operator+=(const WedgeStats& o) {
    loops += o.loops;
    loops_dropped += o.loops_dropped;
    edges_in += o.edges_in;
    parallel_removed += o.parallel_removed;
    edge_wedges += o.edge_wedges;
    corner_wedges += o.corner_wedges;
    corners_dropped += o.corners_dropped;
    crossed += o.crossed;
    side_fallbacks += o.side_fallbacks;
    dropped_non_finite += o.dropped_non_finite;
    dropped_over_budget += o.dropped_over_budget;
    hull_failures += o.hull_failures;
    hull_triangles += o.hull_triangles;
    hulls_clipped += o.hulls_clipped;
    return *this;
}

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// Below this, the cross product of two unit normals is rounding noise and its line undefined.
constexpr double kLineTiny = 1e-9;
// An edge whose direction is within this sine of its light ray is degenerate, option or not.
constexpr double kMinSine = 1e-9;
// Seen from the light, a joint turning by more than 150 degrees is treated as a fold: both
// wedges on the same side of a plane square to the arriving edge. Their near-mirror corrections
// then add up, which for a thin spike is very nearly its true visibility (measured: better than
// a fan of corner wedges, which models the vertex as the corner of a large region).
constexpr double kFoldCosine = -0.8660254037844386; // cos(150 degrees)

// One square root and one division (glm's v / l divides each component).
dvec3 normalize_or_zero(dvec3 v) {
    const double l2 = glm::dot(v, v);
    return l2 > 0.0 ? v * (1.0 / std::sqrt(l2)) : dvec3(0.0);
}

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const glm::vec4& v) {
    return finite(glm::vec3(v)) && std::isfinite(v.w);
}
// Non-zero when a component is infinite or NaN (all exponent bits set). Integer ORs, unlike a
// chain of float tests, can be reordered and vectorised: one branch for the eleven vectors a
// wedge stores instead of one per component.
template <int N>
uint32_t non_finite_bits(const glm::vec<N, float>& v) {
    uint32_t bad = 0;
    for (int i = 0; i < N; ++i)
        bad |= uint32_t((std::bit_cast<uint32_t>(v[i]) & 0x7f800000u) == 0x7f800000u);
    return bad;
}

// §8: an edge (nearly) parallel to the light ray through its midpoint, or of zero length.
bool degenerate_edge(const dvec3& p, const dvec3& q, const dvec3& c, double min_sine) {
    dvec3 e = q - p;
    const double len2 = glm::dot(e, e);
    if (!(len2 > 0.0)) return true;
    dvec3 w = 0.5 * (p + q) - c;
    double w2 = glm::dot(w, w);
    if (!(w2 > 0.0)) return true;
    dvec3 x = glm::cross(e, w);
    return !(glm::dot(x, x) >= min_sine * min_sine * len2 * w2); // sin^2 below min^2
}

// Removes degenerate edges and joins their neighbours at the endpoint nearest the light, until
// none is left. Returns false when fewer than 3 vertices remain.
bool remove_parallel_edges(std::vector<dvec3>& pts, std::vector<dvec3>& tmp,
                           std::vector<uint8_t>& removed, const dvec3& c, double min_sine,
                           uint32_t& removed_count) {
    for (;;) {
        const size_t m = pts.size();
        if (m < 3) return false;
        removed.resize(m);
        size_t count = 0;
        for (size_t i = 0; i < m; ++i) {
            removed[i] = uint8_t(degenerate_edge(pts[i], pts[(i + 1) % m], c, min_sine));
            count += removed[i];
        }
        if (count == 0) return true;
        removed_count += uint32_t(count);
        if (count == m) return false;
        // Start at a vertex whose incoming edge is kept, so it begins a group.
        size_t s = 0;
        while (removed[(s + m - 1) % m])
            ++s;
        tmp.clear();
        for (size_t k = 0; k < m;) {
            size_t best = (s + k) % m;
            double best_d = glm::length(pts[best] - c);
            while (removed[(s + k) % m]) { // the group continues over a removed edge
                ++k;
                size_t v = (s + k) % m;
                double d = glm::length(pts[v] - c);
                if (d < best_d) {
                    best = v;
                    best_d = d;
                }
            }
            tmp.push_back(pts[best]);
            ++k;
        }
        pts.swap(tmp);
    }
}

// The side plane shared by elements ea (arriving at v) and eb (leaving v) [Fig. 5], see
// wedge.hpp for the policy. It always contains the light ray through v (it is "radial"): then
// a wedge's two side planes can only meet on a line through the light centre, never inside the
// wedge, and all the side planes of a corner fan share that ray as their common line, so the
// fan's slices tile. Among the radial planes it takes the one that best contains the paper's
// two lines (front_a ^ front_b and back_a ^ back_b): the one through the ray and the direction
// from the back line to the front line. It is exactly the paper's plane when those lines lie
// symmetrically about the ray, which is the case for edges square to it.
WedgeJoint side_plane(const WedgeElement& ea, const WedgeElement& eb, const dvec3& v,
                      const dvec3& c) {
    WedgeJoint j{};
    dvec3 w = normalize_or_zero(v - c);
    if (w == dvec3(0.0)) w = dvec3(0, 0, 1);
    // The two edges' directions as seen from the light (projected off the ray).
    dvec3 pa = normalize_or_zero(ea.e - w * glm::dot(ea.e, w));
    dvec3 pb = normalize_or_zero(eb.e - w * glm::dot(eb.e, w));
    if (pa == dvec3(0.0)) pa = normalize_or_zero(glm::cross(ea.n, w));
    if (pb == dvec3(0.0)) pb = normalize_or_zero(glm::cross(eb.n, w));
    // The bisector plane, or at a hairpin (the outline folds back on itself seen from the
    // light) the plane square to the arriving edge.
    const bool hairpin = glm::dot(pa, pb) < kFoldCosine;
    dvec3 n0 = hairpin ? pa : normalize_or_zero(pa + pb);
    if (n0 == dvec3(0.0)) n0 = pa;

    dvec3 n = n0;
    bool general = false;
    // Inside a corner fan only the bisector keeps the planes turning monotonically around the
    // ray (steering could swap two neighbouring planes and flip a slice to the wrong side).
    const bool in_fan = ea.kind == WedgeKind::Corner || eb.kind == WedgeKind::Corner;
    dvec3 uf(0.0), ub(0.0);
    double lf = 0.0, lb = 0.0;
    if (!hairpin && !in_fan) {
        uf = glm::cross(dvec3(ea.front), dvec3(eb.front));
        ub = glm::cross(dvec3(ea.back), dvec3(eb.back));
        lf = glm::length(uf);
        lb = glm::length(ub);
    }
    if (!hairpin && !in_fan && lf > kLineTiny && lb > kLineTiny) {
        uf *= 1.0 / lf;
        ub *= 1.0 / lb;
        if (glm::dot(uf, w) < 0.0) uf = -uf; // both lines leave v away from the light
        if (glm::dot(ub, w) < 0.0) ub = -ub;
        dvec3 m = uf - ub;
        m -= w * glm::dot(m, w);
        if (glm::length(m) > kLineTiny) {
            dvec3 cand = normalize_or_zero(glm::cross(w, m));
            if (glm::dot(cand, pa) < 0.0) cand = -cand;
            // Accept it unless it meets either edge much more obliquely than the bisector.
            const double ca = glm::dot(cand, pa), cb = glm::dot(cand, pb);
            const double ba = glm::dot(n0, pa), bb = glm::dot(n0, pb);
            if (ca >= 0.5 * ba && cb * bb > 0.0 && std::abs(cb) >= 0.5 * std::abs(bb)) {
                n = cand;
                general = true;
            }
        }
    }
    if (glm::dot(n, pa) < 0.0) n = -n; // the arriving wedge lies on the negative side
    j.fallback = !general;
    j.bisector = dvec4(n0, -glm::dot(n0, v)); // n0 . pa > 0: the arriving edge's side is negative
    j.hairpin = hairpin;
    // Normally the leaving wedge lies on the positive side (its left plane is this plane
    // negated); where the outline folds back both lie on the negative side.
    j.same_side = glm::dot(n, pb) < 0.0;
    j.plane = dvec4(n, -glm::dot(n, v));
    dvec3 nbar = ea.n + eb.n;
    dvec3 dir = normalize_or_zero(nbar - n * glm::dot(nbar, n));
    if (dir == dvec3(0.0) || hairpin) dir = normalize_or_zero(glm::cross(n, w));
    j.dir = dir;
    return j;
}

void make_planes(WedgeElement& el, const dvec3& c, double r) {
    dvec3 mid = 0.5 * (el.a + el.b);
    if (r == 0.0) {
        el.front = dvec4(el.n, -glm::dot(el.n, mid));
        el.back = -el.front;
        return;
    }
    // The planes turn about the edge's line by atan(r / d) from the quad plane, d the line's
    // distance from c. A line through the light sphere (d < r: the edge points at part of the
    // light) has no tangent plane, and unbounded they would open to a half-space and correct the
    // LI far from any penumbra; bounded by the grazing case (d = r, 45°) they stay a wedge. The
    // quad, and so the hard volume, is unchanged.
    const double d = glm::length(glm::cross(el.a - c, el.e)); // el.e is unit
    // Corner wedges too (their virtual edge's line): unclamped next to a clamped edge wedge they
    // opened to 50-76° and their s mismatched it by up to 0.6 across the shared side plane.
    const double re = std::min(r, d);
    dvec3 f = c - re * el.n;
    dvec3 b = c + re * el.n;
    dvec3 nf = normalize_or_zero(glm::cross(el.a - f, el.e));
    dvec3 nb = normalize_or_zero(glm::cross(el.e, el.a - b));
    el.front = dvec4(nf, -glm::dot(nf, mid));
    el.back = dvec4(nb, -glm::dot(nb, mid));
}

float safe_recip(float x) {
    x = std::abs(x);
    return x > 1e-12f ? 1.0f / x : 1e12f;
}

glm::vec4 to_float(const dvec4& p) {
    return glm::vec4(p);
}

// ---------------------------------------------------------------------------------------------
// Hulls.

struct HullBuilder {
    WedgeHull& hull;
    // Adds a vertex, or returns the index of an identical one (radius 0 makes the front and
    // back rays coincide; sharing the index keeps the flat hull closed).
    uint8_t vertex(const dvec3& p, double w) {
        glm::vec3 xyz(p);
        if (w == 0.0) xyz *= 1.0f / std::sqrt(glm::dot(xyz, xyz)); // unit direction
        const glm::vec4 v{xyz, float(w)};
        for (uint32_t i = 0; i < hull.vertex_count; ++i)
            if (hull.vertices[i] == v) return uint8_t(i);
        hull.vertices[hull.vertex_count] = v;
        return uint8_t(hull.vertex_count++);
    }
    // A convex face given as a vertex loop, triangulated as a fan; triangles with two equal
    // vertices (zero-length edges, radius 0) are skipped.
    void face(std::initializer_list<uint8_t> loop, WedgeFace f) {
        const uint8_t* v = loop.begin();
        for (size_t i = 1; i + 1 < loop.size(); ++i) {
            uint8_t t[3] = {v[0], v[i], v[i + 1]};
            const glm::vec4& p0 = hull.vertices[t[0]];
            const glm::vec4& p1 = hull.vertices[t[1]];
            const glm::vec4& p2 = hull.vertices[t[2]];
            if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0] || p0 == p1 || p1 == p2 || p2 == p0)
                continue;
            PENUMBRA_DCHECK(hull.triangle_count < limits::kMaxHullTriangles, "hull triangles");
            std::copy(t, t + 3, hull.triangles[hull.triangle_count]);
            hull.faces[hull.triangle_count++] = f;
        }
    }
};

// The extreme rays of the polyhedral cone {d : dot(n_k, d) <= 0, k < 4}: lines where two of
// the planes meet that satisfy the other two. Each ray remembers its two planes.
struct ConeRay {
    dvec3 d;
    int i, j;
};
int cone_rays(const dvec3 (&n)[4], ConeRay (&rays)[12]) {
    int count = 0;
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
            dvec3 d = glm::cross(n[i], n[j]);
            double l = glm::length(d);
            if (!(l > kLineTiny)) continue;
            d /= l;
            for (int sgn = -1; sgn <= 1; sgn += 2) {
                dvec3 ds = double(sgn) * d;
                bool ok = true;
                for (int k = 0; k < 4 && ok; ++k)
                    if (k != i && k != j) ok = glm::dot(n[k], ds) <= 1e-9;
                bool dup = false;
                for (int q = 0; q < count && !dup; ++q)
                    dup = glm::length(rays[q].d - ds) < 1e-9;
                if (ok && !dup) rays[count++] = {ds, i, j};
            }
        }
    return count;
}

// A corner wedge (A == B) is a polyhedral cone with apex A.
bool build_cone_hull(const Wedge& w, WedgeHull& hull) {
    const dvec3 apex(w.a);
    const dvec4 pl[4] = {dvec4(w.front), dvec4(w.back), dvec4(w.left), dvec4(w.right)};
    const dvec3 nrm[4] = {dvec3(pl[0]), dvec3(pl[1]), dvec3(pl[2]), dvec3(pl[3])};
    const WedgeFace face_of[4] = {WedgeFace::Front, WedgeFace::Back, WedgeFace::Left,
                                  WedgeFace::Right};
    using Ray = ConeRay;
    Ray rays[12];
    const int count = cone_rays(nrm, rays);
    if (count < 3 || count > 4) return false; // no interior (or rounding noise)
    dvec3 axis(0.0);
    for (int q = 0; q < count; ++q)
        axis += rays[q].d;
    axis = normalize_or_zero(axis);
    if (axis == dvec3(0.0)) return false;
    dvec3 bx = normalize_or_zero(rays[0].d - axis * glm::dot(rays[0].d, axis));
    dvec3 by = glm::cross(axis, bx);
    double ang[4];
    for (int q = 0; q < count; ++q)
        ang[q] = std::atan2(glm::dot(rays[q].d, by), glm::dot(rays[q].d, bx));
    int order[4] = {0, 1, 2, 3};
    std::sort(order, order + count, [&](int x, int y) { return ang[x] < ang[y]; });

    // Indices come from the builder (it merges coincident rays): never assume them.
    HullBuilder hb{hull};
    const uint8_t apex_index = hb.vertex(apex, 1.0);
    uint8_t ray_index[4];
    for (int q = 0; q < count; ++q)
        ray_index[q] = hb.vertex(rays[order[q]].d, 0.0);
    // Side faces (apex, r_q, r_q+1): wound so their normal agrees with the plane's.
    for (int q = 0; q < count; ++q) {
        const Ray& r0 = rays[order[q]];
        const Ray& r1 = rays[order[(q + 1) % count]];
        int shared = -1;
        for (int a : {r0.i, r0.j})
            if (a == r1.i || a == r1.j) shared = a;
        if (shared < 0) return false;
        const uint8_t i0 = ray_index[q], i1 = ray_index[(q + 1) % count];
        dvec3 nrm = glm::cross(r0.d, r1.d);
        if (glm::dot(nrm, dvec3(pl[shared])) >= 0.0)
            hb.face({apex_index, i0, i1}, face_of[shared]);
        else
            hb.face({apex_index, i1, i0}, face_of[shared]);
    }
    // The far face's outward normal is +axis: the rays, sorted counter-clockwise around the
    // axis, are already counter-clockwise seen from outside.
    if (count == 3)
        hb.face({ray_index[0], ray_index[1], ray_index[2]}, WedgeFace::Far);
    else
        hb.face({ray_index[0], ray_index[1], ray_index[2], ray_index[3]}, WedgeFace::Far);
    return true;
}

} // namespace

namespace {

// Float versions for edge wedges: the hull only bounds what the GPU rasterizes, and the planes
// it is built from are the stored floats anyway.
inline bool ray_direction_f(glm::vec3 n1, glm::vec3 n2, glm::vec3 guard, glm::vec3 away,
                            glm::vec3& d) {
    d = glm::cross(n1, n2);
    const float l2 = glm::dot(d, d);
    if (!(l2 > 1e-12f)) return false;
    const float g = glm::dot(guard, d);
    if (g * g > 1e-12f * l2 ? g > 0.0f : glm::dot(d, away) < 0.0f) d = -d; // |g| > 1e-6 |d|
    return true;
}

struct HullBuilderF {
    WedgeHull& hull;
    uint8_t vertex(glm::vec3 xyz, float w) {
        if (w == 0.0f) xyz *= 1.0f / std::sqrt(glm::dot(xyz, xyz)); // unit direction
        const glm::vec4 v{xyz, w};
        for (uint32_t i = 0; i < hull.vertex_count; ++i)
            if (hull.vertices[i] == v) return uint8_t(i);
        hull.vertices[hull.vertex_count] = v;
        return uint8_t(hull.vertex_count++);
    }
    void face(std::initializer_list<uint8_t> loop, WedgeFace f) { HullBuilder{hull}.face(loop, f); }
};

} // namespace

bool build_wedge_hull(const Wedge& w, WedgeHull& hull) {
    hull.vertex_count = 0;
    hull.triangle_count = 0;
    hull.crossed_front = hull.crossed_back = false;
    if (w.a == w.b) return build_cone_hull(w, hull);

    const glm::vec3 A(w.a), B(w.b);
    const glm::vec3 nf(w.front), nb(w.back), nl(w.left), nr(w.right);
    // Both endpoints inside the opposite side plane, or the case analysis below does not apply.
    const float ra = li::plane_distance(w.right, A);
    if (!(ra < 0.0f && li::plane_distance(w.left, B) < 0.0f)) return false;
    const glm::vec3 away = glm::cross(w.edge_dir, w.quad_normal);

    glm::vec3 d_af, d_bf, d_ab, d_bb;
    if (!ray_direction_f(nf, nl, nb, away, d_af) || !ray_direction_f(nf, nr, nb, away, d_bf) ||
        !ray_direction_f(nb, nl, nf, away, d_ab) || !ray_direction_f(nb, nr, nf, away, d_bb))
        return false;

    // Fig. 6: the front (back) rays from A and B converge and meet on the right (left) plane.
    auto crosses = [](glm::vec3 n, glm::vec3 d) { // dot(n, d) > 1e-6 |d|
        const float x = glm::dot(n, d);
        return x > 0.0f && x * x > 1e-12f * glm::dot(d, d);
    };
    hull.crossed_front = crosses(nr, d_af) && crosses(nl, d_bf);
    hull.crossed_back = crosses(nr, d_ab) && crosses(nl, d_bb);
    glm::vec3 g = glm::cross(nl, nr);
    if (hull.crossed_front != hull.crossed_back) {
        if (!(glm::dot(g, g) > 1e-12f)) return false;
        const glm::vec3& guard = hull.crossed_front ? nf : nb; // G leaves the crossing inwards
        if (glm::dot(guard, g) > 0.0f) g = -g;
    }

    // Indices come from the builder (it merges coincident vertices, e.g. X_f = X_b when both
    // crossings meet at one point): never assume them.
    HullBuilderF hb{hull};
    const uint8_t a = hb.vertex(A, 1.0f);
    const uint8_t b = hb.vertex(B, 1.0f);
    if (!hull.crossed_front && !hull.crossed_back) {
        const uint8_t C = hb.vertex(d_af, 0.0f), D = hb.vertex(d_bf, 0.0f);
        const uint8_t E = hb.vertex(d_ab, 0.0f), F = hb.vertex(d_bb, 0.0f);
        hb.face({a, C, D, b}, WedgeFace::Front);
        hb.face({a, b, F, E}, WedgeFace::Back);
        hb.face({a, E, C}, WedgeFace::Left);
        hb.face({b, D, F}, WedgeFace::Right);
        hb.face({C, E, F, D}, WedgeFace::Far);
    } else if (hull.crossed_front && !hull.crossed_back) {
        const uint8_t X = hb.vertex(A + (-ra / glm::dot(nr, d_af)) * d_af, 1.0f); // X_f
        const uint8_t E = hb.vertex(d_ab, 0.0f), F = hb.vertex(d_bb, 0.0f);
        const uint8_t G = hb.vertex(g, 0.0f);
        hb.face({a, X, b}, WedgeFace::Front);
        hb.face({a, b, F, E}, WedgeFace::Back);
        hb.face({a, E, G, X}, WedgeFace::Left);
        hb.face({b, X, G, F}, WedgeFace::Right);
        hb.face({G, E, F}, WedgeFace::Far);
    } else if (!hull.crossed_front && hull.crossed_back) {
        const uint8_t X = hb.vertex(A + (-ra / glm::dot(nr, d_ab)) * d_ab, 1.0f); // X_b
        const uint8_t C = hb.vertex(d_af, 0.0f), D = hb.vertex(d_bf, 0.0f);
        const uint8_t G = hb.vertex(g, 0.0f);
        hb.face({a, C, D, b}, WedgeFace::Front);
        hb.face({a, b, X}, WedgeFace::Back);
        hb.face({a, X, G, C}, WedgeFace::Left);
        hb.face({b, D, G, X}, WedgeFace::Right);
        hb.face({C, G, D}, WedgeFace::Far);
    } else {
        const uint8_t Xf = hb.vertex(A + (-ra / glm::dot(nr, d_af)) * d_af, 1.0f);
        const uint8_t Xb = hb.vertex(A + (-ra / glm::dot(nr, d_ab)) * d_ab, 1.0f);
        hb.face({a, Xf, b}, WedgeFace::Front);
        hb.face({a, b, Xb}, WedgeFace::Back);
        hb.face({a, Xb, Xf}, WedgeFace::Left);
        hb.face({b, Xf, Xb}, WedgeFace::Right);
    }
    for (uint32_t i = 0; i < hull.vertex_count; ++i)
        if (!finite(hull.vertices[i])) return false;
    return hull.triangle_count > 0;
}

namespace {

// Appends a wedge's hull to the light's buffers. Sized once and written field by field: a
// GpuWedgeVertex built whole on the stack and copied costs a store-forwarding stall per vertex
// (18 % of build_loop_wedges in perf).
void append_hull(const WedgeHull& hull, uint32_t wedge, WedgeOutput& out) {
    const uint32_t base = uint32_t(out.hull_vertices.size());
    out.hull_vertices.resize(base + hull.vertex_count);
    for (uint32_t v = 0; v < hull.vertex_count; ++v) {
        out.hull_vertices[base + v].position = hull.vertices[v];
        out.hull_vertices[base + v].wedge = wedge;
    }
    const size_t first = out.hull_indices.size();
    out.hull_indices.resize(first + 3 * size_t(hull.triangle_count));
    uint32_t* idx = out.hull_indices.data() + first;
    for (uint32_t t = 0; t < hull.triangle_count; ++t)
        for (int k = 0; k < 3; ++k)
            *idx++ = base + hull.triangles[t][k];
    const size_t face0 = out.hull_faces.size();
    out.hull_faces.resize(face0 + hull.triangle_count);
    for (uint32_t t = 0; t < hull.triangle_count; ++t)
        out.hull_faces[face0 + t] = uint8_t(hull.faces[t]);
}

} // namespace

GpuWedge pack_gpu_wedge(const Wedge& w) {
    GpuWedge g;
    g.front = w.front;
    g.back = w.back;
    g.left = w.left;
    g.right = w.right;
    g.quad = w.quad;
    g.edge = w.edge;
    g.cut_left = w.cut_left;
    g.cut_right = w.cut_right;
    const glm::vec3 nf(w.front), nb(w.back), nl(w.left), nr(w.right);
    const glm::vec3 ld(w.left_dir), rd(w.right_dir), e(w.edge_dir);
    g.left_dir = glm::vec4(w.left_dir, safe_recip(glm::dot(nl, e)));
    g.right_dir = glm::vec4(w.right_dir, safe_recip(glm::dot(nr, e)));
    g.edge_dir = glm::vec4(w.edge_dir, float(uint32_t(w.kind)));
    g.recip = glm::vec4(safe_recip(glm::dot(nf, ld)), safe_recip(glm::dot(nb, ld)),
                        safe_recip(glm::dot(nf, rd)), safe_recip(glm::dot(nb, rd)));
    return g;
}

void build_loop_wedges(std::span<const glm::vec3> input, const ShadowLight& light,
                       const WedgeOptions& opt, WedgeScratch& s, WedgeOutput& out) {
    WedgeStats& st = out.stats;
    st.edges_in += uint32_t(input.size());
    const dvec3 c(light.centre);
    const double r =
        light.radius > 0.0f && std::isfinite(light.radius) ? double(light.radius) : 0.0;

    s.points.assign(input.begin(), input.end());
    for (const dvec3& p : s.points)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
            ++st.loops_dropped;
            st.dropped_non_finite += uint32_t(input.size());
            return;
        }
    double min_sine = kMinSine;
    if (opt.remove_parallel_edges)
        min_sine = std::max(min_sine, std::sin(double(opt.parallel_threshold_deg) * kDegToRad));
    if (!remove_parallel_edges(s.points, s.joined, s.removed, c, min_sine, st.parallel_removed)) {
        ++st.loops_dropped;
        return;
    }
    const std::vector<dvec3>& P = s.points;
    const size_t m = P.size();

    // Edge elements, and the turn at every vertex seen from the light (positive: convex).
    s.elements.clear();
    s.turn.resize(m);
    auto edge_element = [&](size_t i) {
        WedgeElement el{};
        el.a = P[i];
        el.b = P[(i + 1) % m];
        el.e = normalize_or_zero(el.b - el.a);
        el.n = normalize_or_zero(glm::cross(el.a - c, el.e));
        el.kind = WedgeKind::Edge;
        return el;
    };
    const bool corners = opt.corner_wedges && r > 0.0 && opt.corner_step_deg > 0.0f;
    const uint32_t max_corner = std::min(opt.max_corner_wedges, limits::kMaxCornerWedgesPerVertex);
    const double step = double(opt.corner_step_deg) * kDegToRad;
    const double min_turn = double(opt.corner_min_turn_deg) * kDegToRad;
    const double cos_min_turn = std::cos(min_turn);
    WedgeElement prev = edge_element(m - 1);
    for (size_t i = 0; i < m; ++i) {
        WedgeElement cur = edge_element(i);
        // Only a turn sharper than corner_min_turn_deg can get a fan: most vertices of a smooth
        // outline are rejected by one dot product.
        if (corners && glm::dot(prev.n, cur.n) < cos_min_turn) {
            dvec3 axis = normalize_or_zero(c - P[i]);
            const double turn_sin = glm::dot(glm::cross(prev.n, cur.n), axis);
            // A reflex turn (negative) gets no fan unless asked: decided before the atan2.
            const double theta = turn_sin < 0.0 && !opt.reflex_corner_wedges
                                     ? 0.0
                                     : std::atan2(turn_sin, glm::dot(prev.n, cur.n));
            if (std::abs(theta) >= min_turn && std::cos(theta) >= kFoldCosine) {
                // The virtual edges turn with the quad normal around the light ray through the
                // vertex, and their slope along that ray goes from the arriving edge's to the
                // leaving edge's, so the fan is a smooth family from one edge's wedge to the
                // next one's (the side planes at its two ends join nearly equal wedges).
                uint32_t k = std::min(max_corner, uint32_t(std::abs(theta) / step));
                dvec3 w = -axis; // light -> vertex
                auto split = [&](const dvec3& e, dvec3& proj, double& slope) {
                    double along = glm::dot(e, w);
                    proj = normalize_or_zero(e - along * w);
                    double across = glm::length(e - along * w);
                    slope = across > 0.0 ? along / across : 0.0;
                };
                dvec3 p_prev, p_cur;
                double s_prev, s_cur;
                split(prev.e, p_prev, s_prev);
                split(cur.e, p_cur, s_cur);
                const dvec3 perp_n = glm::cross(axis, prev.n);
                const dvec3 perp_e = glm::cross(axis, p_prev);
                for (uint32_t j = 1; j <= k; ++j) {
                    double f = double(j) / double(k + 1);
                    double phi = theta * f;
                    WedgeElement el{};
                    el.a = el.b = P[i];
                    el.n = normalize_or_zero(prev.n * std::cos(phi) + perp_n * std::sin(phi));
                    dvec3 pe = p_prev * std::cos(phi) + perp_e * std::sin(phi);
                    el.e = normalize_or_zero(pe + ((1.0 - f) * s_prev + f * s_cur) * w);
                    el.kind = WedgeKind::Corner;
                    s.elements.push_back(el);
                }
            }
        }
        s.elements.push_back(cur);
        prev = cur;
    }
    for (WedgeElement& el : s.elements)
        make_planes(el, c, r);

    // Side planes at every joint: joint j lies between element j and element j + 1.
    s.joints.resize(s.elements.size());
    for (size_t j = 0; j < s.elements.size(); ++j)
        s.joints[j] =
            side_plane(s.elements[j], s.elements[(j + 1) % s.elements.size()], s.elements[j].b, c);
    // A corner wedge whose cone is empty marks a fan that folded over (a large light, a coarse
    // step, a steep edge): its neighbours would leave a gap between their side planes. Drop it
    // and join its neighbours directly, until every corner wedge has an interior.
    auto corner_empty = [&](size_t j) {
        const size_t n = s.elements.size();
        const WedgeElement& el = s.elements[j];
        if (el.kind != WedgeKind::Corner) return false;
        const WedgeJoint& jl = s.joints[(j + n - 1) % n];
        const dvec3 planes[4] = {dvec3(el.front), dvec3(el.back),
                                 (jl.same_side ? 1.0 : -1.0) * dvec3(jl.plane),
                                 dvec3(s.joints[j].plane)};
        ConeRay rays[12];
        return cone_rays(planes, rays) < 3;
    };
    for (size_t j = 0; j < s.elements.size() && s.elements.size() > 2;) {
        if (!corner_empty(j)) {
            ++j;
            continue;
        }
        s.elements.erase(s.elements.begin() + std::ptrdiff_t(j));
        s.joints.erase(s.joints.begin() + std::ptrdiff_t(j));
        const size_t n = s.elements.size();
        const size_t prev = (j + n - 1) % n;
        s.joints[prev] =
            side_plane(s.elements[prev], s.elements[(prev + 1) % n], s.elements[prev].b, c);
        ++st.corners_dropped;
        j = prev < j ? prev : 0; // re-check the neighbour that got a new side plane
    }
    const size_t ne = s.elements.size();
    for (const WedgeJoint& jt : s.joints)
        st.side_fallbacks += uint32_t(jt.fallback);
    // Inner cuts: where a fan of corner wedges sits between two edge wedges, split the overlap
    // of the edge wedges' inner halves with the side plane the vertex would have without it.
    s.cuts.assign(ne, WedgeScratch::Cuts{});
    for (size_t j = 0; j < ne; ++j) {
        if (s.elements[j].kind != WedgeKind::Edge) continue;
        size_t k = (j + 1) % ne;
        if (s.elements[k].kind != WedgeKind::Corner) continue;
        while (s.elements[k].kind == WedgeKind::Corner && k != j)
            k = (k + 1) % ne;
        if (k == j) continue; // a loop of corners only cannot happen; be safe
        // The cut is the bisector of the two edges seen from the light. Applied only on the
        // shadow side of each wedge's quad, it removes exactly the overlap opposite the fan
        // (whatever the fan's own planes): see README.md.
        const WedgeJoint mid = side_plane(s.elements[j], s.elements[k], s.elements[j].b, c);
        if (mid.hairpin) continue; // no inner region to share at a fold
        s.cuts[j].right = mid.bisector;
        s.cuts[k].left = -mid.bisector;
        s.cuts[j].has_right = s.cuts[k].has_left = true;
    }

    const uint32_t loop_index = out.loop_count;
    const size_t budget = std::min(opt.max_wedges, limits::kMaxWedgesPerLight);
    bool any = false;
    for (size_t j = 0; j < ne; ++j) {
        const WedgeElement& el = s.elements[j];
        const WedgeJoint& jl = s.joints[(j + ne - 1) % ne];
        const WedgeJoint& jr = s.joints[j];
        Wedge w;
        w.a = glm::vec3(el.a);
        w.b = glm::vec3(el.b);
        w.edge_dir = glm::vec3(el.e);
        w.quad_normal = glm::vec3(el.n);
        w.front = to_float(el.front);
        w.back = r == 0.0 ? -w.front : to_float(el.back);
        {
            const dvec3 mid = 0.5 * (el.a + el.b);
            w.quad = r == 0.0 ? w.front : to_float(dvec4(el.n, -glm::dot(el.n, mid)));
            const dvec3 away = normalize_or_zero(glm::cross(el.e, el.n)); // in the quad, off c
            w.edge = to_float(dvec4(-away, glm::dot(away, mid)));
        }
        w.right = to_float(jr.plane);
        // The neighbour's right plane, bit for bit: negated, or as is where the outline folds.
        w.left = jl.same_side ? to_float(jl.plane) : -to_float(jl.plane);
        w.left_dir = glm::vec3(jl.dir);
        w.right_dir = glm::vec3(jr.dir);
        w.kind = el.kind;
        w.loop = loop_index;
        w.left_fallback = jl.fallback;
        w.right_fallback = jr.fallback;
        if (s.cuts[j].has_left) w.cut_left = to_float(s.cuts[j].left);
        if (s.cuts[j].has_right) w.cut_right = to_float(s.cuts[j].right);
        const uint32_t bad = non_finite_bits(w.front) | non_finite_bits(w.back) |
                             non_finite_bits(w.left) | non_finite_bits(w.right) |
                             non_finite_bits(w.quad) | non_finite_bits(w.edge) |
                             non_finite_bits(w.cut_left) | non_finite_bits(w.cut_right) |
                             non_finite_bits(w.left_dir) | non_finite_bits(w.right_dir) |
                             non_finite_bits(w.edge_dir);
        if (!(bad == 0 && glm::vec3(w.front) != glm::vec3(0.0f) &&
              glm::vec3(w.back) != glm::vec3(0.0f) && glm::vec3(w.left) != glm::vec3(0.0f) &&
              glm::vec3(w.right) != glm::vec3(0.0f))) {
            ++st.dropped_non_finite;
            continue;
        }
        if (out.wedges.size() >= budget) {
            ++st.dropped_over_budget;
            continue;
        }
        const uint32_t index = uint32_t(out.wedges.size());
        if (opt.build_hulls) {
            WedgeHull hull;
            if (build_wedge_hull(w, hull)) {
                if (opt.clip_hulls)
                    st.hulls_clipped +=
                        uint32_t(clip_hull_to_box(hull, opt.receivers_min, opt.receivers_max));
                w.crossed_front = hull.crossed_front;
                w.crossed_back = hull.crossed_back;
                append_hull(hull, index, out);
                st.hull_triangles += hull.triangle_count;
            } else {
                ++st.hull_failures;
            }
        }
        st.crossed += uint32_t(w.crossed_front || w.crossed_back);
        if (w.kind == WedgeKind::Corner)
            ++st.corner_wedges;
        else
            ++st.edge_wedges;
        out.gpu_wedges.push_back(pack_gpu_wedge(w));
        out.wedges.push_back(std::move(w));
        any = true;
    }
    if (any) {
        ++st.loops;
        ++out.loop_count;
    } else {
        ++st.loops_dropped;
    }
}

void build_wedges(const MeshAdjacency& adj, std::span<const glm::vec3> positions,
                  const SilhouetteLoops& loops, const ShadowLight& light,
                  const WedgeOptions& options, WedgeScratch& scratch, WedgeOutput& out) {
    PENUMBRA_CHECK(positions.size() == adj.vertex_count,
                   "positions do not match the adjacency's vertex count");
    for (const SilhouetteLoop& loop : loops.loops) {
        scratch.loop_points.resize(loop.count);
        for (uint32_t i = 0; i < loop.count; ++i)
            scratch.loop_points[i] = positions[adj.position_index(loops.vertices[loop.first + i])];
        build_loop_wedges(scratch.loop_points, light, options, scratch, out);
    }
}

} // namespace penumbra::shadow
