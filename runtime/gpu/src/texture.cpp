// Texture: immutable storage via glTextureStorage2D/3D; uploads with unpack alignment 1.
#include "penumbra/gpu/texture.hpp"

#include "penumbra/core/check.hpp"

#include <algorithm>
#include <bit>

namespace penumbra::gpu {

int full_mip_levels(int w, int h) {
    const unsigned m = unsigned(std::max(1, std::max(w, h)));
    return int(std::bit_width(m));
}

size_t pixel_size(GLenum format, GLenum type) {
    size_t channels = 0;
    switch (format) {
    case GL_RED:
    case GL_RED_INTEGER:
    case GL_DEPTH_COMPONENT:
    case GL_STENCIL_INDEX:
        channels = 1;
        break;
    case GL_RG:
    case GL_RG_INTEGER:
        channels = 2;
        break;
    case GL_RGB:
    case GL_BGR:
    case GL_RGB_INTEGER:
        channels = 3;
        break;
    case GL_RGBA:
    case GL_BGRA:
    case GL_RGBA_INTEGER:
        channels = 4;
        break;
    case GL_DEPTH_STENCIL:
        if (type == GL_UNSIGNED_INT_24_8) return 4;
        if (type == GL_FLOAT_32_UNSIGNED_INT_24_8_REV) return 8;
        return 0;
    default:
        return 0;
    }
    switch (type) {
    case GL_UNSIGNED_BYTE:
    case GL_BYTE:
        return channels;
    case GL_UNSIGNED_SHORT:
    case GL_SHORT:
    case GL_HALF_FLOAT:
        return channels * 2;
    case GL_UNSIGNED_INT:
    case GL_INT:
    case GL_FLOAT:
        return channels * 4;
    default:
        return 0;
    }
}

Texture Texture::create(GLenum target, GLenum internal_format, int w, int h, int layers,
                        int levels) {
    PENUMBRA_CHECK(target == GL_TEXTURE_2D || target == GL_TEXTURE_2D_ARRAY,
                   "Texture supports GL_TEXTURE_2D and GL_TEXTURE_2D_ARRAY");
    PENUMBRA_CHECK(w > 0 && h > 0 && layers > 0, "texture size must be positive");
    PENUMBRA_CHECK(target == GL_TEXTURE_2D_ARRAY || layers == 1, "a 2D texture has one layer");
    const int full = full_mip_levels(w, h);
    if (levels <= 0) levels = full;
    PENUMBRA_CHECK(levels <= full, "more mip levels than the size allows");
    GLuint id = 0;
    glCreateTextures(target, 1, &id);
    if (target == GL_TEXTURE_2D)
        glTextureStorage2D(id, levels, internal_format, w, h);
    else
        glTextureStorage3D(id, levels, internal_format, w, h, layers);
    Texture t;
    t.name_ = GlName<detail::delete_texture>(id);
    t.target_ = target;
    t.internal_format_ = internal_format;
    t.w_ = w;
    t.h_ = h;
    t.layers_ = layers;
    t.levels_ = levels;
    // Integer textures cannot be filtered (a linear filter makes them incomplete: texelFetch
    // would read 0); the others default to linear.
    if (t.is_integer())
        t.set_filter(levels > 1 ? GL_NEAREST_MIPMAP_NEAREST : GL_NEAREST, GL_NEAREST);
    else
        t.set_filter(levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR, GL_LINEAR);
    t.set_wrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    return t;
}

bool Texture::is_depth() const {
    switch (internal_format_) {
    case GL_DEPTH_COMPONENT16:
    case GL_DEPTH_COMPONENT24:
    case GL_DEPTH_COMPONENT32:
    case GL_DEPTH_COMPONENT32F:
    case GL_DEPTH24_STENCIL8:
    case GL_DEPTH32F_STENCIL8:
        return true;
    default:
        return false;
    }
}

bool Texture::is_integer() const {
    switch (internal_format_) {
    case GL_R8I:
    case GL_R8UI:
    case GL_R16I:
    case GL_R16UI:
    case GL_R32I:
    case GL_R32UI:
    case GL_RG8I:
    case GL_RG8UI:
    case GL_RG16I:
    case GL_RG16UI:
    case GL_RG32I:
    case GL_RG32UI:
    case GL_RGB8I:
    case GL_RGB8UI:
    case GL_RGB16I:
    case GL_RGB16UI:
    case GL_RGB32I:
    case GL_RGB32UI:
    case GL_RGBA8I:
    case GL_RGBA8UI:
    case GL_RGBA16I:
    case GL_RGBA16UI:
    case GL_RGBA32I:
    case GL_RGBA32UI:
    case GL_RGB10_A2UI:
        return true;
    default:
        return false;
    }
}

bool Texture::has_stencil() const {
    return internal_format_ == GL_DEPTH24_STENCIL8 || internal_format_ == GL_DEPTH32F_STENCIL8;
}

void Texture::upload(const void* data, GLenum format, GLenum type, int level, int layer) {
    PENUMBRA_CHECK(level >= 0 && level < levels_, "mip level out of range");
    const int lw = std::max(1, w_ >> level), lh = std::max(1, h_ >> level);
    upload_region(data, format, type, level, 0, 0, layer, lw, lh, 1);
}

void Texture::upload_region(const void* data, GLenum format, GLenum type, int level, int x, int y,
                            int z, int w, int h, int depth) {
    PENUMBRA_CHECK(name_, "upload to an empty texture");
    PENUMBRA_CHECK(level >= 0 && level < levels_, "mip level out of range");
    const int lw = std::max(1, w_ >> level), lh = std::max(1, h_ >> level);
    PENUMBRA_CHECK(x >= 0 && y >= 0 && w >= 0 && h >= 0 && x + w <= lw && y + h <= lh,
                   "upload region outside the level");
    PENUMBRA_CHECK(z >= 0 && depth >= 1 && z + depth <= layers_, "upload layers out of range");
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (target_ == GL_TEXTURE_2D)
        glTextureSubImage2D(name_.get(), level, x, y, w, h, format, type, data);
    else
        glTextureSubImage3D(name_.get(), level, x, y, z, w, h, depth, format, type, data);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

void Texture::generate_mipmaps() {
    glGenerateTextureMipmap(name_.get());
}

void Texture::clear(const void* data, GLenum format, GLenum type, int level) {
    PENUMBRA_CHECK(level >= 0 && level < levels_, "mip level out of range");
    glClearTexImage(name_.get(), level, format, type, data);
}

void Texture::set_filter(GLenum min_filter, GLenum mag_filter) {
    glTextureParameteri(name_.get(), GL_TEXTURE_MIN_FILTER, GLint(min_filter));
    glTextureParameteri(name_.get(), GL_TEXTURE_MAG_FILTER, GLint(mag_filter));
}

void Texture::set_wrap(GLenum wrap_s, GLenum wrap_t) {
    glTextureParameteri(name_.get(), GL_TEXTURE_WRAP_S, GLint(wrap_s));
    glTextureParameteri(name_.get(), GL_TEXTURE_WRAP_T, GLint(wrap_t));
}

void Texture::set_compare(GLenum mode, GLenum func) {
    glTextureParameteri(name_.get(), GL_TEXTURE_COMPARE_MODE, GLint(mode));
    glTextureParameteri(name_.get(), GL_TEXTURE_COMPARE_FUNC, GLint(func));
}

void Texture::bind(GLuint unit) const {
    glBindTextureUnit(unit, name_.get());
}

void Texture::bind_image(GLuint unit, GLenum access, int level) const {
    glBindImageTexture(unit, name_.get(), level,
                       target_ == GL_TEXTURE_2D_ARRAY ? GL_TRUE : GL_FALSE, 0, access,
                       internal_format_);
}

std::vector<uint8_t> Texture::read(GLenum format, GLenum type, int level) const {
    PENUMBRA_CHECK(name_, "read of an empty texture");
    PENUMBRA_CHECK(level >= 0 && level < levels_, "mip level out of range");
    const size_t px = pixel_size(format, type);
    PENUMBRA_CHECK(px > 0, "unknown format/type for read");
    const int lw = std::max(1, w_ >> level), lh = std::max(1, h_ >> level);
    std::vector<uint8_t> out(size_t(lw) * size_t(lh) * size_t(layers_) * px);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(name_.get(), level, format, type, GLsizei(out.size()), out.data());
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    return out;
}

} // namespace penumbra::gpu
