// The backdrop (RendererOptions::sky): a full-screen triangle at depth 0 drawn with depth EQUAL
// after shading, so it fills exactly the pixels no geometry covered.
#pragma once

#include "penumbra/gpu/shader_library.hpp"
#include "penumbra/gpu/vertex_array.hpp"
#include "penumbra/render/renderer.hpp"

namespace penumbra::render {

class SkyPass {
public:
    static Result<std::unique_ptr<SkyPass>> create(gpu::ShaderLibrary& shaders);
    // Into the bound frame target (sRGB on), the frame uniforms bound.
    void draw(gpu::ShaderLibrary& shaders, const Sky& sky) const;

private:
    gpu::ProgramHandle program_;
    gpu::VertexArray empty_;
};

} // namespace penumbra::render
