// GLSL source assembly without GL: `#include "file.glsl"` expansion with `#pragma once` guards
// and cycle detection, per-program defines after `#version`, and `#line L S` directives so that
// every line keeps its original file (source-string number S = index into `files`) and line.
// map_shader_log() turns compiler logs back into `path/to/file.glsl:12: error: ...`.
//
// Line numbers carry the file too: line n of file S is emitted as line S*kShaderLineStride + n,
// and the mapping takes the file from the line number, not from S (why: runtime/gpu/README.md);
// S is still emitted for tools that read it.
//
// Not a full preprocessor: includes are expanded unconditionally (an #include inside #if 0 is
// still read), and only `#include "..."` (quotes) is recognized; both are documented choices.
#pragma once

#include "penumbra/core/error.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace penumbra::gpu {

enum class ShaderStage { Vertex, Fragment, Geometry, Compute, TessControl, TessEvaluation };

// .vert .frag .geom .comp .tesc .tese (also before a final .glsl: "x.frag.glsl").
std::optional<ShaderStage> stage_from_path(const std::filesystem::path& path);
std::string_view stage_name(ShaderStage stage);
unsigned gl_stage(ShaderStage stage); // GL_VERTEX_SHADER, ...

// Lines per file in the emitted numbering (a file may have at most this many minus one lines).
inline constexpr int kShaderLineStride = 100000;

struct ShaderSource {
    std::string text;                         // what goes to glShaderSource
    std::vector<std::filesystem::path> files; // source-string number → file (0: the main file)
};

struct PreprocessOptions {
    std::vector<std::filesystem::path> search_dirs; // after the including file's own directory
    // "NAME", "NAME VALUE" or "NAME=VALUE", emitted as #define lines right after #version.
    std::vector<std::string> defines;
    int max_include_depth = 32;
};

// Reads `file` and expands it. Errors: FileNotFound (the main file, or an include that no search
// location has: the message names the including file and line), IncludeError (cycles, depth,
// #version inside an include, malformed #include), ShaderCompile (no #version line).
// `files_seen`, when given, receives every file read or looked for, even on failure: a failed
// program must reload when any of them appears or changes.
Result<ShaderSource> preprocess_shader(const std::filesystem::path& file,
                                       const PreprocessOptions& options,
                                       std::vector<std::filesystem::path>* files_seen = nullptr);

// Rewrites the source-string:line prefixes of a compiler/linker log to file:line. Understands
// Mesa ("0:12(5): error: ..."), NVIDIA ("0(12) : error C0000: ...") and AMD/others
// ("ERROR: 0:12: ..."). Lines without a location are kept as they are. With line_stride > 0
// (sources from preprocess_shader) the file is line / line_stride and the line line %
// line_stride; with 0 the reported source-string number picks the file.
std::string map_shader_log(std::string_view log, std::span<const std::filesystem::path> files,
                           int line_stride = kShaderLineStride);

} // namespace penumbra::gpu
