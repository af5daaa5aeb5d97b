#include "methods.hpp"

namespace penumbra::flythrough {

Result<Method> parse_method(std::string_view text) {
    return shadow::parse_shadow_method(text, kMaxHhSamples);
}

} // namespace penumbra::flythrough
