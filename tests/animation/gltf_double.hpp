// The glTF animation and skinning math re-implemented in double precision, straight from the
// spec and the raw Model data, as the independent oracle the animation tests compare against.
// It shares no code with modules/animation: a bug there cannot hide here.
#pragma once

#include <penumbra/assets/model.hpp>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace penumbra::test::dbl {

struct Trs {
    glm::dvec3 t{0.0};
    glm::dquat r{1.0, 0.0, 0.0, 0.0};
    glm::dvec3 s{1.0};
};

inline Trs from(const assets::Transform& x) {
    const glm::quat& q = x.rotation;
    return {glm::dvec3(x.translation),
            glm::dquat(double(q.w), double(q.x), double(q.y), double(q.z)), glm::dvec3(x.scale)};
}

// T * R * S, with the rotation matrix written out from the unit quaternion.
inline glm::dmat4 matrix(const Trs& x) {
    const glm::dquat q = glm::normalize(x.r);
    const double qx = q.x, qy = q.y, qz = q.z, qw = q.w;
    glm::dmat4 m(1.0);
    m[0] = glm::dvec4(1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy + qz * qw), 2 * (qx * qz - qy * qw),
                      0) *
           x.s.x;
    m[1] = glm::dvec4(2 * (qx * qy - qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz + qx * qw),
                      0) *
           x.s.y;
    m[2] = glm::dvec4(2 * (qx * qz + qy * qw), 2 * (qy * qz - qx * qw), 1 - 2 * (qx * qx + qy * qy),
                      0) *
           x.s.z;
    m[0][3] = m[1][3] = m[2][3] = 0.0;
    m[3] = glm::dvec4(x.t, 1.0);
    return m;
}

inline glm::dquat slerp(glm::dquat a, glm::dquat b, double u) {
    double d = a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
    if (d < 0) {
        b = -b;
        d = -d;
    }
    if (d > 1.0 - 1e-12) return glm::normalize(a * (1 - u) + b * u);
    const double th = std::acos(std::min(d, 1.0));
    return a * (std::sin((1 - u) * th) / std::sin(th)) + b * (std::sin(u * th) / std::sin(th));
}

// All components of a sampler at time t (rotations returned as x, y, z, w, normalised for
// LINEAR by slerp and for CUBICSPLINE after the Hermite curve).
inline std::vector<double> sample(const assets::AnimationSampler& s, double t, bool rotation) {
    const size_t c = size_t(s.components);
    const bool cubic = s.interpolation == assets::Interpolation::CubicSpline;
    auto value = [&](size_t k, size_t i) {
        return double(s.values[(cubic ? 3 * k + 1 : k) * c + i]);
    };
    const size_t n = s.times.size();
    std::vector<double> out(c);
    size_t k0 = 0, k1 = 0;
    double u = 0, dt = 0;
    if (t <= s.times[0]) {
    } else if (t >= s.times[n - 1]) {
        k0 = k1 = n - 1;
    } else {
        while (!(s.times[k0 + 1] > t))
            ++k0;
        k1 = k0 + 1;
        dt = double(s.times[k1]) - double(s.times[k0]);
        u = (t - double(s.times[k0])) / dt;
    }
    if (k0 == k1 || s.interpolation == assets::Interpolation::Step) {
        for (size_t i = 0; i < c; ++i)
            out[i] = value(k0, i);
        return out;
    }
    if (s.interpolation == assets::Interpolation::Linear) {
        if (rotation) { // keys normalised first: files store them slightly off unit length
            const glm::dquat a =
                glm::normalize(glm::dquat(value(k0, 3), value(k0, 0), value(k0, 1), value(k0, 2)));
            const glm::dquat b =
                glm::normalize(glm::dquat(value(k1, 3), value(k1, 0), value(k1, 1), value(k1, 2)));
            const glm::dquat q = slerp(a, b, u);
            return {q.x, q.y, q.z, q.w};
        }
        for (size_t i = 0; i < c; ++i)
            out[i] = value(k0, i) + u * (value(k1, i) - value(k0, i));
        return out;
    }
    const double u2 = u * u, u3 = u2 * u;
    for (size_t i = 0; i < c; ++i) {
        const double v0 = s.values[(3 * k0 + 1) * c + i], b0 = s.values[(3 * k0 + 2) * c + i];
        const double a1 = s.values[(3 * k1 + 0) * c + i], v1 = s.values[(3 * k1 + 1) * c + i];
        out[i] = (2 * u3 - 3 * u2 + 1) * v0 + (u3 - 2 * u2 + u) * dt * b0 +
                 (-2 * u3 + 3 * u2) * v1 + (u3 - u2) * dt * a1;
    }
    if (rotation) {
        double len = 0;
        for (double v : out)
            len += v * v;
        len = std::sqrt(len);
        for (double& v : out)
            v /= len;
    }
    return out;
}

struct Pose {
    std::vector<Trs> local;
    std::vector<std::vector<double>> weights;
};

inline Pose sample_pose(const assets::Model& m, int animation, double t) {
    Pose p;
    for (const auto& n : m.nodes) {
        p.local.push_back(from(n.local));
        p.weights.emplace_back(n.morph_weights.begin(), n.morph_weights.end());
    }
    if (animation < 0) return p;
    const auto& a = m.animations[size_t(animation)];
    for (const auto& ch : a.channels) {
        const auto& s = a.samplers[size_t(ch.sampler)];
        const auto v = sample(s, t, ch.path == assets::ChannelPath::Rotation);
        Trs& x = p.local[size_t(ch.node)];
        switch (ch.path) {
        case assets::ChannelPath::Translation:
            x.t = {v[0], v[1], v[2]};
            break;
        case assets::ChannelPath::Rotation:
            x.r = glm::dquat(v[3], v[0], v[1], v[2]);
            break;
        case assets::ChannelPath::Scale:
            x.s = {v[0], v[1], v[2]};
            break;
        case assets::ChannelPath::Weights:
            p.weights[size_t(ch.node)] = v;
            break;
        }
    }
    return p;
}

// World matrices by walking each node's parent chain (no ordering assumed).
inline std::vector<glm::dmat4> world(const assets::Model& m, const Pose& p) {
    std::vector<glm::dmat4> w(m.nodes.size());
    for (size_t i = 0; i < m.nodes.size(); ++i) {
        glm::dmat4 acc = matrix(p.local[i]);
        for (int q = m.nodes[i].parent; q >= 0; q = m.nodes[size_t(q)].parent)
            acc = matrix(p.local[size_t(q)]) * acc;
        w[i] = acc;
    }
    return w;
}

inline std::vector<glm::dmat4> joints(const assets::Skin& skin, const std::vector<glm::dmat4>& w) {
    std::vector<glm::dmat4> out;
    for (size_t i = 0; i < skin.joints.size(); ++i)
        out.push_back(w[size_t(skin.joints[i])] * (skin.inverse_bind.empty()
                                                       ? glm::dmat4(1.0)
                                                       : glm::dmat4(skin.inverse_bind[i])));
    return out;
}

// Linear-blend skinning of one vertex: sum_k w_k J_k p (world space; mesh node ignored).
inline glm::dvec3 skin_position(const assets::Primitive& p, const std::vector<glm::dmat4>& j,
                                size_t v, const glm::dvec3& pos) {
    glm::dvec4 acc(0.0);
    double total = 0;
    for (size_t s = 0; s < p.influence_sets(); ++s)
        for (int k = 0; k < 4; ++k) {
            const double w = p.weights[s][v][k];
            if (w == 0) continue;
            acc += w * (j[p.joints[s][v][k]] * glm::dvec4(pos, 1.0));
            total += w;
        }
    if (total == 0) return pos;
    return glm::dvec3(acc);
}

} // namespace penumbra::test::dbl
