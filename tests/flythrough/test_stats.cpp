// Order statistics of frame times.
#include "stats.hpp"

#include <gtest/gtest.h>

using namespace penumbra::flythrough;

TEST(FlythroughStats, PercentilesInterpolateBetweenRanks) {
    std::vector<double> v = {5, 1, 4, 2, 3}; // sorted 1..5
    EXPECT_DOUBLE_EQ(percentile(v, 0.5), 3.0);
    EXPECT_DOUBLE_EQ(percentile(v, 0.0), 1.0);
    EXPECT_DOUBLE_EQ(percentile(v, 1.0), 5.0);
    EXPECT_DOUBLE_EQ(percentile(v, 0.25), 2.0);
    EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4}, 0.5), 2.5); // even count: mean of the middle two
    EXPECT_DOUBLE_EQ(percentile({}, 0.5), 0.0);
}

TEST(FlythroughStats, SummaryOfHundredValues) {
    std::vector<double> v;
    for (int i = 100; i >= 1; --i)
        v.push_back(i);
    Summary s = summarize(v);
    EXPECT_EQ(s.count, 100u);
    EXPECT_DOUBLE_EQ(s.mean, 50.5);
    EXPECT_DOUBLE_EQ(s.median, 50.5);
    EXPECT_NEAR(s.p95, 95.05, 1e-9);
    EXPECT_NEAR(s.p99, 99.01, 1e-9);
    EXPECT_DOUBLE_EQ(s.min, 1.0);
    EXPECT_DOUBLE_EQ(s.max, 100.0);
    EXPECT_EQ(summarize({}).count, 0u);
}
