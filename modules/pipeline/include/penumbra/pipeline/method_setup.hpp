// A parsed shadow method (penumbra/shadow/method.hpp) made real: the renderer's visibility pass
// plus the shadow system's build switches. The one configure step every executable goes
// through (via FramePipeline::set_method), so a new method is one enum value, one parse branch
// and one branch here. Configuring creates passes; their GL resources are made on first execute.
#pragma once

#include "penumbra/core/error.hpp"
#include "penumbra/render/render_pass.hpp"
#include "penumbra/render/renderer.hpp"
#include "penumbra/shadow/exact_pass.hpp"
#include "penumbra/shadow/method.hpp"
#include "penumbra/shadow/pcss_pass.hpp"
#include "penumbra/shadow/shadow_system.hpp"
#include "penumbra/shadow/wedge_pass.hpp"

#include <memory>

namespace penumbra::pipeline {

// Per-tool knobs of the passes. The LI mode is not here: every pass writes the layers
// ShadowSystem::li().mode asks for, so all methods fill the same layers.
struct MethodOptions {
    shadow::PcssOptions pcss = {};            // pcss's parameters (li_mode replaced by li().mode)
    shadow::WedgePassOptions wedge_pass = {}; // the wedges' fill switches
    shadow::ExactPassOptions exact_pass = {}; // exact's list store
    bool exact_clip_quads = true;       // exact's hard count from quads cut to the receivers' box
    bool exact_dihedral_pieces = false; // exact's hulls cut to their dihedral pieces
    bool lit_li = false; // none: still fill every LI layer with 255 (LI dumps read "fully lit")
};

// The pass of one configured method, plugged into the renderer by configure_shadow_method and
// unplugged on destruction (if still plugged). Outlive neither the renderer nor the ShadowSystem.
class MethodSetup {
public:
    ~MethodSetup();
    MethodSetup(const MethodSetup&) = delete;
    MethodSetup& operator=(const MethodSetup&) = delete;

    const shadow::ShadowMethod& method() const { return method_; }
    // Whether ShadowSystem::update must run each frame: wedges and hard read its FrameShadows;
    // hh and pcss read the renderer's meshes themselves.
    bool needs_shadow_update() const { return needs_update_; }
    render::VisibilityPass* pass() const { return pass_.get(); } // null for none without lit_li
    double upload_ms() const; // the pass's own CPU upload time last frame (0 if none)
    // exact: the largest light's list entries, read back from the frame before (0 otherwise).
    uint32_t list_nodes() const;

private:
    friend Result<std::unique_ptr<MethodSetup>> configure_shadow_method(const shadow::ShadowMethod&,
                                                                        shadow::ShadowSystem&,
                                                                        render::Renderer&,
                                                                        const MethodOptions&);
    MethodSetup() = default;

    shadow::ShadowMethod method_;
    bool needs_update_ = false;
    render::Renderer* renderer_ = nullptr;
    std::unique_ptr<render::VisibilityPass> pass_;
};

// Sets `shadows`' build switches for `method` (wedges:falloff also turns the falloff on; plain
// wedges leaves it as the caller set it), creates its pass and makes it the renderer's
// visibility pass.
Result<std::unique_ptr<MethodSetup>> configure_shadow_method(const shadow::ShadowMethod& method,
                                                             shadow::ShadowSystem& shadows,
                                                             render::Renderer& renderer,
                                                             const MethodOptions& options = {});

} // namespace penumbra::pipeline
