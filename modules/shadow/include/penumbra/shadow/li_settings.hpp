// How the LI passes and the CPU point query evaluate a frame's wedges: which LI layers are
// written [§7], the falloff [§4.2] and the paper's integer rounding [§4]. Every shadow method
// writes the layers `mode` asks for, so all methods fill the same layers.
#pragma once

namespace penumbra::shadow {

// Light samples of exact:N. N is a multiple of 32 (one 32-bit mask word per 32 samples).
inline constexpr int kExactMinSamples = 32;
inline constexpr int kExactMaxSamples = 256;
// 128: 64 leave default.gltf and the crowd above 1.5 % penumbra MAE; on llvmpipe 128 cost
// 0-7 % more (README "Beyond the paper").
inline constexpr int kExactDefaultSamples = 128;

enum class LiMode {
    Mix,      // the paper's single buffer, each light × 255/n [§7]
    PerLight, // one LI layer per light
    Both,     // both (LI dumps, comparisons)
};

struct LiSettings {
    LiMode mode = LiMode::PerLight;
    bool falloff = false; // s' = 3s^2 - 2s^3 [§4.2]
    bool round = true;    // add round(k * (s_i - s_f)) as the paper's integer buffer does
    // The exact method (exact.hpp): light samples (a multiple of 32, 32..256) and the closed form
    // where one edge alone crosses the light.
    int exact_samples = kExactDefaultSamples;
    bool exact_closed_form = true;
};

} // namespace penumbra::shadow
