#include "penumbra/meshgen/noise.hpp"

#include <cmath>

namespace penumbra::meshgen {

uint32_t hash32(uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

float lattice_value(int32_t x, int32_t y, uint32_t seed) {
    uint32_t h = hash32(uint32_t(x) * 0x8da6b343U ^ hash32(uint32_t(y) * 0xd8163841U ^ seed));
    return float(h >> 8) * (1.0f / 16777216.0f);
}

float value_noise(float x, float y, uint32_t seed) {
    float fx = std::floor(x), fy = std::floor(y);
    auto ix = int32_t(fx), iy = int32_t(fy);
    float tx = x - fx, ty = y - fy;
    auto fade = [](float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); };
    float u = fade(tx), v = fade(ty);
    float a = lattice_value(ix, iy, seed), b = lattice_value(ix + 1, iy, seed);
    float c = lattice_value(ix, iy + 1, seed), d = lattice_value(ix + 1, iy + 1, seed);
    float ab = a + (b - a) * u, cd = c + (d - c) * u;
    return ab + (cd - ab) * v;
}

float fbm(float x, float y, const FbmParams& p) {
    float sum = 0.0f, amp = 1.0f, norm = 0.0f, freq = 1.0f;
    for (int o = 0; o < p.octaves; ++o) {
        sum += amp * value_noise(x * freq, y * freq, p.seed + uint32_t(o) * 1013u);
        norm += amp;
        amp *= p.gain;
        freq *= p.lacunarity;
    }
    return norm > 0.0f ? sum / norm : 0.0f;
}

uint32_t Rng::next_u32() {
    state_ = state_ * 6364136223846793005ull + 1442695040888963407ull;
    auto xorshifted = uint32_t(((state_ >> 18u) ^ state_) >> 27u);
    auto rot = uint32_t(state_ >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
}

float Rng::uniform(float lo, float hi) {
    return lo + (hi - lo) * float(next_u32() >> 8) * (1.0f / 16777216.0f);
}

} // namespace penumbra::meshgen
