// Import step 2: meshes. Each primitive becomes a triangle list with 32-bit indices, float
// attributes and renormalised skin weights; strips and fans are converted, points and lines
// skipped with a warning. Indices are checked against the vertex count here, so no consumer
// ever indexes past an attribute array.
#include "accessor.hpp"
#include "import_context.hpp"

#include "penumbra/assets/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace penumbra::assets::detail {
namespace {

// A vertex whose influences sum this far from 1 is reported (the sum is always renormalised).
// Loose enough for UNSIGNED_BYTE weights, whose rounding alone can reach 4 * 0.5 / 255.
constexpr float kWeightSumTolerance = 0.01f;

const char* mode_name(int mode) {
    switch (mode) {
    case TINYGLTF_MODE_POINTS:
        return "POINTS";
    case TINYGLTF_MODE_LINE:
        return "LINES";
    case TINYGLTF_MODE_LINE_LOOP:
        return "LINE_LOOP";
    case TINYGLTF_MODE_LINE_STRIP:
        return "LINE_STRIP";
    default:
        return "an unknown mode";
    }
}

std::vector<glm::vec3> to_vec3(const std::vector<float>& f) {
    std::vector<glm::vec3> out(f.size() / 3);
    for (size_t i = 0; i < out.size(); ++i)
        out[i] = {f[3 * i], f[3 * i + 1], f[3 * i + 2]};
    return out;
}

int find_attribute(const std::map<std::string, int>& attrs, const char* name) {
    auto it = attrs.find(name);
    return it == attrs.end() ? -1 : it->second;
}

Result<std::vector<glm::vec3>> read_vec3(ImportContext& ctx, int accessor, std::string what,
                                         size_t count, bool finite) {
    auto f = read_floats(ctx, accessor, {std::move(what), kVec3, kF32, count, finite});
    if (!f) return f.error();
    return to_vec3(*f);
}

Status read_skin_sets(ImportContext& ctx, const tinygltf::Primitive& gp, const std::string& where,
                      size_t n, Primitive& prim) {
    for (int s = 0; s < 2; ++s) {
        std::string jn = fmt::format("JOINTS_{}", s), wn = fmt::format("WEIGHTS_{}", s);
        int ja = find_attribute(gp.attributes, jn.c_str());
        int wa = find_attribute(gp.attributes, wn.c_str());
        if (ja < 0 && wa < 0) continue;
        if (ja < 0 || wa < 0) {
            ctx.warn("{} has {} without {}; that influence set is ignored", where, ja < 0 ? wn : jn,
                     ja < 0 ? jn : wn);
            continue;
        }
        if (s == 1 && prim.weights[0].empty()) {
            ctx.warn("{} has JOINTS_1/WEIGHTS_1 without JOINTS_0/WEIGHTS_0; ignored", where);
            continue;
        }
        auto joints = read_uints(ctx, ja, {where + " " + jn, kVec4, kU8 | kU16, n});
        if (!joints) return joints.error();
        auto weights =
            read_floats(ctx, wa, {where + " " + wn, kVec4, kF32 | kU8N | kU16N, n, false});
        if (!weights) return weights.error();
        prim.joints[s].resize(n);
        prim.weights[s].resize(n);
        for (size_t v = 0; v < n; ++v)
            for (int k = 0; k < 4; ++k) {
                prim.joints[s][v][k] = uint16_t((*joints)[4 * v + size_t(k)]);
                prim.weights[s][v][k] = (*weights)[4 * v + size_t(k)];
            }
    }
    return {};
}

// Converts the index stream of `mode` to a triangle list, after checking every index.
Result<std::vector<uint32_t>> triangle_indices(ImportContext& ctx, const tinygltf::Primitive& gp,
                                               int mode, const std::string& where, size_t n) {
    std::vector<uint32_t> idx;
    if (gp.indices >= 0) {
        auto r = read_uints(ctx, gp.indices, {where + " indices", kScalar, kU8 | kU16 | kU32});
        if (!r) return r.error();
        idx = std::move(*r);
        for (size_t k = 0; k < idx.size(); ++k)
            if (idx[k] >= n)
                return ctx.error(Errc::OutOfBounds,
                                 "{} (indices accessor {}): index {} at position {} is not below "
                                 "the vertex count {}",
                                 where, gp.indices, idx[k], k, n);
    } else {
        idx.resize(n);
        std::iota(idx.begin(), idx.end(), 0u);
    }
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) return triangulate_strip(idx);
    if (mode == TINYGLTF_MODE_TRIANGLE_FAN) return triangulate_fan(idx);
    if (idx.size() % 3 != 0) {
        ctx.warn("{} has {} indices, not a multiple of 3; the last {} are dropped", where,
                 idx.size(), idx.size() % 3);
        idx.resize(idx.size() - idx.size() % 3);
    }
    return idx;
}

// Reads one primitive; returns false in `keep` when it is skipped (with a warning).
Status import_primitive(ImportContext& ctx, const tinygltf::Primitive& gp, const std::string& where,
                        Primitive& prim, bool& keep) {
    keep = false;
    const int mode = gp.mode < 0 ? TINYGLTF_MODE_TRIANGLES : gp.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        ctx.warn("{} is {} ({}); only triangles are imported, so it is skipped", where,
                 mode_name(mode), mode);
        return {};
    }
    int pa = find_attribute(gp.attributes, "POSITION");
    if (pa < 0) {
        ctx.warn("{} has no POSITION attribute; skipped", where);
        return {};
    }
    auto positions = read_vec3(ctx, pa, where + " POSITION", kAnyCount, true);
    if (!positions) return positions.error();
    prim.positions = std::move(*positions);
    const size_t n = prim.positions.size();
    if (n == 0) {
        ctx.warn("{} has no vertices; skipped", where);
        return {};
    }

    if (int na = find_attribute(gp.attributes, "NORMAL"); na >= 0) {
        auto normals = read_vec3(ctx, na, where + " NORMAL", n, false);
        if (!normals) return normals.error();
        bool broken = std::any_of(normals->begin(), normals->end(), [](const glm::vec3& v) {
            return !std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z);
        });
        if (broken)
            ctx.warn("{} NORMAL has non-finite values; normals are regenerated", where);
        else
            prim.normals = std::move(*normals);
    }
    if (int ta = find_attribute(gp.attributes, "TEXCOORD_0"); ta >= 0) {
        auto uv = read_floats(ctx, ta, {where + " TEXCOORD_0", kVec2, kF32 | kU8N | kU16N, n});
        if (!uv) return uv.error();
        prim.uvs.resize(n);
        size_t repaired = 0;
        for (size_t v = 0; v < n; ++v) {
            glm::vec2 t((*uv)[2 * v], (*uv)[2 * v + 1]);
            if (!std::isfinite(t.x) || !std::isfinite(t.y)) {
                t = glm::vec2(0.0f);
                ++repaired;
            }
            prim.uvs[v] = t;
        }
        if (repaired) ctx.warn("{} TEXCOORD_0 has {} non-finite values; set to 0", where, repaired);
    }
    if (auto s = read_skin_sets(ctx, gp, where, n, prim); !s) return s;

    auto indices = triangle_indices(ctx, gp, mode, where, n);
    if (!indices) return indices.error();
    prim.indices = std::move(*indices);
    if (prim.indices.empty()) {
        ctx.warn("{} has no complete triangle; skipped", where);
        return {};
    }

    for (size_t t = 0; t < gp.targets.size(); ++t) {
        MorphTarget mt;
        std::string tw = fmt::format("{} morph target {}", where, t);
        if (int a = find_attribute(gp.targets[t], "POSITION"); a >= 0) {
            auto d = read_vec3(ctx, a, tw + " POSITION", n, true);
            if (!d) return d.error();
            mt.position_deltas = std::move(*d);
        }
        if (int a = find_attribute(gp.targets[t], "NORMAL"); a >= 0) {
            auto d = read_vec3(ctx, a, tw + " NORMAL", n, true);
            if (!d) return d.error();
            mt.normal_deltas = std::move(*d);
        }
        prim.morph_targets.push_back(std::move(mt));
    }

    if (prim.normals.empty() && ctx.options.generate_normals)
        prim.normals = area_weighted_normals(prim.positions, prim.indices);
    if (prim.influence_sets() > 0) normalise_skin_weights(ctx, prim, where);

    if (gp.material >= 0 && size_t(gp.material) >= ctx.gm.materials.size())
        ctx.warn("{} refers to material {}, which does not exist (the file has {}); the default "
                 "material is used",
                 where, gp.material, ctx.gm.materials.size());
    else
        prim.material = gp.material;
    keep = true;
    return {};
}

} // namespace

void normalise_skin_weights(ImportContext& ctx, Primitive& prim, const std::string& where) {
    const size_t n = prim.vertex_count();
    const int sets = int(prim.influence_sets());
    size_t off_sum = 0, all_zero = 0, invalid = 0;
    float worst = 1.0f;
    for (size_t v = 0; v < n; ++v) {
        float sum = 0.0f;
        for (int s = 0; s < sets; ++s)
            for (int k = 0; k < 4; ++k) {
                float& w = prim.weights[s][v][k];
                if (!std::isfinite(w) || w < 0.0f) {
                    w = 0.0f;
                    ++invalid;
                }
                sum += w;
            }
        if (sum <= 0.0f) {
            ++all_zero;
            for (int s = 0; s < sets; ++s) {
                prim.weights[s][v] = glm::vec4(0.0f);
                prim.joints[s][v] = glm::u16vec4(0);
            }
            prim.weights[0][v].x = 1.0f;
            continue;
        }
        if (std::abs(sum - 1.0f) > kWeightSumTolerance) {
            ++off_sum;
            if (std::abs(sum - 1.0f) > std::abs(worst - 1.0f)) worst = sum;
        }
        // Sums within float rounding of 1 are left alone, so normalising twice (a save/load
        // round trip) changes nothing.
        if (std::abs(sum - 1.0f) > 1e-6f)
            for (int s = 0; s < sets; ++s)
                prim.weights[s][v] /= sum;
    }
    if (invalid)
        ctx.warn("{}: {} negative or non-finite skin weights were set to 0", where, invalid);
    if (off_sum)
        ctx.warn("{}: {} vertices have skin weights that do not sum to 1 (worst sum {}); "
                 "renormalised",
                 where, off_sum, worst);
    if (all_zero)
        ctx.warn("{}: {} vertices have all-zero skin weights; bound to joint 0 with weight 1",
                 where, all_zero);
}

Status import_meshes(ImportContext& ctx, Model& model) {
    const auto& gm = ctx.gm;
    for (size_t mi = 0; mi < gm.meshes.size(); ++mi) {
        const tinygltf::Mesh& gmesh = gm.meshes[mi];
        Mesh mesh;
        mesh.name = gmesh.name;
        const std::string label = ctx.mesh_label(int(mi));
        size_t targets = kAnyCount;
        for (size_t pi = 0; pi < gmesh.primitives.size(); ++pi) {
            const tinygltf::Primitive& gp = gmesh.primitives[pi];
            std::string where = fmt::format("{} primitive {}", label, pi);
            // glTF 3.7.2.2: every primitive of a mesh has the same number of morph targets.
            if (targets == kAnyCount) targets = gp.targets.size();
            if (gp.targets.size() != targets)
                return ctx.error(Errc::InvalidData,
                                 "{} has {} morph targets but primitive 0 has {}; all primitives "
                                 "of a mesh must have the same number",
                                 where, gp.targets.size(), targets);
            Primitive prim;
            bool keep = false;
            if (auto s = import_primitive(ctx, gp, where, prim, keep); !s) return s;
            if (keep) mesh.primitives.push_back(std::move(prim));
        }
        if (targets == kAnyCount) targets = 0;
        mesh.default_weights.assign(gmesh.weights.begin(), gmesh.weights.end());
        if (mesh.default_weights.size() != targets) {
            if (!mesh.default_weights.empty())
                ctx.warn("{} has {} default morph weights for {} targets; padded / cut with "
                         "zeros",
                         label, mesh.default_weights.size(), targets);
            mesh.default_weights.resize(targets, 0.0f);
        }
        for (float& w : mesh.default_weights)
            if (!std::isfinite(w)) {
                ctx.warn("{} has a non-finite default morph weight; set to 0", label);
                w = 0.0f;
            }
        model.meshes.push_back(std::move(mesh));
    }
    return {};
}

} // namespace penumbra::assets::detail
