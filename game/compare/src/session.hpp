// One scene in one headless GL context, rendered with any shadow method: the shared core of the
// comparison table, the PCSS sweep and the paper figures. A method is named as on the command
// line and parsed by penumbra/shadow/shadow_method.hpp ("wedges", "wedges:falloff", "hard",
// "hh:N", "pcss", "none") and configured by FramePipeline::set_method; each render returns the LI
// layers in [0,1] (lights first, the 255/n mix last) and, when timed, the median frame and
// shadow-pass milliseconds.
#pragma once

#include "penumbra/scene/scene_file.hpp"

#include "penumbra/app/app.hpp"
#include "penumbra/core/image.hpp"
#include "penumbra/pipeline/frame_pipeline.hpp"
#include "penumbra/render/renderer.hpp"
#include "penumbra/shadow/pcss_pass.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace penumbra::compare {

// The PCSS parameters the sweep picked (README "PCSS tuning"); what `pcss` means by default.
shadow::PcssOptions tuned_pcss();

struct MethodConfig {
    shadow::PcssOptions pcss = tuned_pcss();
    bool corner_wedges = true; // WedgeOptions::corner_wedges (Fig. 7 turns it off)
    int frames = 3;            // timed frames after one warm-up; 0 = one untimed frame
    bool read_color = false;   // also read back the shaded frame
};

struct Rendered {
    std::string method;
    std::vector<std::vector<float>> li; // per layer in [0,1]: lights..., mix last
    Image8 color;                       // when MethodConfig::read_color
    double frame_ms = 0.0, shadow_ms = 0.0;
};

struct SessionDesc {
    std::filesystem::path scene;
    std::string camera = "main";
    int width = 512, height = 512;
    scene::SceneOverrides overrides;
};

class Session {
public:
    static Result<std::unique_ptr<Session>> create(const SessionDesc& desc);

    // Unknown method names are InvalidArgument (the message quotes the name and lists the valid
    // ones). `none` renders fully lit LI layers.
    Result<Rendered> render(const std::string& method, const MethodConfig& config = {});

    // Pixels with a surface (from the last render's depth).
    const std::vector<uint8_t>& mask() const { return mask_; }
    int width() const { return desc_.width; }
    int height() const { return desc_.height; }
    std::string renderer_string();

private:
    Session() = default;
    SessionDesc desc_;
    std::unique_ptr<app::App> app_;
    std::unique_ptr<render::Renderer> renderer_;
    scene::LoadedScene scene_;
    scene::CameraView view_;
    std::unique_ptr<pipeline::FramePipeline> frame_;
    std::vector<uint8_t> mask_;
};

// Layer names: light<k>, mix last.
std::string layer_name(size_t layer, size_t layers);

} // namespace penumbra::compare
