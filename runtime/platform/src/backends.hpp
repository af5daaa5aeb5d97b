// The two Context back ends, chosen by ContextDesc::headless (context.cpp).
#pragma once

#include "penumbra/platform/context.hpp"

namespace penumbra::platform::detail {

Result<std::unique_ptr<Context>> create_egl_context(const ContextDesc& desc);
Result<std::unique_ptr<Context>> create_glfw_context(const ContextDesc& desc);
// After a context is current: loads glad through `loader`, checks GL ≥ 4.5 core. The message
// names `what` (e.g. "EGL surfaceless").
Status load_gl(void* (*loader)(const char*), const char* what);

} // namespace penumbra::platform::detail
