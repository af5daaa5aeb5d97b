// penumbra-flythrough's view of the shared shadow-method parser and configurator
// (penumbra/shadow/shadow_method.hpp): every runner mode (single run, sweeps, suite) goes through
// parse_method() and configure_method(), so a new method is added there, once, for every tool.
// What stays here is the flythrough's own limit on hh:N.
#pragma once

#include "penumbra/shadow/shadow_method.hpp"

#include <memory>
#include <string_view>

namespace penumbra::flythrough {

using MethodKind = shadow::MethodKind;
using Method = shadow::ShadowMethod;
using MethodSetup = shadow::ShadowMethodSetup;

// hh:N runs N hard shadows per light per measured frame: the flythrough caps N below the pass's
// own limit (HhOptions::kMaxSamples) to keep sweeps and the suite within minutes on llvmpipe.
inline constexpr int kMaxHhSamples = 1024;

// Parses "wedges", "wedges:falloff", "hard", "hh:N" (1 <= N <= kMaxHhSamples), "pcss" or "none".
Result<Method> parse_method(std::string_view text);

// Sets the renderer's visibility pass and the ShadowSystem's build switches for `method`.
// `lit_li` (for --dump-li): with method none, still fill every LI layer with 255 so the dump
// reads "fully lit".
Result<std::unique_ptr<MethodSetup>> configure_method(const Method& method,
                                                      shadow::ShadowSystem& shadows,
                                                      render::Renderer& renderer,
                                                      bool lit_li = false);

} // namespace penumbra::flythrough
