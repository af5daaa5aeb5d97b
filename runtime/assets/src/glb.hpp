// Internal: validation of the binary glTF container (glTF 2.0 section 4.4) before tinygltf sees
// it. tinygltf 2.7's own check leaves the 8-byte BIN chunk header out of its length test, so a
// truncated .glb could make it read past the end; here every chunk must lie inside the file.
#pragma once

#include "penumbra/core/error.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace penumbra::assets::detail {

struct GlbLayout {
    size_t length = 0; // the header's total length (bytes past it are ignored, with a warning)
    size_t json_offset = 0, json_size = 0;
    size_t bin_offset = 0, bin_size = 0; // bin_size 0: no BIN chunk
};

bool looks_like_glb(std::span<const uint8_t> bytes);

// ParseError naming `file` when the container is truncated or malformed.
Result<GlbLayout> check_glb(std::span<const uint8_t> bytes, const std::string& file,
                            std::vector<std::string>& warnings);

} // namespace penumbra::assets::detail
