// The per-frame pipeline on the job system.
#include "penumbra/shadow/frame.hpp"

#include "penumbra/core/check.hpp"
#include "penumbra/core/clock.hpp"
#include "penumbra/shadow/enclosure.hpp"

namespace penumbra::shadow {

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

void run_light_shadow_job(const LightShadowJob& job) {
    PENUMBRA_CHECK(job.options && job.scratch && job.output, "incomplete light shadow job");
    PENUMBRA_CHECK(job.planes.size() == job.casters.size(), "one plane set per caster");
    LightShadow& out = *job.output;
    const ShadowOptions& opt = *job.options;
    out.light = job.light;
    out.casters.resize(job.casters.size());
    out.wedges.clear();
    out.timings = {};
    out.silhouette_edges = 0;

    for (size_t c = 0; c < job.casters.size(); ++c) {
        const ShadowCaster& caster = job.casters[c];
        PENUMBRA_CHECK(caster.adjacency != nullptr, "caster without adjacency");
        const MeshAdjacency& adj = *caster.adjacency;
        CasterShadow& cs = out.casters[c];

        Stopwatch sw;
        caster_silhouette(adj, caster.positions, job.planes[c], job.light.centre,
                          opt.reference_silhouettes, job.scratch->loops, cs.lit, cs.light_inside,
                          cs.silhouette, cs.loops);
        out.silhouette_edges += uint32_t(cs.silhouette.size());
        out.timings.silhouette_ms += sw.elapsed_ms();

        sw.restart();
        cs.first_wedge = uint32_t(out.wedges.wedges.size());
        build_wedges(adj, caster.positions, cs.loops, job.light, opt.wedges, job.scratch->wedges,
                     out.wedges);
        cs.wedge_count = uint32_t(out.wedges.wedges.size()) - cs.first_wedge;
        out.timings.wedge_ms += sw.elapsed_ms();
    }
}

void build_shadow_frame(JobSystem& jobs, std::span<const ShadowCaster> casters,
                        std::span<const ShadowLight> lights, const ShadowOptions& options,
                        ShadowFrame& frame) {
    Stopwatch sw;
    frame.planes.resize(casters.size());
    jobs.parallel_for(casters.size(), 1, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) {
            PENUMBRA_CHECK(casters[i].adjacency != nullptr, "caster without adjacency");
            compute_triangle_planes(*casters[i].adjacency, casters[i].positions, frame.planes[i]);
        }
    });
    frame.planes_ms = sw.elapsed_ms();

    frame.scratch.resize(lights.size());
    frame.lights.resize(lights.size());
    jobs.parallel_for(lights.size(), 1, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) {
            LightShadowJob job;
            job.casters = casters;
            job.planes = frame.planes;
            job.light = lights[i];
            job.options = &options;
            job.scratch = &frame.scratch[i];
            job.output = &frame.lights[i];
            run_light_shadow_job(job);
        }
    });
}

} // namespace penumbra::shadow
