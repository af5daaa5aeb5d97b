// platform::retain_freed_memory: glibc takes both thresholds and refuses values it cannot hold.
#include "penumbra/platform/heap.hpp"

#include <gtest/gtest.h>

#include <climits>

using namespace penumbra;

#if defined(__SANITIZE_ADDRESS__)
#define PENUMBRA_OWN_ALLOCATOR 1 // AddressSanitizer's allocator ignores mallopt
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PENUMBRA_OWN_ALLOCATOR 1
#endif
#endif

TEST(PlatformHeap, GlibcTakesTheThresholdsAndRefusesTooLargeOnes) {
#if defined(PENUMBRA_OWN_ALLOCATOR)
    GTEST_SKIP() << "a sanitizer's allocator: mallopt does not apply";
#elif defined(__GLIBC__)
    EXPECT_TRUE(platform::retain_freed_memory());
    EXPECT_FALSE(platform::retain_freed_memory({.mmap_threshold = size_t(INT_MAX) + 1}));
    EXPECT_FALSE(platform::retain_freed_memory({.trim_threshold = size_t(INT_MAX) + 1}));
    EXPECT_TRUE(platform::retain_freed_memory()); // the programs' policy again
#else
    GTEST_SKIP() << "not glibc: the heap's policy is the C library's";
#endif
}
