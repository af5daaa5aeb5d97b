// Program: uniform location cache and glProgramUniform* setters.
#include "penumbra/gpu/program.hpp"

#include <glm/gtc/type_ptr.hpp>

namespace penumbra::gpu {

Program Program::adopt(GLuint program_id) {
    Program p;
    p.name_ = GlName<detail::delete_program>(program_id);
    return p;
}

void Program::use() const {
    glUseProgram(name_.get());
}

int Program::uniform(std::string_view name) const {
    if (!name_) return -1;
    if (auto it = uniforms_.find(name); it != uniforms_.end()) return it->second;
    const std::string key(name);
    const int loc = glGetUniformLocation(name_.get(), key.c_str());
    uniforms_.emplace(key, loc);
    return loc;
}

// An absent uniform (location -1) is a no-op in GL, so no branch is needed.
void Program::set(std::string_view n, float v) const {
    glProgramUniform1f(name_.get(), uniform(n), v);
}
void Program::set(std::string_view n, int v) const {
    glProgramUniform1i(name_.get(), uniform(n), v);
}
void Program::set(std::string_view n, unsigned v) const {
    glProgramUniform1ui(name_.get(), uniform(n), v);
}
void Program::set(std::string_view n, glm::vec2 v) const {
    glProgramUniform2fv(name_.get(), uniform(n), 1, glm::value_ptr(v));
}
void Program::set(std::string_view n, glm::vec3 v) const {
    glProgramUniform3fv(name_.get(), uniform(n), 1, glm::value_ptr(v));
}
void Program::set(std::string_view n, glm::vec4 v) const {
    glProgramUniform4fv(name_.get(), uniform(n), 1, glm::value_ptr(v));
}
void Program::set(std::string_view n, glm::ivec2 v) const {
    glProgramUniform2iv(name_.get(), uniform(n), 1, glm::value_ptr(v));
}
void Program::set(std::string_view n, glm::ivec4 v) const {
    glProgramUniform4iv(name_.get(), uniform(n), 1, glm::value_ptr(v));
}
void Program::set(std::string_view n, const glm::mat3& m) const {
    glProgramUniformMatrix3fv(name_.get(), uniform(n), 1, GL_FALSE, glm::value_ptr(m));
}
void Program::set(std::string_view n, const glm::mat4& m) const {
    glProgramUniformMatrix4fv(name_.get(), uniform(n), 1, GL_FALSE, glm::value_ptr(m));
}

void Program::dispatch(GLuint x, GLuint y, GLuint z) const {
    use();
    glDispatchCompute(x, y, z);
}

} // namespace penumbra::gpu
