// The per-frame pipeline on the job system: triangle planes, pair jobs, merge.
#include "penumbra/shadow/frame.hpp"

#include "penumbra/core/check.hpp"
#include "penumbra/core/clock.hpp"
#include "penumbra/shadow/enclosure.hpp"
#include "penumbra/shadow/hull.hpp"
#include "penumbra/shadow/li_eval.hpp"
#include "penumbra/shadow/point_volume.hpp"
#include "penumbra/shadow/visibility.hpp"

#include <algorithm>
#include <array>

namespace penumbra::shadow {

namespace {

bool near_eye(const GpuWedge& w, glm::vec3 eye, float radius) {
    return li::plane_distance(w.front, eye) <= radius &&
           li::plane_distance(w.back, eye) <= radius && li::plane_distance(w.left, eye) <= radius &&
           li::plane_distance(w.right, eye) <= radius;
}

// Runs body(i) for i in [0, n), one item per job when parallel, else inline.
template <class F>
void for_each_item(JobSystem& jobs, size_t n, bool parallel, F&& body) {
    jobs.parallel_for(n, parallel ? 1 : n + 1, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i)
            body(i);
    });
}

void reset_frame(FrameShadows& f, glm::vec3 eye) {
    f.wedges.clear();
    f.vertices.clear();
    f.indices.clear();
    f.lights.clear();
    f.volume_vertices.clear();
    f.quad_vertices.clear();
    f.silhouette_lines.clear();
    f.exact_edges.clear();
    f.exact_vertices.clear();
    f.exact_indices.clear();
    f.exact_unbounded.clear();
    f.exact_boxes.clear();
    f.eye = eye;
}

// The quad of an edge wedge a -> b seen from light c: (b, a, a∞, b∞), the winding
// append_shadow_volume gives its side quads (counter-clockwise from outside).
void append_quad(const Wedge& w, glm::vec3 c, bool clip, const FrameShadows& f,
                 std::vector<glm::vec4>& out) {
    const glm::vec4 a(w.a, 1.0f), b(w.b, 1.0f);
    const glm::vec4 a_far(w.a - c, 0.0f), b_far(w.b - c, 0.0f);
    if (clip) {
        const std::array<glm::vec4, 4> quad{b, a, a_far, b_far};
        append_quad_in_box(quad, f.receivers_min, f.receivers_max, out);
    } else {
        out.insert(out.end(), {b, a, a_far, b, a_far, b_far});
    }
}

// Appends one light's GPU wedges, volumes, quads and silhouette lines; sums its stats into
// `range`.
void merge_light_wedges(const LightShadow& light, bool clip_quads, FrameShadows& f,
                        LightShadowRange& range, ShadowTimings& t) {
    range.wedge_first = uint32_t(f.wedges.size());
    range.volume_first = uint32_t(f.volume_vertices.size());
    range.quad_first = uint32_t(f.quad_vertices.size());
    range.exact_first = uint32_t(f.exact_edges.size());
    int caps = 0;
    for (const CasterShadow& cs : light.casters) {
        f.volume_vertices.insert(f.volume_vertices.end(), cs.volume.begin(), cs.volume.end());
        t.silhouette_ms += cs.silhouette_ms;
        t.wedge_ms += cs.wedge_ms;
        range.silhouette_edges += uint32_t(cs.silhouette.size());
        range.stats += cs.wedges.stats;
        caps += cs.eye_caps;
        f.exact_edges.insert(f.exact_edges.end(), cs.exact_edges.begin(), cs.exact_edges.end());
        f.wedges.insert(f.wedges.end(), cs.wedges.gpu_wedges.begin(), cs.wedges.gpu_wedges.end());
        for (const Wedge& wd : cs.wedges.wedges)
            if (wd.kind == WedgeKind::Edge) {
                f.silhouette_lines.insert(f.silhouette_lines.end(), {wd.a, wd.b});
                append_quad(wd, light.light.centre, clip_quads, f, f.quad_vertices);
            }
    }
    range.quad_count = uint32_t(f.quad_vertices.size()) - range.quad_first;
    range.exact_count = uint32_t(f.exact_edges.size()) - range.exact_first;
    range.wedge_count = uint32_t(f.wedges.size()) - range.wedge_first;
    range.volume_count = uint32_t(f.volume_vertices.size()) - range.volume_first;
    // The clear value: the camera's hard shadow-volume count (li_eval.hpp); each pixel adds its
    // wedges' quad crossings and corrections.
    range.eye_li = li::li_clear_value(caps);
}

// Appends one light's exact-edge hulls and unbounded edges, edge indices made local to the
// light (its casters' edges are concatenated from range.exact_first).
void merge_exact_hulls(const LightShadow& light, ShadowFrame& frame, LightShadowRange& range) {
    FrameShadows& f = frame.merged;
    range.exact_unbounded_first = uint32_t(f.exact_unbounded.size());
    uint32_t edge_base = 0;
    std::vector<uint32_t>& vertex_base = frame.vertex_base; // per caster
    vertex_base.clear();
    for (const CasterShadow& cs : light.casters) {
        vertex_base.push_back(uint32_t(f.exact_vertices.size()));
        for (GpuWedgeVertex v : cs.exact_hulls.vertices) {
            v.wedge += edge_base;
            f.exact_vertices.push_back(v);
        }
        for (uint32_t e : cs.exact_hulls.unbounded)
            f.exact_unbounded.push_back(e + edge_base);
        f.exact_boxes.insert(f.exact_boxes.end(), cs.exact_hulls.boxes.begin(),
                             cs.exact_hulls.boxes.end());
        edge_base += uint32_t(cs.exact_edges.size());
    }
    for (int pass = 0; pass < 2; ++pass) {
        const uint32_t first = uint32_t(f.exact_indices.size());
        for (size_t c = 0; c < light.casters.size(); ++c) {
            const ExactHulls& h = light.casters[c].exact_hulls;
            for (uint32_t i : pass == 0 ? h.far_indices : h.near_indices)
                f.exact_indices.push_back(i + vertex_base[c]);
        }
        const uint32_t count = uint32_t(f.exact_indices.size()) - first;
        (pass == 0 ? range.exact_far_first : range.exact_near_first) = first;
        (pass == 0 ? range.exact_far_count : range.exact_near_count) = count;
    }
    range.exact_unbounded_count = uint32_t(f.exact_unbounded.size()) - range.exact_unbounded_first;
}

// Appends one light's hull vertices (wedge index made global) and its triangles: far hulls
// (front faces, z-tested) first, then near ones (back faces, no depth test: the camera may be
// inside them).
void merge_light_hulls(const LightShadow& light, const ShadowView& view, ShadowFrame& frame,
                       LightShadowRange& range) {
    FrameShadows& f = frame.merged;
    const GpuWedge* lw = f.wedges.data() + range.wedge_first;
    frame.near_flags.assign(range.wedge_count, 0);
    for (uint32_t i = 0; i < range.wedge_count; ++i)
        frame.near_flags[i] = near_eye(lw[i], view.eye, view.near_radius);
    frame.vertex_base.assign(light.casters.size(), 0);
    uint32_t base = range.wedge_first;
    for (size_t c = 0; c < light.casters.size(); ++c) {
        const WedgeOutput& w = light.casters[c].wedges;
        frame.vertex_base[c] = uint32_t(f.vertices.size());
        for (GpuWedgeVertex g : w.hull_vertices) {
            g.wedge += base;
            f.vertices.push_back(g);
        }
        base += uint32_t(w.gpu_wedges.size());
    }
    for (uint8_t pass = 0; pass < 2; ++pass) {
        const uint32_t first = uint32_t(f.indices.size());
        for (size_t c = 0; c < light.casters.size(); ++c) {
            const auto& hi = light.casters[c].wedges.hull_indices;
            const uint32_t vb = frame.vertex_base[c];
            for (size_t t = 0; t + 2 < hi.size(); t += 3) {
                const uint32_t wedge = f.vertices[vb + hi[t]].wedge; // global
                if (frame.near_flags[wedge - range.wedge_first] != pass) continue;
                f.indices.insert(f.indices.end(), {vb + hi[t], vb + hi[t + 1], vb + hi[t + 2]});
            }
        }
        const uint32_t count = uint32_t(f.indices.size()) - first;
        (pass == 0 ? range.far_first : range.near_first) = first;
        (pass == 0 ? range.far_count : range.near_count) = count;
    }
}

void merge_frame(const ShadowView& view, bool clip_quads, ShadowFrame& frame) {
    Stopwatch sw;
    ShadowTimings& t = frame.timings;
    for (const LightShadow& light : frame.lights) {
        LightShadowRange range;
        range.light = light.light;
        merge_light_wedges(light, clip_quads, frame.merged, range, t);
        merge_exact_hulls(light, frame, range);
        merge_light_hulls(light, view, frame, range);
        t.silhouette_edges += range.silhouette_edges;
        t.wedges += range.wedge_count;
        frame.merged.lights.push_back(range);
    }
    t.merge_ms = sw.elapsed_ms();
}

} // namespace

void caster_silhouette(const MeshAdjacency& adj, std::span<const glm::vec3> positions,
                       const TrianglePlanes& planes, glm::vec3 light, bool reference,
                       LoopScratch& scratch, std::vector<uint8_t>& lit, bool& light_inside,
                       std::vector<SilhouetteEdge>& edges, SilhouetteLoops& loops) {
    compute_facing(planes, light, lit);
    light_inside = light_inside_closed(adj, positions, planes, light);
    edges.clear(); // find_silhouette_edges appends; the caller's buffer lives on
    if (reference)
        edges = find_silhouette_edges_reference(adj, positions, light);
    else
        find_silhouette_edges(adj, lit, edges);
    chain_loops(adj, positions, light, edges, scratch, loops);
}

void run_pair_shadow_job(const PairShadowJob& job) {
    PENUMBRA_CHECK(job.caster && job.planes && job.settings && job.scratch && job.output,
                   "incomplete pair shadow job");
    PENUMBRA_CHECK(job.caster->adjacency != nullptr, "caster without adjacency");
    const ShadowCaster& caster = *job.caster;
    const MeshAdjacency& adj = *caster.adjacency;
    const BuildSettings& st = *job.settings;
    CasterShadow& out = *job.output;

    Stopwatch sw;
    caster_silhouette(adj, caster.positions, *job.planes, job.light.centre,
                      st.reference_silhouettes, job.scratch->loops, out.lit, out.light_inside,
                      out.silhouette, out.loops);
    out.silhouette_ms = sw.elapsed_ms();

    sw.restart();
    out.wedges.clear();
    out.eye_caps = 0;
    if (st.build_wedges) {
        build_wedges(adj, caster.positions, out.loops, job.light, st.wedges, job.scratch->wedges,
                     out.wedges);
        out.eye_caps = cap_crossings(caster, out.lit, out.light_inside, job.light.centre, job.eye);
    }
    out.exact_edges.clear();
    out.exact_hulls.clear();
    if (st.build_exact) {
        potential_silhouette_edges(adj, caster.positions, *job.planes, job.light, out.exact_edges);
        build_exact_hulls(out.exact_edges, job.light, st.wedges.receivers_min,
                          st.wedges.receivers_max, job.eye, job.near_radius,
                          st.exact_dihedral_pieces, out.exact_hulls);
    }
    out.volume.clear();
    if (st.build_volumes)
        append_shadow_volume(adj, caster.positions, out.lit, out.light_inside, out.silhouette,
                             job.light.centre, out.volume);
    out.wedge_ms = sw.elapsed_ms();
}

void build_shadow_frame(JobSystem& jobs, std::span<const ShadowCaster> casters,
                        std::span<const ShadowLight> lights, const ShadowView& view,
                        const BuildSettings& settings, ShadowFrame& frame) {
    Stopwatch wall;
    frame.timings = {};
    ShadowTimings& t = frame.timings;
    t.casters = uint32_t(casters.size());
    reset_frame(frame.merged, view.eye);
    frame.merged.receivers_min = settings.wedges.receivers_min;
    frame.merged.receivers_max = settings.wedges.receivers_max;

    frame.planes.resize(casters.size());
    for_each_item(jobs, casters.size(), settings.parallel, [&](size_t i) {
        PENUMBRA_CHECK(casters[i].adjacency != nullptr, "caster without adjacency");
        compute_triangle_planes(*casters[i].adjacency, casters[i].positions, frame.planes[i]);
    });
    t.planes_ms = wall.elapsed_ms();
    for (const ShadowCaster& c : casters)
        t.triangles += c.adjacency->triangle_count;

    const size_t nc = casters.size(), pairs = lights.size() * nc;
    frame.lights.resize(lights.size());
    frame.scratch.resize(pairs);
    for (size_t l = 0; l < lights.size(); ++l) {
        frame.lights[l].light = lights[l];
        frame.lights[l].casters.resize(nc);
    }
    auto run_pair = [&](size_t i) {
        const size_t l = i / nc, c = i % nc;
        PairShadowJob job;
        job.caster = &casters[c];
        job.planes = &frame.planes[c];
        job.light = lights[l];
        job.eye = view.eye;
        job.near_radius = view.near_radius;
        job.settings = &settings;
        job.scratch = &frame.scratch[i];
        job.output = &frame.lights[l].casters[c];
        run_pair_shadow_job(job);
    };
    if (settings.split == JobSplit::Pairs || nc == 0) {
        for_each_item(jobs, pairs, settings.parallel, run_pair);
    } else {
        for_each_item(jobs, lights.size(), settings.parallel, [&](size_t l) {
            for (size_t c = 0; c < nc; ++c)
                run_pair(l * nc + c);
        });
    }
    merge_frame(view, settings.clip_quads, frame);
    t.wall_ms = wall.elapsed_ms();
}

} // namespace penumbra::shadow
