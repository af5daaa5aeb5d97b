// ShaderLibrary: build = preprocess + compile + link, with logs mapped to file:line; hot reload
// rebuilds the programs whose dependency lists meet the changed files.
#include "penumbra/gpu/shader_library.hpp"

#include "penumbra/core/check.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/platform/file_watcher.hpp"

#include <algorithm>

namespace penumbra::gpu {
namespace fs = std::filesystem;

struct ShaderLibrary::Entry {
    std::string name;
    std::vector<fs::path> requested; // stage files as given (to recognize a repeated load)
    std::vector<fs::path> stages;    // resolved
    std::vector<std::string> defines;
    std::vector<fs::path> deps; // every file the last build read or looked for
    Program program;            // the last good one
    std::optional<std::string> error;
    uint64_t generation = 0;
};

namespace {

std::string info_log(GLuint obj, bool program) {
    GLint len = 0;
    if (program)
        glGetProgramiv(obj, GL_INFO_LOG_LENGTH, &len);
    else
        glGetShaderiv(obj, GL_INFO_LOG_LENGTH, &len);
    if (len <= 1) return {};
    std::string log(size_t(len), '\0');
    if (program)
        glGetProgramInfoLog(obj, len, nullptr, log.data());
    else
        glGetShaderInfoLog(obj, len, nullptr, log.data());
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n'))
        log.pop_back();
    return log;
}

std::string file_list(const std::vector<fs::path>& files) {
    std::string s;
    for (const fs::path& f : files)
        s += (s.empty() ? "" : ", ") + f.filename().string();
    return s;
}

void add_unique(std::vector<fs::path>& v, const fs::path& p) {
    if (std::find(v.begin(), v.end(), p) == v.end()) v.push_back(p);
}

} // namespace

ShaderLibrary::ShaderLibrary(std::vector<fs::path> search_dirs, ShaderLibraryOptions options)
    : options_(options) {
    for (const fs::path& d : search_dirs) {
        std::error_code ec;
        if (fs::is_directory(d, ec))
            search_dirs_.push_back(fs::canonical(d, ec));
        else
            log::warn("shader", "shader search dir {} does not exist; ignored", d.string());
    }
    if (options_.hot_reload) {
        auto w = platform::FileWatcher::create(search_dirs_, options_.debounce_ms);
        if (w)
            watcher_ = std::move(*w);
        else
            log::warn("shader", "shader hot reload is off: {}", w.error().message);
    }
}

ShaderLibrary::~ShaderLibrary() = default;

Result<fs::path> ShaderLibrary::resolve(const fs::path& file) const {
    std::error_code ec;
    if (file.is_absolute()) {
        if (fs::is_regular_file(file, ec)) return fs::weakly_canonical(file);
    } else {
        for (const fs::path& d : search_dirs_)
            if (fs::is_regular_file(d / file, ec)) return fs::weakly_canonical(d / file);
    }
    std::string dirs;
    for (const fs::path& d : search_dirs_)
        dirs += (dirs.empty() ? "" : ", ") + d.string();
    return Error::make(Errc::FileNotFound, "{}: shader file not found{}{}", file.string(),
                       file.is_absolute() ? "" : " in the search dirs: ",
                       file.is_absolute() ? "" : (dirs.empty() ? "(none)" : dirs));
}

Result<Program> ShaderLibrary::build(Entry& e) {
    std::vector<fs::path> seen;
    for (const fs::path& s : e.stages)
        seen.push_back(s);
    // Whatever happens, the program depends on what this attempt looked at.
    struct DepsOnExit {
        Entry& e;
        std::vector<fs::path>& seen;
        bool ok = false;
        ~DepsOnExit() {
            if (!ok) // keep the old dependencies too: the fix may be in any of them
                for (const fs::path& p : e.deps)
                    add_unique(seen, p);
            e.deps = seen;
        }
    } on_exit{e, seen};

    PreprocessOptions pp;
    pp.search_dirs = search_dirs_;
    pp.defines = e.defines;

    std::vector<GlName<detail::delete_shader>> shaders;
    std::vector<ShaderStage> stages_seen;
    for (const fs::path& file : e.stages) {
        auto stage = stage_from_path(file);
        if (!stage)
            return Error::make(Errc::InvalidArgument,
                               "{}: unknown shader stage (use .vert .frag .geom .comp .tesc "
                               ".tese)",
                               file.string());
        if (std::find(stages_seen.begin(), stages_seen.end(), *stage) != stages_seen.end())
            return Error::make(Errc::InvalidArgument, "shader '{}': two {} stages ({})", e.name,
                               stage_name(*stage), file_list(e.stages));
        stages_seen.push_back(*stage);

        auto src = preprocess_shader(file, pp, &seen);
        if (!src) return src.error();
        GlName<detail::delete_shader> sh(glCreateShader(gl_stage(*stage)));
        const char* text = src->text.c_str();
        const GLint len = GLint(src->text.size());
        glShaderSource(sh.get(), 1, &text, &len);
        glCompileShader(sh.get());
        GLint ok = 0;
        glGetShaderiv(sh.get(), GL_COMPILE_STATUS, &ok);
        const std::string log = map_shader_log(info_log(sh.get(), false), src->files);
        if (!ok)
            return Error::make(Errc::ShaderCompile, "shader '{}': {} stage failed to compile:\n{}",
                               e.name, stage_name(*stage), log.empty() ? file.string() : log);
        if (!log.empty()) log::warn("shader", "shader '{}': {}", e.name, log);
        shaders.push_back(std::move(sh));
    }

    Program program = Program::adopt(glCreateProgram());
    for (const auto& sh : shaders)
        glAttachShader(program.id(), sh.get());
    glLinkProgram(program.id());
    for (const auto& sh : shaders)
        glDetachShader(program.id(), sh.get());
    GLint ok = 0;
    glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
    const std::string log = info_log(program.id(), true);
    if (!ok)
        return Error::make(Errc::ShaderLink, "shader '{}' ({}): link failed:\n{}", e.name,
                           file_list(e.stages), log);
    if (!log.empty()) log::debug("shader", "shader '{}' link log: {}", e.name, log);
    on_exit.ok = true;
    return program;
}

void ShaderLibrary::watch_dirs_of(const Entry& e) {
    if (!watcher_) return;
    for (const fs::path& p : e.deps) {
        std::error_code ec;
        const fs::path dir = p.parent_path();
        if (!fs::is_directory(dir, ec)) continue;
        if (Status s = watcher_->add_directory(dir); !s)
            log::debug("shader", "not watching {}: {}", dir.string(), s.error().message);
    }
}

Result<ProgramHandle> ShaderLibrary::load(std::string name, std::vector<fs::path> stage_files,
                                          std::vector<std::string> defines) {
    if (stage_files.empty())
        return Error::make(Errc::InvalidArgument, "shader '{}': no stage files given", name);
    if (auto existing = find(name)) {
        const Entry& e = entry(*existing);
        if (e.requested == stage_files && e.defines == defines) return *existing;
        return Error::make(Errc::InvalidArgument,
                           "shader '{}' is already loaded with other files or defines", name);
    }
    auto entry = std::make_unique<Entry>();
    entry->name = name;
    entry->requested = stage_files;
    entry->defines = std::move(defines);
    for (const fs::path& f : stage_files) {
        auto resolved = resolve(f);
        if (!resolved)
            return Error::make(resolved.error().code, "shader '{}': {}", name,
                               resolved.error().message);
        entry->stages.push_back(*resolved);
    }
    auto program = build(*entry);
    if (!program) return program.error();
    entry->program = std::move(*program);
    watch_dirs_of(*entry);
    log::debug("shader", "loaded '{}' ({})", name, file_list(entry->stages));
    programs_.push_back(std::move(entry));
    ProgramHandle h;
    h.index = uint32_t(programs_.size() - 1);
    h.generation = 1;
    return h;
}

const ShaderLibrary::Entry& ShaderLibrary::entry(ProgramHandle h) const {
    PENUMBRA_CHECK(h.valid() && h.index < programs_.size(), "invalid ProgramHandle");
    return *programs_[h.index];
}

const Program& ShaderLibrary::get(ProgramHandle h) const {
    return entry(h).program;
}
const std::string& ShaderLibrary::name(ProgramHandle h) const {
    return entry(h).name;
}
const std::vector<fs::path>& ShaderLibrary::files(ProgramHandle h) const {
    return entry(h).deps;
}
std::optional<std::string> ShaderLibrary::last_error(ProgramHandle h) const {
    return entry(h).error;
}
uint64_t ShaderLibrary::generation(ProgramHandle h) const {
    return entry(h).generation;
}

std::optional<ProgramHandle> ShaderLibrary::find(std::string_view name) const {
    for (size_t i = 0; i < programs_.size(); ++i)
        if (programs_[i]->name == name) return ProgramHandle{uint32_t(i), 1};
    return std::nullopt;
}

std::vector<std::string> ShaderLibrary::errors() const {
    std::vector<std::string> out;
    for (const auto& e : programs_)
        if (e->error) out.push_back(*e->error);
    return out;
}

bool ShaderLibrary::rebuild(Entry& e) {
    auto program = build(e);
    watch_dirs_of(e);
    if (!program) {
        ++reload_failures_;
        e.error = program.error().message;
        log::error("shader", "{}\n(keeping the last good '{}')", *e.error, e.name);
        return false;
    }
    e.program = std::move(*program);
    e.error.reset();
    ++e.generation;
    log::info("shader", "reloaded '{}' (generation {})", e.name, e.generation);
    return true;
}

int ShaderLibrary::reload_changed(const std::vector<fs::path>& changed) {
    if (changed.empty()) return 0;
    std::vector<fs::path> canon;
    for (const fs::path& p : changed)
        canon.push_back(fs::weakly_canonical(p));
    int rebuilt = 0;
    for (auto& e : programs_) {
        const bool hit = std::any_of(e->deps.begin(), e->deps.end(), [&](const fs::path& d) {
            return std::find(canon.begin(), canon.end(), d) != canon.end();
        });
        if (hit && rebuild(*e)) ++rebuilt;
    }
    return rebuilt;
}

int ShaderLibrary::reload_all() {
    int rebuilt = 0;
    for (auto& e : programs_)
        if (rebuild(*e)) ++rebuilt;
    return rebuilt;
}

int ShaderLibrary::poll() {
    if (!watcher_) return 0;
    return reload_changed(watcher_->poll());
}

} // namespace penumbra::gpu
