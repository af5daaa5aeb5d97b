#include "penumbra/core/arena.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

using namespace penumbra;

TEST(FrameArena, AlignsAndZeroes) {
    FrameArena arena(1024);
    auto a = arena.alloc<uint8_t>(3);
    auto b = arena.alloc<double>(4);
    EXPECT_EQ(reinterpret_cast<uintptr_t>(b.data()) % alignof(double), 0u);
    for (double d : b)
        EXPECT_EQ(d, 0.0);
    a[0] = 1;
    EXPECT_GE(arena.bytes_used(), 3 + 32u);
}

TEST(FrameArena, ResetReusesAndMergesBlocks) {
    FrameArena arena(256);
    for (int i = 0; i < 10; ++i)
        (void)arena.alloc<uint64_t>(20); // overflows into new blocks
    size_t reserved = arena.bytes_reserved();
    EXPECT_GT(reserved, 256u);
    arena.reset();
    EXPECT_EQ(arena.bytes_used(), 0u);
    EXPECT_EQ(arena.bytes_reserved(), reserved); // merged into one block of the same size
    void* first = arena.allocate_bytes(8);
    for (int i = 0; i < 9; ++i)
        (void)arena.alloc<uint64_t>(20);
    EXPECT_EQ(arena.bytes_reserved(), reserved); // the steady frame fits: no growth
    arena.reset();
    EXPECT_EQ(arena.allocate_bytes(8), first);
}

TEST(FrameArena, WorksAsPmrResource) {
    FrameArena arena(64);
    std::pmr::vector<int> v(&arena);
    for (int i = 0; i < 1000; ++i)
        v.push_back(i);
    EXPECT_EQ(v[999], 999);
    EXPECT_GT(arena.high_water(), 1000 * sizeof(int));
}
