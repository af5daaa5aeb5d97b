// CPU linear-blend skinning of one primitive into world-space positions and normals.
//
// Each vertex is carried by M = sum_k w_k * joint[j_k] (up to 8 influences, glTF's two sets of
// four); positions by M, normals by the inverse-transpose of M's 3x3 (right under non-uniform
// scale and shear), or by M's 3x3 itself when the caller knows the rig scales uniformly (the
// two agree up to length then, and normals are normalised anyway). A vertex whose influences
// all weigh 0 keeps its bind position (identity matrix) instead of collapsing to the origin.
//
// Two implementations with the same results (to float rounding):
//   skin_reference  plain loops over the Primitive's arrays with glm; the yardstick.
//   skin_fast       over a SkinningInput built once per primitive at load time: zero-weight
//                   influences dropped, joint indices in bytes, vertices in blocks of four so
//                   that the matrix blend runs in SSE2 registers and the transform of positions
//                   and normals runs four vertices at a time (structure of arrays).
// skin_parallel runs skin_fast over vertex ranges on the JobSystem. Nothing here allocates per
// frame: outputs go into caller-provided spans.
#pragma once

#include <penumbra/assets/model.hpp>
#include <penumbra/core/error.hpp>
#include <penumbra/core/jobs.hpp>

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace penumbra::animation {

enum class NormalMode {
    InverseTranspose, // cofactor of the blended 3x3: exact for any affine joint matrices
    Blended3x3,       // the blended 3x3 itself: exact only under uniform scale; cheaper
};

// Runtime switches for skinning.
struct SkinningOptions {
    bool normals = true; // skin normals too (shadow casting needs positions only)
    NormalMode normal_mode = NormalMode::InverseTranspose;
    size_t grain_vertices = 4096; // skin_parallel: vertices per job, at least
    bool allow_avx2 = true;       // skin_fast: the AVX2 + FMA kernel when the CPU has it
};

// Whether skin_fast can use its AVX2 + FMA kernel on this CPU.
bool skinning_avx2_available();

// What is skinned: the primitive's bind-pose attributes, or the output of apply_morph().
struct SkinSource {
    std::span<const glm::vec3> positions;
    std::span<const glm::vec3> normals; // may be empty (then no normals are written)
};

// Where it goes: world-space attributes, vertex_count() entries each.
struct SkinOutput {
    std::span<glm::vec3> positions;
    std::span<glm::vec3> normals; // may be empty
};

// Straight from the Primitive: JOINTS_n / WEIGHTS_n, skipping zero weights.
void skin_reference(const assets::Primitive& primitive, std::span<const glm::mat4> joints,
                    SkinSource in, SkinOutput out, const SkinningOptions& options = {});

// The influences of a primitive pre-packed for skin_fast. Vertices are grouped in blocks of 4;
// block b uses `block_slots[b]` influence slots (the largest non-zero influence count of its
// four vertices), stored from slot `block_first[b]`; slot s holds, for lane (vertex) l of the
// block, joint index `joints[s * 4 + l]` and weight `weights[s * 4 + l]`. Lanes with fewer
// influences are padded with weight 0 on one of their own joints. Index `joint_count` names
// the identity matrix (a vertex without influences).
struct SkinningInput {
    size_t vertex_count = 0;
    size_t joint_count = 0; // palette size the primitive was checked against
    std::vector<uint8_t> block_slots;
    std::vector<uint32_t> block_first;
    std::vector<uint8_t> joints;
    std::vector<float> weights;

    size_t block_count() const { return block_slots.size(); }
    size_t slot_count() const { return weights.size() / 4; }
};

// Errors: Errc::InvalidData when a non-zero weight names a joint >= joint_count or the
// attribute arrays are short; Errc::Unsupported when joint_count > limits::kMaxJoints (indices
// are bytes), or when it is exactly kMaxJoints and a vertex has no influence (no byte is left
// for the identity). `name` prefixes messages (the model file and mesh, say).
Result<SkinningInput> build_skinning_input(const assets::Primitive& primitive, size_t joint_count,
                                           std::string_view name = "primitive");

// joints.size() >= input.joint_count; in/out spans have input.vertex_count entries.
void skin_fast(const SkinningInput& input, std::span<const glm::mat4> joints, SkinSource in,
               SkinOutput out, const SkinningOptions& options = {});

// skin_fast split into vertex ranges of about options.grain_vertices run on `jobs`.
void skin_parallel(JobSystem& jobs, const SkinningInput& input, std::span<const glm::mat4> joints,
                   SkinSource in, SkinOutput out, const SkinningOptions& options = {});

// A rigid (unskinned) mesh into world space: positions by `world`, normals by its
// inverse-transpose, normalised. For static and morph-only meshes such as SimpleMorph.
void transform_rigid(const glm::mat4& world, SkinSource in, SkinOutput out);

} // namespace penumbra::animation
