#include "penumbra/animation/animation_system.hpp"

#include "penumbra/animation/morph.hpp"
#include "penumbra/animation/palette.hpp"
#include "penumbra/core/clock.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/scene/components.hpp"
#include "penumbra/scene/instantiate.hpp"

#include <numeric>

namespace penumbra::animation {

int find_animation(const assets::Model& model, std::string_view name) {
    for (size_t i = 0; i < model.animations.size(); ++i)
        if (model.animations[i].name == name) return int(i);
    return -1;
}

void add_default_animators(ecs::Registry& reg) {
    std::vector<ecs::Entity> todo;
    reg.view<scene::SceneInstance>(ecs::exclude<Animator>)
        .each([&](ecs::Entity e, scene::SceneInstance& inst) {
            if (!inst.model->animations.empty()) todo.push_back(e);
        });
    for (ecs::Entity e : todo) {
        Animator a;
        a.clips.push_back(ClipState{0, 0.0f, 1.0f, true});
        a.weights.push_back(1.0f);
        reg.emplace<Animator>(e, std::move(a));
    }
}

void animate(ecs::Registry& reg, float dt) {
    reg.view<scene::SceneInstance, Animator>().each(
        [&](ecs::Entity, scene::SceneInstance& inst, Animator& a) {
            const assets::Model& m = *inst.model;
            if (a.clips.empty()) return;
            a.poses.resize(a.clips.size());
            for (size_t i = 0; i < a.clips.size(); ++i) {
                ClipState& c = a.clips[i];
                if (c.animation < 0 || size_t(c.animation) >= m.animations.size()) continue;
                if (a.playing) advance(c, m, dt);
                if (a.poses[i].local.size() != m.nodes.size()) a.poses[i] = rest_pose(m);
                sample_clip(m, c, a.poses[i]);
            }
            if (a.clips.size() == 1) {
                a.blended = a.poses[0];
            } else {
                std::vector<const Pose*> ptrs;
                for (auto& p : a.poses)
                    ptrs.push_back(&p);
                std::vector<float> w = a.weights;
                w.resize(a.clips.size(), 0.0f);
                float sum = std::accumulate(w.begin(), w.end(), 0.0f);
                if (sum <= 0.0f)
                    w.assign(w.size(), 1.0f / float(w.size()));
                else
                    for (float& x : w)
                        x /= sum;
                blend_poses(ptrs, w, a.blended);
            }
            for (size_t n = 0; n < m.nodes.size() && n < inst.nodes.size(); ++n) {
                ecs::Entity e = inst.nodes[n];
                if (!reg.alive(e)) continue;
                if (auto* lt = reg.try_get<scene::LocalTransform>(e))
                    lt->value = a.blended.local[n];
            }
        });
}

void SkinningSystem::update(ecs::Registry& reg, JobSystem& jobs) {
    Stopwatch clock;
    stats_ = {};
    reg.view<scene::DeformedMesh, scene::WorldGeometry>().each([&](ecs::Entity e,
                                                                   scene::DeformedMesh& d,
                                                                   scene::WorldGeometry& g) {
        const assets::Model& m = *d.model;
        const assets::Primitive& prim = m.meshes[size_t(d.mesh)].primitives[size_t(d.primitive)];
        auto* inst = reg.try_get<scene::SceneInstance>(d.instance);
        if (!inst) return;
        world_.resize(m.nodes.size());
        for (size_t n = 0; n < m.nodes.size(); ++n) {
            ecs::Entity ne = n < inst->nodes.size() ? inst->nodes[n] : ecs::kNull;
            world_[n] = reg.alive(ne) ? reg.get<scene::WorldTransform>(ne).value : glm::mat4(1.0f);
        }
        Cached& c = cache_[e];
        // Morph targets first (bind space), then skinning or the node transform.
        std::span<const glm::vec3> src_pos = prim.positions, src_nrm = prim.normals;
        if (!prim.morph_targets.empty()) {
            const Animator* a = reg.try_get<Animator>(d.instance);
            std::vector<float> weights = m.nodes[size_t(d.node)].morph_weights;
            if (a && size_t(d.node) < a->blended.weights.size() &&
                !a->blended.weights[size_t(d.node)].empty())
                weights = a->blended.weights[size_t(d.node)];
            c.morphed_positions.resize(prim.positions.size());
            c.morphed_normals.resize(prim.normals.size());
            apply_morph(prim, weights, c.morphed_positions, c.morphed_normals);
            src_pos = c.morphed_positions;
            src_nrm = c.morphed_normals;
        }
        g.positions.resize(prim.positions.size());
        g.normals.resize(prim.normals.size());
        SkinSource in{src_pos, src_nrm};
        SkinOutput out{g.positions, g.normals};
        if (d.skin >= 0 && size_t(d.skin) < m.skins.size()) {
            const assets::Skin& skin = m.skins[size_t(d.skin)];
            if (!c.valid && c.input.vertex_count == 0) {
                auto input = build_skinning_input(prim, skin.joints.size(), m.source.string());
                if (!input) {
                    log::warn("animation", "{}", input.error().message);
                    c.input.vertex_count = prim.positions.size(); // do not retry each frame
                } else {
                    c.input = std::move(*input);
                    c.valid = true;
                }
            }
            joints_.resize(skin.joints.size());
            joint_matrices(skin, world_, joints_);
            if (c.valid)
                skin_parallel(jobs, c.input, joints_, in, out, options_);
            else
                skin_reference(prim, joints_, in, out, options_);
        } else {
            transform_rigid(world_[size_t(d.node)], in, out);
        }
        g.bounds = scene::Aabb::of(g.positions);
        ++g.version;
        ++stats_.meshes;
        stats_.vertices += g.positions.size();
    });
    std::erase_if(cache_, [&](const auto& kv) { return !reg.alive(kv.first); });
    stats_.ms = clock.elapsed_ms();
}

} // namespace penumbra::animation
