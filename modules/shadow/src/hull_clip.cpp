// Cutting a wedge's infinite hull at a plane beyond the receivers. The LI pass pays for every
// pixel a hull face covers, depth-tested or not; the part of a hull beyond the last receiver
// (under the ground, over the sky, towards the vanishing point) only ever fails the depth test
// or lands on empty pixels. The cut hull is still convex and closed, so a pixel's ray still meets
// exactly one front face before any receiver point inside the wedge.
#include "penumbra/shadow/hull.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace penumbra::shadow {

namespace {

// Rays must leave through the plane at least this steeply (cosine): a grazing ray's exit point
// is far away and badly conditioned.
constexpr float kMinExitCosine = 0.02f;

// How far outside the receivers' box the cuts go: receivers on the box's faces stay inside.
float box_margin(glm::vec3 lo, glm::vec3 hi) {
    return 1e-3f * glm::length(hi - lo) +
           1e-5f * glm::length(glm::max(glm::abs(lo), glm::abs(hi))) + 1e-5f;
}

// hull_clip_plane with the box's margin given (clip_hull_to_box computes it once for all cuts).
bool clip_plane(const WedgeHull& hull, glm::vec3 lo, glm::vec3 hi, float box_m, glm::vec4& plane) {
    if (!(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z)) return false;
    glm::vec3 sum(0.0f);
    uint32_t rays = 0;
    for (uint32_t i = 0; i < hull.vertex_count; ++i)
        if (hull.vertices[i].w == 0.0f) {
            sum += glm::vec3(hull.vertices[i]); // unit directions (build_wedge_hull)
            ++rays;
        }
    const float len = glm::length(sum);
    if (rays == 0 || !(len > 1e-6f)) return false;
    const glm::vec3 m = sum / len;
    for (uint32_t i = 0; i < hull.vertex_count; ++i)
        if (hull.vertices[i].w == 0.0f &&
            !(glm::dot(m, glm::vec3(hull.vertices[i])) > kMinExitCosine))
            return false;
    // The box's farthest corner along m, plus a margin so receivers on the box face stay inside.
    float far = 0.0f;
    for (int k = 0; k < 3; ++k)
        far += m[k] > 0.0f ? m[k] * hi[k] : m[k] * lo[k];
    const float margin = 2.0f * box_m + 1e-4f * std::abs(far);
    plane = glm::vec4(m, -(far + margin));
    return std::isfinite(plane.w);
}

} // namespace

bool hull_clip_plane(const WedgeHull& hull, glm::vec3 lo, glm::vec3 hi, glm::vec4& plane) {
    return clip_plane(hull, lo, hi, box_margin(lo, hi), plane);
}

namespace {

// The hull as convex face polygons while it is cut: a cut keeps one polygon per face (no
// triangle splitting), so seven cuts add at most seven faces and the final fan triangulation
// has the fewest triangles. Cuts append their new vertices and mark the removed ones dead, so
// indices stay valid and nothing is copied but the faces.
struct PolyHull {
    static constexpr uint32_t kMaxVertices = 40, kMaxFaces = 24, kMaxFaceVertices = 16;
    struct Face {
        std::array<uint8_t, kMaxFaceVertices> v;
        uint32_t count;
        WedgeFace face;
    };
    std::array<glm::vec4, kMaxVertices> vertices;
    std::array<bool, kMaxVertices> alive; // used by a face (cut away ones stay in the list)
    uint32_t vertex_count = 0;
    std::array<Face, kMaxFaces> faces;
    uint32_t face_count = 0;
};

// False when the hull has more faces than PolyHull holds.
bool to_polygons(const WedgeHull& h, PolyHull& p) {
    p.vertex_count = 0;
    for (uint32_t i = 0; i < h.vertex_count; ++i) {
        p.vertices[p.vertex_count] = h.vertices[i];
        p.alive[p.vertex_count++] = false;
    }
    // build_wedge_hull and to_triangles write each convex face as a fan of consecutive triangles:
    // rejoin them, so a quad is clipped once (and comes out as one polygon, not two). Not the Far
    // faces: those of a hull cut twice are two caps, not one plane (and build_wedge_hull's lie at
    // infinity, where the first cut removes them).
    p.face_count = 0;
    for (uint32_t t = 0; t < h.triangle_count; ++t) {
        const uint8_t* tri = h.triangles[t];
        if (p.face_count > 0) {
            PolyHull::Face& last = p.faces[p.face_count - 1];
            if (last.face == h.faces[t] && last.face != WedgeFace::Far && last.v[0] == tri[0] &&
                last.v[last.count - 1] == tri[1] && last.count < PolyHull::kMaxFaceVertices) {
                p.alive[last.v[last.count++] = tri[2]] = true;
                continue;
            }
        }
        if (p.face_count == PolyHull::kMaxFaces) return false;
        PolyHull::Face& f = p.faces[p.face_count++];
        for (int k = 0; k < 3; ++k)
            p.alive[f.v[k] = tri[k]] = true;
        f.count = 3;
        f.face = h.faces[t];
    }
    return true;
}

bool to_triangles(const PolyHull& p, WedgeHull& h) {
    // Only the vertices faces use, renumbered in order of first use; written straight into h
    // once everything is known to fit.
    std::array<uint8_t, PolyHull::kMaxVertices> remap;
    remap.fill(0xff);
    uint32_t vertices = 0, triangles = 0;
    for (uint32_t f = 0; f < p.face_count; ++f) {
        for (uint32_t k = 0; k < p.faces[f].count; ++k) {
            const uint8_t v = p.faces[f].v[k];
            if (remap[v] != 0xff) continue;
            if (vertices == limits::kMaxHullVertices) return false;
            remap[v] = uint8_t(vertices++);
        }
        triangles += p.faces[f].count - 2;
    }
    if (triangles > limits::kMaxHullTriangles) return false;
    for (uint32_t v = 0; v < p.vertex_count; ++v)
        if (remap[v] != 0xff) h.vertices[remap[v]] = p.vertices[v];
    h.vertex_count = vertices;
    h.triangle_count = 0;
    for (uint32_t f = 0; f < p.face_count; ++f) {
        const PolyHull::Face& face = p.faces[f];
        for (uint32_t k = 1; k + 1 < face.count; ++k) {
            h.triangles[h.triangle_count][0] = remap[face.v[0]];
            h.triangles[h.triangle_count][1] = remap[face.v[k]];
            h.triangles[h.triangle_count][2] = remap[face.v[k + 1]];
            h.faces[h.triangle_count++] = face.face;
        }
    }
    return true;
}

// One cut of a PolyHull in progress. New vertices go after the hull's (it is unchanged until
// commit), new faces into a local list, and each cut face adds one edge of the cap polygon.
struct PolygonCut {
    PolyHull& p;
    std::array<float, PolyHull::kMaxVertices> dist; // signed distances of the live vertices
    uint32_t vertex_count;
    std::array<PolyHull::Face, PolyHull::kMaxFaces> faces;
    uint32_t face_count = 0;
    struct EdgeVertex {
        uint8_t inside, outside, vertex;
    };
    std::array<EdgeVertex, PolyHull::kMaxVertices> edge_vertices;
    uint32_t edge_vertex_count = 0;
    bool overflow = false;
    std::array<uint8_t, PolyHull::kMaxVertices> cap_next; // cap edge from a new vertex, or 0xff
    uint32_t cap_edges = 0;

    explicit PolygonCut(PolyHull& hull) : p(hull), vertex_count(hull.vertex_count) {
        cap_next.fill(0xff);
    }

    // The live vertices' distances from the plane. False when the cut does not apply: nothing is
    // outside, a distance is not finite, or a vertex at infinity is not strictly outside (the cut
    // hull would be unbounded).
    bool measure(glm::vec4 plane) {
        const glm::vec3 n(plane);
        bool any_outside = false;
        for (uint32_t i = 0; i < p.vertex_count; ++i) {
            if (!p.alive[i]) continue;
            const glm::vec4& v = p.vertices[i];
            dist[i] = glm::dot(n, glm::vec3(v)) + plane.w * v.w;
            if (!std::isfinite(dist[i])) return false;
            if (v.w == 0.0f && !(dist[i] > 0.0f)) return false;
            any_outside |= dist[i] > 0.0f;
        }
        return any_outside;
    }

    // The vertex where the plane cuts the edge from inside vertex i to outside vertex o, made
    // once per edge (both faces of the edge use it).
    uint8_t edge_vertex(uint8_t i, uint8_t o) {
        for (uint32_t k = 0; k < edge_vertex_count; ++k)
            if (edge_vertices[k].inside == i && edge_vertices[k].outside == o)
                return edge_vertices[k].vertex;
        if (vertex_count == PolyHull::kMaxVertices || edge_vertex_count == edge_vertices.size()) {
            overflow = true;
            return 0;
        }
        // The inside vertex is finite (every vertex at infinity is outside).
        const glm::vec3 a(p.vertices[i]);
        const glm::vec4& b = p.vertices[o];
        const glm::vec3 x = b.w == 0.0f ? a + (-dist[i] / dist[o]) * glm::vec3(b)
                                        : a + (dist[i] / (dist[i] - dist[o])) * (glm::vec3(b) - a);
        const uint8_t v = uint8_t(vertex_count);
        p.vertices[vertex_count++] = glm::vec4(x, 1.0f); // beyond p.vertex_count: p unchanged
        edge_vertices[edge_vertex_count++] = {i, o, v};
        return v;
    }

    // Sutherland-Hodgman on one face polygon in homogeneous coordinates. The face contributes
    // the cap edge enter -> leave (the reverse of its own new edge leave -> enter), so the cap
    // winds counter-clockwise seen from outside like the rest. False when the result would not
    // fit or the cap would not be a simple loop.
    bool clip_face(const PolyHull::Face& in) {
        PolyHull::Face& poly = faces[face_count];
        poly.count = 0;
        poly.face = in.face;
        uint8_t enter = 0xff, leave = 0xff;
        for (uint32_t k = 0; k < in.count; ++k) {
            const uint8_t i = in.v[k], j = in.v[k + 1 == in.count ? 0 : k + 1];
            const bool in_i = dist[i] <= 0.0f, in_j = dist[j] <= 0.0f;
            if (poly.count + 2 > PolyHull::kMaxFaceVertices) return false;
            if (in_i) poly.v[poly.count++] = i;
            if (in_i && !in_j) poly.v[poly.count++] = leave = edge_vertex(i, j);
            if (!in_i && in_j) poly.v[poly.count++] = enter = edge_vertex(j, i);
        }
        if (overflow) return false;
        if (poly.count >= 3) {
            if (face_count + 1 == PolyHull::kMaxFaces) return false; // room for the cap
            ++face_count;
        }
        if (enter != 0xff && leave != 0xff) {
            if (cap_next[enter] != 0xff) return false;
            cap_next[enter] = leave;
            ++cap_edges;
        }
        return true;
    }

    // The cap polygon (WedgeFace::Far) from the cut edges: one loop through new vertices only.
    bool close_cap() {
        if (cap_edges < 3 || cap_edges > PolyHull::kMaxFaceVertices) return false;
        uint8_t start = 0xff;
        for (uint32_t v = p.vertex_count; v < vertex_count && start == 0xff; ++v)
            if (cap_next[v] != 0xff) start = uint8_t(v);
        PolyHull::Face& cap = faces[face_count];
        cap.count = 0;
        cap.face = WedgeFace::Far;
        // Walk the loop; it must close after exactly cap_edges steps (<= kMaxFaceVertices).
        uint8_t v = start;
        do {
            if (v == 0xff || cap.count == cap_edges) return false;
            cap.v[cap.count++] = v;
            v = cap_next[v];
        } while (v != start);
        if (cap.count != cap_edges) return false;
        ++face_count;
        return true;
    }

    // The vertices outside die, the new ones live, the faces are replaced.
    void commit() {
        for (uint32_t i = 0; i < p.vertex_count; ++i)
            p.alive[i] = p.alive[i] && dist[i] <= 0.0f;
        for (uint32_t i = p.vertex_count; i < vertex_count; ++i)
            p.alive[i] = true;
        p.vertex_count = vertex_count;
        std::copy_n(faces.begin(), face_count, p.faces.begin());
        p.face_count = face_count;
    }
};

// Cuts every face polygon at the plane and closes the hull with the cap. False (and p
// unchanged) when nothing is outside, when a vertex at infinity is not strictly outside, or when
// the result would not fit.
bool clip_polygons(PolyHull& p, glm::vec4 plane) {
    PolygonCut cut(p);
    if (!cut.measure(plane)) return false;
    for (uint32_t f = 0; f < p.face_count; ++f)
        if (!cut.clip_face(p.faces[f])) return false;
    if (!cut.close_cap()) return false;
    cut.commit();
    return true;
}

} // namespace

bool clip_hull_to_box(WedgeHull& hull, glm::vec3 lo, glm::vec3 hi) {
    const float m = box_margin(lo, hi);
    glm::vec4 cut;
    if (!clip_plane(hull, lo, hi, m, cut)) return false;
    PolyHull p;
    if (!to_polygons(hull, p) || !clip_polygons(p, cut)) return false;
    // Finite after that cut: the box's own faces cut what lies beyond it (under the ground, past
    // its edges). Most of them cut nothing; the hull's bounds say so without a pass over its
    // faces (a vertex is outside exactly when it is beyond the bound, the test clip_polygons
    // makes).
    auto bounds = [&p](glm::vec3& bmin, glm::vec3& bmax) {
        bmin = glm::vec3(INFINITY), bmax = glm::vec3(-INFINITY);
        for (uint32_t i = 0; i < p.vertex_count; ++i)
            if (p.alive[i]) {
                bmin = glm::min(bmin, glm::vec3(p.vertices[i]));
                bmax = glm::max(bmax, glm::vec3(p.vertices[i]));
            }
    };
    glm::vec3 bmin, bmax;
    bounds(bmin, bmax);
    for (int axis = 0; axis < 3; ++axis) {
        glm::vec3 n(0.0f);
        n[axis] = 1.0f;
        if (bmax[axis] > hi[axis] + m && clip_polygons(p, glm::vec4(n, -(hi[axis] + m))))
            bounds(bmin, bmax);
        if (bmin[axis] < lo[axis] - m && clip_polygons(p, glm::vec4(-n, lo[axis] - m)))
            bounds(bmin, bmax);
    }
    return to_triangles(p, hull);
}

void box_hull(glm::vec3 lo, glm::vec3 hi, WedgeHull& hull) {
    hull = WedgeHull{};
    for (uint32_t i = 0; i < 8; ++i)
        hull.vertices[i] =
            glm::vec4((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z, 1.0f);
    hull.vertex_count = 8;
    const glm::vec3 centre = 0.5f * (lo + hi);
    static constexpr uint8_t kQuads[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                             {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
    for (const auto& q : kQuads)
        for (int half = 0; half < 2; ++half) {
            uint8_t tri[3] = {q[0], q[1 + half], q[2 + half]};
            const glm::vec3 a(hull.vertices[tri[0]]), b(hull.vertices[tri[1]]),
                c(hull.vertices[tri[2]]);
            if (glm::dot(glm::cross(b - a, c - a), (a + b + c) / 3.0f - centre) < 0.0f)
                std::swap(tri[1], tri[2]);
            std::copy(tri, tri + 3, hull.triangles[hull.triangle_count]);
            hull.faces[hull.triangle_count++] = WedgeFace::Far;
        }
}

namespace {

// Where the segment a-b crosses a plane (sides sa, sb of opposite signs), computed from the same
// end whichever way round it comes: neighbouring quads share an edge in opposite directions, and
// their cut points must agree bit for bit, or the raster leaves cracks or double-counts there.
glm::vec4 cut_point(glm::vec4 a, float sa, glm::vec4 b, float sb) {
    const bool swap = a.x != b.x   ? a.x > b.x
                      : a.y != b.y ? a.y > b.y
                      : a.z != b.z ? a.z > b.z
                                   : a.w > b.w;
    if (swap) std::swap(a, b), std::swap(sa, sb);
    return a + (sa / (sa - sb)) * (b - a);
}

} // namespace

uint32_t append_quad_in_box(std::span<const glm::vec4, 4> quad, glm::vec3 lo, glm::vec3 hi,
                            std::vector<glm::vec4>& out) {
    const size_t first = out.size();
    if (!(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z)) {
        out.insert(out.end(), {quad[0], quad[1], quad[2], quad[0], quad[2], quad[3]});
        return 6;
    }
    const float m = box_margin(lo, hi);
    lo -= glm::vec3(m), hi += glm::vec3(m);
    // Sutherland-Hodgman in homogeneous coordinates: a plane's side is linear in (x, w), so
    // points at infinity cut like any other. A convex 4-gon cut by 6 planes has at most 10.
    std::array<glm::vec4, 10> poly, next;
    uint32_t n = 4;
    std::copy(quad.begin(), quad.end(), poly.begin());
    for (int axis = 0; axis < 3 && n >= 3; ++axis)
        for (int side = 0; side < 2 && n >= 3; ++side) {
            // inside where s <= 0: x - hi w <= 0, or lo w - x <= 0
            auto s = [&](const glm::vec4& v) {
                return side ? v[axis] - hi[axis] * v.w : lo[axis] * v.w - v[axis];
            };
            uint32_t k = 0;
            for (uint32_t i = 0; i < n; ++i) {
                const glm::vec4 &a = poly[i], &b = poly[(i + 1) % n];
                const float sa = s(a), sb = s(b);
                if (sa <= 0.0f) next[k++] = a;
                if ((sa <= 0.0f) != (sb <= 0.0f) && k < next.size())
                    next[k++] = cut_point(a, sa, b, sb);
                if (k == next.size()) break;
            }
            poly = next;
            n = k;
        }
    if (n < 3) return 0;
    for (uint32_t i = 0; i < n; ++i)
        poly[i] = poly[i].w > 0.0f ? glm::vec4(glm::vec3(poly[i]) / poly[i].w, 1.0f) : poly[i];
    for (uint32_t i = 1; i + 1 < n; ++i)
        out.insert(out.end(), {poly[0], poly[i], poly[i + 1]});
    return uint32_t(out.size() - first);
}

namespace {

// Drops the vertices no face uses, renumbering the faces' (each cut appends its new vertices and
// leaves the dead ones in place).
void compact(PolyHull& p) {
    std::array<uint8_t, PolyHull::kMaxVertices> remap;
    uint32_t n = 0;
    for (uint32_t i = 0; i < p.vertex_count; ++i) {
        if (!p.alive[i]) continue;
        remap[i] = uint8_t(n);
        p.vertices[n] = p.vertices[i];
        p.alive[n++] = true;
    }
    p.vertex_count = n;
    for (uint32_t f = 0; f < p.face_count; ++f)
        for (uint32_t k = 0; k < p.faces[f].count; ++k)
            p.faces[f].v[k] = remap[p.faces[f].v[k]];
}

} // namespace

HullCut cut_hull(WedgeHull& hull, std::span<const glm::vec4> planes) {
    PolyHull p;
    if (!to_polygons(hull, p)) return HullCut::Failed;
    for (const glm::vec4& plane : planes) {
        bool inside = false, outside = false;
        for (uint32_t i = 0; i < p.vertex_count; ++i) {
            if (!p.alive[i]) continue;
            const glm::vec4& v = p.vertices[i];
            const float d = glm::dot(glm::vec3(plane), glm::vec3(v)) + plane.w * v.w;
            if (!std::isfinite(d)) return HullCut::Failed;
            (d > 0.0f ? outside : inside) = true;
        }
        if (!inside) return HullCut::Empty;
        if (!outside) continue;
        if (!clip_polygons(p, plane)) return HullCut::Failed;
        compact(p);
    }
    WedgeHull out;
    if (!to_triangles(p, out)) return HullCut::Failed;
    out.crossed_front = hull.crossed_front;
    out.crossed_back = hull.crossed_back;
    hull = out;
    return HullCut::Cut;
}

bool clip_wedge_hull(WedgeHull& hull, glm::vec4 plane) {
    PolyHull p;
    return to_polygons(hull, p) && clip_polygons(p, plane) && to_triangles(p, hull);
}

} // namespace penumbra::shadow
