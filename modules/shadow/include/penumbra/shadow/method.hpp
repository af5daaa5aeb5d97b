// Shadow methods by name: the one place a method string ("wedges", "wedges:falloff", "exact",
// "exact:N", "hard", "hh:N", "pcss", "none") becomes a ShadowMethod value. The game, the flythrough
// and the comparison tool parse through here, and penumbra/pipeline/method_setup.hpp turns the
// value into the renderer's pass and the shadow system's switches. No GL.
#pragma once

#include "penumbra/core/error.hpp"

#include <string>
#include <string_view>

namespace penumbra::shadow {

enum class MethodKind {
    Wedges,       // penumbra wedges (the product) [§4]
    Exact,        // exact:N, the visible fraction from depth complexity (exact.hpp)
    Hard,         // stencil shadow volumes from each light's centre
    HeckbertHerf, // hh:N, the accumulation reference (hh_pass.hpp)
    Pcss,         // cube-map PCSS (pcss_pass.hpp)
    None,         // no shadows
};

struct ShadowMethod {
    MethodKind kind = MethodKind::Wedges;
    int samples = 0;      // hh:N and exact:N: light samples per light
    bool falloff = false; // wedges:falloff: s' = 3s^2 - 2s^3 [§4.2]

    std::string name() const; // canonical spelling: "wedges", "wedges:falloff", "hh:128", ...
    bool operator==(const ShadowMethod&) const = default;
};

// Every spelling parse_shadow_method accepts, as the error messages list them.
inline constexpr std::string_view kShadowMethodNames =
    "wedges, wedges:falloff, exact, exact:N, hard, hh:N, pcss or none";

// Every method a menu offers, in menu order (hh and exact at their usual sample counts).
inline constexpr std::string_view kShadowMethodMenu[] = {
    "wedges", "wedges:falloff", "exact", "exact:128", "hard", "hh:64", "hh:256", "pcss", "none"};

// The most light samples hh:N takes (the Heckbert/Herf pass's own limit).
inline constexpr int kMaxHhSamples = 4096;

// Parses one method name (case-sensitive, no surrounding spaces). hh:N takes a decimal N in
// [1, max_hh_samples]; a tool may allow fewer samples than the pass can take. exact is exact:128;
// exact:N takes a multiple of 32 in [32, 256]. Errors are
// InvalidArgument and quote the bad string.
Result<ShadowMethod> parse_shadow_method(std::string_view text, int max_hh_samples = kMaxHhSamples);

} // namespace penumbra::shadow
