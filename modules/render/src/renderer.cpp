// Renderer: reversed-Z (clip control [0,1], depth cleared to 0, GREATER), an sRGB colour target,
// and the LI array the shadow pass writes into.
#include "penumbra/render/renderer.hpp"

#include "half_visibility.hpp"
#include "light_spheres_pass.hpp"
#include "sky_pass.hpp"

#include "penumbra/core/check.hpp"
#include "penumbra/core/clock.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/gpu/gl.hpp"
#include "penumbra/scene/instantiate.hpp"

#include <algorithm>
#include <cstring>

namespace penumbra::render {

Renderer::~Renderer() = default;

Result<std::unique_ptr<Renderer>> Renderer::create(const RendererOptions& options) {
    std::unique_ptr<Renderer> r(new Renderer());
    if (auto s = r->init(options); !s) return s.error();
    return r;
}

Status Renderer::init(const RendererOptions& options) {
    options_ = options;
    gpu::ShaderLibraryOptions so;
    so.hot_reload = options.hot_reload;
    shaders_ = std::make_unique<gpu::ShaderLibrary>(options.shader_dirs, so);
    auto depth = shaders_->load("depth", {"mesh.vert", "depth.frag"});
    if (!depth) return depth.error();
    auto fwd = shaders_->load("forward", {"mesh.vert", "forward.frag"});
    if (!fwd) return fwd.error();
    depth_program_ = *depth;
    forward_program_ = *fwd;
    auto sky = SkyPass::create(*shaders_);
    if (!sky) return sky.error();
    sky_ = std::move(*sky);
    auto spheres = LightSpheresPass::create(*shaders_);
    if (!spheres) return spheres.error();
    light_spheres_ = std::move(*spheres);
    timer_.set_mode(options.timing);
    frame_ubo_ = gpu::Buffer::create(sizeof(FrameUniforms), nullptr);
    white_ = gpu::Texture::create_2d(GL_RGBA8, 1, 1);
    const uint8_t white[4] = {255, 255, 255, 255};
    white_.upload(white, GL_RGBA, GL_UNSIGNED_BYTE);
    glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    resize(options.width, options.height);
    return {};
}

void Renderer::resize(int width, int height) {
    width = std::max(width, 1);
    height = std::max(height, 1);
    if (width == width_ && height == height_ && color_) return;
    width_ = width;
    height_ = height;
    create_targets();
}

void Renderer::create_targets() {
    color_ = gpu::Texture::create_2d(GL_SRGB8_ALPHA8, width_, height_);
    // Depth with stencil: the hard shadow-volume reference counts in the stencil.
    depth_ = gpu::Texture::create_2d(GL_DEPTH32F_STENCIL8, width_, height_);
    depth_.set_filter(GL_NEAREST, GL_NEAREST);
    li_ = gpu::Texture::create_2d_array(GL_R32F, width_, height_, kLiLayers);
    li_.set_filter(GL_NEAREST, GL_NEAREST);
    frame_fbo_ = gpu::Framebuffer::create();
    frame_fbo_.attach_color(0, color_);
    frame_fbo_.attach_depth(depth_);
    if (auto s = frame_fbo_.check(); !s) log::error("render", "{}", s.error().message);
    li_fbos_ = li_layer_framebuffers(li_, depth_);
}

bool Renderer::ensure_half() {
    if (half_) return true;
    if (half_failed_) return false;
    auto h = HalfVisibility::create(*shaders_);
    if (!h) {
        log::error("render", "{} (visibility at full resolution)", h.error().message);
        half_failed_ = true;
        return false;
    }
    half_ = std::move(*h);
    return true;
}

const gpu::Program& Renderer::forward_program(int lights, VisibilityMode vis) {
    const int v = std::clamp(int(vis), 0, 2);
    lights = std::clamp(lights, 0, int(limits::kMaxLights));
    gpu::ProgramHandle& h = forward_variants_[size_t(lights)][size_t(v)];
    if (!h.valid() && !forward_failed_[size_t(lights)][size_t(v)]) {
        auto p = shaders_->load(
            fmt::format("forward_{}_{}", lights, v), {"mesh.vert", "forward.frag"},
            {fmt::format("FORWARD_LIGHTS {}", lights), fmt::format("FORWARD_VIS {}", v)});
        if (p) {
            h = *p;
        } else {
            log::error("render", "{} (shading with the generic program)", p.error().message);
            forward_failed_[size_t(lights)][size_t(v)] = true;
        }
    }
    return shaders_->get(h.valid() ? h : forward_program_);
}

void Renderer::draw_meshes(const gpu::Program& program, bool with_materials) {
    // World-space triangles are counter-clockwise seen from their front even under mirrored
    // nodes (WorldGeometry::mirrored), so one front-face rule holds for every mesh.
    glFrontFace(GL_CCW);
    glCullFace(GL_BACK);
    for (const auto& [e, m] : scene_.meshes()) {
        if (m.index_count == 0) continue;
        const bool two_sided = m.double_sided || !options_.cull_single_sided;
        if (two_sided)
            glDisable(GL_CULL_FACE);
        else
            glEnable(GL_CULL_FACE);
        if (with_materials) {
            program.set("u_two_sided", two_sided);
            program.set("u_rim", m.rim);
            const assets::Material* mat = m.material;
            program.set("u_base_color", mat ? mat->base_color : glm::vec4(0.8f, 0.8f, 0.8f, 1.0f));
            program.set("u_emissive", mat ? mat->emissive : glm::vec3(0.0f));
            program.set("u_metallic", mat ? mat->metallic : 0.0f);
            program.set("u_roughness", mat ? mat->roughness : 0.6f);
            program.set("u_has_base_color_tex", m.base_color != nullptr);
            (m.base_color ? *m.base_color : white_).bind(0);
        }
        m.vao.bind();
        glDrawElements(GL_TRIANGLES, GLsizei(m.index_count), GL_UNSIGNED_INT, nullptr);
    }
    glDisable(GL_CULL_FACE); // the passes that follow set their own
}

void Renderer::render(ecs::Registry& reg, const scene::CameraView& camera) {
    render(reg, camera, scene::frame_lights(reg));
}

void Renderer::render(ecs::Registry& reg, const scene::CameraView& camera,
                      std::span<const scene::FrameLight> lights) {
    resize(camera.width, camera.height);
    Stopwatch upload_clock;
    stats_.upload = scene_.sync(reg);
    stats_.upload_ms = upload_clock.elapsed_ms();
    stats_.triangles = scene_.triangle_count();
    Stopwatch submit_clock;

    PENUMBRA_CHECK(lights.size() <= limits::kMaxLights, "at most kMaxLights lights");
    lights_.assign(lights.begin(), lights.end());

    VisibilityMode vis = visibility_ ? visibility_->mode() : VisibilityMode::None;
    FrameUniforms u{};
    u.view_proj = camera.view_proj;
    u.inv_view_proj = camera.inv_view_proj;
    u.camera_pos = glm::vec4(camera.position, camera.znear);
    u.viewport =
        glm::vec4(float(width_), float(height_), 1.0f / float(width_), 1.0f / float(height_));
    u.ambient = glm::vec4(options_.ambient, 0.0f);
    u.counts = glm::ivec4(int(lights_.size()), int(vis), int(debug_view_), 0);
    for (size_t i = 0; i < lights_.size(); ++i) {
        u.light_pos_radius[i] = glm::vec4(lights_[i].position, lights_[i].radius);
        u.light_color[i] = glm::vec4(lights_[i].color, lights_[i].range);
    }
    frame_ubo_.update(0, std::span<const FrameUniforms>(&u, 1));
    frame_ubo_.bind_base(GL_UNIFORM_BUFFER, 0);

    // Depth pre-pass.
    timer_.begin("depth");
    frame_fbo_.bind_and_viewport();
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_GREATER);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE); // per mesh in draw_meshes (the material's doubleSided)
    glDisable(GL_FRAMEBUFFER_SRGB);
    frame_fbo_.clear_depth(0.0f);
    if (options_.depth_prepass) {
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        const gpu::Program& dp = shaders_->get(depth_program_);
        dp.use();
        draw_meshes(dp, false);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    }
    timer_.end();

    // Visibility (LI) pass from the shadow module.
    if (visibility_ && options_.half_res_visibility && ensure_half()) {
        half_->resize(li_);
        timer_.begin("li_half_depth");
        half_->downsample(*shaders_, depth_);
        timer_.end();
        // The pass sees a half-size frame: its viewport in the uniforms too.
        FrameUniforms hu = u;
        hu.viewport = glm::vec4(float(half_->width()), float(half_->height()),
                                1.0f / float(half_->width()), 1.0f / float(half_->height()));
        frame_ubo_.update(0, std::span<const FrameUniforms>(&hu, 1));
        frame_ubo_.bind_base(GL_UNIFORM_BUFFER, 0);
        FrameContext ctx{camera,           lights_, half_->depth(), frame_ubo_, half_->li(),
                         half_->li_fbos(), timer_,  *shaders_,      scene_};
        visibility_->execute(ctx);
        frame_ubo_.update(0, std::span<const FrameUniforms>(&u, 1));
        frame_ubo_.bind_base(GL_UNIFORM_BUFFER, 0);
        // The layers the shading reads (the mix too: LiMode::Both fills it beside per light).
        std::array<int, kLiLayers> layers;
        size_t count = 0;
        if (vis == VisibilityMode::PerLight)
            for (int k = 0; k < int(lights_.size()); ++k)
                layers[count++] = k;
        if (vis != VisibilityMode::None) layers[count++] = kMixLayer;
        timer_.begin("li_upsample");
        half_->upsample(*shaders_, li_, depth_, std::span<const int>(layers.data(), count));
        timer_.end();
    } else if (visibility_) {
        FrameContext ctx{camera,   lights_, depth_,    frame_ubo_, li_,
                         li_fbos_, timer_,  *shaders_, scene_};
        visibility_->execute(ctx);
        frame_ubo_.bind_base(GL_UNIFORM_BUFFER, 0);
    }

    // Shading: diffuse + specular × LI, ambient last, into the sRGB target.
    timer_.begin("shading");
    frame_fbo_.bind_and_viewport();
    glEnable(GL_FRAMEBUFFER_SRGB);
    frame_fbo_.clear_color(0, glm::vec4(options_.clear_color, 1.0f));
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    if (options_.depth_prepass) {
        glDepthFunc(GL_EQUAL);
        glDepthMask(GL_FALSE);
    } else {
        glDepthFunc(GL_GREATER);
        glDepthMask(GL_TRUE);
    }
    const gpu::Program& fp = forward_program(int(lights_.size()), vis);
    fp.use();
    li_.bind(1);
    draw_meshes(fp, true);
    if (options_.sky) sky_->draw(*shaders_, *options_.sky);
    if (options_.light_spheres.enabled)
        light_spheres_->draw(*shaders_, lights_, options_.light_spheres);
    timer_.end();

    if (!overlays_.empty()) {
        timer_.begin("overlay");
        glDepthFunc(GL_GEQUAL);
        glDepthMask(GL_FALSE);
        FrameContext ctx{camera,   lights_, depth_,    frame_ubo_, li_,
                         li_fbos_, timer_,  *shaders_, scene_};
        for (OverlayPass* o : overlays_) {
            frame_fbo_.bind_and_viewport();
            glEnable(GL_FRAMEBUFFER_SRGB);
            if (o) o->execute(ctx);
        }
        timer_.end();
    }
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_GREATER);
    glDisable(GL_FRAMEBUFFER_SRGB);
    stats_.submit_ms = submit_clock.elapsed_ms();
    timer_.end_frame();
}

void Renderer::present(int window_width, int window_height) {
    gpu::Framebuffer::bind_default(GL_DRAW_FRAMEBUFFER);
    glBlitNamedFramebuffer(frame_fbo_.id(), 0, 0, 0, width_, height_, 0, 0, window_width,
                           window_height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
}

Image8 Renderer::read_color() const {
    Image8 img(width_, height_, 4);
    frame_fbo_.read_pixels(0, 0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, img.pixels.data());
    flip_rows(img);
    return img;
}

std::vector<float> Renderer::read_depth() const {
    std::vector<float> d(size_t(width_) * height_);
    frame_fbo_.read_pixels(-1, 0, 0, width_, height_, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
    ImageT<float> img;
    img.width = width_, img.height = height_, img.channels = 1, img.pixels = std::move(d);
    flip_rows(img);
    return std::move(img.pixels);
}

std::vector<float> Renderer::read_li(int layer) const {
    // llvmpipe (Mesa 22.3) can hand back the array while a queued scene still writes it (seen
    // after LI passes that fetch the depth, with several raster threads): finish first.
    glFinish();
    std::vector<float> all(size_t(width_) * height_ * kLiLayers);
    glGetTextureImage(li_.id(), 0, GL_RED, GL_FLOAT, GLsizei(all.size() * sizeof(float)),
                      all.data());
    ImageT<float> img;
    img.width = width_, img.height = height_, img.channels = 1;
    size_t plane = size_t(width_) * height_;
    img.pixels.assign(all.begin() + long(plane * size_t(layer)),
                      all.begin() + long(plane * size_t(layer + 1)));
    flip_rows(img);
    for (float& v : img.pixels)
        v = std::clamp(v, 0.0f, 255.0f);
    return std::move(img.pixels);
}

} // namespace penumbra::render
