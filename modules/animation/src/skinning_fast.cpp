// skin_fast: checks, palette packing and dispatch to the block loop of the best instruction set
// the CPU has (skinning_fast_kernel.inl, built for SSE2 and for AVX2 + FMA).
#include "skinning_fast_detail.hpp"

#include <penumbra/animation/skinning.hpp>
#include <penumbra/core/check.hpp>
#include <penumbra/core/limits.hpp>

#include <algorithm>

namespace penumbra::animation {

using detail::Job;
using detail::Palette;

namespace {

Job make_job(const SkinningInput& input, std::span<const glm::mat4> joints, SkinSource in,
             SkinOutput out, const SkinningOptions& options, Palette& palette) {
    const size_t n = input.vertex_count;
    PENUMBRA_CHECK(joints.size() >= input.joint_count, "joint palette smaller than the skin");
    PENUMBRA_CHECK(input.joint_count <= limits::kMaxJoints, "skinning input joint count too big");
    PENUMBRA_CHECK(input.block_count() == (n + 3) / 4 &&
                       input.block_first.size() == input.block_count() &&
                       input.joints.size() == input.weights.size(),
                   "skinning input is not from build_skinning_input");
    PENUMBRA_CHECK(in.positions.size() == n && out.positions.size() == n,
                   "skinning position spans must have one entry per vertex");
    const bool normals = options.normals && !out.normals.empty();
    if (normals)
        PENUMBRA_CHECK(in.normals.size() == n && out.normals.size() == n,
                       "skinning normal spans must have one entry per vertex");
    detail::pack_palette(joints, input.joint_count, palette);
    return Job{&input,
               &palette,
               in.positions.data(),
               normals ? in.normals.data() : nullptr,
               out.positions.data(),
               normals ? out.normals.data() : nullptr,
               options.normal_mode};
}

using BlocksFn = void (*)(const Job&, size_t, size_t);

BlocksFn pick_blocks(const SkinningOptions& options) {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
    static const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    if (avx2 && options.allow_avx2) return detail::avx2::skin_blocks;
#else
    (void)options;
#endif
    return detail::sse2::skin_blocks;
}

} // namespace

bool skinning_avx2_available() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
    return false;
#endif
}

void skin_fast(const SkinningInput& input, std::span<const glm::mat4> joints, SkinSource in,
               SkinOutput out, const SkinningOptions& options) {
    Palette palette; // 16 KiB on the stack: no allocation per frame
    const Job job = make_job(input, joints, in, out, options, palette);
    pick_blocks(options)(job, 0, input.block_count());
}

void skin_parallel(JobSystem& jobs, const SkinningInput& input, std::span<const glm::mat4> joints,
                   SkinSource in, SkinOutput out, const SkinningOptions& options) {
    Palette palette; // packed once, shared read-only by the workers
    const Job job = make_job(input, joints, in, out, options, palette);
    const size_t grain = std::max<size_t>(1, options.grain_vertices / 4);
    const BlocksFn blocks = pick_blocks(options);
    jobs.parallel_for(input.block_count(), grain,
                      [&job, blocks](size_t b0, size_t b1) { blocks(job, b0, b1); });
}

} // namespace penumbra::animation
