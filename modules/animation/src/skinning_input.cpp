// Packing a primitive's influences for skin_fast, once at load time.
#include <penumbra/animation/skinning.hpp>
#include <penumbra/core/check.hpp>
#include <penumbra/core/limits.hpp>

#include <algorithm>

namespace penumbra::animation {

Result<SkinningInput> build_skinning_input(const assets::Primitive& p, size_t joint_count,
                                           std::string_view name) {
    const size_t n = p.vertex_count();
    const size_t sets = p.influence_sets();
    for (size_t s = 0; s < sets; ++s)
        if (p.joints[s].size() != n || p.weights[s].size() != n)
            return Error::make(Errc::InvalidData,
                               "{}: JOINTS_{}/WEIGHTS_{} have {}/{} entries for {} vertices", name,
                               s, s, p.joints[s].size(), p.weights[s].size(), n);
    if (joint_count > limits::kMaxJoints)
        return Error::make(Errc::Unsupported, "{}: skin has {} joints, more than the {} supported",
                           name, joint_count, limits::kMaxJoints);

    SkinningInput out;
    out.vertex_count = n;
    out.joint_count = joint_count;
    const size_t blocks = (n + 3) / 4;
    out.block_slots.resize(blocks);
    out.block_first.resize(blocks);
    out.joints.reserve(blocks * 4 * 4);
    out.weights.reserve(blocks * 4 * 4);

    struct Influence {
        uint32_t joint;
        float weight;
    };
    Influence lanes[4][limits::kMaxInfluences];
    size_t lane_count[4];
    for (size_t b = 0; b < blocks; ++b) {
        size_t slots = 0;
        for (size_t l = 0; l < 4; ++l) {
            lane_count[l] = 0;
            const size_t v = b * 4 + l;
            if (v >= n) continue; // padding lane of the last block: no influences at all
            for (size_t s = 0; s < sets; ++s) {
                for (int k = 0; k < 4; ++k) {
                    const float w = p.weights[s][v][k];
                    if (w == 0.0f) continue; // dropped: it would only add 0 * matrix
                    const uint32_t j = p.joints[s][v][k];
                    if (j >= joint_count)
                        return Error::make(Errc::InvalidData,
                                           "{}: vertex {} influence {} names joint {} but the "
                                           "skin has {} joints",
                                           name, v, s * 4 + size_t(k), j, joint_count);
                    lanes[l][lane_count[l]++] = {j, w};
                }
            }
            if (lane_count[l] == 0) {
                // No influence: the identity entry that skin_fast appends to the palette.
                if (joint_count >= limits::kMaxJoints)
                    return Error::make(Errc::Unsupported,
                                       "{}: vertex {} has no influence and the skin's {} joints "
                                       "leave no joint index for the identity",
                                       name, v, joint_count);
                lanes[l][lane_count[l]++] = {uint32_t(joint_count), 1.0f};
            }
            slots = std::max(slots, lane_count[l]);
        }
        out.block_slots[b] = uint8_t(slots);
        out.block_first[b] = uint32_t(out.weights.size() / 4);
        for (size_t s = 0; s < slots; ++s) {
            for (size_t l = 0; l < 4; ++l) {
                // Padding repeats one of the lane's own joints with weight 0: it adds exactly
                // zero, so sums match skin_reference's bit for bit.
                const bool real = s < lane_count[l];
                const uint32_t j = lane_count[l] ? lanes[l][real ? s : 0].joint : 0;
                out.joints.push_back(uint8_t(j));
                out.weights.push_back(real ? lanes[l][s].weight : 0.0f);
            }
        }
    }
    return out;
}

} // namespace penumbra::animation
