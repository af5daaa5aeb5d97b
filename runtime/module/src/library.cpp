#include "penumbra/module/library.hpp"

#include <dlfcn.h>

#include <fstream>
#include <string_view>
#include <utility>

namespace penumbra::module {
namespace fs = std::filesystem;

Result<Library> Library::open(const fs::path& path) {
    dlerror(); // clear a stale message
    void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (h == nullptr) {
        const char* why = dlerror();
        return Error::make(Errc::ModuleLoad, "{}: dlopen failed: {}", path.string(),
                           why ? why : "unknown error");
    }
    Library lib;
    lib.handle_ = h;
    lib.path_ = path;
    return lib;
}

Library::Library(Library&& o) noexcept
    : handle_(std::exchange(o.handle_, nullptr)), path_(std::move(o.path_)) {}

Library& Library::operator=(Library&& o) noexcept {
    if (this != &o) {
        close();
        handle_ = std::exchange(o.handle_, nullptr);
        path_ = std::move(o.path_);
    }
    return *this;
}

Result<void*> Library::symbol(const char* name) const {
    if (handle_ == nullptr)
        return Error::make(Errc::ModuleLoad, "symbol '{}': library not open", name);
    dlerror();
    void* p = dlsym(handle_, name);
    if (p == nullptr) {
        const char* why = dlerror();
        return Error::make(Errc::ModuleLoad, "{}: symbol '{}' not found: {}", path_.string(), name,
                           why ? why : "null address");
    }
    return p;
}

bool Library::close() {
    if (handle_ == nullptr) return true;
    const bool ok = dlclose(handle_) == 0;
    handle_ = nullptr;
    return ok;
}

size_t count_mappings() {
    std::ifstream in("/proc/self/maps");
    size_t n = 0;
    for (std::string line; std::getline(in, line);)
        ++n;
    return n;
}

size_t count_mappings(const fs::path& prefix) {
    const std::string want = prefix.string();
    std::ifstream in("/proc/self/maps");
    size_t n = 0;
    for (std::string line; std::getline(in, line);) {
        const size_t at = line.find('/');
        if (at != std::string::npos && std::string_view(line).substr(at).starts_with(want)) ++n;
    }
    return n;
}

bool is_mapped(const fs::path& path) {
    // The pathname is the last field; the kernel appends " (deleted)" once the file is unlinked.
    const std::string want = path.string();
    std::ifstream in("/proc/self/maps");
    for (std::string line; std::getline(in, line);) {
        const size_t at = line.find('/');
        if (at == std::string::npos) continue;
        std::string_view name = std::string_view(line).substr(at);
        if (name == want) return true;
        constexpr std::string_view kDeleted = " (deleted)";
        if (name.size() == want.size() + kDeleted.size() && name.starts_with(want) &&
            name.ends_with(kDeleted))
            return true;
    }
    return false;
}

size_t resident_bytes() {
    std::ifstream in("/proc/self/status");
    for (std::string line; std::getline(in, line);) {
        if (!line.starts_with("VmRSS:")) continue;
        size_t kb = 0;
        for (char c : line)
            if (c >= '0' && c <= '9') kb = kb * 10 + size_t(c - '0');
        return kb * 1024;
    }
    return 0;
}

} // namespace penumbra::module
