// save_gltf: builds a tinygltf document from a Model (one buffer, one buffer view per accessor,
// images as PNG inside the buffer) and lets tinygltf serialise it. .glb is written atomically.
#include "image_decode.hpp"

#include "penumbra/assets/gltf.hpp"
#include "penumbra/core/file.hpp"
#include "penumbra/core/log.hpp"

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <algorithm>
#include <climits>
#include <cstring>
#include <sstream>

namespace penumbra::assets {
namespace {

class Writer {
public:
    explicit Writer(tinygltf::Model& gm) : gm_(gm) { gm_.buffers.emplace_back(); }

    // Appends `bytes` (4-byte aligned) as a new buffer view; returns its index.
    int add_view(const void* bytes, size_t size, int target) {
        auto& data = gm_.buffers[0].data;
        data.resize((data.size() + 3) & ~size_t(3), 0);
        tinygltf::BufferView v;
        v.buffer = 0;
        v.byteOffset = data.size();
        v.byteLength = size;
        v.target = target;
        const auto* p = static_cast<const uint8_t*>(bytes);
        data.insert(data.end(), p, p + size);
        gm_.bufferViews.push_back(v);
        return int(gm_.bufferViews.size() - 1);
    }

    template <class T>
    int add_accessor(const std::vector<T>& elems, int type, int component_type, int target,
                     bool normalized = false) {
        tinygltf::Accessor a;
        a.bufferView = add_view(elems.data(), elems.size() * sizeof(T), target);
        a.componentType = component_type;
        a.type = type;
        a.count = elems.size();
        a.normalized = normalized;
        gm_.accessors.push_back(a);
        return int(gm_.accessors.size() - 1);
    }

    // Floats with min / max (required by glTF for POSITION and animation inputs).
    int add_floats(const std::vector<float>& f, int components, int type, int target, bool bounds) {
        tinygltf::Accessor a;
        a.bufferView = add_view(f.data(), f.size() * 4, target);
        a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
        a.type = type;
        a.count = components ? f.size() / size_t(components) : 0;
        if (bounds && a.count > 0) {
            a.minValues.assign(size_t(components), INFINITY);
            a.maxValues.assign(size_t(components), -INFINITY);
            for (size_t i = 0; i < f.size(); ++i) {
                size_t c = i % size_t(components);
                a.minValues[c] = std::min(a.minValues[c], double(f[i]));
                a.maxValues[c] = std::max(a.maxValues[c], double(f[i]));
            }
        }
        gm_.accessors.push_back(a);
        return int(gm_.accessors.size() - 1);
    }

private:
    tinygltf::Model& gm_;
};

template <class V>
std::vector<float> flatten(const std::vector<V>& v) {
    std::vector<float> out(v.size() * V::length());
    if (!v.empty()) std::memcpy(out.data(), v.data(), out.size() * 4);
    return out;
}

// nlohmann::json → tinygltf::Value, which is what tinygltf serialises. Its writer drops nulls and
// its integers are int, so larger integers go out as doubles (exact up to 2^53).
tinygltf::Value to_value(const nlohmann::json& j) {
    switch (j.type()) {
    case nlohmann::json::value_t::object: {
        tinygltf::Value::Object o;
        for (const auto& [key, v] : j.items())
            o.emplace(key, to_value(v));
        return tinygltf::Value(std::move(o));
    }
    case nlohmann::json::value_t::array: {
        tinygltf::Value::Array a;
        for (const auto& v : j)
            a.push_back(to_value(v));
        return tinygltf::Value(std::move(a));
    }
    case nlohmann::json::value_t::string:
        return tinygltf::Value(j.get<std::string>());
    case nlohmann::json::value_t::boolean:
        return tinygltf::Value(j.get<bool>());
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
        if (j.is_number_unsigned() ? j.get<uint64_t>() <= uint64_t(INT_MAX)
                                   : (j.get<int64_t>() >= INT_MIN && j.get<int64_t>() <= INT_MAX))
            return tinygltf::Value(int(j.get<int64_t>()));
        return tinygltf::Value(j.get<double>());
    case nlohmann::json::value_t::number_float:
        return tinygltf::Value(j.get<double>());
    default:
        return tinygltf::Value(); // null (and discarded): left out by tinygltf's writer
    }
}

const char* interpolation_name(Interpolation i) {
    switch (i) {
    case Interpolation::Step:
        return "STEP";
    case Interpolation::Linear:
        return "LINEAR";
    case Interpolation::CubicSpline:
        return "CUBICSPLINE";
    }
    return "LINEAR";
}

const char* path_name(ChannelPath p) {
    switch (p) {
    case ChannelPath::Translation:
        return "translation";
    case ChannelPath::Rotation:
        return "rotation";
    case ChannelPath::Scale:
        return "scale";
    case ChannelPath::Weights:
        return "weights";
    }
    return "translation";
}

void write_primitive(Writer& w, const Primitive& p, tinygltf::Primitive& gp) {
    constexpr int kArray = TINYGLTF_TARGET_ARRAY_BUFFER;
    gp.mode = TINYGLTF_MODE_TRIANGLES;
    gp.material = p.material;
    gp.attributes["POSITION"] =
        w.add_floats(flatten(p.positions), 3, TINYGLTF_TYPE_VEC3, kArray, true);
    if (!p.normals.empty())
        gp.attributes["NORMAL"] =
            w.add_floats(flatten(p.normals), 3, TINYGLTF_TYPE_VEC3, kArray, false);
    if (!p.uvs.empty())
        gp.attributes["TEXCOORD_0"] =
            w.add_floats(flatten(p.uvs), 2, TINYGLTF_TYPE_VEC2, kArray, false);
    for (size_t s = 0; s < p.influence_sets(); ++s) {
        gp.attributes["JOINTS_" + std::to_string(s)] = w.add_accessor(
            p.joints[s], TINYGLTF_TYPE_VEC4, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, kArray);
        gp.attributes["WEIGHTS_" + std::to_string(s)] =
            w.add_floats(flatten(p.weights[s]), 4, TINYGLTF_TYPE_VEC4, kArray, false);
    }
    gp.indices =
        w.add_accessor(p.indices, TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                       TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    for (const MorphTarget& t : p.morph_targets) {
        std::map<std::string, int> target;
        if (!t.position_deltas.empty())
            target["POSITION"] =
                w.add_floats(flatten(t.position_deltas), 3, TINYGLTF_TYPE_VEC3, kArray, true);
        if (!t.normal_deltas.empty())
            target["NORMAL"] =
                w.add_floats(flatten(t.normal_deltas), 3, TINYGLTF_TYPE_VEC3, kArray, false);
        gp.targets.push_back(std::move(target));
    }
}

Result<tinygltf::Model> to_tinygltf(const Model& model, const std::string& file) {
    tinygltf::Model gm;
    gm.asset.version = "2.0";
    gm.asset.generator = "Penumbra assets";
    Writer w(gm);

    for (size_t ni = 0; ni < model.nodes.size(); ++ni) {
        const Node& n = model.nodes[ni];
        tinygltf::Node gn;
        gn.name = n.name;
        gn.children = n.children;
        gn.mesh = n.mesh;
        gn.skin = n.skin;
        gn.camera = n.camera;
        const Transform& t = n.local;
        if (t.translation != glm::vec3(0.0f))
            gn.translation = {t.translation.x, t.translation.y, t.translation.z};
        if (t.rotation != glm::quat(1, 0, 0, 0))
            gn.rotation = {t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w};
        if (t.scale != glm::vec3(1.0f)) gn.scale = {t.scale.x, t.scale.y, t.scale.z};
        gn.weights.assign(n.morph_weights.begin(), n.morph_weights.end());
        if (n.light >= 0) {
            tinygltf::Value::Object ext;
            ext["light"] = tinygltf::Value(n.light);
            gn.extensions["KHR_lights_punctual"] = tinygltf::Value(std::move(ext));
        }
        if (!n.extras.empty()) {
            auto extras = nlohmann::json::parse(n.extras, nullptr, /*allow_exceptions=*/false);
            if (extras.is_discarded())
                return Error::make(Errc::InvalidArgument,
                                   "{}: node {} '{}' has extras that are not JSON", file, ni,
                                   n.name);
            gn.extras = to_value(extras);
        }
        gm.nodes.push_back(std::move(gn));
    }

    for (const Mesh& m : model.meshes) {
        tinygltf::Mesh gmesh;
        gmesh.name = m.name;
        gmesh.weights.assign(m.default_weights.begin(), m.default_weights.end());
        for (const Primitive& p : m.primitives) {
            tinygltf::Primitive gp;
            write_primitive(w, p, gp);
            gmesh.primitives.push_back(std::move(gp));
        }
        gm.meshes.push_back(std::move(gmesh));
    }

    for (const Material& m : model.materials) {
        tinygltf::Material gmat;
        gmat.name = m.name;
        auto& pbr = gmat.pbrMetallicRoughness;
        pbr.baseColorFactor = {m.base_color.r, m.base_color.g, m.base_color.b, m.base_color.a};
        pbr.metallicFactor = m.metallic;
        pbr.roughnessFactor = m.roughness;
        pbr.baseColorTexture.index = m.base_color_texture;
        pbr.metallicRoughnessTexture.index = m.metallic_roughness_texture;
        gmat.emissiveFactor = {m.emissive.r, m.emissive.g, m.emissive.b};
        gmat.doubleSided = m.double_sided;
        gm.materials.push_back(std::move(gmat));
    }
    for (const Texture& t : model.textures) {
        tinygltf::Texture gt;
        gt.source = t.image;
        gm.textures.push_back(gt);
    }
    for (const Image& img : model.images) {
        bool has_pixels = img.width > 0 && img.height > 0 &&
                          img.rgba8.size() == size_t(img.width) * size_t(img.height) * 4;
        static const uint8_t kWhite[4] = {255, 255, 255, 255};
        if (!has_pixels)
            log::warn("assets", "save_gltf: image '{}' has no pixels; a 1x1 white PNG is written",
                      img.name);
        std::vector<uint8_t> png = has_pixels ? detail::encode_png(img.width, img.height, img.rgba8)
                                              : detail::encode_png(1, 1, kWhite);
        tinygltf::Image gi;
        gi.name = img.name;
        gi.mimeType = "image/png";
        gi.bufferView = w.add_view(png.data(), png.size(), 0);
        gm.images.push_back(std::move(gi));
    }

    for (const Camera& c : model.cameras) {
        tinygltf::Camera gc;
        gc.name = c.name;
        if (c.perspective) {
            gc.type = "perspective";
            gc.perspective.yfov = c.yfov;
            gc.perspective.znear = c.znear;
            gc.perspective.zfar = c.zfar;
        } else {
            gc.type = "orthographic";
            gc.orthographic.xmag = c.xmag;
            gc.orthographic.ymag = c.ymag;
            gc.orthographic.znear = c.znear;
            gc.orthographic.zfar = c.zfar;
        }
        gm.cameras.push_back(std::move(gc));
    }
    for (const Light& l : model.lights) {
        tinygltf::Light gl;
        gl.name = l.name;
        gl.type = "point";
        gl.color = {l.color.r, l.color.g, l.color.b};
        gl.intensity = l.intensity;
        gl.range = l.range;
        tinygltf::Value::Object extras;
        extras["radius"] = tinygltf::Value(double(l.radius));
        gl.extras = tinygltf::Value(std::move(extras));
        gm.lights.push_back(std::move(gl));
    }

    for (const Skin& s : model.skins) {
        tinygltf::Skin gs;
        gs.name = s.name;
        gs.joints = s.joints;
        gs.skeleton = s.skeleton;
        std::vector<float> ibm(s.inverse_bind.size() * 16);
        if (!ibm.empty()) std::memcpy(ibm.data(), s.inverse_bind.data(), ibm.size() * 4);
        if (!ibm.empty())
            gs.inverseBindMatrices = w.add_floats(ibm, 16, TINYGLTF_TYPE_MAT4, 0, false);
        gm.skins.push_back(std::move(gs));
    }

    for (const Animation& a : model.animations) {
        tinygltf::Animation ga;
        ga.name = a.name;
        for (size_t si = 0; si < a.samplers.size(); ++si) {
            const AnimationSampler& s = a.samplers[si];
            tinygltf::AnimationSampler gs;
            gs.interpolation = interpolation_name(s.interpolation);
            gs.input = w.add_floats(s.times, 1, TINYGLTF_TYPE_SCALAR, 0, true);
            // Weights outputs are scalars (whatever the target count); T/S are VEC3 and
            // rotations VEC4.
            bool weights = std::any_of(a.channels.begin(), a.channels.end(), [&](auto& c) {
                return c.sampler == int(si) && c.path == ChannelPath::Weights;
            });
            int type = weights             ? TINYGLTF_TYPE_SCALAR
                       : s.components == 3 ? TINYGLTF_TYPE_VEC3
                       : s.components == 4 ? TINYGLTF_TYPE_VEC4
                       : s.components == 2 ? TINYGLTF_TYPE_VEC2
                                           : TINYGLTF_TYPE_SCALAR;
            int per = type == TINYGLTF_TYPE_SCALAR ? 1 : s.components;
            gs.output = w.add_floats(s.values, per, type, 0, false);
            ga.samplers.push_back(std::move(gs));
        }
        for (const AnimationChannel& c : a.channels) {
            tinygltf::AnimationChannel gc;
            gc.sampler = c.sampler;
            gc.target_node = c.node;
            gc.target_path = path_name(c.path);
            ga.channels.push_back(std::move(gc));
        }
        gm.animations.push_back(std::move(ga));
    }

    tinygltf::Scene scene;
    scene.nodes = model.roots;
    gm.scenes.push_back(std::move(scene));
    gm.defaultScene = 0;
    return gm;
}

} // namespace

Status save_gltf(const Model& model, const std::filesystem::path& file) {
    const std::string ext = file.extension().string();
    const bool binary = ext == ".glb" || ext == ".GLB";
    if (!binary && ext != ".gltf" && ext != ".GLTF")
        return Error::make(Errc::InvalidArgument,
                           "{}: save_gltf writes .gltf or .glb; the extension says neither",
                           file.string());
    try {
        auto converted = to_tinygltf(model, file.string());
        if (!converted) return converted.error();
        tinygltf::Model& gm = *converted;
        tinygltf::TinyGLTF writer;
        if (binary) {
            std::ostringstream out;
            if (!writer.WriteGltfSceneToStream(&gm, out, false, true))
                return Error::make(Errc::IoError, "{}: tinygltf could not serialise the model",
                                   file.string());
            return file::write_atomic(file, out.str());
        }
        // .gltf: tinygltf writes <stem>.bin beside it (buffer 0 has no uri).
        if (!writer.WriteGltfSceneToFile(&gm, file.string(), false, false, true, false))
            return Error::make(Errc::IoError, "{}: cannot write the .gltf or its .bin",
                               file.string());
        return {};
    } catch (const std::exception& e) {
        return Error::make(Errc::IoError, "{}: {}", file.string(), e.what());
    }
}

} // namespace penumbra::assets
