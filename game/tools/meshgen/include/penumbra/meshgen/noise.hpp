// Deterministic 2D value noise and fractal Brownian motion for landscapes. Integer hashing and
// polynomial interpolation only (no <random> distributions, no transcendental functions), so the
// same seed gives the same terrain on every standard library.
#pragma once

#include <cstdint>

namespace penumbra::meshgen {

// 32-bit avalanche hash (lowbias32).
uint32_t hash32(uint32_t x);
// A uniform float in [0, 1) from lattice coordinates and a seed.
float lattice_value(int32_t x, int32_t y, uint32_t seed);

// Value noise in [0, 1), C2-continuous (quintic fade).
float value_noise(float x, float y, uint32_t seed);

struct FbmParams {
    int octaves = 6;
    float lacunarity = 2.0f; // frequency ratio between octaves
    float gain = 0.5f;       // amplitude ratio between octaves
    uint32_t seed = 1;
};

// Sum of octaves, normalised to [0, 1).
float fbm(float x, float y, const FbmParams& p = {});

// A small deterministic generator for placement jitter: PCG-like, xorshift output.
class Rng {
public:
    explicit Rng(uint64_t seed) : state_(seed * 0x9E3779B97F4A7C15ull + 1) {}
    uint32_t next_u32();
    float uniform(float lo = 0.0f, float hi = 1.0f); // [lo, hi)

private:
    uint64_t state_;
};

} // namespace penumbra::meshgen
