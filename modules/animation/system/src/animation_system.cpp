#include "penumbra/animation/animation_system.hpp"

#include "penumbra/animation/morph.hpp"
#include "penumbra/animation/palette.hpp"
#include "penumbra/core/clock.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/scene/components.hpp"
#include "penumbra/scene/instantiate.hpp"

#include <numeric>

namespace penumbra::animation {

const std::vector<float>* Animator::morph_weights(int node) const {
    const int slot = scope.slot_of(node);
    if (slot < 0 || size_t(slot) >= blended.weights.size()) return nullptr;
    return &blended.weights[size_t(slot)];
}

int find_animation(const assets::Model& model, std::string_view name) {
    for (size_t i = 0; i < model.animations.size(); ++i)
        if (model.animations[i].name == name) return int(i);
    return -1;
}

namespace {

Animator looping(int animation, float time) {
    Animator a;
    a.clips.push_back(ClipState{animation, time, 1.0f, true});
    a.weights.push_back(1.0f);
    return a;
}

// The animators one instance's hints ask for: (entity, animator) pairs, none when no hint names
// a clip the model has.
struct Planned {
    ecs::Entity entity;
    Animator animator;
};

std::vector<Planned> plan_from_hints(ecs::Registry& reg, ecs::Entity ie,
                                     const scene::SceneInstance& inst) {
    const assets::Model& m = *inst.model;
    std::vector<int> roots;
    std::vector<std::pair<int, float>> clips; // (animation, start time) per root
    for (size_t n = 0; n < inst.nodes.size() && n < m.nodes.size(); ++n) {
        const auto* hint = reg.try_get<scene::AnimationHint>(inst.nodes[n]);
        if (!hint) continue;
        const int anim = find_animation(m, hint->clip);
        if (anim < 0) {
            log::warn("animation",
                      "{}: node '{}' asks for clip '{}', which the file lacks: it "
                      "plays clip 0 with the nodes that have no hint",
                      m.source.string(), m.nodes[n].name, hint->clip);
            continue;
        }
        roots.push_back(int(n));
        clips.emplace_back(anim, hint->phase * m.animations[size_t(anim)].duration);
    }
    std::vector<Planned> out;
    if (roots.empty()) return out;
    NodePartition parts = partition_nodes(m, roots);
    for (size_t r = 0; r < roots.size(); ++r) {
        Animator a = looping(clips[r].first, clips[r].second);
        a.nodes = std::move(parts.parts[r]);
        a.instance = ie;
        out.push_back({inst.nodes[size_t(roots[r])], std::move(a)});
    }
    // The nodes under no hint play clip 0 on the instance entity, when clip 0 moves any of them.
    if (!parts.rest.empty() && !bind_clip(m, 0, make_scope(m, parts.rest)).channels.empty()) {
        Animator a = looping(0, 0.0f);
        a.nodes = std::move(parts.rest);
        out.push_back({ie, std::move(a)});
    }
    return out;
}

// Rebuilds the scope and bindings when the model, the node set or a clip changed.
void bind(Animator& a, const assets::Model& m) {
    const bool whole = a.nodes.empty();
    const bool same_scope = a.bound_model == &m && a.bound_whole == whole &&
                            (whole ? a.scope.size() == m.nodes.size() : a.scope.nodes == a.nodes);
    if (!same_scope) {
        a.scope = whole ? whole_model_scope(m) : make_scope(m, a.nodes);
        a.bindings.clear();
        a.poses.clear();
        a.bound_model = &m;
        a.bound_whole = whole;
    }
    a.bindings.resize(a.clips.size());
    a.poses.resize(a.clips.size());
    for (size_t i = 0; i < a.clips.size(); ++i) {
        const int anim = a.clips[i].animation;
        if (a.bindings[i].animation != anim && anim >= 0 && size_t(anim) < m.animations.size())
            a.bindings[i] = bind_clip(m, anim, a.scope);
        if (a.poses[i].local.size() != a.scope.size()) a.poses[i] = rest_pose(m, a.scope);
    }
}

} // namespace

void add_default_animators(ecs::Registry& reg) {
    std::vector<Planned> todo;
    reg.view<scene::SceneInstance>(ecs::exclude<Animator>)
        .each([&](ecs::Entity e, scene::SceneInstance& inst) {
            if (inst.model->animations.empty()) return;
            std::vector<Planned> planned = plan_from_hints(reg, e, inst);
            if (planned.empty()) {
                todo.push_back({e, looping(0, 0.0f)});
                return;
            }
            for (const Planned& p : planned)
                if (reg.has<Animator>(p.entity)) return; // set up already (a second call)
            for (Planned& p : planned)
                todo.push_back(std::move(p));
        });
    for (Planned& p : todo)
        reg.emplace<Animator>(p.entity, std::move(p.animator));
}

void animate(ecs::Registry& reg, float dt) {
    reg.view<Animator>().each([&](ecs::Entity e, Animator& a) {
        auto* inst = reg.try_get<scene::SceneInstance>(a.instance.valid() ? a.instance : e);
        if (!inst || a.clips.empty()) return;
        const assets::Model& m = *inst->model;
        bind(a, m);
        for (size_t i = 0; i < a.clips.size(); ++i) {
            ClipState& c = a.clips[i];
            if (c.animation < 0 || size_t(c.animation) >= m.animations.size()) continue;
            if (a.playing) advance(c, m, dt);
            sample_clip(m, a.bindings[i], a.scope, c.time, a.poses[i]);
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
        for (size_t s = 0; s < a.scope.size(); ++s) {
            const size_t n = size_t(a.scope.nodes[s]);
            if (n >= inst->nodes.size()) continue;
            ecs::Entity ne = inst->nodes[n];
            if (!reg.alive(ne)) continue;
            if (auto* lt = reg.try_get<scene::LocalTransform>(ne)) lt->value = a.blended.local[s];
        }
    });
}

// The blended morph weights of a deformed mesh's node: from the instance's own Animator, else
// from the (per-character) animator whose part holds the node.
static const std::vector<float>* morph_weights_of(ecs::Registry& reg,
                                                  const scene::DeformedMesh& d) {
    if (const Animator* a = reg.try_get<Animator>(d.instance))
        if (const auto* w = a->morph_weights(d.node)) return w;
    const std::vector<float>* found = nullptr;
    reg.view<const Animator>().each([&](ecs::Entity, const Animator& a) {
        if (!found && a.instance == d.instance) found = a.morph_weights(d.node);
    });
    return found;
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
            std::vector<float> weights = m.nodes[size_t(d.node)].morph_weights;
            if (const std::vector<float>* w = morph_weights_of(reg, d); w && !w->empty())
                weights = *w;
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
            scene::follow_handedness(g, prim.indices, world_[size_t(d.node)]);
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
