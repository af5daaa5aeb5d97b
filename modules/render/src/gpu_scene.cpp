#include "penumbra/render/gpu_scene.hpp"

#include "penumbra/gpu/gl.hpp"

#include <span>

namespace penumbra::render {
namespace {

template <class T>
bool upload(gpu::Buffer& buf, const std::vector<T>& data, size_t& bytes) {
    size_t size = std::max<size_t>(data.size() * sizeof(T), sizeof(T));
    bool replaced = false;
    if (!buf || buf.size() < size) {
        buf = gpu::Buffer::create(size, nullptr);
        replaced = true;
    }
    if (!data.empty()) buf.update(0, std::span<const T>(data));
    bytes += data.size() * sizeof(T);
    return replaced;
}

} // namespace

const gpu::Texture* GpuScene::texture_for(const assets::Model& model, int texture_index) {
    if (texture_index < 0 || size_t(texture_index) >= model.textures.size()) return nullptr;
    const assets::Texture& t = model.textures[size_t(texture_index)];
    if (t.image < 0 || size_t(t.image) >= model.images.size()) return nullptr;
    auto key = std::make_pair(&model, texture_index);
    if (auto it = textures_.find(key); it != textures_.end()) return &it->second;
    const assets::Image& img = model.images[size_t(t.image)];
    if (img.width <= 0 || img.height <= 0 || img.rgba8.size() != size_t(img.width) * img.height * 4)
        return nullptr;
    auto tex =
        gpu::Texture::create_2d(t.srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, img.width, img.height, 0);
    tex.upload(img.rgba8.data(), GL_RGBA, GL_UNSIGNED_BYTE);
    tex.generate_mipmaps();
    tex.set_wrap(GL_REPEAT, GL_REPEAT);
    return &textures_.emplace(key, std::move(tex)).first->second;
}

UploadStats GpuScene::sync(ecs::Registry& reg) {
    UploadStats stats;
    if (registry_ != &reg) clear(); // entity handles are only unique within one registry
    registry_ = &reg;
    for (auto& [e, m] : meshes_)
        m.seen = false;
    reg.view<scene::WorldGeometry>().each([&](ecs::Entity e, scene::WorldGeometry& g) {
        GpuMesh& m = meshes_[e];
        m.seen = true;
        m.casts_shadows = g.casts_shadows;
        m.rim = g.rim;
        if (m.version == g.version && m.topology_version == g.topology_version) return;
        bool rebind = !m.vao;
        rebind |= upload(m.positions, g.positions, stats.bytes_uploaded);
        if (g.normals.size() == g.positions.size()) {
            rebind |= upload(m.normals, g.normals, stats.bytes_uploaded);
        } else {
            std::vector<glm::vec3> up(g.positions.size(), glm::vec3(0, 1, 0));
            rebind |= upload(m.normals, up, stats.bytes_uploaded);
        }
        if (m.topology_version != g.topology_version || !m.uvs) {
            std::vector<glm::vec2> uvs = g.uvs;
            uvs.resize(g.positions.size(), glm::vec2(0.0f));
            rebind |= upload(m.uvs, uvs, stats.bytes_uploaded);
            rebind |= upload(m.indices, g.indices, stats.bytes_uploaded);
            m.index_count = uint32_t(g.indices.size());
        }
        if (rebind) {
            m.vao = gpu::VertexArray::create();
            m.vao.attribute(0, 0, 3, GL_FLOAT);
            m.vao.attribute(1, 1, 3, GL_FLOAT);
            m.vao.attribute(2, 2, 2, GL_FLOAT);
            m.vao.vertex_buffer(0, m.positions, 0, sizeof(glm::vec3));
            m.vao.vertex_buffer(1, m.normals, 0, sizeof(glm::vec3));
            m.vao.vertex_buffer(2, m.uvs, 0, sizeof(glm::vec2));
            m.vao.index_buffer(m.indices);
        }
        m.vertex_count = g.positions.size();
        m.version = g.version;
        m.topology_version = g.topology_version;
        m.material = nullptr;
        m.base_color = nullptr;
        if (g.model && g.material >= 0 && size_t(g.material) < g.model->materials.size()) {
            m.material = &g.model->materials[size_t(g.material)];
            m.base_color = texture_for(*g.model, m.material->base_color_texture);
        }
        m.double_sided = m.material && m.material->double_sided;
        ++stats.meshes_uploaded;
    });
    std::erase_if(meshes_, [](const auto& kv) { return !kv.second.seen; });
    return stats;
}

size_t GpuScene::triangle_count() const {
    size_t n = 0;
    for (const auto& [e, m] : meshes_)
        n += m.index_count / 3;
    return n;
}

} // namespace penumbra::render
