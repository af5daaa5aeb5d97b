#include "penumbra/core/log.hpp"

#include <gtest/gtest.h>

using namespace penumbra;

TEST(Log, CaptureSeesRecordsAtOrAboveLevel) {
    auto saved = log::level();
    log::set_level(log::Level::Info);
    log::Capture cap;
    log::debug("test", "hidden {}", 1);
    log::info("test", "shown {}", 2);
    log::warn("gpu", "warned {}", 3);
    auto recs = cap.records();
    ASSERT_EQ(recs.size(), 2u);
    EXPECT_EQ(recs[0].message, "shown 2");
    EXPECT_EQ(recs[1].channel, "gpu");
    EXPECT_TRUE(cap.contains("warned", log::Level::Warn));
    EXPECT_FALSE(cap.contains("shown", log::Level::Warn));
    EXPECT_EQ(cap.count(log::Level::Warn), 1u);
    log::set_level(saved);
}

TEST(Log, CaptureStopsAtDestruction) {
    auto saved = log::level();
    log::set_level(log::Level::Info);
    std::vector<log::Record> seen;
    {
        log::Capture cap;
        log::info("t", "a");
        seen = cap.records();
    }
    log::Capture later;
    log::info("t", "b");
    EXPECT_EQ(seen.size(), 1u);
    EXPECT_EQ(later.records().size(), 1u);
    log::set_level(saved);
}
