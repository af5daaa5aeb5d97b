// GL texture with immutable storage: GL_TEXTURE_2D or GL_TEXTURE_2D_ARRAY (glTextureStorage*).
// Upload helpers take a whole level/layer or a region; read() reads back (stalls: tests, tools).
#pragma once

#include "penumbra/gpu/gl_object.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace penumbra::gpu {

// The number of mip levels of a full chain for w×h.
int full_mip_levels(int w, int h);

class Texture {
public:
    Texture() = default;
    // target: GL_TEXTURE_2D (layers must be 1) or GL_TEXTURE_2D_ARRAY (layers ≥ 1).
    // levels 0 means a full mip chain. Default sampling: linear (mipmapped when levels > 1),
    // clamp to edge.
    static Texture create(GLenum target, GLenum internal_format, int w, int h, int layers = 1,
                          int levels = 1);
    static Texture create_2d(GLenum internal_format, int w, int h, int levels = 1) {
        return create(GL_TEXTURE_2D, internal_format, w, h, 1, levels);
    }
    static Texture create_2d_array(GLenum internal_format, int w, int h, int layers,
                                   int levels = 1) {
        return create(GL_TEXTURE_2D_ARRAY, internal_format, w, h, layers, levels);
    }

    // Whole level (and layer, for arrays) from client memory, tightly packed (alignment 1).
    void upload(const void* data, GLenum format, GLenum type, int level = 0, int layer = 0);
    // A region; for 2D textures z must be 0 and depth 1.
    void upload_region(const void* data, GLenum format, GLenum type, int level, int x, int y, int z,
                       int w, int h, int depth = 1);
    void generate_mipmaps();
    // Fills a level with one value (glClearTexImage); null data clears to zero.
    void clear(const void* data, GLenum format, GLenum type, int level = 0);
    void set_filter(GLenum min_filter, GLenum mag_filter);
    void set_wrap(GLenum wrap_s, GLenum wrap_t);
    // For depth textures sampled with a shadow sampler (GL_COMPARE_REF_TO_TEXTURE, func).
    void set_compare(GLenum mode, GLenum func = GL_LEQUAL);
    void bind(GLuint unit) const; // glBindTextureUnit
    void bind_image(GLuint unit, GLenum access,
                    int level = 0) const; // glBindImageTexture (layered)

    // Reads back a level (every layer), tightly packed, as format/type (stalls).
    std::vector<uint8_t> read(GLenum format, GLenum type, int level = 0) const;

    GLuint id() const { return name_.get(); }
    GLenum target() const { return target_; }
    GLenum internal_format() const { return internal_format_; }
    int width() const { return w_; }
    int height() const { return h_; }
    int layers() const { return layers_; }
    int levels() const { return levels_; }
    bool is_depth() const; // a depth or depth-stencil format
    bool has_stencil() const;
    bool is_integer() const; // a signed or unsigned integer colour format (no filtering)
    explicit operator bool() const { return bool(name_); }

private:
    GlName<detail::delete_texture> name_;
    GLenum target_ = 0, internal_format_ = 0;
    int w_ = 0, h_ = 0, layers_ = 0, levels_ = 0;
};

// Bytes per pixel of format/type pairs used with upload()/read() (0 when unknown).
size_t pixel_size(GLenum format, GLenum type);

} // namespace penumbra::gpu
