// A linked GL program with a uniform location cache. Uniforms are set with glProgramUniform*
// (no need to bind first). Programs normally come from a ShaderLibrary, which compiles them from
// files and hot-reloads them; Program::adopt() wraps a program linked elsewhere.
#pragma once

#include "penumbra/gpu/gl_object.hpp"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <functional>
#include <string>
#include <string_view>
#include <unordered_map>

namespace penumbra::gpu {

class Program {
public:
    Program() = default;
    static Program adopt(GLuint program_id);

    GLuint id() const { return name_.get(); }
    explicit operator bool() const { return bool(name_); }
    void use() const;

    // The uniform's location (-1 when absent or optimized away), cached by name.
    int uniform(std::string_view name) const;

    // Setters by name; an absent uniform is silently skipped (as GL does for location -1).
    void set(std::string_view name, float v) const;
    void set(std::string_view name, int v) const;
    void set(std::string_view name, unsigned v) const;
    void set(std::string_view name, bool v) const { set(name, int(v)); }
    void set(std::string_view name, glm::vec2 v) const;
    void set(std::string_view name, glm::vec3 v) const;
    void set(std::string_view name, glm::vec4 v) const;
    void set(std::string_view name, glm::ivec2 v) const;
    void set(std::string_view name, glm::ivec4 v) const;
    void set(std::string_view name, const glm::mat3& m) const;
    void set(std::string_view name, const glm::mat4& m) const;

    // Compute dispatch with the given group counts (binds the program).
    void dispatch(GLuint x, GLuint y = 1, GLuint z = 1) const;

private:
    struct StrHash {
        using is_transparent = void;
        size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
    };
    GlName<detail::delete_program> name_;
    mutable std::unordered_map<std::string, int, StrHash, std::equal_to<>> uniforms_;
};

} // namespace penumbra::gpu
