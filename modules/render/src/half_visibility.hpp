// Visibility at half resolution (RendererOptions::half_res_visibility): the scene depth reduced
// to half size (the nearest of each 2x2, half_depth.frag), the visibility pass run against it
// into a half-size LI array, and each layer the shading reads upsampled into the full-size one
// by nearest depth (li_upsample.frag). Any visibility pass runs unchanged: it sees a smaller
// depth, LI array and viewport.
#pragma once

#include "penumbra/gpu/framebuffer.hpp"
#include "penumbra/gpu/shader_library.hpp"
#include "penumbra/gpu/texture.hpp"
#include "penumbra/gpu/vertex_array.hpp"

#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <vector>

namespace penumbra::render {

// One framebuffer per layer of an LI array, each with `depth` attached: the visibility passes get
// the hardware depth test against the pre-pass (a layered colour attachment cannot be combined
// with a non-layered depth texture).
std::vector<gpu::Framebuffer> li_layer_framebuffers(const gpu::Texture& li,
                                                    const gpu::Texture& depth);

class HalfVisibility {
public:
    static Result<std::unique_ptr<HalfVisibility>> create(gpu::ShaderLibrary& shaders);
    // Targets for a full-size frame whose LI array is `full_li` (half its size, rounded up).
    void resize(const gpu::Texture& full_li);
    int width() const { return width_; }
    int height() const { return height_; }
    // Fills the half-size depth from the full-size pre-pass depth (not attached to the bound
    // framebuffer).
    void downsample(gpu::ShaderLibrary& shaders, const gpu::Texture& depth);
    const gpu::Texture& depth() const { return depth_; }
    gpu::Texture& li() { return li_; }
    std::span<gpu::Framebuffer> li_fbos() { return li_fbos_; }
    // Upsamples the given LI layers into `full_li` (resize()'s), the frame uniforms of the
    // full-size frame bound: one draw per eight layers, each a colour target.
    void upsample(gpu::ShaderLibrary& shaders, const gpu::Texture& full_li,
                  const gpu::Texture& full_depth, std::span<const int> layers);

private:
    struct Upsampler {
        gpu::ProgramHandle program; // UPSAMPLE_LAYERS compiled in
        gpu::Framebuffer fbo;       // those layers of the full-size array
        bool failed = false;
    };
    gpu::ProgramHandle downsample_;
    std::map<uint32_t, Upsampler> upsample_; // by layer mask (bit k: layer k)
    gpu::VertexArray empty_;
    gpu::Texture depth_, li_;
    gpu::Framebuffer depth_fbo_;
    std::vector<gpu::Framebuffer> li_fbos_;
    unsigned full_li_ = 0;
    int width_ = 0, height_ = 0;
};

} // namespace penumbra::render
