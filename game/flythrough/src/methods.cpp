#include "methods.hpp"

namespace penumbra::flythrough {

Result<Method> parse_method(std::string_view text) {
    return shadow::parse_shadow_method(text, kMaxHhSamples);
}

Result<std::unique_ptr<MethodSetup>> configure_method(const Method& method,
                                                      shadow::ShadowSystem& shadows,
                                                      render::Renderer& renderer, bool lit_li) {
    // The pass's LI mode follows shadows.settings().li_mode; pcss keeps the pass's defaults.
    return shadow::configure_shadow_method(method, shadows, renderer, {.lit_li = lit_li});
}

} // namespace penumbra::flythrough
