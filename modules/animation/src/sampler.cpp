// Keyframe interpolation (glTF 2.0 "Animations"; CUBICSPLINE per Appendix C).
#include <penumbra/animation/sampler.hpp>
#include <penumbra/core/check.hpp>

#include <algorithm>
#include <cmath>

namespace penumbra::animation {
namespace {

using assets::AnimationSampler;
using assets::Interpolation;

// Where `time` falls: between keys k0 and k1 = k0 + 1 at fraction u of the interval dt, or on a
// single key (k0 == k1) before the first key, after the last, or for one-key samplers.
struct Segment {
    size_t k0 = 0, k1 = 0;
    float u = 0.0f;
    float dt = 0.0f;
};

Segment locate(const std::vector<float>& times, float time) {
    const size_t n = times.size();
    if (!(time > times[0])) return {}; // before the first key (and NaN)
    if (time >= times[n - 1]) return {n - 1, n - 1, 0.0f, 0.0f};
    // First key strictly after `time`: 1 <= k1 <= n - 1 here.
    const size_t k1 = size_t(std::upper_bound(times.begin(), times.end(), time) - times.begin());
    const size_t k0 = k1 - 1;
    const float dt = times[k1] - times[k0];
    return {k0, k1, (time - times[k0]) / dt, dt};
}

void check_shape(const AnimationSampler& s, int components) {
    PENUMBRA_CHECK(!s.times.empty(), "animation sampler without keys");
    PENUMBRA_CHECK(s.components == components, "animation sampler has the wrong component count");
    const size_t per_key = s.interpolation == Interpolation::CubicSpline ? 3 : 1;
    PENUMBRA_CHECK(s.values.size() == s.times.size() * per_key * size_t(s.components),
                   "animation sampler values do not match its keys");
}

// The keyframe value of key k (for CUBICSPLINE the middle of in-tangent, value, out-tangent).
const float* value_at(const AnimationSampler& s, size_t k) {
    const size_t c = size_t(s.components);
    return s.interpolation == Interpolation::CubicSpline ? &s.values[(3 * k + 1) * c]
                                                         : &s.values[k * c];
}

// glTF Appendix C: p(u) = (2u^3 - 3u^2 + 1) v0 + (u^3 - 2u^2 + u) dt b0 + (-2u^3 + 3u^2) v1
// + (u^3 - u^2) dt a1, with b0 the out-tangent of key 0 and a1 the in-tangent of key 1; the
// tangents are per second, hence the scaling by the key interval dt.
void hermite(const AnimationSampler& s, const Segment& g, float* out) {
    const size_t c = size_t(s.components);
    const float u = g.u, u2 = u * u, u3 = u2 * u;
    const float h00 = 2 * u3 - 3 * u2 + 1;
    const float h10 = (u3 - 2 * u2 + u) * g.dt;
    const float h01 = -2 * u3 + 3 * u2;
    const float h11 = (u3 - u2) * g.dt;
    const float* v0 = &s.values[(3 * g.k0 + 1) * c];
    const float* b0 = &s.values[(3 * g.k0 + 2) * c];
    const float* a1 = &s.values[(3 * g.k1 + 0) * c];
    const float* v1 = &s.values[(3 * g.k1 + 1) * c];
    for (size_t i = 0; i < c; ++i)
        out[i] = h00 * v0[i] + h10 * b0[i] + h01 * v1[i] + h11 * a1[i];
}

// T, S and weights: every component interpolated on its own. Writes `count` <= components.
void sample_components(const AnimationSampler& s, float time, float* out, size_t count) {
    const Segment g = locate(s.times, time);
    const float* v0 = value_at(s, g.k0);
    if (g.k0 == g.k1 || s.interpolation == Interpolation::Step) {
        std::copy(v0, v0 + count, out);
        return;
    }
    if (s.interpolation == Interpolation::Linear) {
        const float* v1 = value_at(s, g.k1);
        // (1-u) a + u b is exact at both ends of the interval.
        for (size_t i = 0; i < count; ++i)
            out[i] = (1.0f - g.u) * v0[i] + g.u * v1[i];
        return;
    }
    float tmp[64];
    if (size_t(s.components) <= std::size(tmp)) {
        hermite(s, g, tmp);
        std::copy(tmp, tmp + count, out);
    } else {
        std::vector<float> big(size_t(s.components));
        hermite(s, g, big.data());
        std::copy(big.begin(), big.begin() + count, out);
    }
}

// A rotation key, normalised: files in the wild store keys a little off unit length (SimpleSkin's
// (0, 0, 0.383, 0.924) is 1.0002), and slerp and mat3_cast both assume unit quaternions.
glm::quat quat_xyzw(const float* v) {
    const glm::quat q(v[3], v[0], v[1], v[2]);
    const float len = glm::length(q);
    return len > 0.0f ? q / len : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
}

} // namespace

glm::quat slerp_shortest(const glm::quat& a, const glm::quat& b_in, float u) {
    glm::quat b = b_in;
    float d = glm::dot(a, b);
    if (d < 0.0f) { // q and -q are the same rotation: take the shorter arc
        b = -b;
        d = -d;
    }
    if (d > 0.9995f) return glm::normalize(a * (1.0f - u) + b * u); // sin(theta) ~ 0
    const float theta = std::acos(d);
    const float s = std::sin(theta);
    const float wa = std::sin((1.0f - u) * theta) / s;
    const float wb = std::sin(u * theta) / s;
    return a * wa + b * wb;
}

glm::quat nlerp_shortest(const glm::quat& a, const glm::quat& b, float u) {
    const float sign = glm::dot(a, b) < 0.0f ? -1.0f : 1.0f;
    return glm::normalize(a * (1.0f - u) + b * (u * sign));
}

glm::vec3 sample_vec3(const AnimationSampler& sampler, float time) {
    check_shape(sampler, 3);
    glm::vec3 v;
    sample_components(sampler, time, &v.x, 3);
    return v;
}

glm::quat sample_rotation(const AnimationSampler& s, float time, const SampleOptions& options) {
    check_shape(s, 4);
    const Segment g = locate(s.times, time);
    const glm::quat q0 = quat_xyzw(value_at(s, g.k0));
    if (g.k0 == g.k1 || s.interpolation == Interpolation::Step) return q0;
    if (s.interpolation == Interpolation::Linear) {
        const glm::quat q1 = quat_xyzw(value_at(s, g.k1));
        return options.rotation == RotationInterp::Slerp ? slerp_shortest(q0, q1, g.u)
                                                         : nlerp_shortest(q0, q1, g.u);
    }
    float v[4];
    hermite(s, g, v);
    // Appendix C: the result must be normalised (the tangents stay as stored).
    const glm::quat q(v[3], v[0], v[1], v[2]);
    const float len = glm::length(q);
    return len > 0.0f ? q / len : q0;
}

void sample_weights(const AnimationSampler& sampler, float time, std::span<float> out) {
    PENUMBRA_CHECK(sampler.components >= 0, "negative component count");
    check_shape(sampler, sampler.components);
    const size_t count = std::min(out.size(), size_t(sampler.components));
    if (count == 0) return;
    sample_components(sampler, time, out.data(), count);
}

void apply_channel(const assets::AnimationChannel& ch, const AnimationSampler& s, float time,
                   const SampleOptions& options, assets::Transform& t, std::span<float> weights) {
    switch (ch.path) {
    case assets::ChannelPath::Translation:
        t.translation = sample_vec3(s, time);
        break;
    case assets::ChannelPath::Rotation:
        t.rotation = sample_rotation(s, time, options);
        break;
    case assets::ChannelPath::Scale:
        t.scale = sample_vec3(s, time);
        break;
    case assets::ChannelPath::Weights:
        sample_weights(s, time, weights);
        break;
    }
}

} // namespace penumbra::animation
