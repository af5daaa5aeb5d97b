// Error metrics between a method's LI image and the reference's, as pure functions: what the
// comparison command's tables report. Values are visibilities in [0, 1].
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace penumbra::shadow {

struct ErrorStats {
    size_t pixels = 0;       // pixels measured
    double mae = 0.0;        // mean absolute error
    double p95 = 0.0;        // 95th percentile of the absolute error (nearest rank)
    double max = 0.0;        // largest absolute error
    double over_1_255 = 0.0; // share of pixels off by more than 1/255
    double over_5pct = 0.0;  // share off by more than 0.05
};

struct ImageErrors {
    ErrorStats penumbra;  // where the reference is strictly between 0 and 1
    ErrorStats receivers; // every receiver pixel (mask != 0)
};

// Statistics of |a - b| over the given errors (any order; sorted internally).
ErrorStats error_stats(std::vector<double> abs_errors);

// `test` and `reference` are the same size; `mask` marks receiver pixels (non-zero). Reference
// values within `eps` of 0 or 1 count as umbra or lit, not penumbra.
ImageErrors compare_images(std::span<const float> test, std::span<const float> reference,
                           std::span<const uint8_t> mask, double eps = 0.0);

// Per-pixel |test - reference| (0 outside the mask), for heat maps.
std::vector<float> abs_difference(std::span<const float> test, std::span<const float> reference,
                                  std::span<const uint8_t> mask);

} // namespace penumbra::shadow
