// Import step 1: images (already decoded by the tinygltf callback), textures and materials.
// A texture's colour space follows its use: base colour is sRGB, metallic-roughness linear; a
// texture used both ways is split into two Texture entries.
#include "image_decode.hpp"
#include "import_context.hpp"

#include <algorithm>
#include <cmath>

namespace penumbra::assets::detail {
namespace {

bool is_finite(const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double d) { return std::isfinite(d); });
}

void import_images(ImportContext& ctx, const ImageLoaderState& st, Model& model) {
    const auto& gm = ctx.gm;
    for (size_t i = 0; i < gm.images.size(); ++i) {
        const tinygltf::Image& gi = gm.images[i];
        Image img;
        img.name = gi.name.empty() ? gi.uri : gi.name;
        const size_t want = size_t(std::max(gi.width, 0)) * size_t(std::max(gi.height, 0)) * 4;
        bool seen = std::find(st.seen.begin(), st.seen.end(), int(i)) != st.seen.end();
        bool failed = std::find(st.failed.begin(), st.failed.end(), int(i)) != st.failed.end();
        if (ctx.options.load_images && gi.width > 0 && gi.height > 0 && gi.image.size() == want &&
            gi.component == 4 && gi.bits == 8) {
            img.width = gi.width;
            img.height = gi.height;
            img.rgba8 = gi.image;
        } else if (ctx.options.load_images) {
            // Not decoded: a missing external file (tinygltf only warns) or a decode failure
            // (the callback warned). A viewer shows the material without the texture.
            if (!failed)
                ctx.warn("image {} '{}' could not be {}; a 1x1 white image stands in", i, img.name,
                         seen ? "decoded" : "read");
            img.width = img.height = 1;
            img.rgba8 = {255, 255, 255, 255};
        } else {
            img.width = std::max(gi.width, 0);
            img.height = std::max(gi.height, 0);
        }
        model.images.push_back(std::move(img));
    }
}

int texture_index(ImportContext& ctx, const tinygltf::TextureInfo& info, size_t material,
                  const char* slot) {
    if (info.index < 0) return -1;
    if (size_t(info.index) >= ctx.gm.textures.size()) {
        ctx.warn("material {} {} refers to texture {}, which does not exist (the file has {}); "
                 "ignored",
                 material, slot, info.index, ctx.gm.textures.size());
        return -1;
    }
    if (info.texCoord != 0)
        ctx.warn("material {} {} uses TEXCOORD_{}; only TEXCOORD_0 is imported, so it is used",
                 material, slot, info.texCoord);
    return info.index;
}

} // namespace

Status import_materials(ImportContext& ctx, const ImageLoaderState& images, Model& model) {
    const auto& gm = ctx.gm;
    import_images(ctx, images, model);

    for (size_t i = 0; i < gm.textures.size(); ++i) {
        const tinygltf::Texture& gt = gm.textures[i];
        Texture t;
        t.image = gt.source;
        if (gt.source >= 0 && size_t(gt.source) >= model.images.size()) {
            ctx.warn("texture {} refers to image {}, which does not exist (the file has {}); "
                     "ignored",
                     i, gt.source, model.images.size());
            t.image = -1;
        } else if (gt.source < 0) {
            ctx.warn("texture {} has no image source this importer reads (extensions such as "
                     "KHR_texture_basisu are not supported)",
                     i);
        }
        model.textures.push_back(t);
    }

    std::vector<char> used_srgb(model.textures.size(), 0), used_linear(model.textures.size(), 0);
    for (size_t i = 0; i < gm.materials.size(); ++i) {
        const tinygltf::Material& gmat = gm.materials[i];
        const auto& pbr = gmat.pbrMetallicRoughness;
        Material m;
        m.name = gmat.name;
        if (pbr.baseColorFactor.size() == 4 && is_finite(pbr.baseColorFactor))
            m.base_color = glm::vec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1],
                                     pbr.baseColorFactor[2], pbr.baseColorFactor[3]);
        else
            ctx.warn("material {} has an invalid baseColorFactor; white is used", i);
        if (std::isfinite(pbr.metallicFactor)) m.metallic = float(pbr.metallicFactor);
        if (std::isfinite(pbr.roughnessFactor)) m.roughness = float(pbr.roughnessFactor);
        if (m.metallic < 0 || m.metallic > 1 || m.roughness < 0 || m.roughness > 1) {
            ctx.warn("material {} has metallic {} / roughness {} outside [0, 1]; clamped", i,
                     m.metallic, m.roughness);
            m.metallic = std::clamp(m.metallic, 0.0f, 1.0f);
            m.roughness = std::clamp(m.roughness, 0.0f, 1.0f);
        }
        if (gmat.emissiveFactor.size() == 3 && is_finite(gmat.emissiveFactor))
            m.emissive =
                glm::vec3(gmat.emissiveFactor[0], gmat.emissiveFactor[1], gmat.emissiveFactor[2]);
        else if (!gmat.emissiveFactor.empty())
            ctx.warn("material {} has an invalid emissiveFactor; black is used", i);
        m.base_color_texture = texture_index(ctx, pbr.baseColorTexture, i, "baseColorTexture");
        m.metallic_roughness_texture =
            texture_index(ctx, pbr.metallicRoughnessTexture, i, "metallicRoughnessTexture");
        m.double_sided = gmat.doubleSided;
        if (m.base_color_texture >= 0) used_srgb[size_t(m.base_color_texture)] = 1;
        if (m.metallic_roughness_texture >= 0)
            used_linear[size_t(m.metallic_roughness_texture)] = 1;
        model.materials.push_back(std::move(m));
    }

    // Colour space by use; a texture used both ways gets a linear twin for the linear uses.
    const size_t file_textures = model.textures.size();
    std::vector<int> linear_twin(file_textures, -1);
    for (size_t t = 0; t < file_textures; ++t) {
        model.textures[t].srgb = used_srgb[t] != 0;
        if (used_srgb[t] && used_linear[t]) {
            linear_twin[t] = int(model.textures.size());
            model.textures.push_back(Texture{model.textures[t].image, false});
        }
    }
    for (Material& m : model.materials)
        if (m.metallic_roughness_texture >= 0 &&
            linear_twin[size_t(m.metallic_roughness_texture)] >= 0)
            m.metallic_roughness_texture = linear_twin[size_t(m.metallic_roughness_texture)];
    return {};
}

} // namespace penumbra::assets::detail
