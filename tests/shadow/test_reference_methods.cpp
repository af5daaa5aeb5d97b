// CPU half of the reference methods: point shadow volumes (closed, consistently wound, counting
// like a ray cast), their orientation repair, light-sphere samples and weights, image metrics.
#include "helpers.hpp"

#include "penumbra/core/check.hpp"
#include "penumbra/shadow/image_metrics.hpp"
#include "penumbra/shadow/light_samples.hpp"
#include "penumbra/shadow/point_volume.hpp"

#include <glm/geometric.hpp>

#include <cmath>
#include <cstring>
#include <map>

using namespace penumbra::shadow;
using namespace penumbra::shadow::test;

namespace {

std::vector<glm::vec4> volume_of(const std::vector<const Caster*>& cs, glm::vec3 point) {
    std::vector<glm::vec4> out;
    PointVolumeScratch s;
    for (const Caster* c : cs)
        build_point_volume(c->adjacency, c->mesh.positions, point, s, out);
    return out;
}

// Directed edges as bit patterns: a closed, consistently wound soup has each edge's reverse as
// often as the edge itself.
size_t unmatched_edges(const std::vector<glm::vec4>& tris) {
    using Key = std::array<uint32_t, 8>;
    std::map<Key, int> count;
    auto key = [](glm::vec4 a, glm::vec4 b) {
        Key k;
        std::memcpy(k.data(), &a, 16), std::memcpy(k.data() + 4, &b, 16);
        return k;
    };
    for (size_t t = 0; t < tris.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            glm::vec4 a = tris[t + size_t(k)], b = tris[t + size_t(k + 1) % 3];
            if (a.w == 0 && b.w == 0) continue; // edges at infinity: far cap vs side, by direction
            count[key(a, b)]++, count[key(b, a)]--;
        }
    size_t bad = 0;
    for (auto& [k, v] : count)
        bad += v != 0;
    return bad;
}

TEST(PointVolume, ClosedAndConsistentlyWound) {
    Caster box(test::box({-1, 0.5f, -1}, {1, 1.5f, 1}));
    Caster sphere(uv_sphere({2.5f, 1.0f, 0.0f}, 0.7f, 16, 10));
    auto v = volume_of({&box, &sphere}, {0.3f, 5.0f, 0.8f});
    ASSERT_GT(v.size(), 100u);
    EXPECT_EQ(unmatched_edges(v), 0u);
}

TEST(PointVolume, ZFailAndZPassCountsEqualTheRayCast) {
    Caster box(test::box({-1, 0.5f, -1}, {1, 1.5f, 1}));
    Caster sphere(uv_sphere({2.5f, 1.0f, 0.0f}, 0.7f, 16, 10));
    glm::vec3 light{0.3f, 5.0f, 0.8f};
    auto v = volume_of({&box, &sphere}, light);
    RayOccluders occ;
    occ.add(box.mesh.positions, box.mesh.indices);
    occ.add(sphere.mesh.positions, sphere.mesh.indices);
    Rng rng(7);
    int checked = 0, zfail_bad = 0, zpass_bad = 0;
    // Eyes outside every volume; receivers anywhere around (including far below, where a ray
    // behind the receiver enters through a side and leaves through the far cap).
    for (int i = 0; i < 400; ++i) {
        glm::vec3 eye = rng.in_box({-6, 2, -6}, {6, 6, 6});
        if (hard_visibility(occ, light, eye) < 0.5f) continue;
        glm::vec3 p = rng.in_box({-5, -8, -5}, {5, 0.4f, 5});
        glm::dvec3 o(eye), d = glm::normalize(glm::dvec3(p) - o);
        double tp = glm::length(glm::dvec3(p) - o);
        int inside = hard_visibility(occ, light, p) < 0.5f;
        int zfail = -ray_volume_count(v, o, d, tp, 1e6, glm::dvec3(light));
        int zpass = ray_volume_count(v, o, d, 0.0, tp, glm::dvec3(light));
        zfail_bad += (zfail != 0) != bool(inside);
        zpass_bad += (zpass != 0) != bool(inside);
        ++checked;
    }
    EXPECT_GT(checked, 100);
    EXPECT_EQ(zfail_bad, 0);
    EXPECT_EQ(zpass_bad, 0);
}

TEST(PointVolume, OrientRepairsReversedSidesAndLeavesGoodOnesAlone) {
    Caster box(test::box({-1, 0.5f, -1}, {1, 1.5f, 1}));
    Caster sphere(uv_sphere({2.5f, 1.0f, 0.0f}, 0.7f, 16, 10));
    auto good = volume_of({&box, &sphere}, {0.3f, 5.0f, 0.8f});
    auto copy = good;
    EXPECT_EQ(orient_volume_sides(copy), 0u);
    EXPECT_EQ(std::memcmp(copy.data(), good.data(), good.size() * sizeof(glm::vec4)), 0);
    // Reverse every side triangle (the winding the ShadowSystem's volumes had).
    auto bad = good;
    size_t sides = 0;
    for (size_t t = 0; t < bad.size(); t += 3) {
        int finite = (bad[t].w != 0) + (bad[t + 1].w != 0) + (bad[t + 2].w != 0);
        if (finite == 1 || finite == 2) std::swap(bad[t + 1], bad[t + 2]), ++sides;
    }
    ASSERT_GT(sides, 0u);
    EXPECT_GT(unmatched_edges(bad), 0u);
    EXPECT_EQ(orient_volume_sides(bad), sides);
    EXPECT_EQ(unmatched_edges(bad), 0u);
}

TEST(LightSamples, UnitNormalsInsideTheCap) {
    auto s = fibonacci_cap_samples({1, 2, 3}, 0.5f, {0, -1, 0}, 2.0f, 1024);
    ASSERT_EQ(s.normals.size(), 1024u);
    for (auto n : s.normals) {
        EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
        EXPECT_GE(glm::dot(n, glm::vec3(0, -1, 0)), std::cos(2.0f) - 1e-5f);
    }
    EXPECT_NEAR(glm::length(s.position(0) - s.centre), 0.5f, 1e-5f);
}

TEST(LightSamples, WeightsIntegrateTheSpheresSolidAngle) {
    glm::vec3 c{0, 4, 0};
    float r = 0.8f;
    for (glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(3, 0.5f, -2), glm::vec3(-6, 1, 1)}) {
        glm::vec3 axis;
        float cap = visible_cap(c, {0, 0, 0}, 7.0f, axis);
        auto s = fibonacci_cap_samples(c, r, axis, cap, 1024);
        double cap_area = 2.0 * M_PI * r * r * (1.0 - std::cos(double(cap)));
        double omega = 0.0;
        for (size_t k = 0; k < s.normals.size(); ++k)
            omega += sample_weight(s.position(k), s.normals[k], p) * cap_area / 1024.0;
        double d = glm::length(p - c);
        double exact = 2.0 * M_PI * (1.0 - std::sqrt(1.0 - double(r * r) / (d * d)));
        EXPECT_NEAR(omega / exact, 1.0, 0.005) << p.x;
    }
}

// The weighted average over 1024 lattice points against the brute-force solid-angle reference
// (64² jittered rays) behind a straight edge: half an 8-bit step on average along the row, two at
// most (measured 0.00058 mean, 0.0066 max: about 560 of the 1024 points face a receiver here).
TEST(LightSamples, StratifiedAverageMatchesTheSolidAngleReference) {
    Caster plate(test::quad({-20, 2, -20}, {0, 2, -20}, {0, 2, 20}, {-20, 2, 20}));
    RayOccluders occ;
    occ.add(plate.mesh.positions, plate.mesh.indices);
    ShadowLight light{{0, 5, 0}, 0.6f};
    glm::vec3 axis;
    float cap = visible_cap(light.centre, {0, 0, 0}, 3.0f, axis);
    auto s = fibonacci_cap_samples(light.centre, light.radius, axis, cap, 1024);
    double max_err = 0, sum_err = 0;
    int n = 0;
    for (float x = -1.2f; x <= 1.2f; x += 0.05f) {
        glm::vec3 p{x, 0, 0.3f};
        double num = 0, den = 0;
        for (size_t k = 0; k < s.normals.size(); ++k) {
            double w = sample_weight(s.position(k), s.normals[k], p);
            if (w <= 0) continue;
            den += w;
            if (!occ.segment_blocked(glm::dvec3(p), glm::dvec3(s.position(k)))) num += w;
        }
        double ref = reference_visibility(occ, light, p, {64, 3});
        double e = std::abs(num / den - ref);
        max_err = std::max(max_err, e), sum_err += e, ++n;
    }
    std::printf("1024 lattice points vs 64^2 rays: mean %.5f max %.5f\n", sum_err / n, max_err);
    EXPECT_LT(sum_err / n, 0.5 / 255.0);
    EXPECT_LT(max_err, 2.0 / 255.0);
}

TEST(ImageMetrics, KnownNumbers) {
    // Reference: 2 umbra, 4 penumbra, 2 lit, 2 outside the mask.
    std::vector<float> ref{0, 0, 0.2f, 0.4f, 0.6f, 0.8f, 1, 1, 0.5f, 0.5f};
    std::vector<float> tst{0, 0.01f, 0.2f, 0.5f, 0.6f, 0.7f, 1, 0.99f, 0, 0};
    std::vector<uint8_t> mask{1, 1, 1, 1, 1, 1, 1, 1, 0, 0};
    auto e = compare_images(tst, ref, mask);
    EXPECT_EQ(e.penumbra.pixels, 4u);
    EXPECT_NEAR(e.penumbra.mae, 0.05, 1e-6);
    EXPECT_NEAR(e.penumbra.max, 0.1, 1e-6);
    EXPECT_NEAR(e.penumbra.p95, 0.1, 1e-6);
    EXPECT_NEAR(e.penumbra.over_1_255, 0.5, 1e-9);
    EXPECT_NEAR(e.penumbra.over_5pct, 0.5, 1e-9);
    EXPECT_EQ(e.receivers.pixels, 8u);
    EXPECT_NEAR(e.receivers.mae, 0.22 / 8.0, 1e-6);
    EXPECT_NEAR(e.receivers.over_1_255, 4.0 / 8.0, 1e-9);
    EXPECT_NEAR(e.receivers.over_5pct, 2.0 / 8.0, 1e-9);
    auto d = abs_difference(tst, ref, mask);
    EXPECT_NEAR(d[3], 0.1f, 1e-6f);
    EXPECT_EQ(d[8], 0.0f);
}

TEST(ImageMetrics, PercentileIsNearestRank) {
    std::vector<double> e;
    for (int i = 1; i <= 100; ++i)
        e.push_back(i / 100.0);
    auto s = error_stats(e);
    EXPECT_NEAR(s.p95, 0.95, 1e-12);
    EXPECT_NEAR(s.mae, 0.505, 1e-12);
    EXPECT_EQ(error_stats({}).pixels, 0u);
    EXPECT_EQ(error_stats({0.3}).p95, 0.3);
}

TEST(ImageMetrics, MismatchedSizesAreAContractViolation) {
    std::vector<float> a(3), b(4);
    std::vector<uint8_t> m(3);
    EXPECT_THROW(compare_images(a, b, m), penumbra::ContractViolation);
}

} // namespace
