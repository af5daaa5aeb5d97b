// Named GL programs compiled from GLSL files, with hot reload. load() resolves stage files
// against the search dirs, preprocesses them (shader_source.hpp), compiles and links; a failure
// at first load is returned as an Error (ShaderCompile, ShaderLink, FileNotFound, IncludeError)
// whose message gives file:line, so the app can exit with it at start-up.
//
// poll() asks an inotify FileWatcher on the search dirs (and the dirs of files outside them)
// which files changed, and rebuilds every program that read one of them (includes too). A
// successful rebuild replaces the program from the next get(); a failed one keeps the last good
// program, logs the file:line error on channel "shader" and stores it (last_error, errors()).
// generation() counts successful rebuilds, so users can re-fetch uniform state.
//
// Users fetch the program with get(handle) at each use and do not keep its GLuint across frames.
// Not thread-safe; needs the GL context current for load(), poll() and reload_changed().
#pragma once

#include "penumbra/core/error.hpp"
#include "penumbra/core/handle.hpp"
#include "penumbra/gpu/program.hpp"
#include "penumbra/gpu/shader_source.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace penumbra::platform {
class FileWatcher;
}

namespace penumbra::gpu {

struct ProgramTag;
using ProgramHandle = Handle<ProgramTag>;

struct ShaderLibraryOptions {
    bool hot_reload = true;    // create the FileWatcher (poll() does nothing without it)
    double debounce_ms = 50.0; // FileWatcher debounce
};

class ShaderLibrary {
public:
    explicit ShaderLibrary(std::vector<std::filesystem::path> search_dirs,
                           ShaderLibraryOptions options = {});
    ~ShaderLibrary();
    ShaderLibrary(const ShaderLibrary&) = delete;
    ShaderLibrary& operator=(const ShaderLibrary&) = delete;

    // Loads (compiles and links) a program. Loading an existing name again with the same files
    // and defines returns the same handle; with different ones it is Errc::InvalidArgument.
    Result<ProgramHandle> load(std::string name, std::vector<std::filesystem::path> stage_files,
                               std::vector<std::string> defines = {});

    const Program& get(ProgramHandle h) const; // the last good program
    GLuint id(ProgramHandle h) const { return get(h).id(); }
    std::optional<ProgramHandle> find(std::string_view name) const;
    const std::string& name(ProgramHandle h) const;
    // Every file the program's last build read (stages and includes).
    const std::vector<std::filesystem::path>& files(ProgramHandle h) const;

    // Rebuilds programs whose files changed (FileWatcher). Returns how many were rebuilt
    // successfully.
    int poll();
    // Rebuilds every program that depends on one of `changed` (paths are canonicalized).
    int reload_changed(const std::vector<std::filesystem::path>& changed);
    // Rebuilds everything (a "reload shaders" key).
    int reload_all();

    std::optional<std::string> last_error(ProgramHandle h) const;
    std::vector<std::string> errors() const;    // the current error of every failing program
    uint64_t generation(ProgramHandle h) const; // successful reloads so far (0 after load)
    uint64_t reload_failures() const { return reload_failures_; }

    const std::vector<std::filesystem::path>& search_dirs() const { return search_dirs_; }
    bool watching() const { return watcher_ != nullptr; }
    size_t size() const { return programs_.size(); }

private:
    struct Entry;
    struct Built;
    Result<std::filesystem::path> resolve(const std::filesystem::path& file) const;
    Result<Program> build(Entry& e);
    bool rebuild(Entry& e);
    const Entry& entry(ProgramHandle h) const;
    void watch_dirs_of(const Entry& e);

    std::vector<std::filesystem::path> search_dirs_;
    ShaderLibraryOptions options_;
    std::vector<std::unique_ptr<Entry>> programs_;
    std::unique_ptr<platform::FileWatcher> watcher_;
    uint64_t reload_failures_ = 0;
};

} // namespace penumbra::gpu
