#include "penumbra/shadow/shadow_method.hpp"

#include "penumbra/core/check.hpp"
#include "penumbra/shadow/volume_pass.hpp"
#include "penumbra/shadow/wedge_pass.hpp"

#include <charconv>

namespace penumbra::shadow {

namespace {

// Method none with LI dumps: every light fully visible in every layer, and the shading reads no
// LI (mode None), so it costs one clear per layer.
class LitPass : public render::VisibilityPass {
public:
    std::string_view name() const override { return "lit"; }
    render::VisibilityMode mode() const override { return render::VisibilityMode::None; }
    void execute(render::FrameContext& ctx) override {
        for (auto& fbo : ctx.li_fbos) {
            fbo.bind_and_viewport();
            fbo.clear_color(0, glm::vec4(255.0f));
        }
    }
};

} // namespace

std::string ShadowMethod::name() const {
    switch (kind) {
    case MethodKind::Wedges:
        return falloff ? "wedges:falloff" : "wedges";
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

Result<ShadowMethod> parse_shadow_method(std::string_view text, int max_hh_samples) {
    if (text == "wedges") return ShadowMethod{.kind = MethodKind::Wedges};
    if (text == "wedges:falloff") return ShadowMethod{.kind = MethodKind::Wedges, .falloff = true};
    if (text == "hard") return ShadowMethod{.kind = MethodKind::Hard};
    if (text == "pcss") return ShadowMethod{.kind = MethodKind::Pcss};
    if (text == "none") return ShadowMethod{.kind = MethodKind::None};
    if (text.starts_with("hh:")) {
        // from_chars takes no sign, spaces or base prefix: "hh:+4", "hh: 4" and "hh:0x4" fail.
        const std::string_view n = text.substr(3);
        int samples = 0;
        auto [ptr, ec] = std::from_chars(n.data(), n.data() + n.size(), samples);
        if (ec != std::errc{} || ptr != n.data() + n.size() || samples < 1 ||
            samples > max_hh_samples)
            return Error::make(Errc::InvalidArgument,
                               "method '{}': hh:N needs a sample count N in 1..{}", text,
                               max_hh_samples);
        return ShadowMethod{.kind = MethodKind::HeckbertHerf, .samples = samples};
    }
    return Error::make(Errc::InvalidArgument, "unknown shadow method '{}' (expected {})", text,
                       kShadowMethodNames);
}

ShadowMethodSetup::~ShadowMethodSetup() {
    if (renderer_ && pass_ && renderer_->visibility_pass() == pass_.get())
        renderer_->set_visibility_pass(nullptr);
}

double ShadowMethodSetup::upload_ms() const {
    if (method_.kind == MethodKind::Wedges)
        return static_cast<const WedgeLiPass*>(pass_.get())->upload_ms();
    return 0.0;
}

Result<std::unique_ptr<ShadowMethodSetup>> configure_shadow_method(const ShadowMethod& method,
                                                                   ShadowSystem& shadows,
                                                                   render::Renderer& renderer,
                                                                   const MethodOptions& options) {
    std::unique_ptr<ShadowMethodSetup> setup(new ShadowMethodSetup());
    setup->method_ = method;
    setup->renderer_ = &renderer;
    auto& s = shadows.settings();
    s.build_wedges = method.kind == MethodKind::Wedges;
    s.build_volumes = method.kind == MethodKind::Hard;
    switch (method.kind) {
    case MethodKind::Wedges:
        if (method.falloff) s.falloff = true;
        setup->pass_ = std::make_unique<WedgeLiPass>(shadows);
        setup->needs_update_ = true;
        break;
    case MethodKind::Hard:
        setup->pass_ = std::make_unique<VolumeLiPass>(shadows);
        setup->needs_update_ = true;
        break;
    case MethodKind::HeckbertHerf:
        PENUMBRA_CHECK(method.samples >= 1 && uint32_t(method.samples) <= HhOptions::kMaxSamples,
                       "hh:N needs 1 <= N <= HhOptions::kMaxSamples (parse_shadow_method checks)");
        setup->pass_ = std::make_unique<HeckbertHerfPass>(
            HhOptions{.samples = uint32_t(method.samples), .li_mode = s.li_mode});
        break;
    case MethodKind::Pcss: {
        PcssOptions pcss = options.pcss;
        pcss.li_mode = s.li_mode;
        setup->pass_ = std::make_unique<PcssLiPass>(pcss);
        break;
    }
    case MethodKind::None:
        if (options.lit_li) setup->pass_ = std::make_unique<LitPass>();
        break;
    }
    renderer.set_visibility_pass(setup->pass_.get());
    return setup;
}

} // namespace penumbra::shadow
