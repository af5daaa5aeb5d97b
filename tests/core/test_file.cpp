#include "penumbra/core/file.hpp"

#include "testing/paths.hpp"

#include <gtest/gtest.h>

using namespace penumbra;

TEST(File, MissingFileIsADataErrorNamingThePath) {
    auto r = file::read_text("/nonexistent/dir/shader.frag");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, Errc::FileNotFound);
    EXPECT_NE(r.error().message.find("/nonexistent/dir/shader.frag"), std::string::npos);
}

TEST(File, DirectoryIsUnreadable) {
    auto r = file::read_binary(test::scratch_dir());
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, Errc::FileUnreadable);
}

TEST(File, AtomicWriteRoundTrips) {
    auto dir = test::scratch_dir();
    ASSERT_TRUE(file::write_atomic(dir / "a.txt", "hello"));
    auto r = file::read_text(dir / "a.txt");
    ASSERT_TRUE(r);
    EXPECT_EQ(*r, "hello");
    EXPECT_FALSE(std::filesystem::exists(dir / "a.txt.tmp"));
}
