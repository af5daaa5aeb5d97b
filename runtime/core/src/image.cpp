// PNG through libpng's simplified png_image API. 16-bit files are written with the raw
// (big-endian) low-level API (why: runtime/core/README.md).
#include "penumbra/core/image.hpp"

#include <png.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>

namespace penumbra {
namespace {

int png_format(int channels) {
    switch (channels) {
    case 1:
        return PNG_FORMAT_GRAY;
    case 3:
        return PNG_FORMAT_RGB;
    case 4:
        return PNG_FORMAT_RGBA;
    default:
        return -1;
    }
}

struct FileCloser {
    void operator()(FILE* f) const { std::fclose(f); }
};

} // namespace

Status write_png(const std::filesystem::path& path, const Image8& img) {
    int fmt = png_format(img.channels);
    if (fmt < 0 || img.width <= 0 || img.height <= 0 ||
        img.pixels.size() != size_t(img.width) * img.height * img.channels)
        return Error::make(Errc::InvalidArgument, "{}: invalid image ({}x{}x{})", path.string(),
                           img.width, img.height, img.channels);
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    png.width = png_uint_32(img.width);
    png.height = png_uint_32(img.height);
    png.format = png_uint_32(fmt);
    if (!png_image_write_to_file(&png, path.c_str(), 0, img.pixels.data(), 0, nullptr))
        return Error::make(Errc::IoError, "{}: cannot write PNG ({})", path.string(), png.message);
    return {};
}

Status write_png16(const std::filesystem::path& path, const Image16& img) {
    if (img.channels != 1 || img.width <= 0 || img.height <= 0 ||
        img.pixels.size() != size_t(img.width) * img.height)
        return Error::make(Errc::InvalidArgument, "{}: 16-bit PNG must be 1 channel",
                           path.string());
    std::unique_ptr<FILE, FileCloser> f(std::fopen(path.c_str(), "wb"));
    if (!f) return Error::make(Errc::IoError, "{}: cannot open for writing", path.string());
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info) {
        png_destroy_write_struct(&png, &info);
        return Error::make(Errc::IoError, "{}: libpng init failed", path.string());
    }
    std::vector<uint8_t> row(size_t(img.width) * 2);
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return Error::make(Errc::IoError, "{}: PNG write failed", path.string());
    }
    png_init_io(png, f.get());
    png_set_IHDR(png, info, png_uint_32(img.width), png_uint_32(img.height), 16,
                 PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            uint16_t v = img.pixels[size_t(y) * img.width + x];
            row[size_t(x) * 2] = uint8_t(v >> 8); // PNG is big-endian
            row[size_t(x) * 2 + 1] = uint8_t(v & 0xFF);
        }
        png_write_row(png, row.data());
    }
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return {};
}

Result<Image8> read_png(const std::filesystem::path& path, int channels) {
    int fmt = png_format(channels);
    if (fmt < 0) return Error::make(Errc::InvalidArgument, "read_png: bad channel count");
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&png, path.c_str()))
        return Error::make(std::filesystem::exists(path) ? Errc::ParseError : Errc::FileNotFound,
                           "{}: cannot read PNG ({})", path.string(), png.message);
    png.format = png_uint_32(fmt);
    Image8 img(int(png.width), int(png.height), channels);
    if (!png_image_finish_read(&png, nullptr, img.pixels.data(), 0, nullptr)) {
        png_image_free(&png);
        return Error::make(Errc::ParseError, "{}: PNG decode failed ({})", path.string(),
                           png.message);
    }
    return img;
}

Result<Image16> read_png16_gray(const std::filesystem::path& path) {
    std::unique_ptr<FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
    if (!f) return Error::make(Errc::FileNotFound, "{}: cannot open", path.string());
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info) {
        png_destroy_read_struct(&png, &info, nullptr);
        return Error::make(Errc::IoError, "{}: libpng init failed", path.string());
    }
    Image16 img;
    std::vector<uint8_t> row;
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        return Error::make(Errc::ParseError, "{}: PNG decode failed", path.string());
    }
    png_init_io(png, f.get());
    png_read_info(png, info);
    png_set_expand(png);
    png_set_strip_alpha(png);
    png_set_rgb_to_gray_fixed(png, 1, -1, -1);
    png_read_update_info(png, info);
    int w = int(png_get_image_width(png, info)), h = int(png_get_image_height(png, info));
    int depth = png_get_bit_depth(png, info);
    img = Image16(w, h, 1);
    row.resize(png_get_rowbytes(png, info));
    for (int y = 0; y < h; ++y) {
        png_read_row(png, row.data(), nullptr);
        for (int x = 0; x < w; ++x)
            img.pixels[size_t(y) * w + x] =
                depth == 16 ? uint16_t((row[size_t(x) * 2] << 8) | row[size_t(x) * 2 + 1])
                            : uint16_t(row[size_t(x)] * 257);
    }
    png_destroy_read_struct(&png, &info, nullptr);
    return img;
}

} // namespace penumbra
