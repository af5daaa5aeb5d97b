// What the current GL context offers beyond GL 4.5 core, asked of the driver (glGetStringi), so a
// pass can choose a faster path where an extension exists and keep the core path elsewhere.
#pragma once

#include <string_view>

namespace penumbra::gpu {

// Whether the current context lists `name` (e.g. "GL_ARM_shader_framebuffer_fetch_depth_stencil").
bool has_extension(std::string_view name);

} // namespace penumbra::gpu
