#include "penumbra/core/handle.hpp"

#include <gtest/gtest.h>

#include <unordered_set>

using namespace penumbra;

struct TextureTag;
using TextureHandle = Handle<TextureTag>;

TEST(Handle, DefaultIsInvalid) {
    TextureHandle h;
    EXPECT_FALSE(h.valid());
    EXPECT_EQ(h, TextureHandle::invalid());
    TextureHandle a{3, 1}, b{3, 2};
    EXPECT_TRUE(a.valid());
    EXPECT_NE(a, b); // same slot, different generation: not the same resource
    std::unordered_set<TextureHandle> set{a, b};
    EXPECT_EQ(set.size(), 2u);
}
