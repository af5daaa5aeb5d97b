#include "penumbra/core/jobs.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <numeric>
#include <stdexcept>
#include <vector>

using namespace penumbra;

class JobsTest : public ::testing::TestWithParam<int> {};

TEST_P(JobsTest, ParallelForVisitsEveryIndexOnce) {
    JobSystem jobs(GetParam());
    std::vector<std::atomic<int>> hits(10007);
    jobs.parallel_for(hits.size(), 16, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i)
            hits[i].fetch_add(1);
    });
    for (auto& h : hits)
        ASSERT_EQ(h.load(), 1);
}

TEST_P(JobsTest, NestedParallelForDoesNotDeadlock) {
    JobSystem jobs(GetParam());
    std::atomic<int> total{0};
    jobs.parallel_for(8, 1, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i)
            jobs.parallel_for(100, 10, [&](size_t b2, size_t e2) { total += int(e2 - b2); });
    });
    EXPECT_EQ(total.load(), 800);
}

TEST_P(JobsTest, ExceptionReachesCaller) {
    JobSystem jobs(GetParam());
    EXPECT_THROW(jobs.parallel_for(100, 1,
                                   [](size_t, size_t e) {
                                       if (e > 50) throw std::runtime_error("boom");
                                   }),
                 std::runtime_error);
    // The pool still works afterwards.
    std::atomic<int> n{0};
    jobs.run_all({[&] { ++n; }, [&] { ++n; }, [&] { ++n; }});
    EXPECT_EQ(n.load(), 3);
}

INSTANTIATE_TEST_SUITE_P(Workers, JobsTest, ::testing::Values(0, 1, 3));
