#include "penumbra/pipeline/method_setup.hpp"

#include "penumbra/core/check.hpp"
#include "penumbra/shadow/exact_pass.hpp"
#include "penumbra/shadow/hh_pass.hpp"
#include "penumbra/shadow/volume_pass.hpp"
#include "penumbra/shadow/wedge_pass.hpp"

namespace penumbra::pipeline {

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

MethodSetup::~MethodSetup() {
    if (renderer_ && pass_ && renderer_->visibility_pass() == pass_.get())
        renderer_->set_visibility_pass(nullptr);
}

double MethodSetup::upload_ms() const {
    if (method_.kind == shadow::MethodKind::Wedges)
        return static_cast<const shadow::WedgeLiPass*>(pass_.get())->upload_ms();
    if (method_.kind == shadow::MethodKind::Exact)
        return static_cast<const shadow::ExactLiPass*>(pass_.get())->stats().upload_ms;
    return 0.0;
}

uint32_t MethodSetup::list_nodes() const {
    if (method_.kind != shadow::MethodKind::Exact) return 0;
    return static_cast<const shadow::ExactLiPass*>(pass_.get())->stats().list_nodes;
}

Result<std::unique_ptr<MethodSetup>> configure_shadow_method(const shadow::ShadowMethod& method,
                                                             shadow::ShadowSystem& shadows,
                                                             render::Renderer& renderer,
                                                             const MethodOptions& options) {
    using shadow::MethodKind;
    std::unique_ptr<MethodSetup> setup(new MethodSetup());
    setup->method_ = method;
    setup->renderer_ = &renderer;
    auto& build = shadows.settings();
    auto& li = shadows.li();
    // exact counts its hard part with the edge wedges' quads: it builds wedges too.
    build.build_wedges = method.kind == MethodKind::Wedges || method.kind == MethodKind::Exact;
    build.build_exact = method.kind == MethodKind::Exact;
    build.clip_quads = method.kind == MethodKind::Exact && options.exact_clip_quads;
    build.exact_dihedral_pieces = options.exact_dihedral_pieces;
    build.build_volumes = method.kind == MethodKind::Hard;
    switch (method.kind) {
    case MethodKind::Wedges:
        if (method.falloff) li.falloff = true;
        {
            auto pass = std::make_unique<shadow::WedgeLiPass>(shadows.frame(), shadows.li());
            pass->options() = options.wedge_pass;
            setup->pass_ = std::move(pass);
            setup->needs_update_ = true;
            break;
        }
    case MethodKind::Exact:
        PENUMBRA_CHECK(method.samples >= shadow::kExactMinSamples &&
                           method.samples <= shadow::kExactMaxSamples && method.samples % 32 == 0,
                       "exact:N needs a multiple of 32 in range (parse_shadow_method checks)");
        li.exact_samples = method.samples;
        setup->pass_ = std::make_unique<shadow::ExactLiPass>(shadows.frame(), shadows.li(),
                                                             options.exact_pass);
        setup->needs_update_ = true;
        break;
    case MethodKind::Hard:
        setup->pass_ = std::make_unique<shadow::VolumeLiPass>(shadows.frame(), shadows.li());
        setup->needs_update_ = true;
        break;
    case MethodKind::HeckbertHerf:
        PENUMBRA_CHECK(method.samples >= 1 && method.samples <= shadow::kMaxHhSamples,
                       "hh:N needs 1 <= N <= kMaxHhSamples (parse_shadow_method checks)");
        setup->pass_ = std::make_unique<shadow::HeckbertHerfPass>(
            shadow::HhOptions{.samples = uint32_t(method.samples), .li_mode = li.mode});
        break;
    case MethodKind::Pcss: {
        shadow::PcssOptions pcss = options.pcss;
        pcss.li_mode = li.mode;
        setup->pass_ = std::make_unique<shadow::PcssLiPass>(pcss);
        break;
    }
    case MethodKind::None:
        if (options.lit_li) setup->pass_ = std::make_unique<LitPass>();
        break;
    }
    renderer.set_visibility_pass(setup->pass_.get());
    return setup;
}

} // namespace penumbra::pipeline
