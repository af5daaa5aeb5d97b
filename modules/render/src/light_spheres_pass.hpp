// The lights' emissive spheres and halos (RendererOptions::light_spheres), drawn after shading
// with depth test and writes against the scene (the halo blends additively without writes).
#pragma once

#include "penumbra/gpu/buffer.hpp"
#include "penumbra/gpu/shader_library.hpp"
#include "penumbra/gpu/vertex_array.hpp"
#include "penumbra/render/renderer.hpp"

#include <span>

namespace penumbra::render {

class LightSpheresPass {
public:
    static Result<std::unique_ptr<LightSpheresPass>> create(gpu::ShaderLibrary& shaders);
    // Into the bound frame target (sRGB on), the frame uniforms bound.
    void draw(gpu::ShaderLibrary& shaders, std::span<const scene::FrameLight> lights,
              const LightSpheres& options) const;

private:
    gpu::ProgramHandle program_;
    gpu::Buffer positions_, indices_;
    gpu::VertexArray sphere_, empty_;
    int index_count_ = 0;
};

} // namespace penumbra::render
