// The plain skinning loop: the yardstick skin_fast is tested against, and what rigid meshes use.
#include <penumbra/animation/skinning.hpp>
#include <penumbra/core/check.hpp>

#include <cmath>

namespace penumbra::animation {
namespace {

void check_spans(size_t n, const SkinSource& in, const SkinOutput& out, bool normals) {
    PENUMBRA_CHECK(in.positions.size() == n && out.positions.size() == n,
                   "skinning position spans must have one entry per vertex");
    if (normals)
        PENUMBRA_CHECK(in.normals.size() == n && out.normals.size() == n,
                       "skinning normal spans must have one entry per vertex");
}

// The normal matrix: inverse-transpose of the 3x3, or the 3x3 itself (uniform scale). A
// singular matrix gives zero normals rather than infinities.
glm::vec3 transform_normal(const glm::mat3& a, const glm::vec3& n, NormalMode mode) {
    glm::vec3 r;
    if (mode == NormalMode::InverseTranspose) {
        const float det = glm::determinant(a);
        if (det == 0.0f) return glm::vec3(0.0f);
        r = glm::transpose(glm::inverse(a)) * n;
    } else {
        r = a * n;
    }
    const float len = glm::length(r);
    return len > 0.0f ? r / len : glm::vec3(0.0f);
}

} // namespace

void skin_reference(const assets::Primitive& p, std::span<const glm::mat4> joints, SkinSource in,
                    SkinOutput out, const SkinningOptions& options) {
    const size_t n = p.vertex_count();
    const bool normals = options.normals && !out.normals.empty();
    check_spans(n, in, out, normals);
    const size_t sets = p.influence_sets();
    for (size_t s = 0; s < sets; ++s)
        PENUMBRA_CHECK(p.joints[s].size() == n && p.weights[s].size() == n,
                       "primitive joints/weights arrays must have one entry per vertex");

    for (size_t v = 0; v < n; ++v) {
        glm::mat4 m(0.0f);
        bool weighted = false;
        for (size_t s = 0; s < sets; ++s) {
            for (int k = 0; k < 4; ++k) {
                const float w = p.weights[s][v][k];
                if (w == 0.0f) continue;
                const size_t j = p.joints[s][v][k];
                PENUMBRA_CHECK(j < joints.size(), "vertex influence names a joint out of range");
                m += w * joints[j];
                weighted = true;
            }
        }
        if (!weighted) m = glm::mat4(1.0f); // keep the bind position (see skinning.hpp)
        out.positions[v] = glm::vec3(m * glm::vec4(in.positions[v], 1.0f));
        if (normals)
            out.normals[v] = transform_normal(glm::mat3(m), in.normals[v], options.normal_mode);
    }
}

void transform_rigid(const glm::mat4& world, SkinSource in, SkinOutput out) {
    const size_t n = in.positions.size();
    const bool normals = !out.normals.empty();
    check_spans(n, in, out, normals);
    const glm::mat3 a(world);
    for (size_t v = 0; v < n; ++v) {
        out.positions[v] = glm::vec3(world * glm::vec4(in.positions[v], 1.0f));
        if (normals)
            out.normals[v] = transform_normal(a, in.normals[v], NormalMode::InverseTranspose);
    }
}

} // namespace penumbra::animation
