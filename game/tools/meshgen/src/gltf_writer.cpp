#include "penumbra/meshgen/gltf_writer.hpp"

#include "penumbra/core/check.hpp"
#include "penumbra/core/file.hpp"

#include <fmt/format.h>

#include <bit>
#include <charconv>
#include <cstring>
#include <limits>

namespace penumbra::meshgen::gltf {

static_assert(std::endian::native == std::endian::little,
              "the .bin is written with memcpy: glTF buffers are little-endian");

namespace {

constexpr int kUnsignedShort = 5123;
constexpr int kUnsignedInt = 5125;
constexpr int kFloat = 5126;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;

nlohmann::json vec(const float* v, int n) {
    auto a = nlohmann::json::array();
    for (int i = 0; i < n; ++i)
        a.push_back(json_number(v[i]));
    return a;
}

template <int N>
std::pair<nlohmann::json, nlohmann::json> min_max(const float* data, size_t count) {
    float lo[N], hi[N];
    for (int c = 0; c < N; ++c) {
        lo[c] = std::numeric_limits<float>::infinity();
        hi[c] = -std::numeric_limits<float>::infinity();
    }
    for (size_t i = 0; i < count; ++i)
        for (int c = 0; c < N; ++c) {
            lo[c] = std::min(lo[c], data[i * N + c]);
            hi[c] = std::max(hi[c], data[i * N + c]);
        }
    return {vec(lo, N), vec(hi, N)};
}

const char* path_name(Path p) {
    switch (p) {
    case Path::Translation:
        return "translation";
    case Path::Rotation:
        return "rotation";
    case Path::Scale:
        return "scale";
    }
    return "rotation";
}

} // namespace

double json_number(float f) {
    if (f == 0.0f) return 0.0; // no "-0.0" in the files
    char buf[32];
    auto res = std::to_chars(buf, buf + sizeof buf, f); // shortest round-trip form
    double d = 0.0;
    std::from_chars(buf, res.ptr, d);
    return d;
}

glm::quat look_at(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up) {
    glm::vec3 back = glm::normalize(eye - target); // local +z points away from the target
    glm::vec3 right = glm::normalize(glm::cross(up, back));
    glm::vec3 true_up = glm::cross(back, right);
    return glm::normalize(glm::quat_cast(glm::mat3(right, true_up, back)));
}

Writer::Writer(std::string generator) : generator_(std::move(generator)) {}

int Writer::add_accessor(const void* data, size_t bytes, size_t count, int component_type,
                         const char* type, int target, nlohmann::json min, nlohmann::json max) {
    PENUMBRA_CHECK(count > 0, "glTF accessors must have at least one element");
    while (bin_.size() % 4 != 0)
        bin_.push_back(0); // every view starts 4-byte aligned
    size_t offset = bin_.size();
    bin_.resize(offset + bytes);
    std::memcpy(bin_.data() + offset, data, bytes);
    nlohmann::json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
    if (target != 0) view["target"] = target;
    buffer_views_.push_back(view);
    nlohmann::json acc = {{"bufferView", buffer_views_.size() - 1},
                          {"componentType", component_type},
                          {"count", count},
                          {"type", type}};
    if (!min.is_null()) acc["min"] = std::move(min);
    if (!max.is_null()) acc["max"] = std::move(max);
    accessors_.push_back(std::move(acc));
    return int(accessors_.size() - 1);
}

int Writer::add_positions(std::span<const glm::vec3> v) {
    auto [lo, hi] = min_max<3>(&v[0].x, v.size());
    return add_accessor(v.data(), v.size_bytes(), v.size(), kFloat, "VEC3", kArrayBuffer, lo, hi);
}

int Writer::add_vec3(std::span<const glm::vec3> v, bool vertex_attribute) {
    return add_accessor(v.data(), v.size_bytes(), v.size(), kFloat, "VEC3",
                        vertex_attribute ? kArrayBuffer : 0);
}

int Writer::add_vec4(std::span<const glm::vec4> v, bool vertex_attribute) {
    return add_accessor(v.data(), v.size_bytes(), v.size(), kFloat, "VEC4",
                        vertex_attribute ? kArrayBuffer : 0);
}

int Writer::add_joints(std::span<const glm::u16vec4> v) {
    return add_accessor(v.data(), v.size_bytes(), v.size(), kUnsignedShort, "VEC4", kArrayBuffer);
}

int Writer::add_indices(std::span<const uint32_t> v) {
    return add_accessor(v.data(), v.size_bytes(), v.size(), kUnsignedInt, "SCALAR",
                        kElementArrayBuffer);
}

int Writer::add_times(std::span<const float> v) {
    for (size_t i = 1; i < v.size(); ++i)
        PENUMBRA_CHECK(v[i] > v[i - 1], "animation key times must increase strictly");
    auto [lo, hi] = min_max<1>(v.data(), v.size());
    return add_accessor(v.data(), v.size_bytes(), v.size(), kFloat, "SCALAR", 0, lo, hi);
}

int Writer::add_rotations(std::span<const glm::quat> v) {
    std::vector<float> xyzw;
    xyzw.reserve(v.size() * 4);
    for (glm::quat q : v) {
        q = glm::normalize(q);
        xyzw.insert(xyzw.end(), {q.x, q.y, q.z, q.w});
    }
    return add_accessor(xyzw.data(), xyzw.size() * sizeof(float), v.size(), kFloat, "VEC4", 0);
}

int Writer::add_matrices(std::span<const glm::mat4> v) {
    return add_accessor(v.data(), v.size_bytes(), v.size(), kFloat, "MAT4", 0);
}

int Writer::add_material(const Material& m) {
    nlohmann::json j = {{"name", m.name},
                        {"pbrMetallicRoughness",
                         {{"baseColorFactor", vec(&m.base_color.x, 4)},
                          {"metallicFactor", json_number(m.metallic)},
                          {"roughnessFactor", json_number(m.roughness)}}}};
    if (m.emissive != glm::vec3(0.0f)) j["emissiveFactor"] = vec(&m.emissive.x, 3);
    materials_.push_back(std::move(j));
    return int(materials_.size() - 1);
}

int Writer::add_mesh(const std::string& name, const Mesh& mesh, int material,
                     const SkinAttributes* skin) {
    PENUMBRA_CHECK(mesh.normals.size() == mesh.positions.size(), "mesh needs one normal a vertex");
    PENUMBRA_CHECK(material >= 0 && material < int(materials_.size()), "unknown material");
    for (uint32_t i : mesh.indices)
        PENUMBRA_CHECK(i < mesh.positions.size(), "index range");
    nlohmann::json attributes = {{"POSITION", add_positions(mesh.positions)},
                                 {"NORMAL", add_vec3(mesh.normals, true)}};
    if (skin) {
        PENUMBRA_CHECK(skin->joints.size() == mesh.positions.size() &&
                           skin->weights.size() == mesh.positions.size(),
                       "skin attributes need one entry per vertex");
        attributes["JOINTS_0"] = add_joints(skin->joints);
        attributes["WEIGHTS_0"] = add_vec4(skin->weights, true);
    }
    nlohmann::json prim = {{"attributes", attributes},
                           {"indices", add_indices(mesh.indices)},
                           {"material", material},
                           {"mode", 4}};
    meshes_.push_back({{"name", name}, {"primitives", nlohmann::json::array({prim})}});
    mesh_triangles_.push_back(mesh.triangle_count());
    return int(meshes_.size() - 1);
}

int Writer::add_node(Node n) {
    nodes_.push_back(std::move(n));
    return int(nodes_.size() - 1);
}

Node& Writer::node(int index) {
    PENUMBRA_CHECK(index >= 0 && index < int(nodes_.size()), "node index out of range");
    return nodes_[size_t(index)];
}

void Writer::add_child(int parent, int child) {
    PENUMBRA_CHECK(parent != child && child >= 0 && child < int(nodes_.size()), "bad child");
    node(parent).children.push_back(child);
}

void Writer::add_root(int n) {
    PENUMBRA_CHECK(n >= 0 && n < int(nodes_.size()), "root node out of range");
    roots_.push_back(n);
}

int Writer::add_camera(const PerspectiveCamera& c) {
    PENUMBRA_CHECK(c.yfov > 0.0f && c.znear > 0.0f && c.zfar > c.znear, "bad camera");
    cameras_.push_back({{"name", c.name},
                        {"type", "perspective"},
                        {"perspective",
                         {{"yfov", json_number(c.yfov)},
                          {"znear", json_number(c.znear)},
                          {"zfar", json_number(c.zfar)}}}});
    return int(cameras_.size() - 1);
}

int Writer::add_light(const PointLight& l) {
    PENUMBRA_CHECK(l.radius >= 0.0f && l.intensity >= 0.0f, "bad light");
    lights_.push_back({{"name", l.name},
                       {"type", "point"},
                       {"color", vec(&l.color.x, 3)},
                       {"intensity", json_number(l.intensity)},
                       {"extras", {{"radius", json_number(l.radius)}}}});
    return int(lights_.size() - 1);
}

int Writer::add_skin(const std::string& name, const std::vector<int>& joints, int ibm,
                     int skeleton) {
    PENUMBRA_CHECK(!joints.empty(), "a skin needs joints");
    nlohmann::json j = {{"name", name}, {"joints", joints}, {"inverseBindMatrices", ibm}};
    if (skeleton >= 0) j["skeleton"] = skeleton;
    skins_.push_back(std::move(j));
    return int(skins_.size() - 1);
}

int Writer::add_animation(const std::string& name, const std::vector<Channel>& channels) {
    auto samplers = nlohmann::json::array();
    auto chans = nlohmann::json::array();
    for (const Channel& c : channels) {
        PENUMBRA_CHECK(c.node >= 0 && c.node < int(nodes_.size()), "channel node out of range");
        samplers.push_back({{"input", c.input}, {"output", c.output}, {"interpolation", "LINEAR"}});
        chans.push_back({{"sampler", samplers.size() - 1},
                         {"target", {{"node", c.node}, {"path", path_name(c.path)}}}});
    }
    animations_.push_back({{"name", name}, {"samplers", samplers}, {"channels", chans}});
    return int(animations_.size() - 1);
}

size_t Writer::scene_triangle_count() const {
    size_t n = 0;
    for (const Node& node : nodes_)
        if (node.mesh >= 0) n += mesh_triangles_[size_t(node.mesh)];
    return n;
}

nlohmann::json Writer::to_json(const std::string& bin_uri) const {
    nlohmann::json doc;
    doc["asset"] = {{"version", "2.0"}, {"generator", generator_}};
    doc["scene"] = 0;
    nlohmann::json scene = {{"name", "scene"}, {"nodes", roots_}};
    if (!scene_extras_.is_null()) scene["extras"] = scene_extras_;
    doc["scenes"] = nlohmann::json::array({scene});
    auto nodes = nlohmann::json::array();
    for (const Node& n : nodes_) {
        nlohmann::json j = {{"name", n.name}};
        if (n.translation != glm::vec3(0.0f)) j["translation"] = vec(&n.translation.x, 3);
        glm::quat q = glm::normalize(n.rotation);
        if (q != glm::quat(1.0f, 0.0f, 0.0f, 0.0f)) {
            float xyzw[4] = {q.x, q.y, q.z, q.w};
            j["rotation"] = vec(xyzw, 4);
        }
        if (n.scale != glm::vec3(1.0f)) j["scale"] = vec(&n.scale.x, 3);
        if (n.mesh >= 0) j["mesh"] = n.mesh;
        if (n.skin >= 0) j["skin"] = n.skin;
        if (n.camera >= 0) j["camera"] = n.camera;
        if (n.light >= 0) j["extensions"]["KHR_lights_punctual"]["light"] = n.light;
        if (!n.children.empty()) j["children"] = n.children;
        if (!n.extras.is_null()) j["extras"] = n.extras;
        nodes.push_back(std::move(j));
    }
    doc["nodes"] = std::move(nodes);
    auto put = [&](const char* key, const nlohmann::json& arr) {
        if (!arr.empty()) doc[key] = arr;
    };
    put("meshes", meshes_);
    put("materials", materials_);
    put("cameras", cameras_);
    put("skins", skins_);
    put("animations", animations_);
    put("accessors", accessors_);
    put("bufferViews", buffer_views_);
    if (!bin_.empty())
        doc["buffers"] = nlohmann::json::array({{{"byteLength", bin_.size()}, {"uri", bin_uri}}});
    if (!lights_.empty()) {
        doc["extensionsUsed"] = nlohmann::json::array({"KHR_lights_punctual"});
        doc["extensions"]["KHR_lights_punctual"]["lights"] = lights_;
    }
    return doc;
}

Status Writer::write(const std::filesystem::path& path) const {
    if (path.extension() != ".gltf")
        return Error::make(Errc::InvalidArgument, "{}: glTF output must end in .gltf",
                           path.string());
    std::filesystem::path bin_path = path;
    bin_path.replace_extension(".bin");
    std::error_code ec;
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
    if (ec)
        return Error::make(Errc::IoError, "{}: cannot create folder ({})",
                           path.parent_path().string(), ec.message());
    std::string json = to_json(bin_path.filename().string()).dump(1, '\t') + "\n";
    if (!bin_.empty()) {
        auto s = file::write_atomic(
            bin_path, std::string_view(reinterpret_cast<const char*>(bin_.data()), bin_.size()));
        if (!s) return s;
    }
    return file::write_atomic(path, json);
}

} // namespace penumbra::meshgen::gltf
