// Order statistics of per-frame samples (pure functions, tested in tests/flythrough).
#pragma once

#include <span>
#include <vector>

namespace penumbra::flythrough {

struct Summary {
    double mean = 0.0, median = 0.0, p95 = 0.0, p99 = 0.0, min = 0.0, max = 0.0;
    size_t count = 0;
};

// Percentile q in [0,1] by linear interpolation between closest ranks (q = 0.5: the median,
// the mean of the two middle values for an even count). 0 for no samples.
double percentile(std::vector<double> values, double q);
Summary summarize(std::span<const double> values);

} // namespace penumbra::flythrough
