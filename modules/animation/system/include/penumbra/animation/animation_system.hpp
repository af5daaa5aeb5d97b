// The animation module over the ECS: an Animator plays and blends its clips into the node
// transforms of a scene instance (all of it, or one part: a character's subtree) at the fixed step,
// and the SkinningSystem rewrites every DeformedMesh's WorldGeometry (morph targets, then skinning)
// from the current world transforms, on the job system. What it writes is the one buffer the
// renderer draws and the shadow module reads (DESIGN).
#pragma once

#include "penumbra/animation/blend.hpp"
#include "penumbra/animation/clip.hpp"
#include "penumbra/animation/pose.hpp"
#include "penumbra/animation/scope.hpp"
#include "penumbra/animation/skinning.hpp"
#include "penumbra/core/jobs.hpp"
#include "penumbra/ecs/registry.hpp"

#include <string_view>
#include <unordered_map>
#include <vector>

namespace penumbra::animation {

// Clips playing on one instance, or on part of it, blended by weight (normalised when they do
// not sum to 1).
struct Animator {
    std::vector<ClipState> clips;
    std::vector<float> weights;
    bool playing = true;
    // What it drives. Empty: every node of the model (a viewer's default, the game's hero).
    // Otherwise only these node indices (subtree_nodes() of a character root, or a part of
    // partition_nodes()), and only the channels of each clip that target them, so several
    // animators can play different clips on one instance. Parts of animators of one instance
    // should not overlap: the one that runs last would win.
    std::vector<int> nodes;
    // The entity holding the SceneInstance it animates; null: the entity it is on.
    ecs::Entity instance;

    // Working state, kept between steps and rebuilt when the model, `nodes` or a clip's
    // animation changes. Poses are in the scope's slot order (node order when `nodes` is empty).
    NodeScope scope;
    std::vector<ClipBinding> bindings;
    std::vector<Pose> poses;
    Pose blended;
    const assets::Model* bound_model = nullptr;
    bool bound_whole = false;

    // The blended morph weights of a node it drives, or null.
    const std::vector<float>* morph_weights(int node) const;
};

// The index of the animation called `name`, or -1.
int find_animation(const assets::Model& model, std::string_view name);

// Gives every instance whose model has animations what its file asks for. Without any
// scene::AnimationHint on its nodes (see scene/node_extras.hpp): one Animator on the instance
// entity playing the first clip over everything, looping (what a viewer does with an animated
// file). With hints: each hinted node's subtree (minus hinted subtrees inside it) gets an
// Animator on the node's entity playing the named clip's own channels, looping, from phase x
// duration; the nodes under no hint get clip 0 on the instance entity when it moves any of them.
// A hint naming a clip the model lacks is warned about and treated as no hint. Instances that
// already have animators are left alone.
void add_default_animators(ecs::Registry& reg);

// Advances every Animator by dt, samples and blends its clips and writes the LocalTransforms of
// the node entities it drives. Run before scene::update_world_transforms.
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
