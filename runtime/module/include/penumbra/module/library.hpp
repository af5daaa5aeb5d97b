// A shared library opened with dlopen (RAII), and the /proc/self views that prove a closed one
// is really gone: how many mappings the process has, whether a file is still mapped, and the
// resident set size. Linux only.
#pragma once

#include "penumbra/core/error.hpp"

#include <cstddef>
#include <filesystem>
#include <string>

namespace penumbra::module {

class Library {
public:
    // RTLD_NOW (a missing symbol fails here, not at the first call) | RTLD_LOCAL (two versions of
    // one module can be mapped at once without their symbols binding to each other).
    // Errc::ModuleLoad with dlerror()'s text on failure.
    static Result<Library> open(const std::filesystem::path& path);

    Library() = default;
    ~Library() { close(); }
    Library(Library&& o) noexcept;
    Library& operator=(Library&& o) noexcept;
    Library(const Library&) = delete;
    Library& operator=(const Library&) = delete;

    // The address of an exported symbol, or Errc::ModuleLoad naming the symbol and the file.
    Result<void*> symbol(const char* name) const;
    // dlclose; returns false when dlclose reported an error. Idempotent.
    bool close();

    bool is_open() const { return handle_ != nullptr; }
    const std::filesystem::path& path() const { return path_; }

private:
    void* handle_ = nullptr;
    std::filesystem::path path_;
};

// Entries (lines) of /proc/self/maps; 0 if it cannot be read.
size_t count_mappings();
// Entries backed by a file whose path starts with `prefix` (a directory: the Reloader's copies).
size_t count_mappings(const std::filesystem::path& prefix);
// True when some mapping of this process is backed by `path` (also after the file was deleted).
bool is_mapped(const std::filesystem::path& path);
// VmRSS from /proc/self/status, bytes; 0 if it cannot be read.
size_t resident_bytes();

} // namespace penumbra::module
