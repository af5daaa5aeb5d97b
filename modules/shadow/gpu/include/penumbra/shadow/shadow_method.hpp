// Shadow methods by name: the one place a method string ("wedges", "wedges:falloff", "hard",
// "hh:N", "pcss", "none") becomes a ShadowMethod value, and a ShadowMethod becomes the renderer's
// visibility pass plus the ShadowSystem's build switches. penumbra-flythrough and
// penumbra-compare both go through here, so a new method is one enum value, one parse branch and
// one configure branch. Parsing needs no GL; configuring creates passes (their GL resources are
// made on first execute).
#pragma once

#include "penumbra/core/error.hpp"
#include "penumbra/render/render_pass.hpp"
#include "penumbra/render/renderer.hpp"
#include "penumbra/shadow/hh_pass.hpp"
#include "penumbra/shadow/pcss_pass.hpp"
#include "penumbra/shadow/shadow_system.hpp"

#include <memory>
#include <string>
#include <string_view>

namespace penumbra::shadow {

enum class MethodKind {
    Wedges,       // penumbra wedges (the product) [§4]
    Hard,         // stencil shadow volumes from each light's centre
    HeckbertHerf, // hh:N, the accumulation reference (hh_pass.hpp)
    Pcss,         // cube-map PCSS (pcss_pass.hpp)
    None,         // no shadows
};

struct ShadowMethod {
    MethodKind kind = MethodKind::Wedges;
    int samples = 0;      // hh:N: light samples per light
    bool falloff = false; // wedges:falloff: s' = 3s^2 - 2s^3 [§4.2]

    std::string name() const; // canonical spelling: "wedges", "wedges:falloff", "hh:128", ...
    bool operator==(const ShadowMethod&) const = default;
};

// Every spelling parse_shadow_method accepts, as the error messages list them.
inline constexpr std::string_view kShadowMethodNames =
    "wedges, wedges:falloff, hard, hh:N, pcss or none";

// Parses one method name (exact, case-sensitive, no surrounding spaces). hh:N takes a decimal
// N in [1, max_hh_samples]; a tool may allow fewer samples than the pass can take. Errors are
// InvalidArgument and quote the bad string.
Result<ShadowMethod> parse_shadow_method(std::string_view text,
                                         int max_hh_samples = int(HhOptions::kMaxSamples));

// Per-tool knobs of the passes. The LI mode is not here: every pass writes the layers
// ShadowSettings::li_mode asks for, so all methods fill the same layers.
struct MethodOptions {
    PcssOptions pcss = {}; // pcss's parameters (li_mode replaced by ShadowSettings::li_mode)
    bool lit_li = false;   // none: still fill every LI layer with 255 (LI dumps read "fully lit")
};

// The pass of one configured method, plugged into the renderer by configure_shadow_method and
// unplugged on destruction (if still plugged). Outlive neither the renderer nor the ShadowSystem.
class ShadowMethodSetup {
public:
    ~ShadowMethodSetup();
    ShadowMethodSetup(const ShadowMethodSetup&) = delete;
    ShadowMethodSetup& operator=(const ShadowMethodSetup&) = delete;

    const ShadowMethod& method() const { return method_; }
    // Whether ShadowSystem::update must run each frame: wedges and hard read its FrameShadows;
    // hh and pcss read the renderer's meshes themselves.
    bool needs_shadow_update() const { return needs_update_; }
    render::VisibilityPass* pass() const { return pass_.get(); } // null for none without lit_li
    double upload_ms() const; // the pass's own CPU upload time last frame (0 if none)

private:
    friend Result<std::unique_ptr<ShadowMethodSetup>> configure_shadow_method(const ShadowMethod&,
                                                                              ShadowSystem&,
                                                                              render::Renderer&,
                                                                              const MethodOptions&);
    ShadowMethodSetup() = default;

    ShadowMethod method_;
    bool needs_update_ = false;
    render::Renderer* renderer_ = nullptr;
    std::unique_ptr<render::VisibilityPass> pass_;
};

// Sets `shadows`' build switches for `method` (wedges:falloff also turns falloff on; plain
// wedges leaves it as the caller set it), creates its pass and makes it the renderer's visibility
// pass. Methods whose passes cannot be made here would return Errc::Unsupported; none do today.
Result<std::unique_ptr<ShadowMethodSetup>>
configure_shadow_method(const ShadowMethod& method, ShadowSystem& shadows,
                        render::Renderer& renderer, const MethodOptions& options = {});

} // namespace penumbra::shadow
