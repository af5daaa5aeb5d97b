// Writes glTF 2.0 as a .gltf (JSON) plus a .bin beside it, the way DESIGN.md's conventions want:
// cameras picked by node name, KHR_lights_punctual point lights whose sphere radius is
// extras.radius on the light, skins, LINEAR animations. Every accessor gets its own tightly
// packed, 4-byte aligned bufferView; POSITION and animation inputs carry min/max as the spec
// requires. Output is deterministic: same calls, same bytes (JSON keys are sorted, numbers are
// printed as the shortest decimal that reads back as the same float).
//
// It does not do: textures, morph targets, sparse accessors, GLB, interleaving.
#pragma once

#include "penumbra/core/error.hpp"
#include "penumbra/meshgen/mesh.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace penumbra::meshgen::gltf {

struct Material {
    std::string name;
    glm::vec4 base_color{0.8f, 0.8f, 0.8f, 1.0f};
    float metallic = 0.0f;
    float roughness = 0.7f;
    glm::vec3 emissive{0.0f};
};

struct Node {
    std::string name;
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
    int mesh = -1;
    int skin = -1;
    int camera = -1;
    int light = -1;
    std::vector<int> children;
    nlohmann::json extras; // written when not null
};

struct PerspectiveCamera {
    std::string name;
    float yfov = 0.8f; // radians, vertical (DESIGN: aspect comes from the image)
    float znear = 0.05f;
    float zfar = 500.0f;
};

struct PointLight {
    std::string name;
    glm::vec3 color{1.0f};
    float intensity = 10.0f; // candela
    float radius = 0.25f;    // sphere radius in scene units, written as extras.radius
};

// Per-vertex skinning attributes for add_mesh (JOINTS_0 as unsigned short, WEIGHTS_0 float).
struct SkinAttributes {
    std::vector<glm::u16vec4> joints;
    std::vector<glm::vec4> weights;
};

enum class Path { Translation, Rotation, Scale };

struct Channel {
    int node = -1;
    Path path = Path::Rotation;
    int input = -1;  // accessor of key times (SCALAR float, with min/max)
    int output = -1; // accessor of values (VEC3 or VEC4 float)
};

// Builds one document in memory; write() puts it on disk.
class Writer {
public:
    explicit Writer(std::string generator = "Penumbra content generators");

    // Accessors, each with its own bufferView.
    int add_positions(std::span<const glm::vec3> v);                   // ARRAY_BUFFER, min/max
    int add_vec3(std::span<const glm::vec3> v, bool vertex_attribute); // normals, keyed values
    int add_vec4(std::span<const glm::vec4> v, bool vertex_attribute);
    int add_joints(std::span<const glm::u16vec4> v);
    int add_indices(std::span<const uint32_t> v);
    int add_times(std::span<const float> v);         // animation input, min/max
    int add_rotations(std::span<const glm::quat> v); // normalised, written x, y, z, w
    int add_matrices(std::span<const glm::mat4> v);

    int add_material(const Material& m);
    // One triangle primitive with POSITION, NORMAL and, with skin, JOINTS_0/WEIGHTS_0.
    int add_mesh(const std::string& name, const Mesh& mesh, int material,
                 const SkinAttributes* skin = nullptr);
    int add_node(Node n);
    Node& node(int index);
    void add_child(int parent, int child);
    void add_root(int node); // a root node of the (only) scene
    int add_camera(const PerspectiveCamera& c);
    int add_light(const PointLight& l);
    int add_skin(const std::string& name, const std::vector<int>& joints, int inverse_bind_accessor,
                 int skeleton = -1);
    int add_animation(const std::string& name, const std::vector<Channel>& channels);
    void set_scene_extras(nlohmann::json extras) { scene_extras_ = std::move(extras); }

    int node_count() const { return int(nodes_.size()); }
    int mesh_count() const { return int(meshes_.size()); }
    // Triangles drawn by the scene: every node's mesh counted once per node.
    size_t scene_triangle_count() const;

    nlohmann::json to_json(const std::string& bin_uri) const;
    const std::vector<uint8_t>& binary() const { return bin_; }

    // Writes `path` (.gltf) and the buffer as <stem>.bin in the same folder, atomically.
    Status write(const std::filesystem::path& path) const;

private:
    int add_accessor(const void* data, size_t bytes, size_t count, int component_type,
                     const char* type, int target, nlohmann::json min = {},
                     nlohmann::json max = {});

    std::string generator_;
    std::vector<uint8_t> bin_;
    nlohmann::json buffer_views_ = nlohmann::json::array();
    nlohmann::json accessors_ = nlohmann::json::array();
    nlohmann::json materials_ = nlohmann::json::array();
    nlohmann::json meshes_ = nlohmann::json::array();
    nlohmann::json cameras_ = nlohmann::json::array();
    nlohmann::json lights_ = nlohmann::json::array();
    nlohmann::json skins_ = nlohmann::json::array();
    nlohmann::json animations_ = nlohmann::json::array();
    std::vector<size_t> mesh_triangles_;
    std::vector<Node> nodes_;
    std::vector<int> roots_;
    nlohmann::json scene_extras_;
};

// A JSON number for a float: the shortest decimal that reads back as the same float.
double json_number(float f);

// Rotation for a node at `eye` looking at `target` (glTF cameras look down their local -z
// with +y up).
glm::quat look_at(const glm::vec3& eye, const glm::vec3& target,
                  const glm::vec3& up = glm::vec3(0.0f, 1.0f, 0.0f));

} // namespace penumbra::meshgen::gltf
