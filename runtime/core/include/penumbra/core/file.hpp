// Whole-file reads and writes that report data errors (missing, unreadable) as Result values
// naming the path, plus atomic writes (temp file + rename) so readers never see half a file.
#pragma once

#include "penumbra/core/error.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace penumbra::file {

Result<std::string> read_text(const std::filesystem::path& path);
Result<std::vector<uint8_t>> read_binary(const std::filesystem::path& path);
Status write_text(const std::filesystem::path& path, std::string_view text);
// Writes to path.tmp then renames over path.
Status write_atomic(const std::filesystem::path& path, std::string_view bytes);

} // namespace penumbra::file
