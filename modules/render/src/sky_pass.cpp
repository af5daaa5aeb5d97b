#include "sky_pass.hpp"

#include "penumbra/gpu/gl.hpp"

namespace penumbra::render {

Result<std::unique_ptr<SkyPass>> SkyPass::create(gpu::ShaderLibrary& shaders) {
    auto program = shaders.load("sky", {"fullscreen.vert", "sky.frag"});
    if (!program) return program.error();
    auto pass = std::make_unique<SkyPass>();
    pass->program_ = *program;
    pass->empty_ = gpu::VertexArray::create();
    return pass;
}

void SkyPass::draw(gpu::ShaderLibrary& shaders, const Sky& sky) const {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_EQUAL); // fullscreen.vert puts the triangle at depth 0, the clear value
    glDepthMask(GL_FALSE);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    const gpu::Program& p = shaders.get(program_);
    p.use();
    p.set("u_zenith", sky.zenith);
    p.set("u_horizon", sky.horizon);
    p.set("u_nadir", sky.nadir);
    p.set("u_stars", sky.stars);
    empty_.bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

} // namespace penumbra::render
