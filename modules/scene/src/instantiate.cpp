// Model → entities, and the per-frame transform propagation.
#include "penumbra/scene/instantiate.hpp"

#include "penumbra/core/log.hpp"
#include "penumbra/scene/node_extras.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace penumbra::scene {
namespace {

// World-space positions and normals of a primitive under `world`; the indices follow the
// matrix's handedness unless `skinned` (the node's matrix does not place a skinned mesh).
void bake(WorldGeometry& g, const assets::Primitive& prim, const glm::mat4& world,
          bool skinned = false) {
    if (skinned)
        g.indices = prim.indices; // a fresh WorldGeometry: instantiate bakes a skinned mesh once
    else
        follow_handedness(g, prim.indices, world);
    glm::mat3 normal_m = glm::transpose(glm::inverse(glm::mat3(world)));
    g.positions.resize(prim.positions.size());
    g.normals.resize(prim.normals.size());
    Aabb b;
    for (size_t i = 0; i < prim.positions.size(); ++i) {
        g.positions[i] = glm::vec3(world * glm::vec4(prim.positions[i], 1.0f));
        b.grow(g.positions[i]);
    }
    for (size_t i = 0; i < prim.normals.size(); ++i) {
        glm::vec3 n = normal_m * prim.normals[i];
        float len = glm::length(n);
        g.normals[i] = len > 0.0f ? n / len : glm::vec3(0.0f, 1.0f, 0.0f);
    }
    g.bounds = b;
    ++g.version;
}

void topo_visit(const assets::Model& m, int node, std::vector<int>& out, std::vector<char>& seen) {
    if (node < 0 || size_t(node) >= m.nodes.size() || seen[size_t(node)]) return;
    seen[size_t(node)] = 1;
    out.push_back(node);
    for (int c : m.nodes[size_t(node)].children)
        topo_visit(m, c, out, seen);
}

} // namespace

ecs::Entity instantiate(ecs::Registry& reg, std::shared_ptr<const assets::Model> model,
                        const InstantiateOptions& options) {
    const assets::Model& m = *model;
    ecs::Entity root = reg.create();
    SceneInstance inst;
    inst.model = model;
    inst.root_transform = options.root_transform;
    inst.nodes.assign(m.nodes.size(), ecs::kNull);

    std::vector<char> seen(m.nodes.size(), 0);
    std::vector<int> roots = m.roots;
    if (roots.empty())
        for (size_t i = 0; i < m.nodes.size(); ++i)
            if (m.nodes[i].parent < 0) roots.push_back(int(i));
    for (int r : roots)
        topo_visit(m, r, inst.topo_order, seen);

    std::vector<glm::mat4> world(m.nodes.size(), glm::mat4(1.0f));
    for (int ni : inst.topo_order) {
        const assets::Node& n = m.nodes[size_t(ni)];
        ecs::Entity e = reg.create();
        inst.nodes[size_t(ni)] = e;
        glm::mat4 parent_world = n.parent >= 0 ? world[size_t(n.parent)] : options.root_transform;
        world[size_t(ni)] = parent_world * n.local.matrix();
        reg.emplace<Name>(e, n.name);
        reg.emplace<LocalTransform>(e, n.local);
        reg.emplace<WorldTransform>(e, world[size_t(ni)]);
        reg.emplace<NodeRef>(e, model, ni);
        if (n.parent >= 0 && inst.nodes[size_t(n.parent)].valid())
            reg.emplace<Parent>(e, inst.nodes[size_t(n.parent)]);
        if (n.camera >= 0 && size_t(n.camera) < m.cameras.size())
            reg.emplace<CameraComponent>(e, m.cameras[size_t(n.camera)]);
        if (n.light >= 0 && size_t(n.light) < m.lights.size()) {
            const assets::Light& l = m.lights[size_t(n.light)];
            reg.emplace<SphereLight>(
                e, SphereLight{l.color, l.intensity, l.radius, l.range, n.light, true});
        }
    }

    // Geometry after all nodes exist (a skinned mesh's joints may come later in node order).
    for (int ni : inst.topo_order) {
        const assets::Node& n = m.nodes[size_t(ni)];
        if (n.mesh < 0 || size_t(n.mesh) >= m.meshes.size()) continue;
        const assets::Mesh& mesh = m.meshes[size_t(n.mesh)];
        for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
            const assets::Primitive& prim = mesh.primitives[pi];
            if (prim.positions.empty() || prim.indices.empty()) continue;
            ecs::Entity g = reg.create();
            WorldGeometry geo;
            geo.uvs = prim.uvs;
            geo.model = model;
            geo.material = prim.material;
            bool skinned = n.skin >= 0 && prim.influence_sets() > 0;
            bool morphed = !prim.morph_targets.empty();
            bake(geo, prim, world[size_t(ni)], skinned);
            if (skinned || morphed) {
                geo.dynamic = true;
                reg.emplace<DeformedMesh>(
                    g, DeformedMesh{model, ni, n.mesh, int(pi), skinned ? n.skin : -1, root});
            } else {
                reg.emplace<RigidMesh>(g, RigidMesh{model, inst.nodes[size_t(ni)], n.mesh, int(pi),
                                                    world[size_t(ni)]});
            }
            reg.emplace<WorldGeometry>(g, std::move(geo));
            inst.geometry.push_back(g);
        }
    }
    log::debug("scene", "{}: instantiated {} nodes, {} geometry entities", m.source.string(),
               inst.topo_order.size(), inst.geometry.size());
    reg.emplace<SceneInstance>(root, std::move(inst));
    // Per-character clips from the imported node extras (bad ones are warnings, never failures).
    if (options.animation_hints) {
        const auto hints = clip_hints(m);
        if (!hints.empty()) attach_clip_hints(reg, root, hints, m.source.string());
    }
    return root;
}

void update_world_transforms(ecs::Registry& reg) {
    reg.view<SceneInstance>().each([&](ecs::Entity, SceneInstance& inst) {
        const assets::Model& m = *inst.model;
        for (int ni : inst.topo_order) {
            ecs::Entity e = inst.nodes[size_t(ni)];
            if (!reg.alive(e)) continue;
            const assets::Node& n = m.nodes[size_t(ni)];
            glm::mat4 parent = inst.root_transform;
            if (n.parent >= 0 && reg.alive(inst.nodes[size_t(n.parent)]))
                parent = reg.get<WorldTransform>(inst.nodes[size_t(n.parent)]).value;
            reg.get<WorldTransform>(e).value = parent * reg.get<LocalTransform>(e).value.matrix();
        }
    });
    reg.view<RigidMesh, WorldGeometry>().each([&](RigidMesh& rm, WorldGeometry& geo) {
        if (!reg.alive(rm.node)) return;
        const glm::mat4& w = reg.get<WorldTransform>(rm.node).value;
        if (w == rm.baked) return;
        rm.baked = w;
        bake(geo, rm.model->meshes[size_t(rm.mesh)].primitives[size_t(rm.primitive)], w);
    });
}

void follow_handedness(WorldGeometry& g, std::span<const uint32_t> indices,
                       const glm::mat4& world) {
    const glm::mat3 m(world);
    const float det = glm::determinant(m);
    // A (nearly) flat matrix has no handedness, only rounding noise in its determinant's sign
    // (a parent scaled to zero to hide a rotating child): keep the winding there, or the
    // topology would flip, and the shadow adjacency be rebuilt, on random frames.
    const float scale = glm::length(m[0]) * glm::length(m[1]) * glm::length(m[2]);
    const bool flat = !(std::abs(det) > 1e-6f * scale);
    const bool mirrored = flat ? g.mirrored : det < 0.0f;
    if (g.indices.size() == indices.size() && mirrored == g.mirrored) return;
    g.indices.assign(indices.begin(), indices.end());
    if (mirrored)
        for (size_t t = 0; t + 2 < g.indices.size(); t += 3)
            std::swap(g.indices[t + 1], g.indices[t + 2]);
    g.mirrored = mirrored;
    ++g.topology_version;
}

std::optional<ecs::Entity> find_camera(ecs::Registry& reg, std::string_view name) {
    std::optional<ecs::Entity> found;
    reg.view<CameraComponent, Name>().each([&](ecs::Entity e, CameraComponent&, Name& n) {
        if (!found && n.value == name) found = e;
    });
    return found;
}

Aabb scene_bounds(ecs::Registry& reg) {
    Aabb b;
    reg.view<WorldGeometry>().each([&](WorldGeometry& g) { b.grow(g.bounds); });
    return b;
}

std::vector<ecs::Entity> lights_in_order(ecs::Registry& reg) {
    std::vector<std::pair<int, ecs::Entity>> v;
    reg.view<SphereLight>().each(
        [&](ecs::Entity e, SphereLight& l) { v.emplace_back(l.order, e); });
    std::stable_sort(v.begin(), v.end(), [](auto& a, auto& b) { return a.first < b.first; });
    std::vector<ecs::Entity> out;
    for (auto& [o, e] : v)
        out.push_back(e);
    return out;
}

} // namespace penumbra::scene
