// Test helper: builds small glTF documents by hand. Binary data goes into one buffer that is
// written as a data URI (or, on request, as an external .bin), so each test owns its file.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace penumbra::test {

class GltfBuilder {
public:
    GltfBuilder();

    nlohmann::json doc; // edit freely; "buffers" is filled in by text() / write()
    std::vector<uint8_t> bin;

    // Appends bytes (4-byte aligned) as a new buffer view; returns its index.
    int view(const void* data, size_t size, size_t stride = 0);
    template <class T>
    int view(const std::vector<T>& v, size_t stride = 0) {
        return view(v.data(), v.size() * sizeof(T), stride);
    }
    // Adds an accessor (view < 0: none) and returns its index.
    int accessor(int view, int component_type, const char* type, size_t count,
                 size_t byte_offset = 0, bool normalized = false);
    // View + accessor in one call, tightly packed.
    int floats(const std::vector<float>& f, const char* type);
    int u16s(const std::vector<uint16_t>& v, const char* type, bool normalized = false);
    int u8s(const std::vector<uint8_t>& v, const char* type, bool normalized = false);
    int u32s(const std::vector<uint32_t>& v, const char* type);

    // A mesh with one triangle primitive; attributes given as accessor indices.
    int mesh(const nlohmann::json& attributes, int indices = -1, int mode = -1);
    int node(const nlohmann::json& fields);
    void scene(const std::vector<int>& roots);

    std::string text() const; // the .gltf JSON with the buffer as a data URI
    // Writes dir/name (.gltf); with external_bin the buffer goes to dir/<bin_name>.
    std::filesystem::path write(const std::filesystem::path& dir, const std::string& name,
                                bool external_bin = false,
                                const std::string& bin_name = "data.bin") const;
};

std::string base64(const std::vector<uint8_t>& bytes);
// A PNG file's bytes (stb_image_write), for images embedded by tests.
std::vector<uint8_t> png(int width, int height, const std::vector<uint8_t>& rgba8);
// Component type numbers, to keep the tests readable.
inline constexpr int kFloat = 5126, kU8 = 5121, kU16 = 5123, kU32 = 5125, kI8 = 5120, kI16 = 5122;

// A triangle (3 vertices, u16 indices) on node 0 in scene 0: the base most bad-input tests
// break in one place.
GltfBuilder triangle_scene();

} // namespace penumbra::test
