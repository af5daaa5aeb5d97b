// penumbra-flythrough's view of the shared shadow-method parser (penumbra/shadow/method.hpp):
// every runner mode (single run, sweeps, suite) parses through parse_method() and configures
// through FramePipeline::set_method, so a new method is added there, once, for every tool. What
// stays here is the flythrough's own limit on hh:N.
#pragma once

#include "penumbra/shadow/method.hpp"

#include <memory>
#include <string_view>

namespace penumbra::flythrough {

using MethodKind = shadow::MethodKind;
using Method = shadow::ShadowMethod;

// hh:N runs N hard shadows per light per measured frame: the flythrough caps N below the pass's
// own limit (HhOptions::kMaxSamples) to keep sweeps and the suite within minutes on llvmpipe.
inline constexpr int kMaxHhSamples = 1024;

// Parses "wedges", "wedges:falloff", "exact", "exact:N", "hard", "hh:N" (1 <= N <=
// kMaxHhSamples), "pcss" or "none".
Result<Method> parse_method(std::string_view text);

} // namespace penumbra::flythrough
