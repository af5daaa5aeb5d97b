#include "penumbra/core/file.hpp"
#include "penumbra/core/image.hpp"

#include "testing/paths.hpp"

#include <gtest/gtest.h>

using namespace penumbra;

TEST(Image, Png8RoundTrip) {
    Image8 img(5, 3, 4);
    for (size_t i = 0; i < img.pixels.size(); ++i)
        img.pixels[i] = uint8_t(i * 7);
    auto path = test::scratch_dir() / "a.png";
    ASSERT_TRUE(write_png(path, img));
    auto back = read_png(path, 4);
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(back->width, 5);
    EXPECT_EQ(back->pixels, img.pixels);
}

TEST(Image, Png16GrayRoundTripKeepsFullRange) {
    Image16 img(4, 2, 1);
    uint16_t vals[] = {0, 1, 255, 256, 32768, 65534, 65535, 12345};
    std::copy(std::begin(vals), std::end(vals), img.pixels.begin());
    auto path = test::scratch_dir() / "li.png";
    ASSERT_TRUE(write_png16(path, img));
    auto back = read_png16_gray(path);
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(back->pixels, img.pixels);
}

TEST(Image, MissingAndCorruptFilesAreDataErrors) {
    auto missing = read_png("/nonexistent.png");
    ASSERT_FALSE(missing);
    EXPECT_EQ(missing.error().code, Errc::FileNotFound);
    auto path = test::scratch_dir() / "bad.png";
    ASSERT_TRUE(file::write_text(path, "not a png at all"));
    auto bad = read_png(path);
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().message.find("bad.png"), std::string::npos);
}

TEST(Image, FlipRows) {
    Image8 img(1, 3, 1);
    img.pixels = {1, 2, 3};
    flip_rows(img);
    EXPECT_EQ(img.pixels, (std::vector<uint8_t>{3, 2, 1}));
}
