// GLSL source assembly: #version first, defines, then each file's lines under #line directives
// (GLSL 3.30+: the line after `#line L S` is line L of source string S). Includes are expanded
// in place, so the compiler's line numbers are the original ones, offset by S*kShaderLineStride
// so that the line alone names the file (map_shader_log).
#include "penumbra/gpu/shader_source.hpp"

#include "penumbra/core/file.hpp"
#include "penumbra/gpu/gl.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <set>

namespace penumbra::gpu {
namespace fs = std::filesystem;

std::optional<ShaderStage> stage_from_path(const fs::path& path) {
    std::string ext = path.extension().string();
    if (ext == ".glsl") ext = path.stem().extension().string();
    if (ext == ".vert") return ShaderStage::Vertex;
    if (ext == ".frag") return ShaderStage::Fragment;
    if (ext == ".geom") return ShaderStage::Geometry;
    if (ext == ".comp") return ShaderStage::Compute;
    if (ext == ".tesc") return ShaderStage::TessControl;
    if (ext == ".tese") return ShaderStage::TessEvaluation;
    return std::nullopt;
}

std::string_view stage_name(ShaderStage s) {
    switch (s) {
    case ShaderStage::Vertex:
        return "vertex";
    case ShaderStage::Fragment:
        return "fragment";
    case ShaderStage::Geometry:
        return "geometry";
    case ShaderStage::Compute:
        return "compute";
    case ShaderStage::TessControl:
        return "tessellation control";
    case ShaderStage::TessEvaluation:
        return "tessellation evaluation";
    }
    return "?";
}

unsigned gl_stage(ShaderStage s) {
    switch (s) {
    case ShaderStage::Vertex:
        return GL_VERTEX_SHADER;
    case ShaderStage::Fragment:
        return GL_FRAGMENT_SHADER;
    case ShaderStage::Geometry:
        return GL_GEOMETRY_SHADER;
    case ShaderStage::Compute:
        return GL_COMPUTE_SHADER;
    case ShaderStage::TessControl:
        return GL_TESS_CONTROL_SHADER;
    case ShaderStage::TessEvaluation:
        return GL_TESS_EVALUATION_SHADER;
    }
    return 0;
}

namespace {

std::vector<std::string_view> split_lines(std::string_view text) {
    std::vector<std::string_view> lines;
    size_t start = 0;
    while (start < text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(start, end - start);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        lines.push_back(line);
        start = end + 1;
    }
    return lines;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())))
        s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
        s.remove_suffix(1);
    return s;
}

// Tracks /* */ comments across lines. Returns the line's code outside comments.
std::string strip_comments(std::string_view line, bool& in_block) {
    std::string code;
    for (size_t i = 0; i < line.size(); ++i) {
        if (in_block) {
            if (line.compare(i, 2, "*/") == 0) {
                in_block = false;
                ++i;
            }
            continue;
        }
        if (line.compare(i, 2, "//") == 0) break;
        if (line.compare(i, 2, "/*") == 0) {
            in_block = true;
            code.push_back(' ');
            ++i;
            continue;
        }
        code.push_back(line[i]);
    }
    return code;
}

// "#  word rest" → word and rest, when the code is a directive.
bool directive(std::string_view code, std::string_view& word, std::string_view& rest) {
    code = trim(code);
    if (code.empty() || code.front() != '#') return false;
    code = trim(code.substr(1));
    size_t n = 0;
    while (n < code.size() && (std::isalnum(static_cast<unsigned char>(code[n])) || code[n] == '_'))
        ++n;
    word = code.substr(0, n);
    rest = trim(code.substr(n));
    return true;
}

bool is_identifier(std::string_view s) {
    if (s.empty() || std::isdigit(static_cast<unsigned char>(s.front()))) return false;
    return std::all_of(s.begin(), s.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    });
}

class Preprocessor {
public:
    Preprocessor(const PreprocessOptions& o, std::vector<fs::path>* seen) : opt_(o), seen_(seen) {}

    Result<ShaderSource> run(const fs::path& file) {
        const fs::path main = fs::weakly_canonical(file);
        note_seen(main);
        auto text = file::read_text(main);
        if (!text)
            return Error::make(Errc::FileNotFound, "{}: shader file not found or unreadable",
                               main.string());
        std::string defines;
        for (const std::string& d : opt_.defines) {
            const size_t cut = d.find_first_of(" =");
            const std::string_view name = trim(std::string_view(d).substr(0, cut));
            const std::string_view value = cut == std::string::npos
                                               ? std::string_view{}
                                               : trim(std::string_view(d).substr(cut + 1));
            if (!is_identifier(name))
                return Error::make(Errc::InvalidArgument, "{}: define '{}' has no valid name",
                                   main.string(), d);
            defines += fmt::format("#define {} {}\n", name, value);
        }
        if (Status s = expand(main, *text, 0, &defines); !s) return s.error();
        return ShaderSource{std::move(out_), std::move(files_)};
    }

private:
    void note_seen(const fs::path& p) {
        if (seen_ && std::find(seen_->begin(), seen_->end(), p) == seen_->end())
            seen_->push_back(p);
    }

    int file_id(const fs::path& p) {
        auto it = std::find(files_.begin(), files_.end(), p);
        if (it != files_.end()) return int(it - files_.begin());
        files_.push_back(p);
        return int(files_.size() - 1);
    }

    static std::string line_directive(int line, int id) {
        return fmt::format("#line {} {}\n", id * kShaderLineStride + line, id);
    }

    std::string chain(const fs::path& last) const {
        std::string s;
        for (const fs::path& p : stack_)
            s += p.filename().string() + " -> ";
        return s + last.filename().string();
    }

    // `defines` is non-null for the main file: emit #version, the defines, then the rest.
    Status expand(const fs::path& path, std::string_view text, int depth,
                  const std::string* defines) {
        const int id = file_id(path);
        const std::string where = path.string();
        const auto lines = split_lines(text);
        if (lines.size() >= size_t(kShaderLineStride))
            return Error::make(Errc::IncludeError, "{}: more than {} lines", where,
                               kShaderLineStride - 1);
        stack_.push_back(path);

        if (defines) {
            // The #version must be the first directive (comments and blank lines may precede).
            bool in_block = false;
            size_t version_line = lines.size();
            for (size_t i = 0; i < lines.size(); ++i) {
                const std::string code = strip_comments(lines[i], in_block);
                if (trim(code).empty()) continue;
                std::string_view word, rest;
                if (directive(code, word, rest) && word == "version") version_line = i;
                break;
            }
            if (version_line == lines.size())
                return Error::make(Errc::ShaderCompile,
                                   "{}:1: error: the shader must start with a #version line",
                                   where);
            out_ += std::string(trim(lines[version_line])) + "\n";
            out_ += *defines;
            out_ += line_directive(1, id);
            version_line_ = version_line;
        }

        bool in_block = false;
        for (size_t i = 0; i < lines.size(); ++i) {
            const int line_no = int(i) + 1;
            const bool was_in_block = in_block;
            const std::string code = strip_comments(lines[i], in_block);
            std::string_view word, rest;
            const bool is_directive = !was_in_block && directive(code, word, rest);
            if (defines && i == version_line_) {
                out_ += "\n"; // emitted first; keep the line count
                continue;
            }
            if (is_directive && word == "version")
                return Error::make(Errc::IncludeError,
                                   "{}:{}: error: #version is only allowed in the main shader "
                                   "file, not in an included one",
                                   where, line_no);
            if (is_directive && word == "pragma" && trim(rest) == "once") {
                once_.insert(path);
                out_ += "\n";
                continue;
            }
            if (!is_directive || word != "include") {
                out_.append(lines[i]);
                out_ += "\n";
                continue;
            }
            if (rest.size() < 2 || rest.front() != '"' || rest.find('"', 1) != rest.size() - 1)
                return Error::make(Errc::IncludeError,
                                   "{}:{}: error: malformed #include (expected #include "
                                   "\"file.glsl\")",
                                   where, line_no);
            const std::string name(rest.substr(1, rest.size() - 2));
            std::vector<fs::path> candidates{path.parent_path() / name};
            for (const fs::path& d : opt_.search_dirs)
                if (fs::weakly_canonical(d) != path.parent_path()) candidates.push_back(d / name);
            std::optional<fs::path> found;
            for (const fs::path& c : candidates) {
                std::error_code ec;
                if (fs::is_regular_file(c, ec)) {
                    found = fs::weakly_canonical(c);
                    break;
                }
            }
            if (!found) {
                for (const fs::path& c : candidates)
                    note_seen(fs::weakly_canonical(c));
                std::string looked;
                for (const fs::path& c : candidates)
                    looked += (looked.empty() ? "" : ", ") + c.parent_path().string();
                return Error::make(Errc::FileNotFound,
                                   "{}:{}: error: #include \"{}\" not found (looked in {})", where,
                                   line_no, name, looked);
            }
            note_seen(*found);
            if (once_.count(*found)) {
                out_ += "\n";
                continue;
            }
            if (std::find(stack_.begin(), stack_.end(), *found) != stack_.end())
                return Error::make(Errc::IncludeError, "{}:{}: error: #include cycle: {}", where,
                                   line_no, chain(*found));
            if (depth + 1 > opt_.max_include_depth)
                return Error::make(Errc::IncludeError,
                                   "{}:{}: error: includes nested deeper than {}: {}", where,
                                   line_no, opt_.max_include_depth, chain(*found));
            auto inc = file::read_text(*found);
            if (!inc)
                return Error::make(Errc::FileNotFound, "{}:{}: error: #include \"{}\": {}", where,
                                   line_no, name, inc.error().message);
            const int inc_id = file_id(*found);
            out_ += line_directive(1, inc_id);
            if (Status s = expand(*found, *inc, depth + 1, nullptr); !s) return s;
            out_ += line_directive(line_no + 1, id);
        }
        stack_.pop_back();
        return {};
    }

    const PreprocessOptions& opt_;
    std::vector<fs::path>* seen_;
    std::string out_;
    std::vector<fs::path> files_;
    std::vector<fs::path> stack_;
    std::set<fs::path> once_;
    size_t version_line_ = 0;
};

bool parse_uint(std::string_view s, size_t& pos, unsigned& v) {
    const char* b = s.data() + pos;
    auto [p, ec] = std::from_chars(b, s.data() + s.size(), v);
    if (ec != std::errc() || p == b) return false;
    pos = size_t(p - s.data());
    return true;
}

bool eat(std::string_view s, size_t& pos, std::string_view lit) {
    if (s.compare(pos, lit.size(), lit) != 0) return false;
    pos += lit.size();
    return true;
}

// One log line → "file:line: rest" when it starts with a known location prefix.
std::string map_line(std::string_view line, std::span<const fs::path> files, int stride) {
    unsigned src = 0, ln = 0, col = 0;
    size_t pos = 0;
    std::string severity;
    bool ok = false;
    // Mesa: "0:12(5): error: ..."
    if (parse_uint(line, pos, src) && eat(line, pos, ":") && parse_uint(line, pos, ln) &&
        eat(line, pos, "(") && parse_uint(line, pos, col) && eat(line, pos, "):"))
        ok = true;
    // NVIDIA: "0(12) : error C0000: ..."
    if (!ok) {
        pos = 0;
        if (parse_uint(line, pos, src) && eat(line, pos, "(") && parse_uint(line, pos, ln) &&
            eat(line, pos, ") :"))
            ok = true;
    }
    // AMD and others: "ERROR: 0:12: ..." / "WARNING: 0:12: ..."
    if (!ok) {
        for (std::string_view sev : {"ERROR: ", "WARNING: "}) {
            pos = 0;
            if (eat(line, pos, sev) && parse_uint(line, pos, src) && eat(line, pos, ":") &&
                parse_uint(line, pos, ln) && eat(line, pos, ":")) {
                ok = true;
                severity = sev == "ERROR: " ? " error:" : " warning:";
                break;
            }
        }
    }
    if (ok && stride > 0) {
        src = ln / unsigned(stride);
        ln %= unsigned(stride);
    }
    if (!ok || src >= files.size()) return std::string(line);
    std::string_view rest = line.substr(pos);
    return fmt::format("{}:{}:{}{}{}", files[src].string(), ln, severity,
                       rest.empty() || rest.front() == ' ' ? "" : " ", rest);
}

} // namespace

Result<ShaderSource> preprocess_shader(const fs::path& file, const PreprocessOptions& options,
                                       std::vector<fs::path>* files_seen) {
    Preprocessor pp(options, files_seen);
    return pp.run(file);
}

std::string map_shader_log(std::string_view log, std::span<const fs::path> files, int line_stride) {
    std::string out;
    for (std::string_view line : split_lines(log)) {
        out += map_line(line, files, line_stride);
        out += "\n";
    }
    while (!out.empty() && (out.back() == '\n' || out.back() == '\0'))
        out.pop_back();
    return out;
}

} // namespace penumbra::gpu
