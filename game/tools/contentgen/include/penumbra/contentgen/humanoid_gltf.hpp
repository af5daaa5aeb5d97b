// Puts the humanoid into a glTF document: its shared data once (mesh, material, inverse bind
// matrices, keyframes), then any number of instances, each with its own copy of the joint
// hierarchy and its own skin so each can animate independently, and finally the clips as glTF
// animations whose channels cover every instance (samplers share the keyframe accessors).
#pragma once

#include "penumbra/contentgen/humanoid.hpp"
#include "penumbra/meshgen/gltf_writer.hpp"

#include <string>
#include <vector>

namespace penumbra::contentgen {

struct HumanoidData {
    int mesh = -1;
    int inverse_bind = -1; // accessor shared by every instance's skin
    struct ClipData {
        int times = -1;
        std::vector<int> rotations; // accessor per joint
        int root_translation = -1;
    };
    std::vector<ClipData> clips; // parallel to Humanoid::clips
};

struct HumanoidInstance {
    int root = -1;      // placement node: the parent of the hips joint
    int mesh_node = -1; // a root node with the mesh and the skin (its transform is ignored)
    int skin = -1;
    std::vector<int> joint_nodes; // parallel to Humanoid::joints
};

HumanoidData write_humanoid_data(meshgen::gltf::Writer& w, const Humanoid& h,
                                 const meshgen::gltf::Material& material);

// Adds the instance's nodes (placement root, joints, skinned mesh node) and makes the placement
// root and the mesh node scene roots. Node names get the prefix (e.g. "npc03_hips").
HumanoidInstance add_humanoid_instance(meshgen::gltf::Writer& w, const Humanoid& h,
                                       const HumanoidData& data, const std::string& prefix,
                                       const glm::vec3& position, float yaw_radians = 0.0f);

// One glTF animation per clip (idle, walk, run), each driving all `instances`.
void add_humanoid_animations(meshgen::gltf::Writer& w, const Humanoid& h, const HumanoidData& data,
                             const std::vector<HumanoidInstance>& instances);

} // namespace penumbra::contentgen
