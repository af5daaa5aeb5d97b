// Skinning and pose sampling costs, one thread unless named. Target (brief): 100k vertices,
// 4 influences, 64 joints, skin_fast <= 0.5 ms on one core of the development machine.
#include <penumbra/animation/palette.hpp>
#include <penumbra/animation/pose.hpp>
#include <penumbra/animation/skinning.hpp>
#include <penumbra/core/jobs.hpp>

#include "hand_models.hpp"

#include <benchmark/benchmark.h>

#include <map>
#include <memory>

namespace {

using namespace penumbra;
using namespace penumbra::animation;

constexpr size_t kVertices = 100'000;
constexpr size_t kJoints = 64;

struct SkinFixture {
    assets::Primitive prim;
    std::vector<glm::mat4> palette;
    SkinningInput input;
    std::vector<glm::vec3> pos, nrm;

    explicit SkinFixture(size_t vertices) {
        std::mt19937 rng(42);
        prim = test::random_skinned(rng, vertices, kJoints, 4, /*vary_counts=*/false);
        for (size_t j = 0; j < kJoints; ++j)
            palette.push_back(test::random_joint(rng));
        input = std::move(build_skinning_input(prim, kJoints).value());
        pos.resize(vertices);
        nrm.resize(vertices);
    }
    // The brief's 100k vertices (6.8 MB of streams per call: beyond L2), or another count
    // given as the benchmark's second argument (10k fits in L2: the compute-bound cost).
    static SkinFixture& get(const benchmark::State& state, int arg = -1) {
        static std::map<size_t, std::unique_ptr<SkinFixture>> fixtures;
        const size_t n = arg >= 0 && state.range(arg) > 0 ? size_t(state.range(arg)) : kVertices;
        auto& f = fixtures[n];
        if (!f) f = std::make_unique<SkinFixture>(n);
        return *f;
    }
    size_t vertices() const { return pos.size(); }
};

void per_vertex(benchmark::State& state, size_t vertices) {
    state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(vertices));
    // Printed as time per vertex (an inverted rate), e.g. "5.2ns".
    state.counters["per_vertex"] =
        benchmark::Counter(double(vertices), benchmark::Counter::kIsIterationInvariantRate |
                                                 benchmark::Counter::kInvert);
}

void BM_SkinReference(benchmark::State& state) {
    auto& f = SkinFixture::get(state);
    for (auto _ : state) {
        skin_reference(f.prim, f.palette, {f.prim.positions, f.prim.normals}, {f.pos, f.nrm});
        benchmark::DoNotOptimize(f.pos.data());
    }
    per_vertex(state, f.vertices());
}

void BM_SkinFast(benchmark::State& state) {
    auto& f = SkinFixture::get(state, 1);
    SkinningOptions o;
    o.normal_mode = state.range(0) ? NormalMode::Blended3x3 : NormalMode::InverseTranspose;
    for (auto _ : state) {
        skin_fast(f.input, f.palette, {f.prim.positions, f.prim.normals}, {f.pos, f.nrm}, o);
        benchmark::DoNotOptimize(f.pos.data());
    }
    per_vertex(state, f.vertices());
    state.SetLabel(state.range(0) ? "blended 3x3 normals" : "inverse-transpose normals");
}

// The SSE2 baseline kernel beside the default (AVX2 + FMA where the CPU has it): the ratio of
// the two in one run is the figure to quote.
void BM_SkinFastSse2(benchmark::State& state) {
    auto& f = SkinFixture::get(state, 1);
    SkinningOptions o;
    o.allow_avx2 = false;
    for (auto _ : state) {
        skin_fast(f.input, f.palette, {f.prim.positions, f.prim.normals}, {f.pos, f.nrm}, o);
        benchmark::DoNotOptimize(f.pos.data());
    }
    per_vertex(state, f.vertices());
    state.SetLabel("SSE2, inverse-transpose normals");
}

void BM_SkinFastPositionsOnly(benchmark::State& state) {
    auto& f = SkinFixture::get(state, 0);
    SkinningOptions o;
    o.normals = false;
    for (auto _ : state) {
        skin_fast(f.input, f.palette, {f.prim.positions, {}}, {f.pos, {}}, o);
        benchmark::DoNotOptimize(f.pos.data());
    }
    per_vertex(state, f.vertices());
}

void BM_SkinParallel(benchmark::State& state) {
    auto& f = SkinFixture::get(state);
    JobSystem jobs(int(state.range(0)) - 1);
    for (auto _ : state) {
        skin_parallel(jobs, f.input, f.palette, {f.prim.positions, f.prim.normals}, {f.pos, f.nrm});
        benchmark::DoNotOptimize(f.pos.data());
    }
    per_vertex(state, f.vertices());
}

// A 20-joint chain with T, R and S LINEAR channels of 31 keys each (30 fps over 1 s), skinned
// by a 20-joint skin: sample the clip, world matrices, joint palette.
struct PoseFixture {
    assets::Model model;
    Hierarchy hierarchy;
    Pose pose;
    std::vector<glm::mat4> world, joints;

    PoseFixture() {
        std::mt19937 rng(7);
        std::uniform_real_distribution<float> u(-1, 1);
        assets::Skin skin;
        for (int j = 0; j < 20; ++j) {
            const int n = test::add_node(model, j - 1, test::trs({0, 0.1f, 0}));
            skin.joints.push_back(n);
            skin.inverse_bind.push_back(glm::mat4(1.0f));
            std::vector<float> times, t, r, s;
            for (int k = 0; k <= 30; ++k) {
                times.push_back(float(k) / 30.0f);
                t.insert(t.end(), {u(rng) * 0.1f, 0.1f, u(rng) * 0.1f});
                const glm::quat q = test::axis_angle(30 * u(rng), {u(rng), 1, u(rng)});
                r.insert(r.end(), {q.x, q.y, q.z, q.w});
                s.insert(s.end(), {1, 1, 1});
            }
            using assets::ChannelPath;
            using assets::Interpolation;
            test::add_channel(model, 0, n, ChannelPath::Translation, Interpolation::Linear, times,
                              t, 3);
            test::add_channel(model, 0, n, ChannelPath::Rotation, Interpolation::Linear, times, r,
                              4);
            test::add_channel(model, 0, n, ChannelPath::Scale, Interpolation::Linear, times, s, 3);
        }
        model.skins.push_back(skin);
        hierarchy = build_hierarchy(model);
        pose = rest_pose(model);
        world.resize(model.nodes.size());
        joints.resize(skin.joints.size());
    }
};

void BM_SamplePose20Joints(benchmark::State& state) {
    PoseFixture f;
    float t = 0;
    for (auto _ : state) {
        sample_clip(f.model, 0, t, f.pose);
        world_matrices(f.hierarchy, f.pose, f.world);
        joint_matrices(f.model.skins[0], f.world, f.joints);
        benchmark::DoNotOptimize(f.joints.data());
        t += 0.013f;
        if (t > 1.0f) t -= 1.0f;
    }
}

BENCHMARK(BM_SkinReference)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SkinFast)
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({0, 10'000})
    ->ArgNames({"blended", "vertices"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SkinFastSse2)->Arg(0)->ArgName("vertices")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SkinFastPositionsOnly)
    ->Arg(0)
    ->Arg(10'000)
    ->ArgName("vertices")
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SkinParallel)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_SamplePose20Joints)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
