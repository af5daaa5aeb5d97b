// Method names to values and back.
#include "penumbra/shadow/method.hpp"

#include "penumbra/shadow/exact.hpp"

#include <charconv>

namespace penumbra::shadow {

std::string ShadowMethod::name() const {
    switch (kind) {
    case MethodKind::Wedges:
        return falloff ? "wedges:falloff" : "wedges";
    case MethodKind::Exact:
        return samples == kExactDefaultSamples ? "exact" : "exact:" + std::to_string(samples);
    case MethodKind::Hard:
        return "hard";
    case MethodKind::HeckbertHerf:
        return "hh:" + std::to_string(samples);
    case MethodKind::Pcss:
        return "pcss";
    case MethodKind::None:
        return "none";
    }
    return "?";
}

namespace {

// A decimal count: from_chars takes no sign, spaces or base prefix, so "hh:+4", "hh: 4" and
// "hh:0x4" fail.
bool parse_count(std::string_view n, int& value) {
    auto [ptr, ec] = std::from_chars(n.data(), n.data() + n.size(), value);
    return ec == std::errc{} && ptr == n.data() + n.size();
}

} // namespace

Result<ShadowMethod> parse_shadow_method(std::string_view text, int max_hh_samples) {
    if (text == "wedges") return ShadowMethod{.kind = MethodKind::Wedges};
    if (text == "wedges:falloff") return ShadowMethod{.kind = MethodKind::Wedges, .falloff = true};
    if (text == "hard") return ShadowMethod{.kind = MethodKind::Hard};
    if (text == "pcss") return ShadowMethod{.kind = MethodKind::Pcss};
    if (text == "none") return ShadowMethod{.kind = MethodKind::None};
    if (text == "exact")
        return ShadowMethod{.kind = MethodKind::Exact, .samples = kExactDefaultSamples};
    if (text.starts_with("exact:")) {
        int samples = 0;
        if (!parse_count(text.substr(6), samples) || samples < kExactMinSamples ||
            samples > kExactMaxSamples || samples % 32 != 0)
            return Error::make(Errc::InvalidArgument,
                               "method '{}': exact:N needs a multiple of 32 in {}..{}", text,
                               kExactMinSamples, kExactMaxSamples);
        return ShadowMethod{.kind = MethodKind::Exact, .samples = samples};
    }
    if (text.starts_with("hh:")) {
        int samples = 0;
        if (!parse_count(text.substr(3), samples) || samples < 1 || samples > max_hh_samples)
            return Error::make(Errc::InvalidArgument,
                               "method '{}': hh:N needs a sample count N in 1..{}", text,
                               max_hh_samples);
        return ShadowMethod{.kind = MethodKind::HeckbertHerf, .samples = samples};
    }
    return Error::make(Errc::InvalidArgument, "unknown shadow method '{}' (expected {})", text,
                       kShadowMethodNames);
}

} // namespace penumbra::shadow
