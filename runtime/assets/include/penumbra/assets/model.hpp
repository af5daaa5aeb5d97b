// Engine-native glTF 2.0 data: what the importer produces and what the scene, animation and
// render modules consume. Plain structs, no GL, no tinygltf types. Everything is already
// validated and decoded (sparse accessors applied, integer weights normalised, indices widened to
// 32 bits), so consumers never re-check the file.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace penumbra::assets {

// TRS of a node; glTF rotation is a unit quaternion (x, y, z, w in the file; glm stores w first).
struct Transform {
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};

    glm::mat4 matrix() const; // T * R * S
};

struct Node {
    std::string name;
    int parent = -1;
    std::vector<int> children;
    Transform local; // a node given as a matrix is decomposed into TRS at import
    int mesh = -1;
    int skin = -1;
    int camera = -1;
    int light = -1;                   // index into Model::lights (KHR_lights_punctual)
    std::vector<float> morph_weights; // default weights (node's, else the mesh's)
    // The node's glTF "extras" as compact JSON text (any JSON value; empty when it has none), so
    // that game data such as {"clip": "walk", "phase": 0.25} reaches the engine. Kept as text to
    // keep this header free of a JSON library: node_extras() (extras.hpp) parses it.
    std::string extras;
};

struct MorphTarget {
    std::vector<glm::vec3> position_deltas; // empty or one per vertex
    std::vector<glm::vec3> normal_deltas;   // empty or one per vertex
};

// One draw: triangles only (strips and fans are converted; points and lines are skipped with a
// warning). Attribute arrays are either empty or have vertex_count() entries.
struct Primitive {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals; // generated (area-weighted) when the file has none
    std::vector<glm::vec2> uvs;     // TEXCOORD_0
    // Skinning: up to 8 influences as two sets of 4 (JOINTS_0/WEIGHTS_0, JOINTS_1/WEIGHTS_1).
    // Weights are floats, normalised so the influences of a vertex sum to 1.
    std::vector<glm::u16vec4> joints[2];
    std::vector<glm::vec4> weights[2];
    std::vector<uint32_t> indices; // always present (generated 0..n-1 for non-indexed)
    std::vector<MorphTarget> morph_targets;
    int material = -1;

    size_t vertex_count() const { return positions.size(); }
    size_t influence_sets() const { return weights[1].empty() ? (weights[0].empty() ? 0 : 1) : 2; }
};

struct Mesh {
    std::string name;
    std::vector<Primitive> primitives;
    std::vector<float> default_weights;
};

struct Image {
    std::string name;
    int width = 0, height = 0;
    std::vector<uint8_t> rgba8; // always 4 channels
};

struct Texture {
    int image = -1;
    bool srgb = false; // base colour textures are sRGB, metallic-roughness linear
};

struct Material {
    std::string name;
    glm::vec4 base_color{1.0f};
    float metallic = 1.0f;
    float roughness = 1.0f;
    glm::vec3 emissive{0.0f};
    int base_color_texture = -1; // index into Model::textures
    int metallic_roughness_texture = -1;
    bool double_sided = false;
};

struct Camera {
    std::string name;
    bool perspective = true;
    float yfov = 0.8f; // radians, vertical; the aspect ratio comes from the image (DESIGN)
    float znear = 0.05f;
    float zfar = 0.0f;              // 0 = infinite
    float xmag = 1.0f, ymag = 1.0f; // orthographic
};

// KHR_lights_punctual point light; the sphere radius is extras.radius on the light or its node.
struct Light {
    std::string name;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float range = 0.0f;  // 0 = infinite
    float radius = 0.0f; // sphere radius in scene units (0 = point light, hard shadows)
};

struct Skin {
    std::string name;
    std::vector<int> joints;             // node indices
    std::vector<glm::mat4> inverse_bind; // one per joint (identity when the file has none)
    int skeleton = -1;
};

enum class Interpolation { Step, Linear, CubicSpline };
enum class ChannelPath { Translation, Rotation, Scale, Weights };

struct AnimationSampler {
    Interpolation interpolation = Interpolation::Linear;
    std::vector<float> times; // strictly increasing seconds
    // Flattened keyframe values: `components` floats per element (3 for T/S, 4 for rotation as
    // x,y,z,w, morph target count for weights). CUBICSPLINE stores (in-tangent, value,
    // out-tangent) per key, as the file does.
    std::vector<float> values;
    int components = 0;
};

struct AnimationChannel {
    int sampler = -1;
    int node = -1;
    ChannelPath path = ChannelPath::Translation;
};

struct Animation {
    std::string name;
    std::vector<AnimationSampler> samplers;
    std::vector<AnimationChannel> channels;
    float duration = 0.0f; // largest key time
};

struct Model {
    std::filesystem::path source;
    std::vector<Node> nodes;
    std::vector<Mesh> meshes;
    std::vector<Material> materials;
    std::vector<Texture> textures;
    std::vector<Image> images;
    std::vector<Camera> cameras;
    std::vector<Light> lights;
    std::vector<Skin> skins;
    std::vector<Animation> animations;
    std::vector<int> roots; // root nodes of the default scene
};

} // namespace penumbra::assets
