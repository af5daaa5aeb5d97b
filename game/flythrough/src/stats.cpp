#include "stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace penumbra::flythrough {

namespace {
double percentile_sorted(const std::vector<double>& v, double q) {
    if (v.empty()) return 0.0;
    q = std::clamp(q, 0.0, 1.0);
    double pos = q * double(v.size() - 1);
    size_t i = size_t(std::floor(pos));
    size_t j = std::min(i + 1, v.size() - 1);
    return v[i] + (v[j] - v[i]) * (pos - double(i));
}
} // namespace

double percentile(std::vector<double> values, double q) {
    std::sort(values.begin(), values.end());
    return percentile_sorted(values, q);
}

Summary summarize(std::span<const double> values) {
    Summary s;
    s.count = values.size();
    if (values.empty()) return s;
    std::vector<double> v(values.begin(), values.end());
    std::sort(v.begin(), v.end());
    s.mean = std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
    s.median = percentile_sorted(v, 0.5);
    s.p95 = percentile_sorted(v, 0.95);
    s.p99 = percentile_sorted(v, 0.99);
    s.min = v.front();
    s.max = v.back();
    return s;
}

} // namespace penumbra::flythrough
