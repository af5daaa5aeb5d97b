// Hard shadow volumes from a point, their orientation repair and a brute-force ray count.
#include "penumbra/shadow/point_volume.hpp"

#include "penumbra/shadow/enclosure.hpp"

#include <glm/geometric.hpp>

#include <cmath>
#include <cstring>
#include <unordered_map>

namespace penumbra::shadow {

uint32_t build_point_volume(const MeshAdjacency& adj, std::span<const glm::vec3> pos, glm::vec3 c,
                            PointVolumeScratch& s, std::vector<glm::vec4>& out, bool planes_ready) {
    if (!planes_ready) compute_triangle_planes(adj, pos, s.planes);
    compute_facing(s.planes, c, s.lit);
    s.point_inside = light_inside_closed(adj, pos, s.planes, c);
    s.edges.clear();
    find_silhouette_edges(adj, s.lit, s.edges);
    append_shadow_volume(adj, pos, s.lit, s.point_inside, s.edges, c, out);
    return uint32_t(s.edges.size());
}

void append_shadow_volume(const MeshAdjacency& adj, std::span<const glm::vec3> pos,
                          std::span<const uint8_t> lit, bool point_inside,
                          std::span<const SilhouetteEdge> edges, glm::vec3 c,
                          std::vector<glm::vec4>& out) {
    // Triangles hold input-vertex indices (representatives); silhouette edges hold welded ids.
    // Scaling about the point keeps the sides on the same rays (the shadow is unchanged) and
    // moves the near cap just behind the surface it came from, which is then outside its own
    // volume instead of z-fighting it. Inside a closed caster that surface is the caster's wall,
    // whose inner side the light sees (lit, for a camera inside) and whose outer side faces away
    // (dark by N·L whatever the LI says).
    auto away = [&](glm::vec3 v) { return c + (v - c) * 1.001f; };
    const uint8_t cap = point_inside ? 0 : 1;
    for (uint32_t t = 0; t < adj.triangle_count; ++t) {
        if ((lit[t] != 0) != (cap != 0)) continue;
        const uint32_t* tri = &adj.triangles[size_t(t) * 3];
        // Faces away from an inside point are reversed: every cap faces the point.
        const int k0 = point_inside ? 2 : 0, step = point_inside ? -1 : 1;
        for (int i = 0, k = k0; i < 3; ++i, k += step)
            out.push_back(glm::vec4(away(pos[tri[k]]), 1.0f));
        for (int i = 0, k = k0 + 2 * step; i < 3; ++i, k -= step)
            out.push_back(glm::vec4(pos[tri[k]] - c, 0.0f));
    }
    for (const SilhouetteEdge& e : edges) {
        glm::vec3 a = away(pos[adj.position_index(e.v0)]);
        glm::vec3 b = away(pos[adj.position_index(e.v1)]);
        glm::vec4 ai(a - c, 0.0f), bi(b - c, 0.0f);
        out.insert(out.end(), {glm::vec4(b, 1.0f), glm::vec4(a, 1.0f), ai});
        out.insert(out.end(), {glm::vec4(b, 1.0f), ai, bi});
    }
}

namespace {

struct EdgeKey {
    float v[8];
    bool operator==(const EdgeKey& o) const { return std::memcmp(v, o.v, sizeof v) == 0; }
};
struct EdgeHash {
    size_t operator()(const EdgeKey& k) const {
        uint32_t u[8];
        std::memcpy(u, k.v, sizeof u);
        size_t h = 1469598103934665603ull;
        for (uint32_t x : u)
            h = (h ^ x) * 1099511628211ull;
        return h;
    }
};
EdgeKey key(glm::vec4 a, glm::vec4 b) {
    return {{a.x, a.y, a.z, a.w, b.x, b.y, b.z, b.w}};
}
int finite_count(const glm::vec4* t) {
    return (t[0].w != 0) + (t[1].w != 0) + (t[2].w != 0);
}

} // namespace

size_t orient_volume_sides(std::span<glm::vec4> tris) {
    size_t n = tris.size() / 3, flipped = 0;
    std::unordered_map<EdgeKey, int, EdgeHash> cap_edges, side_edges;
    for (size_t t = 0; t < n; ++t) {
        const glm::vec4* v = &tris[t * 3];
        if (finite_count(v) != 3) continue;
        for (int k = 0; k < 3; ++k)
            cap_edges[key(v[k], v[(k + 1) % 3])]++;
    }
    // Sides with a finite edge: that edge must run against the cap's.
    for (size_t t = 0; t < n; ++t) {
        glm::vec4* v = &tris[t * 3];
        if (finite_count(v) != 2) continue;
        for (int k = 0; k < 3; ++k) {
            glm::vec4 a = v[k], b = v[(k + 1) % 3];
            if (a.w == 0 || b.w == 0) continue;
            if (cap_edges.count(key(a, b))) std::swap(v[0], v[1]), ++flipped;
            break;
        }
        for (int k = 0; k < 3; ++k)
            side_edges[key(v[k], v[(k + 1) % 3])]++;
    }
    // Sides with one finite vertex: their finite-to-infinite edges run against their partner's.
    for (size_t t = 0; t < n; ++t) {
        glm::vec4* v = &tris[t * 3];
        if (finite_count(v) != 1) continue;
        for (int k = 0; k < 3; ++k) {
            glm::vec4 a = v[k], b = v[(k + 1) % 3];
            if ((a.w == 0) == (b.w == 0)) continue;
            if (side_edges.count(key(a, b))) {
                std::swap(v[0], v[1]), ++flipped;
                break;
            }
            if (side_edges.count(key(b, a))) break;
        }
    }
    return flipped;
}

int ray_volume_count(std::span<const glm::vec4> tris, glm::dvec3 o, glm::dvec3 d, double t0,
                     double t1, glm::dvec3 pinf, double far) {
    int count = 0;
    for (size_t t = 0; t + 2 < tris.size(); t += 3) {
        glm::dvec3 v[3];
        for (int k = 0; k < 3; ++k) {
            glm::dvec4 h = tris[t + size_t(k)];
            v[k] = h.w == 0 ? pinf + glm::normalize(glm::dvec3(h)) * far : glm::dvec3(h) / h.w;
        }
        glm::dvec3 e1 = v[1] - v[0], e2 = v[2] - v[0], p = glm::cross(d, e2);
        double det = glm::dot(e1, p);
        if (std::abs(det) < 1e-300) continue;
        glm::dvec3 s = o - v[0];
        double u = glm::dot(s, p) / det;
        if (u < 0 || u > 1) continue;
        glm::dvec3 q = glm::cross(s, e1);
        double w = glm::dot(d, q) / det;
        if (w < 0 || u + w > 1) continue;
        double th = glm::dot(e2, q) / det;
        if (th <= t0 || th >= t1) continue;
        count += glm::dot(glm::cross(e1, e2), d) < 0 ? 1 : -1;
    }
    return count;
}

} // namespace penumbra::shadow
