// Shadow CPU pipeline benchmark: a 100k-triangle closed caster, deformed every frame as skinning
// would, one light on one thread, stage by stage, fast vs reference; then build_shadow_frame
// (what ShadowSystem::update runs every frame in the game and the tools) for one light and for
// several lights and casters on the job system, split by pairs or by lights. Two casters (benchmark
// argument): 0 = a torus knot (long, thin, twisted: ~2.5k silhouette edges), 1 = a noisy sphere
// (~350). Target: silhouettes + wedges <= 1 ms per light here.
#include "meshes.hpp"

#include "penumbra/core/jobs.hpp"
#include "penumbra/shadow/adjacency.hpp"
#include "penumbra/shadow/frame.hpp"

#include <glm/common.hpp>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>

using namespace penumbra;
using namespace penumbra::shadow;
using namespace penumbra::shadow::test;

namespace {

struct Fixture {
    TestMesh mesh;
    MeshAdjacency adjacency;
    std::vector<std::vector<glm::vec3>> frames; // pre-deformed positions, cycled
    ShadowLight light{{0.5f, 0.7f, 9.0f}, 0.6f};
    glm::vec3 lo{1e30f}, hi{-1e30f}; // bounds of every frame, as WorldGeometry keeps them
    explicit Fixture(int kind) {
        // Both 100,000 triangles.
        mesh = kind == 0 ? torus_knot(1.0f, 0.35f, 2, 3, 500, 100)
                         : noisy_sphere(glm::vec3(0), 2.0f, 250, 201, 0.15f, 3);
        auto adj = build_adjacency(mesh.positions, mesh.indices);
        if (!adj) {
            std::fprintf(stderr, "%s\n", adj.error().message.c_str());
            std::abort();
        }
        adjacency = std::move(*adj);
        frames.resize(8);
        for (size_t i = 0; i < frames.size(); ++i) {
            deform(mesh.positions, frames[i], 0.3f * float(i), 0.02f);
            for (const glm::vec3& p : frames[i])
                lo = glm::min(lo, p), hi = glm::max(hi, p);
        }
    }
    std::span<const glm::vec3> frame(size_t i) const { return frames[i % frames.size()]; }
};

const Fixture& fixture(int kind) {
    static Fixture knot(0), sphere(1);
    return kind == 0 ? knot : sphere;
}

void counters(benchmark::State& state, const LightShadowRange& out, const Fixture& f) {
    state.counters["sil_edges"] = double(out.silhouette_edges);
    state.counters["loops"] = double(out.stats.loops);
    state.counters["wedges"] = double(out.wedge_count);
    state.counters["corner_wedges"] = double(out.stats.corner_wedges);
    state.counters["hull_tris"] = double(out.stats.hull_triangles);
    state.counters["triangles"] = double(f.adjacency.triangle_count);
}

// The receivers' box the frame cuts hulls to (ShadowSystem: every receiver and the eye).
void receivers_box(BuildSettings& s) {
    s.wedges.receivers_min = glm::vec3(-6.0f);
    s.wedges.receivers_max = glm::vec3(6.0f);
}

void BM_TrianglePlanes(benchmark::State& state) {
    const Fixture& f = fixture(int(state.range(0)));
    TrianglePlanes planes;
    size_t i = 0;
    for (auto _ : state) {
        compute_triangle_planes(f.adjacency, f.frame(i++), planes);
        benchmark::DoNotOptimize(planes.d.data());
    }
}
BENCHMARK(BM_TrianglePlanes)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Facing + silhouette edges + loops for one light (planes precomputed, as they are shared).
void silhouette(benchmark::State& state, bool reference) {
    const Fixture& f = fixture(int(state.range(0)));
    std::vector<TrianglePlanes> planes(f.frames.size());
    for (size_t k = 0; k < planes.size(); ++k)
        compute_triangle_planes(f.adjacency, f.frames[k], planes[k]);
    std::vector<uint8_t> lit;
    std::vector<SilhouetteEdge> edges;
    LoopScratch scratch;
    SilhouetteLoops loops;
    size_t i = 0;
    for (auto _ : state) {
        size_t k = i++ % f.frames.size();
        edges.clear();
        if (reference) {
            edges = find_silhouette_edges_reference(f.adjacency, f.frames[k], f.light.centre);
        } else {
            compute_facing(planes[k], f.light.centre, lit);
            find_silhouette_edges(f.adjacency, lit, edges);
        }
        chain_loops(f.adjacency, f.frames[k], f.light.centre, edges, scratch, loops);
        benchmark::DoNotOptimize(loops.vertices.data());
    }
    state.counters["sil_edges"] = double(edges.size());
    state.counters["loops"] = double(loops.loops.size());
}
void BM_Silhouette_Fast(benchmark::State& s) {
    silhouette(s, false);
}
void BM_Silhouette_Reference(benchmark::State& s) {
    silhouette(s, true);
}
BENCHMARK(BM_Silhouette_Fast)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Silhouette_Reference)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Wedges, packing and hulls for one light from precomputed loops. Clipped: the hulls cut to a
// receiver box around the caster as ShadowSystem does every frame (WedgeOptions::clip_hulls).
enum class Hulls { None, Infinite, Clipped };
void wedges(benchmark::State& state, Hulls hulls) {
    const Fixture& f = fixture(int(state.range(0)));
    struct Loops {
        SilhouetteLoops loops;
    };
    std::vector<Loops> per_frame(f.frames.size());
    LoopScratch ls;
    for (size_t k = 0; k < f.frames.size(); ++k) {
        TrianglePlanes planes;
        compute_triangle_planes(f.adjacency, f.frames[k], planes);
        std::vector<uint8_t> lit;
        std::vector<SilhouetteEdge> edges;
        compute_facing(planes, f.light.centre, lit);
        find_silhouette_edges(f.adjacency, lit, edges);
        chain_loops(f.adjacency, f.frames[k], f.light.centre, edges, ls, per_frame[k].loops);
    }
    WedgeOptions opt;
    opt.build_hulls = hulls != Hulls::None;
    opt.clip_hulls = hulls == Hulls::Clipped;
    opt.receivers_min = glm::vec3(-6.0f);
    opt.receivers_max = glm::vec3(6.0f);
    WedgeScratch scratch;
    WedgeOutput out;
    size_t i = 0;
    for (auto _ : state) {
        size_t k = i++ % f.frames.size();
        out.clear();
        build_wedges(f.adjacency, f.frames[k], per_frame[k].loops, f.light, opt, scratch, out);
        benchmark::DoNotOptimize(out.gpu_wedges.data());
    }
    state.counters["wedges"] = double(out.wedges.size());
    state.counters["corner_wedges"] = double(out.stats.corner_wedges);
    state.counters["hull_tris"] = double(out.stats.hull_triangles);
    state.counters["clipped"] = double(out.stats.hulls_clipped);
}
void BM_Wedges(benchmark::State& s) {
    wedges(s, Hulls::Infinite);
}
void BM_Wedges_NoHulls(benchmark::State& s) {
    wedges(s, Hulls::None);
}
void BM_Wedges_Clipped(benchmark::State& s) {
    wedges(s, Hulls::Clipped);
}
BENCHMARK(BM_Wedges)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Wedges_NoHulls)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Wedges_Clipped)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Everything one light costs on one thread, through build_shadow_frame: planes + facing +
// silhouette + loops + wedges + hulls + the merge into the GPU arrays. Clipped: the hulls cut to
// the receivers' box, as every frame of the game and the tools does.
enum class Silhouettes { Fast, Reference };
void light_total(benchmark::State& state, Silhouettes sil, Hulls hulls) {
    const Fixture& f = fixture(int(state.range(0)));
    BuildSettings opt;
    opt.reference_silhouettes = sil == Silhouettes::Reference;
    if (hulls == Hulls::Clipped) receivers_box(opt);
    JobSystem inline_jobs(0);
    ShadowFrame frame;
    ShadowCaster caster{&f.adjacency, {}, f.lo, f.hi}; // with bounds, as ShadowSystem passes
    size_t i = 0;
    for (auto _ : state) {
        caster.positions = f.frame(i++);
        build_shadow_frame(inline_jobs, {&caster, 1}, {&f.light, 1}, {glm::vec3(0, 0, 8), 0.1f},
                           opt, frame);
        benchmark::DoNotOptimize(frame.merged.wedges.data());
    }
    counters(state, frame.merged.lights[0], f);
    state.counters["silhouette_ms"] = frame.timings.silhouette_ms;
    state.counters["wedge_ms"] = frame.timings.wedge_ms;
    state.counters["planes_ms"] = frame.timings.planes_ms;
    state.counters["merge_ms"] = frame.timings.merge_ms;
}
void BM_Light_Total_Fast(benchmark::State& s) {
    light_total(s, Silhouettes::Fast, Hulls::Infinite);
}
void BM_Light_Total_Reference(benchmark::State& s) {
    light_total(s, Silhouettes::Reference, Hulls::Infinite);
}
void BM_Light_Total_Clipped(benchmark::State& s) {
    light_total(s, Silhouettes::Fast, Hulls::Clipped);
}
// The exact method's CPU half on top of the clipped light: potential silhouette edges and their
// influence hulls (cut to the box and to the dihedral pieces), through build_shadow_frame.
void BM_Light_Total_Exact(benchmark::State& state) {
    const Fixture& f = fixture(int(state.range(0)));
    BuildSettings opt;
    opt.build_exact = true;
    receivers_box(opt);
    JobSystem inline_jobs(0);
    ShadowFrame frame;
    ShadowCaster caster{&f.adjacency, {}, f.lo, f.hi};
    size_t i = 0;
    for (auto _ : state) {
        caster.positions = f.frame(i++);
        build_shadow_frame(inline_jobs, {&caster, 1}, {&f.light, 1}, {glm::vec3(0, 0, 8), 0.1f},
                           opt, frame);
        benchmark::DoNotOptimize(frame.merged.exact_indices.data());
    }
    state.counters["exact_edges"] = double(frame.merged.exact_edges.size());
    state.counters["hull_triangles"] = double(frame.merged.exact_indices.size() / 3);
    state.counters["unbounded"] = double(frame.merged.exact_unbounded.size());
}
BENCHMARK(BM_Light_Total_Exact)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Light_Total_Fast)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Light_Total_Reference)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Light_Total_Clipped)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The frame on the job system (args: caster kind, lights, casters, worker threads, split 0 =
// pairs, 1 = lights). Every caster is the fixture's mesh; the hulls are cut to the receivers' box.
void BM_Frame(benchmark::State& state) {
    const Fixture& f = fixture(int(state.range(0)));
    const int lights = int(state.range(1)), casters = int(state.range(2));
    JobSystem jobs(int(state.range(3)));
    std::vector<ShadowLight> ls;
    for (int l = 0; l < lights; ++l)
        ls.push_back({glm::vec3(6.0f * std::cos(l * 1.7f), 6.0f * std::sin(l * 1.7f), 7.0f), 0.5f});
    BuildSettings opt;
    receivers_box(opt);
    opt.split = state.range(4) == 0 ? JobSplit::Pairs : JobSplit::Lights;
    ShadowFrame frame;
    std::vector<ShadowCaster> cs(size_t(casters), ShadowCaster{&f.adjacency, {}, f.lo, f.hi});
    size_t i = 0;
    for (auto _ : state) {
        for (ShadowCaster& c : cs)
            c.positions = f.frame(i++);
        build_shadow_frame(jobs, cs, ls, {glm::vec3(0, 0, 8), 0.1f}, opt, frame);
        benchmark::DoNotOptimize(frame.merged.wedges.data());
    }
    state.counters["wedges_total"] = double(frame.merged.wedges.size());
    state.counters["threads"] = double(jobs.concurrency());
}
BENCHMARK(BM_Frame)
    ->ArgNames({"caster", "lights", "casters", "workers", "split"})
    ->Args({0, 4, 1, 0, 0})
    ->Args({0, 4, 1, 1, 0})
    ->Args({0, 4, 1, 1, 1})
    ->Args({1, 4, 1, 1, 0})
    ->Args({1, 4, 1, 1, 1})
    ->Args({1, 1, 4, 1, 0})
    ->Args({1, 1, 4, 1, 1})
    ->Args({1, 3, 4, 1, 0})
    ->Args({1, 3, 4, 1, 1})
    ->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
