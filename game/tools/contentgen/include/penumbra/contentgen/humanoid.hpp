// The procedural humanoid: a 21-joint skeleton, a closed skinned mesh and three looping clips
// (idle, walk, run). Built in memory so tests, the scene generator and the glTF writer share one
// definition; humanoid_gltf.hpp writes it.
//
// Bind pose: standing on y = 0, facing +z, about 1.8 units tall, arms in a relaxed A-pose. The
// character's left is +x. Every joint's bind rotation is the identity, so a joint's local
// translation is the difference of bind positions and its inverse bind matrix a translation.
//
// The mesh is a few closed, welded lofts (torso with head, two arms, two legs, two feet) in one
// primitive: each component is watertight, components overlap where limbs meet the body (no
// boolean union). Skin weights blend at most 4 joints smoothly along each limb.
#pragma once

#include "penumbra/meshgen/mesh.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace penumbra::contentgen {

struct HumanoidOptions {
    // Mesh density: 1 about 2.5k triangles, 2 about 5k (default), 3 about 10k.
    int detail = 2;
    // Uniform scale of the whole character (1 = about 1.8 units tall).
    float height_scale = 1.0f;
};

struct Joint {
    std::string name;
    int parent = -1;
    glm::vec3 bind_position{0.0f}; // model space, bind pose
};

struct RotationTrack {
    int joint = -1;
    std::vector<glm::quat> keys; // local rotation per key time, w >= 0
};

// A looping clip: the last key repeats the first, so LINEAR playback wraps seamlessly.
struct Clip {
    std::string name;
    float duration = 0.0f;
    std::vector<float> times;                // 0 ... duration
    std::vector<RotationTrack> tracks;       // one per joint
    std::vector<glm::vec3> root_translation; // hips' local translation per key
};

struct Humanoid {
    std::vector<Joint> joints; // parents come before children; joint 0 (hips) is the root
    meshgen::Mesh mesh;        // bind pose
    std::vector<glm::u16vec4> joint_indices; // JOINTS_0
    std::vector<glm::vec4> weights;          // WEIGHTS_0: sum to exactly 1, largest first
    std::vector<Clip> clips;                 // idle, walk, run

    int joint_index(std::string_view name) const; // -1 when absent
    const Clip* clip(std::string_view name) const;
    glm::vec3 local_translation(int joint) const;
    std::vector<glm::mat4> inverse_bind_matrices() const;
};

Humanoid build_humanoid(const HumanoidOptions& options = {});

// Forward kinematics: model-space joint matrices for local rotations (one per joint) and the
// hips' local translation.
std::vector<glm::mat4> pose_joints(const Humanoid& h, std::span<const glm::quat> local_rotations,
                                   const glm::vec3& root_translation);
// Local rotations of a clip at key k.
std::vector<glm::quat> clip_key(const Clip& clip, size_t k, size_t joint_count);
// Linear-blend skinning of the bind mesh with joint matrices from pose_joints.
std::vector<glm::vec3> skin_positions(const Humanoid& h, std::span<const glm::mat4> joints);

} // namespace penumbra::contentgen
