#include "penumbra/core/file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

namespace penumbra::file {
namespace fs = std::filesystem;

namespace {

template <class Container>
Result<Container> read_all(const fs::path& path) {
    std::error_code ec;
    if (!fs::exists(path, ec))
        return Error::make(Errc::FileNotFound, "{}: file not found", path.string());
    if (fs::is_directory(path, ec))
        return Error::make(Errc::FileUnreadable, "{}: is a directory, not a file", path.string());
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return Error::make(Errc::FileUnreadable, "{}: cannot open ({})", path.string(),
                           std::strerror(errno));
    Container out;
    in.seekg(0, std::ios::end);
    auto size = in.tellg();
    if (size < 0) return Error::make(Errc::FileUnreadable, "{}: cannot read", path.string());
    out.resize(size_t(size));
    in.seekg(0, std::ios::beg);
    in.read(reinterpret_cast<char*>(out.data()), size);
    if (!in && !in.eof())
        return Error::make(Errc::FileUnreadable, "{}: read failed", path.string());
    out.resize(size_t(in.gcount()));
    return out;
}

} // namespace

Result<std::string> read_text(const fs::path& path) {
    return read_all<std::string>(path);
}

Result<std::vector<uint8_t>> read_binary(const fs::path& path) {
    return read_all<std::vector<uint8_t>>(path);
}

Status write_text(const fs::path& path, std::string_view text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out)
        return Error::make(Errc::IoError, "{}: cannot open for writing ({})", path.string(),
                           std::strerror(errno));
    out.write(text.data(), std::streamsize(text.size()));
    if (!out) return Error::make(Errc::IoError, "{}: write failed", path.string());
    return {};
}

Status write_atomic(const fs::path& path, std::string_view bytes) {
    fs::path tmp = path;
    tmp += ".tmp";
    if (auto s = write_text(tmp, bytes); !s) return s;
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec)
        return Error::make(Errc::IoError, "{}: rename failed ({})", path.string(), ec.message());
    return {};
}

} // namespace penumbra::file
