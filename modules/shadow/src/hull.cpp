// A wedge's bounding polyhedron [Fig. 6], built from the wedge's stored float planes (wedge.cpp
// says why).
#include "penumbra/shadow/hull.hpp"

#include "penumbra/core/check.hpp"
#include "penumbra/shadow/li_eval.hpp"
#include "wedge_internal.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace penumbra::shadow {

using detail::ConeRay;
using detail::normalize_or_zero;
using glm::dvec3;
using glm::dvec4;

namespace {

bool finite(const glm::vec4& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

// Empties a hull. Each builder starts with it, so the compiler sees the counts start at 0.
void clear_hull(WedgeHull& hull) {
    hull.vertex_count = 0;
    hull.triangle_count = 0;
    hull.crossed_front = hull.crossed_back = false;
}

// Writes a hull's vertices and faces.
struct HullBuilder {
    WedgeHull& hull;
    // Adds a vertex (w = 0: a direction, stored unit), or returns the index of an identical one
    // (radius 0 makes the front and back rays coincide; sharing the index keeps the flat hull
    // closed).
    uint8_t vertex(glm::vec3 xyz, float w) {
        if (w == 0.0f) xyz *= 1.0f / std::sqrt(glm::dot(xyz, xyz));
        const glm::vec4 v{xyz, w};
        for (uint32_t i = 0; i < hull.vertex_count; ++i)
            if (hull.vertices[i] == v) return uint8_t(i);
        hull.vertices[hull.vertex_count] = v;
        return uint8_t(hull.vertex_count++);
    }
    // A convex face given as a vertex loop, triangulated as a fan; triangles with two equal
    // vertices (zero-length edges, radius 0) are skipped.
    void face(std::initializer_list<uint8_t> loop, WedgeFace tag) {
        const uint8_t* v = loop.begin();
        for (size_t i = 1; i + 1 < loop.size(); ++i) {
            const uint8_t t[3] = {v[0], v[i], v[i + 1]};
            const glm::vec4& p0 = hull.vertices[t[0]];
            const glm::vec4& p1 = hull.vertices[t[1]];
            const glm::vec4& p2 = hull.vertices[t[2]];
            if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0] || p0 == p1 || p1 == p2 || p2 == p0)
                continue;
            PENUMBRA_DCHECK(hull.triangle_count < limits::kMaxHullTriangles, "hull triangles");
            std::copy(t, t + 3, hull.triangles[hull.triangle_count]);
            hull.faces[hull.triangle_count++] = tag;
        }
    }
};

// ---------------------------------------------------------------------------------------------
// Corner wedges (A == B): a polyhedral cone with apex A.

bool build_cone_hull(const Wedge& w, WedgeHull& hull) {
    clear_hull(hull);
    const dvec4 planes[4] = {dvec4(w.front), dvec4(w.back), dvec4(w.left), dvec4(w.right)};
    const dvec3 normals[4] = {dvec3(planes[0]), dvec3(planes[1]), dvec3(planes[2]),
                              dvec3(planes[3])};
    const WedgeFace face_of[4] = {WedgeFace::Front, WedgeFace::Back, WedgeFace::Left,
                                  WedgeFace::Right};
    ConeRay rays[12];
    const int count = detail::cone_rays(normals, rays);
    if (count < 3 || count > 4) return false; // no interior (or rounding noise)
    dvec3 axis(0.0);
    for (int q = 0; q < count; ++q)
        axis += rays[q].dir;
    axis = normalize_or_zero(axis);
    if (axis == dvec3(0.0)) return false;
    // The rays in counter-clockwise order around the axis.
    const dvec3 bx = normalize_or_zero(rays[0].dir - axis * glm::dot(rays[0].dir, axis));
    const dvec3 by = glm::cross(axis, bx);
    double angle[4];
    for (int q = 0; q < count; ++q)
        angle[q] = std::atan2(glm::dot(rays[q].dir, by), glm::dot(rays[q].dir, bx));
    int order[4] = {0, 1, 2, 3};
    std::sort(order, order + count, [&](int x, int y) { return angle[x] < angle[y]; });

    // Indices come from the builder (it merges coincident rays): never assume them.
    HullBuilder builder{hull};
    const uint8_t apex = builder.vertex(w.a, 1.0f);
    uint8_t ray_index[4];
    for (int q = 0; q < count; ++q)
        ray_index[q] = builder.vertex(glm::vec3(rays[order[q]].dir), 0.0f);
    // Side faces (apex, r_q, r_q+1): wound so that their normal agrees with the plane's.
    for (int q = 0; q < count; ++q) {
        const ConeRay& r0 = rays[order[q]];
        const ConeRay& r1 = rays[order[(q + 1) % count]];
        int shared = -1;
        for (int p : {r0.first, r0.second})
            if (p == r1.first || p == r1.second) shared = p;
        if (shared < 0) return false;
        const uint8_t i0 = ray_index[q], i1 = ray_index[(q + 1) % count];
        if (glm::dot(glm::cross(r0.dir, r1.dir), dvec3(planes[shared])) >= 0.0)
            builder.face({apex, i0, i1}, face_of[shared]);
        else
            builder.face({apex, i1, i0}, face_of[shared]);
    }
    // The far face's outward normal is +axis: the rays, sorted counter-clockwise around the
    // axis, are already counter-clockwise seen from outside.
    if (count == 3)
        builder.face({ray_index[0], ray_index[1], ray_index[2]}, WedgeFace::Far);
    else
        builder.face({ray_index[0], ray_index[1], ray_index[2], ray_index[3]}, WedgeFace::Far);
    return true;
}

// ---------------------------------------------------------------------------------------------
// Edge wedges [Fig. 6]: the front quadrilateral ABDC, the back one ABFE, the side faces ACE and
// BFD, closed at infinity; where the side planes cross, the quadrilateral on that plane becomes
// the triangle up to the crossing point X and the crossing line G an edge. (The helpers are
// `inline` because they run several times per wedge and GCC keeps them out of line otherwise.)

// The direction of the line where planes n1 and n2 meet that runs on the inner side of `guard`
// (the wedge's other front or back plane), or, where the line lies (nearly) in that plane
// (radius 0), the one leaving the light (`away`: in the quad, off the light).
inline bool ray_direction(glm::vec3 n1, glm::vec3 n2, glm::vec3 guard, glm::vec3 away,
                          glm::vec3& d) {
    d = glm::cross(n1, n2);
    const float l2 = glm::dot(d, d);
    if (!(l2 > 1e-12f)) return false;
    const float g = glm::dot(guard, d);
    if (g * g > 1e-12f * l2 ? g > 0.0f : glm::dot(d, away) < 0.0f) d = -d; // |g| > 1e-6 |d|
    return true;
}

// The rays from A and B where the front and back planes meet the side planes, named as the far
// vertices of Fig. 6.
struct EdgeRays {
    glm::vec3 c, d; // front plane, from A and from B
    glm::vec3 e, f; // back plane, from A and from B
};

inline bool edge_rays(const Wedge& w, EdgeRays& rays) {
    const glm::vec3 nf(w.front), nb(w.back), nl(w.left), nr(w.right);
    const glm::vec3 away = glm::cross(w.edge_dir, w.quad_normal);
    return ray_direction(nf, nl, nb, away, rays.c) && ray_direction(nf, nr, nb, away, rays.d) &&
           ray_direction(nb, nl, nf, away, rays.e) && ray_direction(nb, nr, nf, away, rays.f);
}

// dot(n, d) > 1e-6 |d|: the ray d leaves through the plane with normal n.
inline bool ray_crosses(glm::vec3 n, glm::vec3 d) {
    const float x = glm::dot(n, d);
    return x > 0.0f && x * x > 1e-12f * glm::dot(d, d);
}

bool build_edge_hull(const Wedge& w, WedgeHull& hull) {
    clear_hull(hull);
    const glm::vec3 A(w.a), nf(w.front), nb(w.back), nl(w.left), nr(w.right);
    // Both endpoints inside the opposite side plane, or the case analysis does not apply.
    const float a_to_right = li::plane_distance(w.right, A);
    if (!(a_to_right < 0.0f && li::plane_distance(w.left, w.b) < 0.0f)) return false;
    EdgeRays rays;
    if (!edge_rays(w, rays)) return false;

    // The front (back) rays from A and B converge and meet on the right (left) plane.
    hull.crossed_front = ray_crosses(nr, rays.c) && ray_crosses(nl, rays.d);
    hull.crossed_back = ray_crosses(nr, rays.e) && ray_crosses(nl, rays.f);
    glm::vec3 crossing = glm::cross(nl, nr); // the side planes' line, G
    if (hull.crossed_front != hull.crossed_back) {
        if (!(glm::dot(crossing, crossing) > 1e-12f)) return false;
        const glm::vec3& guard = hull.crossed_front ? nf : nb; // G leaves the crossing inwards
        if (glm::dot(guard, crossing) > 0.0f) crossing = -crossing;
    }
    auto on_right_plane = [&](glm::vec3 d) { return A + (-a_to_right / glm::dot(nr, d)) * d; };

    // Indices come from the builder (it merges coincident vertices, e.g. X_f = X_b when both
    // crossings meet at one point): never assume them.
    HullBuilder hb{hull};
    const uint8_t a = hb.vertex(A, 1.0f);
    const uint8_t b = hb.vertex(w.b, 1.0f);
    if (!hull.crossed_front && !hull.crossed_back) {
        const uint8_t C = hb.vertex(rays.c, 0.0f), D = hb.vertex(rays.d, 0.0f);
        const uint8_t E = hb.vertex(rays.e, 0.0f), F = hb.vertex(rays.f, 0.0f);
        hb.face({a, C, D, b}, WedgeFace::Front);
        hb.face({a, b, F, E}, WedgeFace::Back);
        hb.face({a, E, C}, WedgeFace::Left);
        hb.face({b, D, F}, WedgeFace::Right);
        hb.face({C, E, F, D}, WedgeFace::Far);
    } else if (hull.crossed_front && !hull.crossed_back) {
        const uint8_t X = hb.vertex(on_right_plane(rays.c), 1.0f); // X_f
        const uint8_t E = hb.vertex(rays.e, 0.0f), F = hb.vertex(rays.f, 0.0f);
        const uint8_t G = hb.vertex(crossing, 0.0f);
        hb.face({a, X, b}, WedgeFace::Front);
        hb.face({a, b, F, E}, WedgeFace::Back);
        hb.face({a, E, G, X}, WedgeFace::Left);
        hb.face({b, X, G, F}, WedgeFace::Right);
        hb.face({G, E, F}, WedgeFace::Far);
    } else if (!hull.crossed_front && hull.crossed_back) {
        const uint8_t X = hb.vertex(on_right_plane(rays.e), 1.0f); // X_b
        const uint8_t C = hb.vertex(rays.c, 0.0f), D = hb.vertex(rays.d, 0.0f);
        const uint8_t G = hb.vertex(crossing, 0.0f);
        hb.face({a, C, D, b}, WedgeFace::Front);
        hb.face({a, b, X}, WedgeFace::Back);
        hb.face({a, X, G, C}, WedgeFace::Left);
        hb.face({b, D, G, X}, WedgeFace::Right);
        hb.face({C, G, D}, WedgeFace::Far);
    } else {
        const uint8_t Xf = hb.vertex(on_right_plane(rays.c), 1.0f);
        const uint8_t Xb = hb.vertex(on_right_plane(rays.e), 1.0f);
        hb.face({a, Xf, b}, WedgeFace::Front);
        hb.face({a, b, Xb}, WedgeFace::Back);
        hb.face({a, Xb, Xf}, WedgeFace::Left);
        hb.face({b, Xf, Xb}, WedgeFace::Right);
    }
    for (uint32_t i = 0; i < hull.vertex_count; ++i)
        if (!finite(hull.vertices[i])) return false;
    return hull.triangle_count > 0;
}

} // namespace

int detail::cone_rays(const dvec3 (&normals)[4], ConeRay (&rays)[12]) {
    int count = 0;
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
            dvec3 d = glm::cross(normals[i], normals[j]);
            const double l = glm::length(d);
            if (!(l > kLineTiny)) continue;
            d /= l;
            for (int sign = -1; sign <= 1; sign += 2) {
                const dvec3 ds = double(sign) * d;
                bool inside = true;
                for (int k = 0; k < 4 && inside; ++k)
                    if (k != i && k != j) inside = glm::dot(normals[k], ds) <= 1e-9;
                bool duplicate = false;
                for (int q = 0; q < count && !duplicate; ++q)
                    duplicate = glm::length(rays[q].dir - ds) < 1e-9;
                if (inside && !duplicate) rays[count++] = {ds, i, j};
            }
        }
    return count;
}

bool build_wedge_hull(const Wedge& w, WedgeHull& hull) {
    return w.a == w.b ? build_cone_hull(w, hull) : build_edge_hull(w, hull);
}

} // namespace penumbra::shadow
