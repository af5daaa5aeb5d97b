#include "methods.hpp"

#include "penumbra/shadow/hh_pass.hpp"
#include "penumbra/shadow/pcss_pass.hpp"
#include "penumbra/shadow/volume_pass.hpp"
#include "penumbra/shadow/wedge_pass.hpp"

#include <charconv>

namespace penumbra::flythrough {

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

std::string Method::name() const {
    switch (kind) {
    case MethodKind::Wedges:
        return "wedges";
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

Result<Method> parse_method(std::string_view text) {
    if (text == "wedges") return Method{MethodKind::Wedges, 0};
    if (text == "hard") return Method{MethodKind::Hard, 0};
    if (text == "pcss") return Method{MethodKind::Pcss, 0};
    if (text == "none") return Method{MethodKind::None, 0};
    if (text.starts_with("hh:")) {
        std::string_view n = text.substr(3);
        int samples = 0;
        auto [ptr, ec] = std::from_chars(n.data(), n.data() + n.size(), samples);
        if (ec != std::errc{} || ptr != n.data() + n.size() || samples < 1 || samples > 1024)
            return Error::make(Errc::InvalidArgument,
                               "method '{}': hh:N needs a sample count N in 1..1024", text);
        return Method{MethodKind::HeckbertHerf, samples};
    }
    return Error::make(Errc::InvalidArgument,
                       "unknown shadow method '{}' (expected wedges, hard, hh:N, pcss or none)",
                       text);
}

MethodSetup::~MethodSetup() {
    if (renderer_ && renderer_->visibility_pass() == pass_.get())
        renderer_->set_visibility_pass(nullptr);
}

double MethodSetup::upload_ms() const {
    if (method_.kind == MethodKind::Wedges)
        return static_cast<const shadow::WedgeLiPass*>(pass_.get())->upload_ms();
    return 0.0;
}

Result<std::unique_ptr<MethodSetup>> configure_method(const Method& method,
                                                      shadow::ShadowSystem& shadows,
                                                      render::Renderer& renderer, bool lit_li) {
    std::unique_ptr<MethodSetup> setup(new MethodSetup());
    setup->method_ = method;
    setup->renderer_ = &renderer;
    auto& s = shadows.settings();
    switch (method.kind) {
    case MethodKind::Wedges:
        s.build_wedges = true;
        s.build_volumes = false;
        setup->pass_ = std::make_unique<shadow::WedgeLiPass>(shadows);
        setup->shadowed_ = true;
        break;
    case MethodKind::Hard:
        s.build_wedges = false;
        s.build_volumes = true;
        setup->pass_ = std::make_unique<shadow::VolumeLiPass>(shadows);
        setup->shadowed_ = true;
        break;
    case MethodKind::HeckbertHerf: // the in-engine reference (modules/shadow/gpu/hh_pass.hpp)
        s.build_wedges = false;
        s.build_volumes = false;
        setup->pass_ = std::make_unique<shadow::HeckbertHerfPass>(
            shadow::HhOptions{.samples = uint32_t(method.samples), .li_mode = s.li_mode});
        setup->shadowed_ = false; // reads the renderer's meshes itself
        break;
    case MethodKind::Pcss: // cube-map PCSS (modules/shadow/gpu/pcss_pass.hpp)
        s.build_wedges = false;
        s.build_volumes = false;
        setup->pass_ =
            std::make_unique<shadow::PcssLiPass>(shadow::PcssOptions{.li_mode = s.li_mode});
        setup->shadowed_ = false;
        break;
    case MethodKind::None:
        s.build_wedges = false;
        s.build_volumes = false;
        if (lit_li) setup->pass_ = std::make_unique<LitPass>();
        setup->shadowed_ = false;
        break;
    }
    renderer.set_visibility_pass(setup->pass_.get());
    return setup;
}

} // namespace penumbra::flythrough
