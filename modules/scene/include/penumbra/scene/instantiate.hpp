// Turns an imported glTF model into entities: one per node (LocalTransform, WorldTransform,
// Parent, Name, NodeRef, and CameraComponent / SphereLight / AnimationHint where the node has
// them) and one per mesh primitive with its WorldGeometry. Static geometry is baked to world
// space here, once.
#pragma once

#include "penumbra/scene/components.hpp"

#include <optional>
#include <span>
#include <string_view>

namespace penumbra::scene {

// Everything one instantiate() created, in node order (parents before children), kept as a
// component on the instance's root entity so systems can walk the hierarchy in order.
struct SceneInstance {
    std::shared_ptr<const assets::Model> model;
    std::vector<ecs::Entity> nodes;    // index = glTF node index
    std::vector<int> topo_order;       // node indices, parents first
    std::vector<ecs::Entity> geometry; // one per (node, primitive)
    glm::mat4 root_transform{1.0f};    // placement of the whole model in the world
};

struct InstantiateOptions {
    glm::mat4 root_transform{1.0f};
    // Put an AnimationHint on each node whose extras ask for a clip (node_extras.hpp), so the
    // animation system gives that character its own Animator. Off: the file's hints are ignored
    // and the whole model plays one clip.
    bool animation_hints = true;
};

// Returns the instance entity (holding SceneInstance).
ecs::Entity instantiate(ecs::Registry& reg, std::shared_ptr<const assets::Model> model,
                        const InstantiateOptions& options = {});

// Recomputes WorldTransform for every node of every instance, parents first, and re-bakes static
// geometry whose node moved (rigid node animation).
void update_world_transforms(ecs::Registry& reg);

// Makes g.indices the primitive's `indices`, every triangle reversed when `world` mirrors
// (WorldGeometry::mirrored), bumping topology_version when they change. For geometry placed by
// a node's matrix (rigid and morph-only meshes), called whenever that matrix is applied.
void follow_handedness(WorldGeometry& g, std::span<const uint32_t> indices, const glm::mat4& world);

// The camera entity whose node is named `name`, if any.
std::optional<ecs::Entity> find_camera(ecs::Registry& reg, std::string_view name);

// Union of the bounds of every WorldGeometry.
Aabb scene_bounds(ecs::Registry& reg);

// Lights in file order (SphereLight::order), for LI outputs.
std::vector<ecs::Entity> lights_in_order(ecs::Registry& reg);

} // namespace penumbra::scene
