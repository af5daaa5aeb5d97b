// Error statistics between LI images.
#include "penumbra/shadow/image_metrics.hpp"

#include "penumbra/core/check.hpp"

#include <algorithm>
#include <cmath>

namespace penumbra::shadow {

ErrorStats error_stats(std::vector<double> e) {
    ErrorStats s;
    s.pixels = e.size();
    if (e.empty()) return s;
    std::sort(e.begin(), e.end());
    double sum = 0.0;
    size_t over1 = 0, over5 = 0;
    for (double x : e) {
        sum += x;
        over1 += x > 1.0 / 255.0;
        over5 += x > 0.05;
    }
    double n = double(e.size());
    s.mae = sum / n;
    // Nearest rank: the smallest value with at least 95 % of the values at or below it.
    size_t rank = size_t(std::ceil(0.95 * n));
    s.p95 = e[std::clamp<size_t>(rank, 1, e.size()) - 1];
    s.max = e.back();
    s.over_1_255 = double(over1) / n;
    s.over_5pct = double(over5) / n;
    return s;
}

ImageErrors compare_images(std::span<const float> test, std::span<const float> ref,
                           std::span<const uint8_t> mask, double eps) {
    PENUMBRA_CHECK(test.size() == ref.size() && mask.size() == ref.size(), "image sizes differ");
    std::vector<double> all, pen;
    for (size_t i = 0; i < ref.size(); ++i) {
        if (!mask[i]) continue;
        double e = std::abs(double(test[i]) - double(ref[i]));
        all.push_back(e);
        if (ref[i] > eps && ref[i] < 1.0 - eps) pen.push_back(e);
    }
    return {error_stats(std::move(pen)), error_stats(std::move(all))};
}

std::vector<float> abs_difference(std::span<const float> test, std::span<const float> ref,
                                  std::span<const uint8_t> mask) {
    PENUMBRA_CHECK(test.size() == ref.size() && mask.size() == ref.size(), "image sizes differ");
    std::vector<float> d(ref.size(), 0.0f);
    for (size_t i = 0; i < ref.size(); ++i)
        if (mask[i]) d[i] = std::abs(test[i] - ref[i]);
    return d;
}

} // namespace penumbra::shadow
