// Node extras → AnimationHint components.
#include "penumbra/scene/node_extras.hpp"

#include "penumbra/core/file.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/scene/components.hpp"
#include "penumbra/scene/instantiate.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>

namespace penumbra::scene {
namespace {

void warn(std::vector<std::string>* warnings, std::string message) {
    log::warn("scene", "{}", message);
    if (warnings) warnings->push_back(std::move(message));
}

uint32_t le32(const std::vector<uint8_t>& b, size_t at) {
    uint32_t v = 0;
    std::memcpy(&v, b.data() + at, 4); // glb is little-endian, like every target we build for
    return v;
}

// The JSON chunk of a .glb (glTF 2.0 "Binary glTF Layout": 12-byte header, then chunks of
// length, type, data; the first chunk is JSON).
Result<std::string_view> glb_json(const std::vector<uint8_t>& b, const std::string& what) {
    if (b.size() < 20)
        return Error::make(Errc::ParseError, "{}: a .glb shorter than its headers", what);
    const uint32_t length = le32(b, 12), type = le32(b, 16);
    if (type != 0x4E4F534Au) // "JSON"
        return Error::make(Errc::ParseError, "{}: the first .glb chunk is not JSON", what);
    if (length > b.size() - 20)
        return Error::make(Errc::ParseError, "{}: the .glb JSON chunk runs past the file", what);
    return std::string_view(reinterpret_cast<const char*>(b.data()) + 20, length);
}

} // namespace

Result<std::vector<NodeClipHint>> parse_clip_hints(std::string_view json, const std::string& what,
                                                   std::vector<std::string>* warnings) {
    nlohmann::json doc = nlohmann::json::parse(json, nullptr, /*allow_exceptions=*/false);
    if (doc.is_discarded() || !doc.is_object())
        return Error::make(Errc::ParseError, "{}: not a glTF JSON document", what);
    std::vector<NodeClipHint> hints;
    auto nodes = doc.find("nodes");
    if (nodes == doc.end() || !nodes->is_array()) return hints;
    for (size_t i = 0; i < nodes->size(); ++i) {
        const nlohmann::json& node = (*nodes)[i];
        if (!node.is_object()) continue;
        auto extras = node.find("extras");
        if (extras == node.end() || !extras->is_object()) continue;
        auto clip = extras->find("clip");
        if (clip == extras->end()) continue;
        if (!clip->is_string()) {
            warn(warnings,
                 fmt::format("{}: node {} has extras.clip that is not a string: ignored", what, i));
            continue;
        }
        NodeClipHint h;
        h.node = int(i);
        h.clip = clip->get<std::string>();
        auto phase = extras->find("phase");
        if (phase != extras->end()) {
            const double p = phase->is_number() ? phase->get<double>() : NAN;
            if (!std::isfinite(p)) {
                warn(warnings, fmt::format("{}: node {} has extras.phase that is not a finite "
                                           "number: 0 is used",
                                           what, i));
            } else {
                h.phase = float(p - std::floor(p));  // wraps into [0, 1)
                if (h.phase >= 1.0f) h.phase = 0.0f; // -1e-9 rounds up to 1 in float
            }
        }
        hints.push_back(std::move(h));
    }
    return hints;
}

Result<std::vector<NodeClipHint>> read_clip_hints(const std::filesystem::path& file,
                                                  std::vector<std::string>* warnings) {
    auto bytes = file::read_binary(file);
    if (!bytes) return bytes.error();
    const std::string what = file.string();
    const auto& b = *bytes;
    if (b.size() >= 4 && std::memcmp(b.data(), "glTF", 4) == 0) {
        auto json = glb_json(b, what);
        if (!json) return json.error();
        return parse_clip_hints(*json, what, warnings);
    }
    return parse_clip_hints(std::string_view(reinterpret_cast<const char*>(b.data()), b.size()),
                            what, warnings);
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
