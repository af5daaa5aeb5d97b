// Cutting a wedge's infinite hull at a plane beyond the receivers. The LI pass pays for every
// pixel a hull face covers, depth-tested or not; the part of a hull beyond the last receiver
// (under the ground, over the sky, towards the vanishing point) only ever fails the depth test
// or lands on empty pixels. The cut hull is still convex and closed, so a pixel's ray still meets
// exactly one front face before any receiver point inside the wedge.
#include "penumbra/shadow/wedge.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace penumbra::shadow {

namespace {

// Rays must leave through the plane at least this steeply (cosine): a grazing ray's exit point
// is far away and badly conditioned.
constexpr float kMinExitCosine = 0.02f;

} // namespace

bool hull_clip_plane(const WedgeHull& hull, glm::vec3 lo, glm::vec3 hi, glm::vec4& plane) {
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
    const float margin = 1e-3f * glm::length(hi - lo) + 1e-4f * std::abs(far) + 1e-5f;
    plane = glm::vec4(m, -(far + margin));
    return std::isfinite(plane.w);
}

bool clip_wedge_hull(WedgeHull& hull, glm::vec4 plane) {
    constexpr uint32_t kMaxV = limits::kMaxHullVertices;
    constexpr uint32_t kMaxT = limits::kMaxHullTriangles;
    const glm::vec3 n(plane);
    std::array<float, kMaxV> dist{};
    bool any_outside = false;
    for (uint32_t i = 0; i < hull.vertex_count; ++i) {
        const glm::vec4& v = hull.vertices[i];
        dist[i] = glm::dot(n, glm::vec3(v)) + plane.w * v.w;
        if (!std::isfinite(dist[i])) return false;
        // A ray that does not leave through the plane would make the cut hull unbounded.
        if (v.w == 0.0f && !(dist[i] > 0.0f)) return false;
        any_outside |= dist[i] > 0.0f;
    }
    if (!any_outside) return false;

    WedgeHull out;
    out.crossed_front = hull.crossed_front;
    out.crossed_back = hull.crossed_back;
    std::array<uint8_t, kMaxV> remap;
    remap.fill(0xff);
    for (uint32_t i = 0; i < hull.vertex_count; ++i)
        if (dist[i] <= 0.0f) {
            remap[i] = uint8_t(out.vertex_count);
            out.vertices[out.vertex_count++] = hull.vertices[i];
        }
    // One new vertex per cut edge, shared by the two triangles on it (keyed inside, outside).
    struct Cut {
        uint8_t inside, outside, vertex;
    };
    std::array<Cut, kMaxV * 2> cuts;
    uint32_t cut_count = 0;
    bool overflow = false;
    auto cut_vertex = [&](uint8_t i, uint8_t o) -> uint8_t {
        for (uint32_t k = 0; k < cut_count; ++k)
            if (cuts[k].inside == i && cuts[k].outside == o) return cuts[k].vertex;
        if (out.vertex_count == kMaxV || cut_count == cuts.size()) {
            overflow = true;
            return 0;
        }
        // The inside vertex is finite (every vertex at infinity is outside).
        const glm::vec3 p(hull.vertices[i]);
        const glm::vec4& q = hull.vertices[o];
        glm::vec3 x;
        if (q.w == 0.0f)
            x = p + (-dist[i] / dist[o]) * glm::vec3(q); // dist[o] = n · direction
        else
            x = p + (dist[i] / (dist[i] - dist[o])) * (glm::vec3(q) - p);
        const uint8_t v = uint8_t(out.vertex_count);
        out.vertices[out.vertex_count++] = glm::vec4(x, 1.0f);
        cuts[cut_count++] = {i, o, v};
        return v;
    };
    // Cap boundary: each cut triangle contributes the edge enter -> leave (the reverse of its own
    // new edge leave -> enter), so the cap winds counter-clockwise seen from outside.
    std::array<uint8_t, kMaxV> cap_next;
    cap_next.fill(0xff);
    uint32_t cap_edges = 0;
    auto emit = [&](uint8_t a, uint8_t b, uint8_t c, WedgeFace f) {
        if (out.triangle_count == kMaxT) {
            overflow = true;
            return;
        }
        out.triangles[out.triangle_count][0] = a;
        out.triangles[out.triangle_count][1] = b;
        out.triangles[out.triangle_count][2] = c;
        out.faces[out.triangle_count++] = f;
    };
    for (uint32_t t = 0; t < hull.triangle_count && !overflow; ++t) {
        std::array<uint8_t, 4> poly;
        uint32_t size = 0;
        uint8_t enter = 0xff, leave = 0xff;
        for (int k = 0; k < 3; ++k) {
            const uint8_t i = hull.triangles[t][k], j = hull.triangles[t][(k + 1) % 3];
            const bool in_i = dist[i] <= 0.0f, in_j = dist[j] <= 0.0f;
            if (in_i) poly[size++] = remap[i];
            if (in_i && !in_j) poly[size++] = leave = cut_vertex(i, j);
            if (!in_i && in_j) poly[size++] = enter = cut_vertex(j, i);
        }
        if (overflow) break;
        for (uint32_t k = 1; k + 1 < size; ++k)
            emit(poly[0], poly[k], poly[k + 1], hull.faces[t]);
        if (enter != 0xff && leave != 0xff) {
            if (cap_next[enter] != 0xff) return false; // not a simple loop: leave the hull
            cap_next[enter] = leave;
            ++cap_edges;
        }
    }
    if (overflow || cap_edges < 3) return false;
    // Walk the cap loop; it must visit every cap edge once.
    uint8_t start = 0xff;
    for (uint32_t v = 0; v < out.vertex_count && start == 0xff; ++v)
        if (cap_next[v] != 0xff) start = uint8_t(v);
    std::array<uint8_t, kMaxV> loop;
    uint32_t loop_size = 0;
    for (uint8_t v = start; loop_size <= cap_edges; v = cap_next[v]) {
        if (v == 0xff) return false;
        loop[loop_size++] = v;
        if (cap_next[v] == start) break;
    }
    if (loop_size != cap_edges) return false;
    for (uint32_t k = 1; k + 1 < loop_size; ++k)
        emit(loop[0], loop[k], loop[k + 1], WedgeFace::Far);
    if (overflow) return false;
    hull = out;
    return true;
}

} // namespace penumbra::shadow
