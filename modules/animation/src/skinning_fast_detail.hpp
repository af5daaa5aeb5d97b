// Shared by the skin_fast kernels (skinning_fast_kernel.inl, one build per instruction set):
// the packed joint palette and one call's job. Internal to modules/animation.
#pragma once

#include <penumbra/animation/skinning.hpp>
#include <penumbra/core/limits.hpp>

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace penumbra::animation::detail {

static_assert(sizeof(glm::vec3) == 12, "skin_fast reads and writes packed float triples");

static_assert(sizeof(glm::vec3) == 12, "skin_fast reads and writes packed float triples");

// The rows of a joint matrix's affine part: row i = (m[0][i], m[1][i], m[2][i], m[3][i]),
// padded to 64 bytes so that a joint is one cache line and its address one shift away.
struct alignas(64) Rows3x4 {
    float r[4][4];
};
static_assert(sizeof(Rows3x4) == 64);

// The packed palette: the caller's joints, then the identity at index joint_count.
struct Palette {
    Rows3x4 rows[limits::kMaxJoints + 1];
};

inline void pack_palette(std::span<const glm::mat4> joints, size_t joint_count, Palette& pal) {
    for (size_t j = 0; j < joint_count; ++j)
        for (int i = 0; i < 3; ++i)
            for (int c = 0; c < 4; ++c)
                pal.rows[j].r[i][c] = joints[j][c][i];
    Rows3x4& id = pal.rows[joint_count];
    std::memset(&id, 0, sizeof id);
    id.r[0][0] = id.r[1][1] = id.r[2][2] = 1.0f;
}

struct Job {
    const SkinningInput* input;
    const Palette* palette;
    const glm::vec3* src_pos;
    const glm::vec3* src_nrm; // null: no normals
    glm::vec3* dst_pos;
    glm::vec3* dst_nrm;
    NormalMode mode;
};

// The block loops, one per instruction set (skinning_fast_sse2.cpp, skinning_fast_avx2.cpp).
namespace sse2 {
void skin_blocks(const Job& job, size_t b0, size_t b1);
}
namespace avx2 {
void skin_blocks(const Job& job, size_t b0, size_t b1);
}

} // namespace penumbra::animation::detail
