// The one place that turns a shadow method name into renderer + ShadowSystem configuration:
// "wedges | hard | hh:N | pcss | none". Every runner mode (single run, sweeps, suite) goes
// through configure_method(), so a new method is one branch here.
#pragma once

#include "penumbra/core/error.hpp"
#include "penumbra/render/renderer.hpp"
#include "penumbra/shadow/shadow_system.hpp"

#include <memory>
#include <string>
#include <string_view>

namespace penumbra::flythrough {

enum class MethodKind { Wedges, Hard, HeckbertHerf, Pcss, None };

struct Method {
    MethodKind kind = MethodKind::Wedges;
    int samples = 0;          // hh:N light samples
    std::string name() const; // canonical spelling: "wedges", "hh:128", ...
};

// Parses "wedges", "hard", "hh:N" (1 <= N <= 1024), "pcss" or "none".
Result<Method> parse_method(std::string_view text);

// The passes of one configured method; plugged into the renderer by configure_method and
// unplugged on destruction. `shadowed` says whether ShadowSystem::update must run per frame.
class MethodSetup {
public:
    virtual ~MethodSetup();
    bool shadowed() const { return shadowed_; }
    const Method& method() const { return method_; }
    double upload_ms() const; // the method's own CPU upload time this frame (0 if none)

protected:
    friend Result<std::unique_ptr<MethodSetup>>
    configure_method(const Method&, shadow::ShadowSystem&, render::Renderer&, bool);
    MethodSetup() = default;
    Method method_;
    bool shadowed_ = false;
    render::Renderer* renderer_ = nullptr;
    std::unique_ptr<render::VisibilityPass> pass_;
};

// Sets the renderer's visibility pass and the ShadowSystem's build switches for `method`.
// `lit_li` (for --dump-li): with method none, still fill every LI layer with 255 so the dump
// reads "fully lit". Methods whose passes do not exist yet return Errc::Unsupported.
Result<std::unique_ptr<MethodSetup>> configure_method(const Method& method,
                                                      shadow::ShadowSystem& shadows,
                                                      render::Renderer& renderer,
                                                      bool lit_li = false);

} // namespace penumbra::flythrough
