// Binary glTF container checks (see glb.hpp).
#include "glb.hpp"

#include <fmt/format.h>

#include <cstring>

namespace penumbra::assets::detail {
namespace {

constexpr uint32_t kMagic = 0x46546C67;     // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A; // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;  // "BIN\0"

uint32_t u32_at(std::span<const uint8_t> b, size_t offset) {
    uint32_t v;
    std::memcpy(&v, b.data() + offset, 4); // glb is little-endian, like every target we build for
    return v;
}

} // namespace

bool looks_like_glb(std::span<const uint8_t> bytes) {
    return bytes.size() >= 4 && u32_at(bytes, 0) == kMagic;
}

Result<GlbLayout> check_glb(std::span<const uint8_t> bytes, const std::string& file,
                            std::vector<std::string>& warnings) {
    auto fail = [&](std::string why) {
        return Error{Errc::ParseError, fmt::format("{}: invalid .glb: {}", file, why)};
    };
    if (bytes.size() < 12)
        return fail(
            fmt::format("truncated: {} bytes, shorter than the 12-byte header", bytes.size()));
    if (u32_at(bytes, 0) != kMagic) return fail("bad magic (not a binary glTF file)");
    uint32_t version = u32_at(bytes, 4);
    if (version != 2)
        return fail(fmt::format("container version {} (only 2 is supported)", version));
    GlbLayout layout;
    layout.length = u32_at(bytes, 8);
    if (layout.length > bytes.size())
        return fail(fmt::format("truncated: the header says {} bytes but the file has {}",
                                layout.length, bytes.size()));
    if (layout.length < bytes.size())
        warnings.push_back(fmt::format("{}: {} bytes after the end the .glb header declares "
                                       "were ignored",
                                       file, bytes.size() - layout.length));

    // Walk the chunks: each has an 8-byte header (length, type) and must end inside `length`.
    size_t at = 12;
    int index = 0;
    while (at < layout.length) {
        if (layout.length - at < 8)
            return fail(fmt::format("truncated: chunk {} header at byte {} is cut off", index, at));
        uint32_t clen = u32_at(bytes, at), ctype = u32_at(bytes, at + 4);
        size_t data = at + 8;
        if (clen > layout.length - data)
            return fail(fmt::format("truncated: chunk {} at byte {} declares {} bytes but only "
                                    "{} remain",
                                    index, at, clen, layout.length - data));
        if (index == 0) {
            if (ctype != kChunkJson) return fail("the first chunk is not JSON");
            if (clen == 0) return fail("the JSON chunk is empty");
            layout.json_offset = data;
            layout.json_size = clen;
        } else if (index == 1 && ctype == kChunkBin) {
            // tinygltf requires the BIN chunk right after the JSON chunk, 4-byte padded.
            if (clen % 4 != 0)
                return fail(fmt::format("the BIN chunk length {} is not a multiple of 4", clen));
            layout.bin_offset = data;
            layout.bin_size = clen;
        } else if (ctype == kChunkBin) {
            return fail("the BIN chunk must directly follow the JSON chunk");
        }
        // Other chunk types are skipped, as the spec asks (glTF 2.0 section 4.4.3.1).
        at = data + clen;
        at += (4 - at % 4) % 4;
        ++index;
    }
    if (index == 0) return fail("no JSON chunk");
    return layout;
}

} // namespace penumbra::assets::detail
