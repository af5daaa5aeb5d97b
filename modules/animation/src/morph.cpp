// Morph targets (glTF 2.0 section 3.7.2.2), applied before skinning.
#include <penumbra/animation/morph.hpp>
#include <penumbra/core/check.hpp>

#include <algorithm>

namespace penumbra::animation {

void apply_morph(const assets::Primitive& p, std::span<const float> weights,
                 std::span<glm::vec3> out_positions, std::span<glm::vec3> out_normals) {
    const size_t n = p.vertex_count();
    PENUMBRA_CHECK(out_positions.size() == n, "morph output positions span has the wrong size");
    const bool normals = !out_normals.empty() && !p.normals.empty();
    PENUMBRA_CHECK(!normals || out_normals.size() == n,
                   "morph output normals span has the wrong size");
    std::copy(p.positions.begin(), p.positions.end(), out_positions.begin());
    if (normals) std::copy(p.normals.begin(), p.normals.end(), out_normals.begin());

    const size_t targets = std::min(weights.size(), p.morph_targets.size());
    for (size_t t = 0; t < targets; ++t) {
        const float w = weights[t];
        if (w == 0.0f) continue; // most targets are off most of the time
        const assets::MorphTarget& target = p.morph_targets[t];
        if (!target.position_deltas.empty()) {
            PENUMBRA_CHECK(target.position_deltas.size() == n, "morph target size mismatch");
            for (size_t v = 0; v < n; ++v)
                out_positions[v] += w * target.position_deltas[v];
        }
        if (normals && !target.normal_deltas.empty()) {
            PENUMBRA_CHECK(target.normal_deltas.size() == n, "morph target size mismatch");
            for (size_t v = 0; v < n; ++v)
                out_normals[v] += w * target.normal_deltas[v];
        }
    }
}

} // namespace penumbra::animation
