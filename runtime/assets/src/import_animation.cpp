// Import step 4: animations. Each sampler's element size follows the path of the channels that
// use it (3 for translation / scale, 4 for rotation as x,y,z,w, the target count for weights).
// Key times must be finite and strictly increasing: unsorted times are sorted (with their
// values) and repeated times keep the last key, with a warning, as a viewer would play them.
#include "accessor.hpp"
#include "import_context.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

namespace penumbra::assets::detail {
namespace {

std::optional<ChannelPath> parse_path(const std::string& p) {
    if (p == "translation") return ChannelPath::Translation;
    if (p == "rotation") return ChannelPath::Rotation;
    if (p == "scale") return ChannelPath::Scale;
    if (p == "weights") return ChannelPath::Weights;
    return std::nullopt;
}

const char* path_name(ChannelPath p) {
    switch (p) {
    case ChannelPath::Translation:
        return "translation";
    case ChannelPath::Rotation:
        return "rotation";
    case ChannelPath::Scale:
        return "scale";
    case ChannelPath::Weights:
        return "weights";
    }
    return "?";
}

// Sorts keys by time and keeps the last of equal times; `block` floats per key.
void sort_keys(AnimationSampler& s, size_t block) {
    const size_t keys = s.times.size();
    std::vector<size_t> order(keys);
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return s.times[a] < s.times[b]; });
    std::vector<float> times, values;
    for (size_t k = 0; k < keys; ++k) {
        size_t src = order[k];
        if (!times.empty() && times.back() == s.times[src]) {
            times.pop_back();
            values.resize(values.size() - block);
        }
        times.push_back(s.times[src]);
        values.insert(values.end(), s.values.begin() + std::ptrdiff_t(src * block),
                      s.values.begin() + std::ptrdiff_t((src + 1) * block));
    }
    s.times = std::move(times);
    s.values = std::move(values);
}

struct SamplerUse {
    std::optional<ChannelPath> path;
    int components = 0;
    int first_channel = -1;
};

} // namespace

Status import_animations(ImportContext& ctx, Model& model) {
    const auto& gm = ctx.gm;
    for (size_t ai = 0; ai < gm.animations.size(); ++ai) {
        const tinygltf::Animation& ga = gm.animations[ai];
        const std::string label = ctx.animation_label(int(ai));
        Animation anim;
        anim.name = ga.name;

        // Channels first: they decide what each sampler's output holds.
        std::vector<SamplerUse> uses(ga.samplers.size());
        for (size_t ci = 0; ci < ga.channels.size(); ++ci) {
            const tinygltf::AnimationChannel& gc = ga.channels[ci];
            const std::string where = fmt::format("{} channel {}", label, ci);
            if (gc.sampler < 0 || size_t(gc.sampler) >= ga.samplers.size())
                return ctx.error(Errc::InvalidData,
                                 "{} uses sampler {}, which does not exist (the animation has "
                                 "{})",
                                 where, gc.sampler, ga.samplers.size());
            if (gc.target_node < 0) {
                ctx.warn("{} has no target node (extension targets are not supported); ignored",
                         where);
                continue;
            }
            if (size_t(gc.target_node) >= model.nodes.size())
                return ctx.error(Errc::InvalidData,
                                 "{} targets node {}, which does not exist (the file has {} "
                                 "nodes)",
                                 where, gc.target_node, model.nodes.size());
            auto path = parse_path(gc.target_path);
            if (!path) {
                ctx.warn("{} has target path '{}', which is not supported; ignored", where,
                         gc.target_path);
                continue;
            }
            int components = *path == ChannelPath::Rotation ? 4 : 3;
            if (*path == ChannelPath::Weights) {
                const Node& node = model.nodes[size_t(gc.target_node)];
                size_t targets =
                    node.mesh >= 0 ? model.meshes[size_t(node.mesh)].default_weights.size() : 0;
                if (targets == 0)
                    return ctx.error(Errc::InvalidData,
                                     "{} animates the morph weights of {}, which has no morph "
                                     "targets",
                                     where, ctx.node_label(gc.target_node));
                components = int(targets);
            }
            SamplerUse& use = uses[size_t(gc.sampler)];
            if (use.path && (*use.path != *path || use.components != components))
                return ctx.error(Errc::InvalidData,
                                 "{} and channel {} share sampler {} but animate {} ({} values) "
                                 "and {} ({} values)",
                                 where, use.first_channel, gc.sampler, path_name(*path), components,
                                 path_name(*use.path), use.components);
            use.path = path;
            use.components = components;
            if (use.first_channel < 0) use.first_channel = int(ci);
            anim.channels.push_back({gc.sampler, gc.target_node, *path});
        }

        for (size_t si = 0; si < ga.samplers.size(); ++si) {
            const tinygltf::AnimationSampler& gs = ga.samplers[si];
            const std::string where = fmt::format("{} sampler {}", label, si);
            AnimationSampler s;
            if (gs.interpolation == "LINEAR" || gs.interpolation.empty()) {
                s.interpolation = Interpolation::Linear;
            } else if (gs.interpolation == "STEP") {
                s.interpolation = Interpolation::Step;
            } else if (gs.interpolation == "CUBICSPLINE") {
                s.interpolation = Interpolation::CubicSpline;
            } else {
                ctx.warn("{} has interpolation '{}'; LINEAR is used", where, gs.interpolation);
            }
            auto times =
                read_floats(ctx, gs.input, {where + " input", kScalar, kF32, kAnyCount, true});
            if (!times) return times.error();
            s.times = std::move(*times);
            if (s.times.empty()) return ctx.error(Errc::InvalidData, "{} has no keyframes", where);

            const SamplerUse& use = uses[si];
            AccessorRules out{where + " output", 0, kF32, kAnyCount, true};
            if (!use.path) {
                out.types = kScalar | kVec2 | kVec3 | kVec4; // unused: keep what the file has
                out.components = kF32 | kI8N | kU8N | kI16N | kU16N;
            } else if (*use.path == ChannelPath::Rotation) {
                out.types = kVec4;
                out.components = kF32 | kI8N | kU8N | kI16N | kU16N;
            } else if (*use.path == ChannelPath::Weights) {
                out.types = kScalar;
                out.components = kF32 | kI8N | kU8N | kI16N | kU16N;
            } else {
                out.types = kVec3;
            }
            auto values = read_floats(ctx, gs.output, out);
            if (!values) return values.error();
            s.values = std::move(*values);
            s.components = use.path ? use.components
                                    : tinygltf::GetNumComponentsInType(
                                          uint32_t(gm.accessors[size_t(gs.output)].type));
            // CUBICSPLINE keys hold (in-tangent, value, out-tangent), glTF appendix C.
            const size_t block =
                size_t(s.components) * (s.interpolation == Interpolation::CubicSpline ? 3 : 1);
            if (s.values.size() != s.times.size() * block)
                return ctx.error(Errc::InvalidData,
                                 "{} has {} keyframe times but {} output values; {} {} needs {} "
                                 "per key",
                                 where, s.times.size(), s.values.size(),
                                 use.path ? path_name(*use.path) : "unused",
                                 s.interpolation == Interpolation::CubicSpline ? "CUBICSPLINE"
                                                                               : "sampler",
                                 block);
            bool increasing = true;
            for (size_t k = 1; k < s.times.size(); ++k)
                if (!(s.times[k] > s.times[k - 1])) increasing = false;
            if (!increasing) {
                size_t before = s.times.size();
                sort_keys(s, block);
                ctx.warn("{} has key times that are not strictly increasing; sorted{}", where,
                         before == s.times.size()
                             ? std::string()
                             : fmt::format(", {} repeated times dropped (the last key kept)",
                                           before - s.times.size()));
            }
            anim.duration = std::max(anim.duration, s.times.back());
            anim.samplers.push_back(std::move(s));
        }
        model.animations.push_back(std::move(anim));
    }
    return {};
}

} // namespace penumbra::assets::detail
