// libFuzzer target: glTF import (runtime/assets load_gltf) on arbitrary bytes, as .gltf JSON or
// .glb (load_gltf picks the format from the first bytes). Errors are fine; a crash, a sanitizer
// report, or a Model that breaks the invariants model.hpp promises its consumers (indices in
// range, attribute arrays empty or one per vertex, every cross reference valid, key times
// strictly increasing) is a bug: the last one traps.
//
// load_gltf reads files, so each input is written to one scratch file in a private directory
// (external buffer or image URIs then resolve next to it, where nothing else lives).
#include "fuzz_common.hpp"
#include "penumbra/assets/gltf.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using namespace penumbra;

void require(bool ok) {
    if (!ok) __builtin_trap();
}

bool index_ok(int index, size_t size) {
    return index == -1 || (index >= 0 && size_t(index) < size);
}

template <class V>
bool empty_or(const V& v, size_t n) {
    return v.empty() || v.size() == n;
}

void check_model(const assets::Model& m) {
    for (const assets::Mesh& mesh : m.meshes) {
        for (const assets::Primitive& p : mesh.primitives) {
            size_t n = p.vertex_count();
            require(p.indices.size() % 3 == 0);
            for (uint32_t i : p.indices)
                require(i < n);
            require(empty_or(p.normals, n) && empty_or(p.uvs, n));
            for (int s = 0; s < 2; ++s) {
                require(empty_or(p.joints[s], n) && empty_or(p.weights[s], n));
                require(p.joints[s].empty() == p.weights[s].empty());
            }
            for (const assets::MorphTarget& t : p.morph_targets)
                require(empty_or(t.position_deltas, n) && empty_or(t.normal_deltas, n));
            require(index_ok(p.material, m.materials.size()));
        }
    }
    for (size_t i = 0; i < m.nodes.size(); ++i) {
        const assets::Node& node = m.nodes[i];
        require(index_ok(node.parent, m.nodes.size()) && node.parent != int(i));
        require(index_ok(node.mesh, m.meshes.size()) && index_ok(node.skin, m.skins.size()));
        require(index_ok(node.camera, m.cameras.size()) && index_ok(node.light, m.lights.size()));
        for (int c : node.children)
            require(c >= 0 && size_t(c) < m.nodes.size() && m.nodes[size_t(c)].parent == int(i));
    }
    for (int r : m.roots)
        require(r >= 0 && size_t(r) < m.nodes.size());
    for (const assets::Material& mat : m.materials)
        require(index_ok(mat.base_color_texture, m.textures.size()) &&
                index_ok(mat.metallic_roughness_texture, m.textures.size()));
    for (const assets::Texture& t : m.textures)
        require(index_ok(t.image, m.images.size()));
    for (const assets::Image& img : m.images)
        require(img.rgba8.empty() ||
                img.rgba8.size() == size_t(img.width) * size_t(img.height) * 4);
    for (const assets::Skin& s : m.skins) {
        require(s.inverse_bind.size() == s.joints.size());
        for (int j : s.joints)
            require(j >= 0 && size_t(j) < m.nodes.size());
        require(index_ok(s.skeleton, m.nodes.size()));
    }
    for (const assets::Animation& a : m.animations) {
        for (const assets::AnimationChannel& c : a.channels)
            require(c.sampler >= 0 && size_t(c.sampler) < a.samplers.size() && c.node >= 0 &&
                    size_t(c.node) < m.nodes.size());
        for (const assets::AnimationSampler& s : a.samplers) {
            for (size_t k = 1; k < s.times.size(); ++k)
                require(s.times[k] > s.times[k - 1]);
            size_t per_key = size_t(s.components) *
                             (s.interpolation == assets::Interpolation::CubicSpline ? 3 : 1);
            require(s.values.size() == s.times.size() * per_key);
        }
    }
    // The derived views must cope with whatever hierarchy was accepted (cycles were rejected).
    require(assets::world_matrices(m).size() == m.nodes.size());
    require(assets::parents_first_order(m).size() == m.nodes.size());
}

fs::path scratch_file() {
    static fs::path file = [] {
        const char* shm = "/dev/shm";
        fs::path base = fs::is_directory(shm) ? fs::path(shm) : fs::temp_directory_path();
        fs::path dir = base / ("penumbra-fuzz-gltf-" + std::to_string(getpid()));
        fs::create_directories(dir);
        return dir / "input.gltf";
    }();
    return file;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    penumbra::fuzz::quiet_logs();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    fs::path file = scratch_file();
    FILE* f = std::fopen(file.c_str(), "wb");
    if (!f) return 0;
    if (size) std::fwrite(data, 1, size, f);
    std::fclose(f);

    assets::LoadOptions options; // images decoded and normals generated: the most code
    assets::LoadReport report;
    Result<assets::Model> model = assets::load_gltf(file, options, &report);
    if (fuzz::verbose())
        std::fprintf(stderr, "load_gltf: %s\n", model ? "ok" : model.error().message.c_str());
    if (model) check_model(*model);
    return 0;
}
