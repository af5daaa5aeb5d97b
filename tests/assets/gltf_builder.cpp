// Test helper implementation (see gltf_builder.hpp).
#include "gltf_builder.hpp"

#include "penumbra/core/file.hpp"

#include <stb/stb_image_write.h>

#include <stdexcept>

namespace penumbra::test {

std::string base64(const std::vector<uint8_t>& in) {
    static const char* tbl = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        uint32_t v = uint32_t(in[i]) << 16 | uint32_t(in[i + 1]) << 8 | in[i + 2];
        for (int k = 3; k >= 0; --k)
            out += tbl[(v >> (6 * k)) & 63];
    }
    if (i + 1 == in.size()) {
        uint32_t v = uint32_t(in[i]) << 16;
        out += tbl[(v >> 18) & 63];
        out += tbl[(v >> 12) & 63];
        out += "==";
    } else if (i + 2 == in.size()) {
        uint32_t v = uint32_t(in[i]) << 16 | uint32_t(in[i + 1]) << 8;
        out += tbl[(v >> 18) & 63];
        out += tbl[(v >> 12) & 63];
        out += tbl[(v >> 6) & 63];
        out += '=';
    }
    return out;
}

std::vector<uint8_t> png(int width, int height, const std::vector<uint8_t>& rgba8) {
    std::vector<uint8_t> out;
    auto sink = [](void* ctx, void* data, int size) {
        auto* v = static_cast<std::vector<uint8_t>*>(ctx);
        v->insert(v->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
    };
    stbi_write_png_to_func(sink, &out, width, height, 4, rgba8.data(), width * 4);
    return out;
}

GltfBuilder::GltfBuilder() {
    doc["asset"] = {{"version", "2.0"}};
}

int GltfBuilder::view(const void* data, size_t size, size_t stride) {
    bin.resize((bin.size() + 3) & ~size_t(3), 0);
    nlohmann::json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", size}};
    if (stride) v["byteStride"] = stride;
    const auto* p = static_cast<const uint8_t*>(data);
    bin.insert(bin.end(), p, p + size);
    doc["bufferViews"].push_back(v);
    return int(doc["bufferViews"].size() - 1);
}

int GltfBuilder::accessor(int view, int component_type, const char* type, size_t count,
                          size_t byte_offset, bool normalized) {
    nlohmann::json a = {{"componentType", component_type}, {"type", type}, {"count", count}};
    if (view >= 0) a["bufferView"] = view;
    if (byte_offset) a["byteOffset"] = byte_offset;
    if (normalized) a["normalized"] = true;
    doc["accessors"].push_back(a);
    return int(doc["accessors"].size() - 1);
}

namespace {
size_t components(const std::string& type) {
    if (type == "SCALAR") return 1;
    if (type == "VEC2") return 2;
    if (type == "VEC3") return 3;
    if (type == "VEC4") return 4;
    if (type == "MAT4") return 16;
    throw std::invalid_argument("GltfBuilder: unknown type " + type);
}
} // namespace

int GltfBuilder::floats(const std::vector<float>& f, const char* type) {
    return accessor(view(f), kFloat, type, f.size() / components(type));
}
int GltfBuilder::u16s(const std::vector<uint16_t>& v, const char* type, bool normalized) {
    return accessor(view(v), kU16, type, v.size() / components(type), 0, normalized);
}
int GltfBuilder::u8s(const std::vector<uint8_t>& v, const char* type, bool normalized) {
    return accessor(view(v), kU8, type, v.size() / components(type), 0, normalized);
}
int GltfBuilder::u32s(const std::vector<uint32_t>& v, const char* type) {
    return accessor(view(v), kU32, type, v.size() / components(type));
}

int GltfBuilder::mesh(const nlohmann::json& attributes, int indices, int mode) {
    nlohmann::json prim = {{"attributes", attributes}};
    if (indices >= 0) prim["indices"] = indices;
    if (mode >= 0) prim["mode"] = mode;
    doc["meshes"].push_back({{"primitives", nlohmann::json::array({prim})}});
    return int(doc["meshes"].size() - 1);
}

int GltfBuilder::node(const nlohmann::json& fields) {
    doc["nodes"].push_back(fields.is_null() ? nlohmann::json::object() : fields);
    return int(doc["nodes"].size() - 1);
}

void GltfBuilder::scene(const std::vector<int>& roots) {
    doc["scenes"] = nlohmann::json::array({{{"nodes", roots}}});
    doc["scene"] = 0;
}

std::string GltfBuilder::text() const {
    nlohmann::json d = doc;
    if (!bin.empty())
        d["buffers"] = nlohmann::json::array(
            {{{"byteLength", bin.size()},
              {"uri", "data:application/octet-stream;base64," + base64(bin)}}});
    return d.dump(2);
}

std::filesystem::path GltfBuilder::write(const std::filesystem::path& dir, const std::string& name,
                                         bool external_bin, const std::string& bin_name) const {
    std::filesystem::path path = dir / name;
    std::string json;
    if (external_bin) {
        nlohmann::json d = doc;
        d["buffers"] = nlohmann::json::array({{{"byteLength", bin.size()}, {"uri", bin_name}}});
        json = d.dump(2);
        std::string bytes(bin.begin(), bin.end());
        if (!file::write_text(dir / bin_name, bytes)) throw std::runtime_error("write failed");
    } else {
        json = text();
    }
    if (!file::write_text(path, json)) throw std::runtime_error("write failed");
    return path;
}

GltfBuilder triangle_scene() {
    GltfBuilder b;
    int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    int idx = b.u16s({0, 1, 2}, "SCALAR");
    b.mesh({{"POSITION", pos}}, idx);
    b.node({{"mesh", 0}});
    b.scene({0});
    return b;
}

} // namespace penumbra::test
