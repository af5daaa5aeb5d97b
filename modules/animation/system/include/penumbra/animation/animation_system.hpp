// The animation module over the ECS: an Animator on a scene instance plays and blends its clips
// into the node transforms at the fixed step, and the SkinningSystem rewrites every
// DeformedMesh's WorldGeometry (morph targets, then skinning) from the current world transforms,
// on the job system. What it writes is the one buffer the renderer draws and the shadow module
// reads (DESIGN).
#pragma once

#include "penumbra/animation/blend.hpp"
#include "penumbra/animation/clip.hpp"
#include "penumbra/animation/pose.hpp"
#include "penumbra/animation/skinning.hpp"
#include "penumbra/core/jobs.hpp"
#include "penumbra/ecs/registry.hpp"

#include <string_view>
#include <unordered_map>
#include <vector>

namespace penumbra::animation {

// Clips playing on one instance, blended by weight (normalised when they do not sum to 1).
struct Animator {
    std::vector<ClipState> clips;
    std::vector<float> weights;
    bool playing = true;
    // Working poses, kept between steps.
    std::vector<Pose> poses;
    Pose blended;
};

// The index of the animation called `name`, or -1.
int find_animation(const assets::Model& model, std::string_view name);

// Gives every instance whose model has animations an Animator playing the first clip, looping
// (what a viewer does with an animated file).
void add_default_animators(ecs::Registry& reg);

// Advances every Animator by dt, samples and blends its clips and writes the node entities'
// LocalTransforms. Run before scene::update_world_transforms.
void animate(ecs::Registry& reg, float dt);

struct SkinningStats {
    size_t meshes = 0, vertices = 0;
    double ms = 0.0;
};

class SkinningSystem {
public:
    // Rewrites every DeformedMesh's WorldGeometry from its node entities' WorldTransforms (run
    // after scene::update_world_transforms).
    void update(ecs::Registry& reg, JobSystem& jobs);
    const SkinningStats& stats() const { return stats_; }
    SkinningOptions& options() { return options_; }

private:
    struct Cached {
        SkinningInput input;
        bool valid = false;
        std::vector<glm::vec3> morphed_positions, morphed_normals;
    };
    std::unordered_map<ecs::Entity, Cached> cache_;
    std::vector<glm::mat4> world_, joints_;
    SkinningOptions options_;
    SkinningStats stats_;
};

} // namespace penumbra::animation
