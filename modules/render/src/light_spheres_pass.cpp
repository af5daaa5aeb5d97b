#include "light_spheres_pass.hpp"

#include "penumbra/gpu/gl.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace penumbra::render {
namespace {

// A unit UV sphere, counter-clockwise seen from outside.
void unit_sphere(int stacks, int slices, std::vector<glm::vec3>& pos, std::vector<uint32_t>& idx) {
    const float pi = 3.14159265f;
    for (int i = 0; i <= stacks; ++i) {
        const float phi = pi * float(i) / float(stacks);
        for (int j = 0; j <= slices; ++j) {
            const float th = 2.0f * pi * float(j) / float(slices);
            pos.push_back(
                {std::sin(phi) * std::cos(th), std::cos(phi), std::sin(phi) * std::sin(th)});
        }
    }
    const auto at = [&](int i, int j) { return uint32_t(i * (slices + 1) + j); };
    for (int i = 0; i < stacks; ++i)
        for (int j = 0; j < slices; ++j)
            idx.insert(idx.end(), {at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i, j),
                                   at(i + 1, j + 1), at(i + 1, j)});
}

} // namespace

Result<std::unique_ptr<LightSpheresPass>> LightSpheresPass::create(gpu::ShaderLibrary& shaders) {
    auto program = shaders.load("light_sphere", {"light_sphere.vert", "light_sphere.frag"});
    if (!program) return program.error();
    auto pass = std::make_unique<LightSpheresPass>();
    pass->program_ = *program;
    std::vector<glm::vec3> pos;
    std::vector<uint32_t> idx;
    unit_sphere(12, 20, pos, idx);
    pass->positions_ = gpu::Buffer::create(std::span<const glm::vec3>(pos));
    pass->indices_ = gpu::Buffer::create(std::span<const uint32_t>(idx));
    pass->index_count_ = int(idx.size());
    pass->sphere_ = gpu::VertexArray::create();
    pass->sphere_.attribute(0, 0, 3, GL_FLOAT);
    pass->sphere_.vertex_buffer(0, pass->positions_, 0, sizeof(glm::vec3));
    pass->sphere_.index_buffer(pass->indices_);
    pass->empty_ = gpu::VertexArray::create();
    return pass;
}

void LightSpheresPass::draw(gpu::ShaderLibrary& shaders, std::span<const scene::FrameLight> lights,
                            const LightSpheres& o) const {
    const gpu::Program& p = shaders.get(program_);
    p.use();
    p.set("u_glow_size", std::max(o.glow_size, 1.0f));
    p.set("u_glow_strength", o.glow_strength);
    auto colour = [](const scene::FrameLight& l) {
        const float peak = std::max({l.color.r, l.color.g, l.color.b, 1e-6f});
        return l.color / peak;
    };
    auto sphere = [&](const scene::FrameLight& l) {
        return glm::vec4(l.position, std::max(l.radius, o.min_radius));
    };
    // Spheres: opaque, occluded by the scene and occluding what the overlays draw later.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    p.set("u_glow", false);
    sphere_.bind();
    for (const auto& l : lights) {
        if (sphere(l).w <= 0.0f) continue;
        p.set("u_sphere", sphere(l));
        p.set("u_color", colour(l));
        glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
    }
    glDisable(GL_CULL_FACE);
    if (o.glow_size <= 1.0f && o.highlight < 0) return;
    // Halos: added, tested against the scene but not written, so they never hide anything.
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    p.set("u_glow", true);
    empty_.bind();
    for (size_t i = 0; i < lights.size(); ++i) {
        const bool picked = int(i) == o.highlight;
        if (sphere(lights[i]).w <= 0.0f || (!picked && o.glow_size <= 1.0f)) continue;
        p.set("u_sphere", sphere(lights[i]));
        p.set("u_color", picked ? glm::vec3(1.0f) : colour(lights[i]));
        p.set("u_glow_size", std::max(picked ? 1.6f : o.glow_size, 1.0f));
        p.set("u_glow_strength", picked ? 0.9f : o.glow_strength);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
}

} // namespace penumbra::render
