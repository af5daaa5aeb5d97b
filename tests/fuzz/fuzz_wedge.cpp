// libFuzzer target: the CPU wedge builder and LI evaluation (modules/shadow) on a few triangles
// and 1-3 spherical lights decoded from the input bytes. Coordinates are small integers on a
// grid times a per-input power-of-two scale (2^-40 .. 2^20), so repeated vertices, collinear
// and zero-area triangles, edges along light rays and lights inside or touching casters come
// up constantly; an escape code also allows raw float bits (NaN and inf must be rejected by
// build_adjacency as data errors). For every light, the whole pipeline runs (build_shadow_frame:
// planes, facing, silhouettes, loops, wedges, hulls, the exact method's potential silhouette
// edges and their hulls) and then:
//   - the fast silhouette equals the reference one (as a sorted multiset),
//   - every CPU and GPU wedge plane and every hull vertex is finite,
//   - LI at a few points in and around the scene is finite before clamping and in [0, 1] after,
//     through point_visibility and through the GPU's per-pixel form from near the light,
//   - every exact edge and hull vertex is finite, every region box finite, empty or flagged
//     unbounded, every hull index in range, and the exact model's V at the same points in [0, 1].
// Any violation is __builtin_trap(); a contract violation aborts (both count as crashes).
#include "fuzz_common.hpp"

#include "penumbra/core/jobs.hpp"
#include "penumbra/shadow/adjacency.hpp"
#include "penumbra/shadow/exact.hpp"
#include "penumbra/shadow/frame.hpp"
#include "penumbra/shadow/li_eval.hpp"
#include "penumbra/shadow/silhouette.hpp"
#include "penumbra/shadow/visibility.hpp"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

namespace {

using namespace penumbra;
using namespace penumbra::shadow;

void require(bool ok) {
    if (!ok) __builtin_trap();
}

bool finite4(glm::vec4 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

bool finite3(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Reads the input front to back; past the end every read is 0, so any prefix is a valid input.
struct Bytes {
    const uint8_t* p;
    size_t n;
    uint8_t u8() {
        if (n == 0) return 0;
        --n;
        return *p++;
    }
    float raw_float() {
        uint32_t bits =
            uint32_t(u8()) | uint32_t(u8()) << 8 | uint32_t(u8()) << 16 | uint32_t(u8()) << 24;
        float f;
        std::memcpy(&f, &bits, sizeof f);
        return f;
    }
};

struct Decoder {
    Bytes in;
    float scale = 1.0f;
    bool allow_raw = false;
    // One coordinate: a grid value in [-8, 7.75] times scale, or (escape 0x80) raw float bits.
    float coord() {
        uint8_t b = in.u8();
        if (b == 0x80 && allow_raw) { // NaN and inf pass (rejected as data); finite: in range
            float f = in.raw_float();
            return std::isfinite(f) ? std::clamp(f, -1.0e6f, 1.0e6f) : f;
        }
        return float(int8_t(b)) * 0.0625f * scale;
    }
    glm::vec3 vec3() {
        float x = coord();
        float y = coord();
        float z = coord();
        return {x, y, z};
    }
    float radius() {
        uint8_t b = in.u8();
        if (b < 64) return 0.0f; // a quarter of all lights are points: hard shadows
        return float(b - 63) * (1.0f / 64.0f) * scale;
    }
};

struct Case {
    std::vector<glm::vec3> positions;
    std::vector<uint32_t> indices;
    std::vector<ShadowLight> lights;
    std::vector<glm::vec3> probes;
    BuildSettings options;
    bool falloff = false;
};

Case decode(const uint8_t* data, size_t size) {
    Decoder d{Bytes{data, size}};
    Case c;
    uint8_t flags = d.in.u8();
    uint8_t counts = d.in.u8();
    // 2^-40 .. 2^20 (1e-12 .. 1e6). Far beyond that Eq. 3's one-division form (li_eval.hpp
    // wedge_s: cubic in distances, times side-direction reciprocals) overflows float to
    // inf / inf = NaN: a known limit (README.md, known/), not fuzzed until it is fixed.
    int scale_exp = int(d.in.u8() % 61) - 40;
    d.scale = std::ldexp(1.0f, scale_exp);
    d.allow_raw = (flags & 0x80) != 0;

    WedgeOptions& w = c.options.wedges;
    w.corner_wedges = (flags & 0x01) == 0;
    w.reflex_corner_wedges = (flags & 0x02) != 0;
    w.remove_parallel_edges = (flags & 0x04) == 0;
    w.build_hulls = (flags & 0x08) == 0;
    w.clip_hulls = (flags & 0x10) == 0;
    c.options.reference_silhouettes = (flags & 0x20) != 0;
    c.options.build_exact = true;
    c.falloff = (flags & 0x40) != 0;

    size_t vertex_count = 3 + (counts & 0x07);       // 3 .. 10
    size_t triangle_count = 1 + ((counts >> 3) & 7); // 1 .. 8
    size_t light_count = 1 + (counts >> 6) % 3;      // 1 .. 3
    for (size_t i = 0; i < vertex_count; ++i)
        c.positions.push_back(d.vec3());
    for (size_t i = 0; i < triangle_count * 3; ++i)
        c.indices.push_back(d.in.u8() % vertex_count);
    for (size_t i = 0; i < light_count; ++i) {
        glm::vec3 centre = d.vec3();
        c.lights.push_back({centre, d.radius()});
    }

    glm::vec3 lo = c.positions[0], hi = c.positions[0];
    for (glm::vec3 p : c.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    w.receivers_min = lo - (hi - lo);
    w.receivers_max = hi + (hi - lo);
    // Probes: explicit points, vertices, and points behind each vertex as seen from the light
    // (where shadows fall), all at the scene's own scale.
    for (int i = 0; i < 3; ++i)
        c.probes.push_back(d.vec3());
    for (glm::vec3 p : c.positions) {
        c.probes.push_back(p);
        glm::vec3 from = c.lights[0].centre;
        c.probes.push_back(p + (p - from) * (0.25f + float(d.in.u8()) / 64.0f));
    }
    return c;
}

void check_light(const LightShadow& out, std::span<const ShadowCaster> casters,
                 const MeshAdjacency& adj, std::span<const glm::vec3> positions, const Case& c) {
    const WedgeOutput& w = out.casters[0].wedges; // one caster: the light's whole output
    std::vector<SilhouetteEdge> fast = out.casters[0].silhouette;
    std::sort(fast.begin(), fast.end());
    require(fast == find_silhouette_edges_reference(adj, positions, out.light.centre));

    for (const Wedge& x : w.wedges)
        for (glm::vec4 v : {x.front, x.back, x.left, x.right, x.quad, x.edge})
            require(finite4(v));
    for (const GpuWedge& x : w.gpu_wedges)
        for (glm::vec4 v : {x.front, x.back, x.left, x.right, x.quad, x.edge, x.cut_left,
                            x.cut_right, x.left_dir, x.right_dir, x.edge_dir, x.recip})
            require(finite4(v));
    for (const GpuWedgeVertex& v : w.hull_vertices)
        require(finite4(v.position));
    require(w.hull_indices.size() % 3 == 0);
    for (uint32_t i : w.hull_indices)
        require(i < w.hull_vertices.size());

    const CasterShadow& cs = out.casters[0];
    for (const GpuExactEdge& e : cs.exact_edges)
        for (glm::vec4 v : {e.a, e.b, e.plane_fwd, e.plane_back})
            require(finite4(v));
    const ExactHulls& xh = cs.exact_hulls;
    for (const GpuWedgeVertex& v : xh.vertices)
        require(finite4(v.position) && v.wedge < cs.exact_edges.size());
    for (const auto* list : {&xh.far_indices, &xh.near_indices}) {
        require(list->size() % 3 == 0);
        for (uint32_t i : *list)
            require(i < xh.vertices.size());
    }
    require(xh.boxes.size() == 2 * cs.exact_edges.size());
    for (size_t e = 0; e < cs.exact_edges.size(); ++e) {
        // Flagged unbounded (w = 1), empty (min > max, infinities allowed) or finite.
        const glm::vec4 lo = xh.boxes[2 * e], hi = xh.boxes[2 * e + 1];
        if (lo.w != 0.0f) continue;
        require(!glm::any(glm::isnan(lo)) && !glm::any(glm::isnan(hi)));
        if (glm::all(glm::lessThanEqual(glm::vec3(lo), glm::vec3(hi))))
            require(finite4(lo) && finite4(hi));
    }
    for (uint32_t e : xh.unbounded)
        require(e < cs.exact_edges.size());

    const std::vector<GpuWedge>& g = w.gpu_wedges;
    glm::vec3 eye = out.light.centre + glm::vec3(0.0f, 0.0f, 0.01f);
    for (glm::vec3 p : c.probes) {
        if (!finite3(p)) continue;
        float li = eye_visibility(out, casters, p, c.falloff);
        if (penumbra::fuzz::verbose())
            std::fprintf(stderr, "light (%g %g %g) r %g, %zu wedges, p (%g %g %g): LI %g\n",
                         out.light.centre.x, out.light.centre.y, out.light.centre.z,
                         out.light.radius, g.size(), p.x, p.y, p.z, li);
        if (penumbra::fuzz::verbose() && !std::isfinite(li))
            for (const GpuWedge& w : g)
                std::fprintf(stderr, "  wedge: corrects %d s %g recip (%g %g %g %g) side %g %g\n",
                             int(li::wedge_corrects(w, p)), li::wedge_s(w, p), w.recip.x, w.recip.y,
                             w.recip.z, w.recip.w, w.left_dir.w, w.right_dir.w);
        require(std::isfinite(li));
        float vis = point_visibility(out, casters, p, c.falloff);
        require(vis >= 0.0f && vis <= 1.0f);
        float pixel = li::segment_visibility(g.data(), uint32_t(g.size()), 1.0f, eye, p, c.falloff);
        require(pixel >= 0.0f && pixel <= 1.0f);
        const float exact = exact_visibility(p, out.light, cs.exact_edges, 0);
        require(exact >= 0.0f && exact <= 1.0f);
    }
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    penumbra::fuzz::quiet_logs();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    Case c = decode(data, size);
    Result<MeshAdjacency> adj = build_adjacency(c.positions, c.indices);
    if (!adj) return 0; // non-finite positions: a data error, reported, fine
    ShadowCaster caster{&*adj, c.positions};
    for (const ShadowLight& l : c.lights)
        if (!finite3(l.centre) || !std::isfinite(l.radius)) return 0; // callers' contract

    static JobSystem inline_jobs(0);
    ShadowFrame frame;
    std::span<const ShadowCaster> casters(&caster, 1);
    build_shadow_frame(inline_jobs, casters, c.lights, {glm::vec3(0.0f), 0.0f}, c.options, frame);
    require(frame.lights.size() == c.lights.size());
    for (const LightShadow& out : frame.lights)
        check_light(out, casters, *adj, c.positions, c);
    return 0;
}
