// Internal: image decoding to RGBA8 (stb_image from libstb) and the image-loader callback handed
// to tinygltf, which checks an image's buffer view against its buffer (tinygltf 2.7 does not)
// before touching its bytes. Also PNG encoding for save_gltf.
#pragma once

#include "penumbra/core/error.hpp"

#include <tiny_gltf.h>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace penumbra::assets::detail {

struct ImageLoaderState {
    tinygltf::Model* model = nullptr; // the document tinygltf is filling in
    bool decode = true;               // false: read the header only (size), keep no pixels
    std::string file;
    std::vector<std::string> warnings;
    std::vector<int> seen;      // image indices the callback was called for
    std::vector<int> failed;    // ... and those it could not decode (already warned)
    std::optional<Error> error; // a fatal problem (image buffer view out of bounds)
};

// tinygltf::LoadImageDataFunction; user_data is an ImageLoaderState.
bool load_image_callback(tinygltf::Image* image, int index, std::string* err, std::string* warn,
                         int req_width, int req_height, const unsigned char* bytes, int size,
                         void* user_data);

struct DecodedImage {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba8;
};

// Decodes PNG / JPEG / BMP / GIF (whatever stb_image reads) to RGBA8; `why` gets the reason on
// failure. Images above kMaxImagePixels are refused rather than allocated.
std::optional<DecodedImage> decode_rgba8(std::span<const uint8_t> bytes, std::string& why);
inline constexpr uint64_t kMaxImagePixels = uint64_t(16384) * 16384;

std::vector<uint8_t> encode_png(int width, int height, std::span<const uint8_t> rgba8);

} // namespace penumbra::assets::detail
