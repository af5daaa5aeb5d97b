// Joint matrices (glTF 2.0 section 3.7.3).
#include <penumbra/animation/palette.hpp>
#include <penumbra/core/check.hpp>

namespace penumbra::animation {

void joint_matrices(const assets::Skin& skin, std::span<const glm::mat4> world,
                    std::span<glm::mat4> out) {
    PENUMBRA_CHECK(out.size() >= skin.joints.size(), "joint palette span too small");
    PENUMBRA_CHECK(skin.inverse_bind.empty() || skin.inverse_bind.size() == skin.joints.size(),
                   "skin has a different number of inverse bind matrices and joints");
    for (size_t i = 0; i < skin.joints.size(); ++i) {
        const int node = skin.joints[i];
        PENUMBRA_CHECK(node >= 0 && size_t(node) < world.size(), "skin joint node out of range");
        out[i] = skin.inverse_bind.empty() ? world[size_t(node)]
                                           : world[size_t(node)] * skin.inverse_bind[i];
    }
}

} // namespace penumbra::animation
