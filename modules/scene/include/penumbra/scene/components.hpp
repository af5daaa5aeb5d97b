// The scene's components: transforms and hierarchy, cameras, spherical lights, and the world-space
// geometry of every mesh. WorldGeometry is the one buffer the renderer draws and the shadow
// module reads (DESIGN): skinning writes it for animated meshes, instantiate() once for static
// ones, so what casts is exactly what is drawn.
#pragma once

#include "penumbra/assets/model.hpp"
#include "penumbra/ecs/registry.hpp"
#include "penumbra/scene/bounds.hpp"

#include <glm/glm.hpp>

#include <memory>
#include <string>
#include <vector>

namespace penumbra::scene {

struct Name {
    std::string value;
};

struct LocalTransform {
    assets::Transform value;
};

struct WorldTransform {
    glm::mat4 value{1.0f};
};

struct Parent {
    ecs::Entity entity;
};

// The glTF node an entity came from (index into the model's nodes).
struct NodeRef {
    std::shared_ptr<const assets::Model> model;
    int node = -1;
};

// What the file asks a node's subtree to play: glTF node extras {"clip": name, "phase": 0..1}
// (a character root in a crowd). instantiate() attaches it from the imported extras; the animation
// system's add_default_animators() gives the subtree its own Animator starting at phase x duration.
struct AnimationHint {
    std::string clip;
    float phase = 0.0f; // in [0, 1)
};

struct CameraComponent {
    assets::Camera camera;
};

// A spherical light (KHR_lights_punctual point light with extras.radius). Position is the
// entity's WorldTransform translation. `order` is the light's index in the file, which fixes the
// LI output order (light<k>.png).
struct SphereLight {
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float radius = 0.0f;
    float range = 0.0f; // 0 = infinite
    int order = 0;
    bool enabled = true;
};

// World-space triangles of one mesh primitive: drawn by the renderer, read by the shadow module.
struct WorldGeometry {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> uvs;
    std::vector<uint32_t> indices;
    std::shared_ptr<const assets::Model> model; // for the material and its textures
    int material = -1;
    Aabb bounds;
    uint64_t version = 1;          // bumped whenever positions or normals change
    uint64_t topology_version = 1; // bumped when indices change (adjacency must be rebuilt)
    // The world matrix mirrors (negative determinant), so `indices` are the primitive's with
    // every triangle's winding reversed: world-space triangles stay counter-clockwise seen from
    // outside, as glTF defines winding by that determinant (the shadow module's facing,
    // silhouettes and caps rely on it). Rigid and morph-only meshes, which their node's matrix
    // places; a skinned mesh's node transform is ignored and its winding kept.
    bool mirrored = false;
    bool casts_shadows = true;
    bool dynamic = false; // rewritten every frame (skinned)
    // A view-dependent edge glow the renderer adds unlit and unshadowed (linear colour; 0: none),
    // so a character stays readable against a dark ground at night.
    glm::vec3 rim{0.0f};
};

// Marks a WorldGeometry that skinning or morphing rewrites each frame from the model's rest data.
struct DeformedMesh {
    std::shared_ptr<const assets::Model> model;
    int node = -1; // the mesh node (its own transform is ignored for skinned meshes)
    int mesh = -1;
    int primitive = -1;
    int skin = -1;        // -1: morph-only or rigid node animation
    ecs::Entity instance; // the SceneInstance root this belongs to
};

// A WorldGeometry baked from the model's rest positions by its node's world matrix; re-baked when
// that matrix changes (rigid node animation, moved props).
struct RigidMesh {
    std::shared_ptr<const assets::Model> model;
    ecs::Entity node;
    int mesh = -1;
    int primitive = -1;
    glm::mat4 baked{0.0f}; // the world matrix the current positions were baked with
};

} // namespace penumbra::scene
