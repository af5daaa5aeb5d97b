// GPU copies of every WorldGeometry: vertex buffers re-uploaded when the geometry's version
// changes (skinned meshes every frame, static meshes once), and material textures per model
// image. Entities that disappear release their buffers on the next sync().
#pragma once

#include "penumbra/ecs/registry.hpp"
#include "penumbra/gpu/buffer.hpp"
#include "penumbra/gpu/texture.hpp"
#include "penumbra/gpu/vertex_array.hpp"
#include "penumbra/scene/components.hpp"

#include <map>
#include <unordered_map>

namespace penumbra::render {

struct GpuMesh {
    gpu::Buffer positions, normals, uvs, indices;
    gpu::VertexArray vao;
    size_t vertex_count = 0;
    uint32_t index_count = 0;
    uint64_t version = 0, topology_version = 0;
    const assets::Material* material = nullptr;
    const gpu::Texture* base_color = nullptr;
    bool casts_shadows = true;
    bool double_sided = false; // the material's (glTF's default material is single-sided)
    glm::vec3 rim{0.0f};       // WorldGeometry::rim
    bool seen = false;
};

struct UploadStats {
    size_t meshes_uploaded = 0;
    size_t bytes_uploaded = 0;
};

class GpuScene {
public:
    // Uploads what changed; returns what it uploaded.
    UploadStats sync(ecs::Registry& reg);
    const std::unordered_map<ecs::Entity, GpuMesh>& meshes() const { return meshes_; }
    size_t triangle_count() const;
    void clear() { meshes_.clear(), textures_.clear(); }

private:
    const gpu::Texture* texture_for(const assets::Model& model, int texture_index);
    const ecs::Registry* registry_ = nullptr;
    std::unordered_map<ecs::Entity, GpuMesh> meshes_;
    std::map<std::pair<const assets::Model*, int>, gpu::Texture> textures_;
};

} // namespace penumbra::render
