// CPU images and PNG files (through libpng): 8-bit RGBA/RGB/gray for
// screenshots and goldens, 16-bit gray for LI dumps (65535 = fully lit). Rows are top first.
#pragma once

#include "penumbra/core/error.hpp"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace penumbra {

template <class T>
struct ImageT {
    int width = 0, height = 0, channels = 0;
    std::vector<T> pixels; // row-major, top row first, interleaved channels

    ImageT() = default;
    ImageT(int w, int h, int c) : width(w), height(h), channels(c), pixels(size_t(w) * h * c) {}
    T& at(int x, int y, int c = 0) { return pixels[(size_t(y) * width + x) * channels + c]; }
    const T& at(int x, int y, int c = 0) const {
        return pixels[(size_t(y) * width + x) * channels + c];
    }
    bool empty() const { return pixels.empty(); }
};

using Image8 = ImageT<uint8_t>;
using Image16 = ImageT<uint16_t>;

Status write_png(const std::filesystem::path& path, const Image8& image);
// 16-bit grayscale (channels must be 1), stored as written (no gamma conversion).
Status write_png16(const std::filesystem::path& path, const Image16& image);
// Any PNG as 8-bit with the requested channel count (1, 3 or 4).
Result<Image8> read_png(const std::filesystem::path& path, int channels = 4);
// Any PNG as 16-bit gray values (8-bit files are scaled by 257).
Result<Image16> read_png16_gray(const std::filesystem::path& path);

// Flips rows in place (GL reads bottom row first).
template <class T>
void flip_rows(ImageT<T>& image) {
    size_t row = size_t(image.width) * image.channels;
    for (int y = 0; y < image.height / 2; ++y)
        std::swap_ranges(image.pixels.begin() + y * row, image.pixels.begin() + (y + 1) * row,
                         image.pixels.begin() + (image.height - 1 - y) * row);
}

} // namespace penumbra
