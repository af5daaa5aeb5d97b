// Image decoding through stb (see image_decode.hpp). libstb.so already holds the stb
// implementations, so no STB_*_IMPLEMENTATION here.
#include "image_decode.hpp"

#include <fmt/format.h>
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <climits>
#include <cstring>

namespace penumbra::assets::detail {

std::optional<DecodedImage> decode_rgba8(std::span<const uint8_t> bytes, std::string& why) {
    if (bytes.empty() || bytes.size() > size_t(INT_MAX)) {
        why = bytes.empty() ? "no image data" : "image data larger than 2 GiB";
        return std::nullopt;
    }
    int w = 0, h = 0, comp = 0;
    if (!stbi_info_from_memory(bytes.data(), int(bytes.size()), &w, &h, &comp)) {
        why = stbi_failure_reason() ? stbi_failure_reason() : "unknown format";
        return std::nullopt;
    }
    if (w <= 0 || h <= 0 || uint64_t(w) * uint64_t(h) > kMaxImagePixels) {
        why = fmt::format("{}x{} pixels is outside the supported size", w, h);
        return std::nullopt;
    }
    // 16-bit PNGs are converted to 8 bits per channel by stbi_load (stbi__convert_16_to_8).
    stbi_uc* pixels = stbi_load_from_memory(bytes.data(), int(bytes.size()), &w, &h, &comp, 4);
    if (!pixels) {
        why = stbi_failure_reason() ? stbi_failure_reason() : "decode failed";
        return std::nullopt;
    }
    DecodedImage out;
    out.width = w;
    out.height = h;
    out.rgba8.assign(pixels, pixels + size_t(w) * size_t(h) * 4);
    stbi_image_free(pixels);
    return out;
}

bool load_image_callback(tinygltf::Image* image, int index, std::string* err, std::string*, int,
                         int, const unsigned char* bytes, int size, void* user_data) {
    auto& st = *static_cast<ImageLoaderState*>(user_data);
    st.seen.push_back(index);
    std::string label = image->name.empty() ? fmt::format("image {}", index)
                                            : fmt::format("image {} '{}'", index, image->name);
    // tinygltf passes &buffer.data[view.byteOffset] with view.byteLength unchecked: verify the
    // range before reading a byte of it.
    if (image->bufferView >= 0) {
        const auto& views = st.model->bufferViews;
        const auto& buffers = st.model->buffers;
        const tinygltf::BufferView& v = views.at(size_t(image->bufferView)); // index checked
        const auto& data = buffers.at(size_t(v.buffer)).data;                // by tinygltf
        if (v.byteOffset > data.size() || v.byteLength > data.size() - v.byteOffset) {
            st.error = Error::make(Errc::OutOfBounds,
                                   "{}: {} uses buffer view {}, which spans bytes [{}, {}) of a "
                                   "{}-byte buffer",
                                   st.file, label, image->bufferView, v.byteOffset,
                                   uint64_t(v.byteOffset) + v.byteLength, data.size());
            if (err) *err += st.error->message + "\n";
            return false;
        }
    }
    std::span<const uint8_t> span(bytes, size > 0 ? size_t(size) : 0);
    if (!st.decode) {
        int w = 0, h = 0, comp = 0;
        if (!span.empty() && stbi_info_from_memory(span.data(), int(span.size()), &w, &h, &comp)) {
            image->width = w;
            image->height = h;
        } else {
            image->width = image->height = 0;
        }
        image->image.clear();
        return true;
    }
    std::string why;
    auto decoded = decode_rgba8(span, why);
    if (!decoded) {
        st.failed.push_back(index);
        st.warnings.push_back(fmt::format("{}: {} cannot be decoded ({}); a 1x1 white image "
                                          "stands in",
                                          st.file, label, why));
        image->width = image->height = 0;
        image->image.clear();
        return true; // a viewer draws the material without the texture; so do we
    }
    image->width = decoded->width;
    image->height = decoded->height;
    image->component = 4;
    image->bits = 8;
    image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image->image = std::move(decoded->rgba8);
    return true;
}

std::vector<uint8_t> encode_png(int width, int height, std::span<const uint8_t> rgba8) {
    std::vector<uint8_t> out;
    auto sink = [](void* ctx, void* data, int size) {
        auto* v = static_cast<std::vector<uint8_t>*>(ctx);
        auto* p = static_cast<const uint8_t*>(data);
        v->insert(v->end(), p, p + size);
    };
    stbi_write_png_to_func(sink, &out, width, height, 4, rgba8.data(), width * 4);
    return out;
}

} // namespace penumbra::assets::detail
