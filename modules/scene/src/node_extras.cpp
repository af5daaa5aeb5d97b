// Node extras → AnimationHint components.
#include "penumbra/scene/node_extras.hpp"

#include "penumbra/assets/extras.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/scene/components.hpp"
#include "penumbra/scene/instantiate.hpp"

#include <cmath>

namespace penumbra::scene {
namespace {

void warn(std::vector<std::string>* warnings, std::string message) {
    log::warn("scene", "{}", message);
    if (warnings) warnings->push_back(std::move(message));
}

// "node 4 'Hips'" (the name only when the node has one), like the importer's messages.
std::string node_label(const assets::Model& m, size_t i) {
    const std::string& n = m.nodes[i].name;
    return n.empty() ? fmt::format("node {}", i) : fmt::format("node {} '{}'", i, n);
}

} // namespace

std::vector<NodeClipHint> clip_hints(const assets::Model& model,
                                     std::vector<std::string>* warnings) {
    const std::string what = model.source.string();
    std::vector<NodeClipHint> hints;
    for (size_t i = 0; i < model.nodes.size(); ++i) {
        if (model.nodes[i].extras.empty()) continue; // most nodes: skip the parse
        auto parsed = assets::node_extras(model, int(i));
        if (!parsed) { // only a Model built in code can get here
            warn(warnings, parsed.error().message + ": no animation hint");
            continue;
        }
        const nlohmann::json& extras = *parsed;
        if (!extras.is_object()) continue;
        auto clip = extras.find("clip");
        if (clip == extras.end()) continue;
        if (!clip->is_string()) {
            warn(warnings, fmt::format("{}: {} has extras.clip that is not a string: ignored", what,
                                       node_label(model, i)));
            continue;
        }
        NodeClipHint h;
        h.node = int(i);
        h.clip = clip->get<std::string>();
        auto phase = extras.find("phase");
        if (phase != extras.end()) {
            const double p = phase->is_number() ? phase->get<double>() : NAN;
            if (!std::isfinite(p)) {
                warn(warnings, fmt::format("{}: {} has extras.phase that is not a finite "
                                           "number: 0 is used",
                                           what, node_label(model, i)));
            } else {
                h.phase = float(p - std::floor(p));  // wraps into [0, 1)
                if (h.phase >= 1.0f) h.phase = 0.0f; // -1e-9 rounds up to 1 in float
            }
        }
        hints.push_back(std::move(h));
    }
    return hints;
}

void attach_clip_hints(ecs::Registry& reg, ecs::Entity instance,
                       std::span<const NodeClipHint> hints, const std::string& what) {
    auto* inst = reg.try_get<SceneInstance>(instance);
    PENUMBRA_CHECK(inst != nullptr, "attach_clip_hints: the entity holds no SceneInstance");
    for (const NodeClipHint& h : hints) {
        const bool known = h.node >= 0 && size_t(h.node) < inst->nodes.size() &&
                           reg.alive(inst->nodes[size_t(h.node)]);
        if (!known) {
            log::warn("scene", "{}: an animation hint names node {}, which the scene lacks", what,
                      h.node);
            continue;
        }
        reg.emplace_or_replace<AnimationHint>(inst->nodes[size_t(h.node)],
                                              AnimationHint{h.clip, h.phase});
    }
}

} // namespace penumbra::scene
