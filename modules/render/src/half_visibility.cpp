#include "half_visibility.hpp"

#include "penumbra/core/log.hpp"
#include "penumbra/gpu/gl.hpp"
#include "penumbra/render/frame_uniforms.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace penumbra::render {

std::vector<gpu::Framebuffer> li_layer_framebuffers(const gpu::Texture& li,
                                                    const gpu::Texture& depth) {
    std::vector<gpu::Framebuffer> fbos;
    for (int layer = 0; layer < kLiLayers; ++layer) {
        auto fbo = gpu::Framebuffer::create();
        fbo.attach_color_layer(0, li, layer);
        fbo.attach_depth(depth);
        if (auto s = fbo.check(); !s) log::error("render", "{}", s.error().message);
        fbos.push_back(std::move(fbo));
    }
    return fbos;
}

Result<std::unique_ptr<HalfVisibility>> HalfVisibility::create(gpu::ShaderLibrary& shaders) {
    auto d = shaders.load("half_depth", {"fullscreen.vert", "half_depth.frag"});
    if (!d) return d.error();
    auto h = std::make_unique<HalfVisibility>();
    h->downsample_ = *d;
    h->empty_ = gpu::VertexArray::create();
    return h;
}

void HalfVisibility::resize(const gpu::Texture& full_li) {
    const int w = std::max((full_li.width() + 1) / 2, 1),
              h = std::max((full_li.height() + 1) / 2, 1);
    if (w == width_ && h == height_ && depth_ && full_li_ == full_li.id()) return;
    width_ = w, height_ = h, full_li_ = full_li.id();
    for (auto& [key, entry] : upsample_)
        entry.fbo = {}; // they hold the old array's layers
    // With stencil, as the full-size depth: the hard-volume reference counts in it.
    depth_ = gpu::Texture::create_2d(GL_DEPTH32F_STENCIL8, w, h);
    depth_.set_filter(GL_NEAREST, GL_NEAREST);
    glTextureParameteri(depth_.id(), GL_DEPTH_STENCIL_TEXTURE_MODE, GL_DEPTH_COMPONENT);
    li_ = gpu::Texture::create_2d_array(GL_R32F, w, h, kLiLayers);
    li_.set_filter(GL_LINEAR, GL_LINEAR); // the upsampler's bilinear fetch (passes texelFetch)
    glTextureParameteri(li_.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(li_.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTextureParameteri(depth_.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(depth_.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    depth_fbo_ = gpu::Framebuffer::create();
    depth_fbo_.attach_depth(depth_);
    li_fbos_ = li_layer_framebuffers(li_, depth_);
}

void HalfVisibility::downsample(gpu::ShaderLibrary& shaders, const gpu::Texture& depth) {
    depth_fbo_.bind_and_viewport();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glDisable(GL_STENCIL_TEST);
    shaders.get(downsample_).use();
    depth.bind(0);
    empty_.bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDepthFunc(GL_GREATER);
}

void HalfVisibility::upsample(gpu::ShaderLibrary& shaders, const gpu::Texture& full_li,
                              const gpu::Texture& full_depth, std::span<const int> layers) {
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glDisable(GL_STENCIL_TEST);
    full_depth.bind(0);
    depth_.bind(1);
    li_.bind(2);
    empty_.bind();
    // Up to kMaxColor layers per draw, each a colour target; the program per layer list.
    for (size_t first = 0; first < layers.size(); first += gpu::Framebuffer::kMaxColor) {
        const auto group = layers.subspan(
            first, std::min<size_t>(gpu::Framebuffer::kMaxColor, layers.size() - first));
        uint32_t mask = 0; // the group's layers: the cache key, no string per frame
        for (int l : group)
            mask |= 1u << uint32_t(l);
        Upsampler& entry = upsample_[mask];
        if (!entry.program.valid() && !entry.failed) {
            std::string name = "li_upsample", list;
            for (int l : group) {
                name += fmt::format("_{}", l);
                list += fmt::format("{}{}", list.empty() ? "" : ",", l);
            }
            auto p = shaders.load(name, {"fullscreen.vert", "li_upsample.frag"},
                                  {fmt::format("UPSAMPLE_COUNT {}", group.size()),
                                   fmt::format("UPSAMPLE_LAYERS {}", list)});
            if (p) {
                entry.program = *p;
            } else {
                log::error("render", "{}", p.error().message);
                entry.failed = true;
            }
        }
        if (!entry.program.valid()) continue;
        if (!entry.fbo) {
            entry.fbo = gpu::Framebuffer::create();
            for (size_t i = 0; i < group.size(); ++i)
                entry.fbo.attach_color_layer(int(i), full_li, group[i]);
        }
        entry.fbo.bind_and_viewport();
        shaders.get(entry.program).use();
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
}

} // namespace penumbra::render
