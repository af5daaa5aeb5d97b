// The exact method's CPU half: its method names, the potential silhouette edges, the depth-
// complexity model against ray casting with the same samples, the closed form against
// integration and the straight edge, and the screen bins against the unbinned model.
#include "analytic_edge.hpp"
#include "helpers.hpp"

#include "penumbra/shadow/exact.hpp"
#include "penumbra/shadow/method.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>

namespace penumbra::shadow {
namespace {

using test::Caster;
using test::LightRun;

TEST(ExactMethod, ParsesSampleCounts) {
    auto m = parse_shadow_method("exact");
    ASSERT_TRUE(m);
    EXPECT_EQ(m->kind, MethodKind::Exact);
    EXPECT_EQ(m->samples, kExactDefaultSamples);
    EXPECT_EQ(m->name(), "exact");
    EXPECT_EQ(m->samples, 128);
    auto m128 = parse_shadow_method("exact:128"); // the default, named as such
    ASSERT_TRUE(m128);
    EXPECT_EQ(m128->samples, 128);
    EXPECT_EQ(m128->name(), "exact");
    auto m64 = parse_shadow_method("exact:64");
    ASSERT_TRUE(m64);
    EXPECT_EQ(m64->samples, 64);
    EXPECT_EQ(m64->name(), "exact:64");
    for (const char* bad : {"exact:0", "exact:33", "exact:288", "exact:", "exact:+64", "exact:64x"})
        EXPECT_FALSE(parse_shadow_method(bad)) << bad;
    for (std::string_view menu : kShadowMethodMenu)
        EXPECT_TRUE(parse_shadow_method(menu)) << menu;
}

struct Scene {
    std::vector<std::unique_ptr<Caster>> casters;
    LightRun run;
    std::vector<GpuExactEdge> edges;

    void build(const ShadowLight& light) {
        run.options.build_exact = true;
        std::vector<const Caster*> cs;
        for (auto& c : casters)
            cs.push_back(c.get());
        run.run(cs, light);
        edges.clear();
        for (const CasterShadow& c : run.out.casters)
            edges.insert(edges.end(), c.exact_edges.begin(), c.exact_edges.end());
    }
    int h(glm::vec3 p) const {
        return cap_crossings(run.out, run.casters, run.out.light.centre, p);
    }
    float model(glm::vec3 p, int samples, bool closed_form) const {
        return exact_visibility(p, run.out.light, edges, h(p),
                                {.samples = samples, .closed_form = closed_form});
    }
    float reference(glm::vec3 p, int samples) const {
        return exact_visibility_reference(p, run.out.light, run.casters, samples);
    }
};

TEST(ExactEdges, PointLightKeepsExactlyTheSilhouette) {
    Scene s;
    s.casters.push_back(std::make_unique<Caster>(test::torus({0, 2, 0}, 1.0f, 0.35f, 32, 16)));
    s.build({{0.7f, 6.0f, 0.3f}, 0.0f});
    size_t silhouette = 0;
    for (const CasterShadow& c : s.run.out.casters)
        silhouette += c.silhouette.size();
    EXPECT_EQ(s.edges.size(), silhouette);
    Scene big;
    big.casters.push_back(std::make_unique<Caster>(test::torus({0, 2, 0}, 1.0f, 0.35f, 32, 16)));
    big.build({{0.7f, 6.0f, 0.3f}, 1.0f});
    EXPECT_GT(big.edges.size(), silhouette); // a wider band of potential silhouettes
}

TEST(ExactEdges, OpenEdgesFacingAwayFromTheWholeLightAreDropped) {
    Scene up, down;
    up.casters.push_back(std::make_unique<Caster>(
        test::quad({-1, 1, -1}, {-1, 1, 1}, {1, 1, 1}, {1, 1, -1}))); // faces +y
    up.build({{0, 4, 0}, 0.5f});
    EXPECT_EQ(up.edges.size(), 4u);
    down.casters.push_back(std::make_unique<Caster>(
        test::quad({-1, 1, -1}, {1, 1, -1}, {1, 1, 1}, {-1, 1, 1}))); // faces -y
    down.build({{0, 4, 0}, 0.5f});
    EXPECT_EQ(down.edges.size(), 0u);
}

// Receiver points on the ground y = 0 under the casters, and some in the air between them.
std::vector<glm::vec3> probe_points(float extent, int n, uint32_t seed) {
    std::vector<glm::vec3> pts;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            pts.push_back({extent * (2.0f * (float(i) + 0.5f) / float(n) - 1.0f), 0.0f,
                           extent * (2.0f * (float(j) + 0.5f) / float(n) - 1.0f)});
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-extent, extent), y(0.0f, 1.5f);
    for (int i = 0; i < n * n / 4; ++i)
        pts.push_back({u(rng), y(rng), u(rng)});
    return pts;
}

// The model equals ray casting with the same samples (closed form off) except where a sample
// ray grazes an edge; both are the same estimator.
void expect_model_matches_reference(const Scene& s, float extent, int samples) {
    const auto pts = probe_points(extent, 24, 7);
    int differing = 0, penumbra = 0;
    double worst = 0.0;
    for (glm::vec3 p : pts) {
        const float m = s.model(p, samples, false), r = s.reference(p, samples);
        if (r > 0.0f && r < 1.0f) ++penumbra;
        const double diff = std::abs(double(m) - double(r));
        if (diff > 1e-4) ++differing;
        worst = std::max(worst, diff);
    }
    EXPECT_GT(penumbra, int(pts.size()) / 20) << "the probes should cross penumbrae";
    EXPECT_LE(differing, int(pts.size()) / 100) << "worst " << worst;
    EXPECT_LT(worst, 0.1);
}

TEST(ExactModel, MatchesRayCastingOnOverlappingSpheres) {
    Scene s;
    s.casters.push_back(std::make_unique<Caster>(test::uv_sphere({-0.4f, 1.5f, 0}, 0.6f, 24, 12)));
    s.casters.push_back(
        std::make_unique<Caster>(test::uv_sphere({0.4f, 1.7f, 0.2f}, 0.6f, 24, 12)));
    s.build({{0.3f, 5.0f, 0.2f}, 1.2f}); // a light larger than the occluders' features
    expect_model_matches_reference(s, 3.0f, 64);
}

TEST(ExactModel, MatchesRayCastingOnSelfShadowingTorusAndOpenQuad) {
    Scene s;
    s.casters.push_back(std::make_unique<Caster>(test::torus({0, 1.2f, 0}, 0.9f, 0.3f, 24, 12)));
    s.casters.push_back(std::make_unique<Caster>(test::quad(
        {0.5f, 2.2f, 0.5f}, {0.5f, 2.2f, 1.5f}, {1.5f, 2.2f, 1.5f}, {1.5f, 2.2f, 0.5f})));
    s.build({{-0.5f, 4.5f, 0.8f}, 0.8f});
    expect_model_matches_reference(s, 3.0f, 128);
}

TEST(ExactModel, MatchesRayCastingOnANoisySphere) {
    Scene s;
    s.casters.push_back(
        std::make_unique<Caster>(test::noisy_sphere({0, 1.5f, 0}, 0.8f, 32, 16, 0.15f, 3)));
    s.build({{1.0f, 5.0f, -0.5f}, 0.7f});
    expect_model_matches_reference(s, 3.0f, 64);
}

// A hard count one too low (a quad grazing the surface at a terminator) leaves some samples below
// zero; lifting them gives the answer of the right count wherever some sample sees the light.
TEST(ExactModel, RecoversFromAHardCountOneTooLow) {
    Scene s;
    s.casters.push_back(std::make_unique<Caster>(test::uv_sphere({0, 1.5f, 0}, 0.6f, 24, 12)));
    s.build({{0.3f, 5.0f, 0.2f}, 1.0f});
    int penumbra = 0;
    for (glm::vec3 p : probe_points(2.0f, 24, 5))
        for (bool closed_form : {false, true}) {
            const int h = s.h(p);
            const ExactOptions o{.samples = 64, .closed_form = closed_form};
            const float v = exact_visibility(p, s.run.out.light, s.edges, h, o);
            if (!(v > 0.0f && v < 1.0f)) continue;
            ++penumbra;
            EXPECT_EQ(exact_visibility(p, s.run.out.light, s.edges, h - 1, o), v);
        }
    EXPECT_GT(penumbra, 50);
}

TEST(ExactClosedForm, SegmentFractionMatchesIntegration) {
    // Directions uniform in solid angle over the cone, on a fine stratified grid.
    for (double theta : {0.05, 0.3, 0.7})
        for (double frac_delta : {0.0, 0.3, 0.6, 0.95}) {
            const double delta = frac_delta * theta;
            const glm::dvec3 m(0.0, std::cos(delta), -std::sin(delta)); // plane normal, off axis
            const int nu = 600, nphi = 600;
            double beyond = 0.0;
            for (int i = 0; i < nu; ++i) {
                const double cz = 1.0 - (double(i) + 0.5) / nu * (1.0 - std::cos(theta));
                const double sz = std::sqrt(1.0 - cz * cz);
                for (int j = 0; j < nphi; ++j) {
                    const double phi = 2.0 * std::numbers::pi * (double(j) + 0.5) / nphi;
                    const glm::dvec3 d(sz * std::cos(phi), sz * std::sin(phi), cz);
                    if (glm::dot(d, m) > 0.0) beyond += 1.0;
                }
            }
            EXPECT_NEAR(exact_segment_fraction(delta, theta), beyond / (nu * nphi), 2e-3)
                << "theta " << theta << " delta " << delta;
        }
    EXPECT_DOUBLE_EQ(exact_segment_fraction(0.4, 0.3), 0.0);
}

// Tiny lights (a cap 1e-12 rad wide: 1 - cos rounds to 0) get the flat disk's segment, finite
// and continuous where the formulas meet; the model stays in [0, 1] (a fuzzer case: a light of
// radius 5e-12 at 1.25e6).
TEST(ExactClosedForm, TinyLightsStayFiniteAndContinuous) {
    for (double theta : {1e-12, 1e-6, 1e-3, 0.5 * kExactPlanarTheta})
        for (double x : {0.0, 0.2, 0.5, 0.9, 0.999}) {
            const double f = exact_segment_fraction(std::atan(x * std::tan(theta)), theta);
            EXPECT_NEAR(f, (std::acos(x) - x * std::sqrt(1.0 - x * x)) / std::numbers::pi, 1e-9)
                << theta << " " << x;
        }
    for (double x : {0.0, 0.3, 0.7, 0.95}) {
        const double below = kExactPlanarTheta * (1.0 - 1e-9), above = kExactPlanarTheta;
        EXPECT_NEAR(exact_segment_fraction(std::atan(x * std::tan(below)), below),
                    exact_segment_fraction(std::atan(x * std::tan(above)), above), 1e-4)
            << x;
    }
    const ShadowLight light{{1.8e-12f, -1e6f, 7e-12f}, 5.46e-12f};
    GpuExactEdge e;
    e.a = glm::vec4(-1e3f, 0.0f, -1.0f, 1.0f), e.b = glm::vec4(1e3f, 0.0f, -1.0f, 1.0f);
    e.plane_fwd = glm::vec4(0.0f, 0.0f, 1.0f, 1.0f);  // z = -1: faces +z
    e.plane_back = glm::vec4(0.0f, 0.0f, 0.0f, 0.0f); // open edge
    for (float z : {-1.0f, -0.999f, -1.001f, 0.0f}) {
        const float v = exact_visibility(glm::vec3(0.0f, 2.5e5f, z), light, {&e, 1}, 0);
        EXPECT_TRUE(v >= 0.0f && v <= 1.0f) << z << " " << v;
    }
}

TEST(ExactClosedForm, StraightEdgeMatchesTheCircularSegment) {
    // A large occluder y = 2, x < 0 under a light at height 6: receivers on y = 0 across the
    // penumbra of its straight edge x = 0.
    Scene s;
    s.casters.push_back(
        std::make_unique<Caster>(test::quad({-20, 2, -20}, {-20, 2, 20}, {0, 2, 20}, {0, 2, -20})));
    const ShadowLight light{{0.0f, 6.0f, 0.0f}, 0.5f};
    s.build(light);
    double sum = 0.0;
    int n = 0;
    // Off the point right under the edge, where the centre's ray grazes it (a tie in h).
    for (int i = 0; i < 100; ++i) {
        const glm::vec3 p(-0.35f + 0.7f * (float(i) + 0.5f) / 100.0f, 0.0f, 0.1f);
        const double d = penumbra::test::disk_offset(p, light.centre, light.radius, {0, 2, 0},
                                                     {0, 0, 1}, {-1, 2, 0});
        if (std::abs(d) >= 1.0) continue;
        const double truth = penumbra::test::segment_fraction(d);
        sum += std::abs(double(s.model(p, 64, true)) - truth);
        ++n;
    }
    ASSERT_GT(n, 30);
    EXPECT_LT(sum / n, 0.002);
}

// The hull tests' casters: a torus and a sphere beside it, over the box [-3, 3] x [0, 2] x [-3, 3].
void add_torus_and_sphere(Scene& s) {
    s.casters.push_back(std::make_unique<Caster>(test::torus({0, 1.2f, 0}, 0.9f, 0.3f, 24, 12)));
    s.casters.push_back(std::make_unique<Caster>(test::uv_sphere({1.2f, 0.8f, 1.0f}, 0.4f, 16, 8)));
}

// Every probe point where an edge alone changes a sample's count lies in that edge's region box
// (the screen rectangles of edges without a hull come from it), and some edges have hulls.
TEST(ExactHulls, RegionBoxesHoldEveryPointTheirEdgeChanges) {
    Scene s;
    add_torus_and_sphere(s);
    const ShadowLight light{{-0.5f, 4.5f, 0.8f}, 0.8f};
    s.build(light);
    const glm::vec3 lo(-3.0f, 0.0f, -3.0f), hi(3.0f, 2.0f, 3.0f), eye(4.0f, 5.0f, 6.0f);
    ExactHulls hulls;
    build_exact_hulls(s.edges, light, lo, hi, eye, 0.1f, false, hulls);
    ASSERT_EQ(hulls.boxes.size(), 2 * s.edges.size());
    EXPECT_GT(hulls.far_indices.size(), 0u);
    int checked = 0, outside = 0;
    const ExactOptions o{.samples = 64, .closed_form = false};
    for (glm::vec3 p : probe_points(2.9f, 16, 3))
        for (size_t e = 0; e < s.edges.size(); ++e) {
            if (exact_visibility(p, light, {&s.edges[e], 1}, 0, o) == 1.0f) continue;
            ++checked;
            const glm::vec4 blo = hulls.boxes[2 * e], bhi = hulls.boxes[2 * e + 1];
            if (blo.w != 0.0f) continue; // unbounded: every pixel visits it
            outside += !(glm::all(glm::lessThanEqual(glm::vec3(blo) - 1e-4f, p)) &&
                         glm::all(glm::lessThanEqual(p, glm::vec3(bhi) + 1e-4f)));
        }
    EXPECT_GT(checked, 200);
    EXPECT_EQ(outside, 0);
}

// Every point where an edge changes a sample's count lies inside one of the convex pieces the
// list pass rasterizes for it (its influence hull cut to the receivers' box, whole or cut to the
// dihedral pieces): the pieces, not only their boxes, are conservative.
// The hulls' pieces as planes: triangles grouped by the vertex range append_hull gave each
// (pieces share none); slivers' planes are left out (they mean nothing).
struct Piece {
    uint32_t edge;
    uint32_t facing; // GpuWedgeVertex::facing: the k it is for (kAnyFacing: either)
    std::vector<glm::dvec4> planes;
    bool counts(int k) const {
        return facing == kAnyFacing || (k > 0 ? facing == kFacingPlus : facing == kFacingMinus);
    }
    bool holds(glm::vec3 p, double tolerance) const {
        for (const glm::dvec4& pl : planes)
            if (glm::dot(glm::dvec3(pl), glm::dvec3(p)) + pl.w > tolerance) return false;
        return true;
    }
};

// The model's k at p (exact.cpp: a triangle faces away only beyond kBehindEpsilon of the
// light's distance behind its plane).
int edge_k(const GpuExactEdge& e, const ShadowLight& light, glm::vec3 p) {
    const float eps = -1e-5f * glm::length(light.centre - p);
    return int(glm::dot(glm::vec3(e.plane_fwd), p) + e.plane_fwd.w < eps) -
           int(glm::dot(glm::vec3(e.plane_back), p) + e.plane_back.w < eps);
}

std::vector<Piece> hull_pieces(const ExactHulls& hulls, glm::vec3 lo, glm::vec3 hi) {
    // An edge has at most one piece per facing (its two dihedral pieces, or one whole).
    std::vector<Piece> pieces;
    std::map<std::pair<uint32_t, uint32_t>, size_t> piece_of;
    for (const auto* list : {&hulls.far_indices, &hulls.near_indices})
        for (size_t t = 0; t + 2 < list->size(); t += 3) {
            const GpuWedgeVertex& v0 = hulls.vertices[(*list)[t]];
            auto [it, fresh] = piece_of.try_emplace({v0.wedge, v0.facing}, pieces.size());
            if (fresh) pieces.push_back({v0.wedge, v0.facing, {}});
            const glm::dvec3 a(v0.position), b(hulls.vertices[(*list)[t + 1]].position),
                c(hulls.vertices[(*list)[t + 2]].position);
            const glm::dvec3 n = glm::cross(b - a, c - a);
            const double len = glm::length(n), extent = glm::length(glm::dvec3(hi - lo));
            if (len < 1e-6 * extent * extent) continue;
            pieces[it->second].planes.push_back(glm::dvec4(n / len, -glm::dot(n / len, a)));
        }
    return pieces;
}

// A light, and whether the hulls are cut to their dihedral pieces.
class ExactPieces : public ::testing::TestWithParam<std::tuple<ShadowLight, bool>> {};

TEST_P(ExactPieces, HoldEveryPointTheirEdgeChanges) {
    Scene s;
    add_torus_and_sphere(s);
    const auto [light, dihedral] = GetParam();
    s.build(light);
    const glm::vec3 lo(-3.0f, 0.0f, -3.0f), hi(3.0f, 2.0f, 3.0f), eye(4.0f, 5.0f, 6.0f);
    ExactHulls hulls;
    build_exact_hulls(s.edges, light, lo, hi, eye, 0.1f, dihedral, hulls);
    const std::vector<Piece> pieces = hull_pieces(hulls, lo, hi);
    std::vector<bool> unbounded(s.edges.size(), false);
    for (uint32_t e : hulls.unbounded)
        unbounded[e] = true;
    // Edges through the light have pieces too (checked below with the rest).
    int through_light = 0;
    Wedge w;
    for (size_t e = 0; e < s.edges.size(); ++e)
        through_light += !unbounded[e] && !exact_influence_wedge(glm::vec3(s.edges[e].a),
                                                                 glm::vec3(s.edges[e].b), light, w);
    EXPECT_GT(through_light, 20); // 44 and 64 of about 430
    int checked = 0, outside = 0, twice = 0;
    const ExactOptions o{.samples = 64, .closed_form = false};
    for (glm::vec3 p : probe_points(2.9f, 16, 3))
        for (size_t e = 0; e < s.edges.size(); ++e) {
            if (unbounded[e] || exact_visibility(p, light, {&s.edges[e], 1}, 0, o) == 1.0f)
                continue;
            ++checked;
            // Exactly one piece counts p for this edge: the one of p's k (a ray may cross both
            // dihedral pieces before p; the list pass keeps the fragment of p's own).
            const int k = edge_k(s.edges[e], light, p);
            int holding = 0;
            for (const Piece& pc : pieces)
                holding += pc.edge == e && pc.counts(k) && pc.holds(p, 1e-4);
            outside += holding == 0;
            twice += holding > 1;
        }
    EXPECT_GT(checked, 200);
    EXPECT_EQ(outside, 0) << "of " << checked;
    EXPECT_EQ(twice, 0) << "of " << checked;
}

// The list pass as the GPU runs it, on the CPU: from an eye outside, each piece whose boundary
// the segment eye -> p enters before p makes a fragment, and a fragment pushes the edge when p
// has k != 0 there, whether or not p lies in that piece. The two dihedral pieces meet along the
// edge's line, so a segment can cross both; each piece counts only p of its own k, and every
// point the edge changes is counted exactly once.
TEST_P(ExactPieces, ListPassCountsEachEdgeOnce) {
    Scene s;
    add_torus_and_sphere(s);
    const auto [light, dihedral] = GetParam();
    s.build(light);
    const glm::vec3 lo(-3.0f, 0.0f, -3.0f), hi(3.0f, 2.0f, 3.0f);
    ExactHulls hulls;
    build_exact_hulls(s.edges, light, lo, hi, glm::vec3(4.0f, 5.0f, 6.0f), 0.1f, dihedral, hulls);
    const std::vector<Piece> pieces = hull_pieces(hulls, lo, hi);
    // 0: the segment misses the piece; 1: it enters it before p; -1: the eye is inside.
    auto entered = [](const Piece& pc, glm::dvec3 e, glm::dvec3 p) {
        double t_in = 0.0, t_out = 1.0;
        bool outside = false;
        for (const glm::dvec4& pl : pc.planes) {
            const double f0 = glm::dot(glm::dvec3(pl), e) + pl.w;
            const double f1 = glm::dot(glm::dvec3(pl), p) + pl.w;
            if (f0 > 0.0) {
                outside = true;
                if (f1 > 0.0) return 0;
                t_in = std::max(t_in, f0 / (f0 - f1));
            } else if (f1 > 0.0) {
                t_out = std::min(t_out, f0 / (f0 - f1));
            }
        }
        if (!outside) return -1;
        return t_in <= t_out ? 1 : 0;
    };
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    int checked = 0, wrong = 0, crossed_both = 0;
    const ExactOptions o{.samples = 64, .closed_form = false};
    for (glm::vec3 p : probe_points(2.9f, 16, 3))
        for (size_t e = 0; e < s.edges.size(); ++e) {
            const int k = edge_k(s.edges[e], light, p);
            if (k == 0 || exact_visibility(p, light, {&s.edges[e], 1}, 0, o) == 1.0f) continue;
            for (int view = 0; view < 8; ++view) {
                const glm::vec3 eye = glm::vec3(0.0f, 1.0f, 0.0f) +
                                      9.0f * glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
                int counted = 0, any = 0;
                bool eye_inside = false;
                for (const Piece& pc : pieces) {
                    if (pc.edge != e) continue;
                    const int hit = entered(pc, glm::dvec3(eye), glm::dvec3(p));
                    eye_inside = eye_inside || hit < 0;
                    any += hit > 0;
                    counted += hit > 0 && pc.counts(k);
                }
                if (eye_inside) continue;
                ++checked;
                wrong += counted != 1;
                crossed_both += any > 1;
            }
        }
    EXPECT_GT(checked, 1000);
    if (dihedral) {
        EXPECT_GT(crossed_both, 0); // the case the facing is for
    }
    EXPECT_EQ(wrong, 0) << "of " << checked;
}

// A light high above, and one just above the sphere and the torus (wide influence wedges, cut
// twice). Both have edges whose line passes through the light, whose piece is their box cut to
// the pyramid around their cone.
INSTANTIATE_TEST_SUITE_P(
    ExactHulls, ExactPieces,
    ::testing::Combine(::testing::Values(ShadowLight{{-0.5f, 4.5f, 0.8f}, 0.8f},
                                         ShadowLight{{1.2f, 2.0f, 1.0f}, 0.5f}),
                       ::testing::Bool()));

// An edge whose line passes through the light: every point of its region (an edge point e, a
// light point l, p = e + t(e - l)) inside the receivers' box where the edge is a silhouette lies
// in its piece of that k: the region box cut to the pyramid around the cone and to the dihedral
// pieces. Sampled on the region itself, its rim included (l on the sphere's silhouette from e),
// where a cone too narrow would show.
TEST(ExactHulls, ThroughLightPiecesHoldTheirWholeRegion) {
    for (bool dihedral : {false, true}) {
        SCOPED_TRACE(dihedral ? "dihedral pieces" : "whole hulls");
        Scene s;
        add_torus_and_sphere(s);
        const ShadowLight light{{1.2f, 2.0f, 1.0f}, 0.5f};
        s.build(light);
        const glm::vec3 lo(-3.0f, 0.0f, -3.0f), hi(3.0f, 2.0f, 3.0f), eye(4.0f, 5.0f, 6.0f);
        ExactHulls hulls;
        build_exact_hulls(s.edges, light, lo, hi, eye, 0.1f, dihedral, hulls);
        const std::vector<Piece> pieces = hull_pieces(hulls, lo, hi);
        std::mt19937 rng(3);
        std::uniform_real_distribution<float> u01(0.0f, 1.0f);
        int edges = 0, checked = 0, outside = 0;
        Wedge w;
        for (size_t e = 0; e < s.edges.size(); ++e) {
            const glm::vec3 a(s.edges[e].a), b(s.edges[e].b);
            if (exact_influence_wedge(a, b, light, w)) continue; // a regular piece
            bool has_piece = false;
            for (const Piece& pc : pieces)
                has_piece = has_piece || pc.edge == e;
            if (!has_piece) continue; // kept as a rectangle
            ++edges;
            for (int k = 0; k < 2000; ++k) {
                const glm::vec3 q = a + u01(rng) * (b - a);
                // A light point on the sphere's silhouette seen from q (k even: the line from it
                // through q is tangent to the sphere, the cone's rim) or anywhere on the sphere.
                const glm::vec3 axis = glm::normalize(q - light.centre);
                const float c = light.radius / glm::length(q - light.centre);
                glm::vec3 g =
                    glm::normalize(glm::vec3(u01(rng) - 0.5f, u01(rng) - 0.5f, u01(rng) - 0.5f));
                if (k % 2 == 0)
                    g = c * axis +
                        std::sqrt(1.0f - c * c) * glm::normalize(g - glm::dot(g, axis) * axis);
                const glm::vec3 l = light.centre + light.radius * g;
                const glm::vec3 p = q + (8.0f * u01(rng)) * (q - l);
                if (!glm::all(glm::lessThanEqual(lo, p)) || !glm::all(glm::lessThanEqual(p, hi)))
                    continue;
                const int kp = edge_k(s.edges[e], light, p);
                if (kp == 0) continue; // not a silhouette from p: no piece need hold it
                ++checked;
                bool inside = false;
                for (const Piece& pc : pieces)
                    inside = inside || (pc.edge == e && pc.counts(kp) && pc.holds(p, 1e-4));
                outside += !inside;
            }
        }
        EXPECT_GT(edges, 20);
        EXPECT_GT(checked, 1000); // most of the cone has k = 0
        EXPECT_EQ(outside, 0) << "of " << checked;
    }
}

} // namespace
} // namespace penumbra::shadow

namespace penumbra::shadow {
namespace {

// Every point where one edge changes a sample's count lies in that edge's influence wedge.
TEST(ExactInfluence, WedgeHoldsEveryPointTheEdgeChanges) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    int checked = 0, missed = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const ShadowLight light{{u(rng), 4.0f + u(rng), u(rng)}, 0.3f + 0.3f * (u(rng) + 1.0f)};
        const glm::vec3 a(u(rng), 1.5f + 0.5f * u(rng), u(rng));
        const glm::vec3 b = a + 0.6f * glm::vec3(u(rng), 0.5f * u(rng), u(rng));
        // Two triangles folding about the edge so that it is a silhouette from most points.
        GpuExactEdge e{glm::vec4(a, 0), glm::vec4(b, 0), glm::vec4(0), glm::vec4(0)};
        const glm::vec3 n0 = glm::normalize(glm::cross(b - a, glm::vec3(u(rng), u(rng), u(rng))));
        e.plane_fwd = glm::vec4(n0, -glm::dot(n0, a)); // open edge: the other plane zero
        Wedge w;
        if (!exact_influence_wedge(a, b, light, w)) continue;
        for (int i = 0; i < 2000; ++i) {
            const glm::vec3 p(3.0f * u(rng), 1.0f + 1.0f * u(rng), 3.0f * u(rng));
            const float v =
                exact_visibility(p, light, {&e, 1}, 0, {.samples = 64, .closed_form = false});
            if (v == 1.0f) continue;
            ++checked;
            const float worst = std::max({glm::dot(glm::vec3(w.front), p) + w.front.w,
                                          glm::dot(glm::vec3(w.back), p) + w.back.w,
                                          glm::dot(glm::vec3(w.left), p) + w.left.w,
                                          glm::dot(glm::vec3(w.right), p) + w.right.w});
            missed += worst > 1e-4f;
        }
    }
    EXPECT_GT(checked, 1000);
    EXPECT_EQ(missed, 0);
}

// The depth range a box's points can have, for the rectangles of edges without a hull: every
// point of the box in front of the eye lies within it, and the range is tight (a corner).
TEST(ExactHulls, BoxDepthHoldsEveryVisiblePointOfTheBox) {
    // Reversed-Z infinite perspective, as scene::perspective_reversed_infinite.
    glm::mat4 proj(0.0f);
    proj[0][0] = 1.2f, proj[1][1] = 1.6f, proj[2][3] = -1.0f, proj[3][2] = 0.05f;
    const glm::mat4 vp = proj * glm::lookAt(glm::vec3(3, 2, 6), glm::vec3(0), glm::vec3(0, 1, 0));
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-8.0f, 8.0f), t(0.0f, 1.0f);
    int visible = 0;
    for (int box = 0; box < 200; ++box) {
        glm::vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
        const glm::vec3 lo = glm::min(a, b), hi = glm::max(a, b);
        float near = 0.0f, far = 0.0f;
        exact_box_depth(lo, hi, vp, near, far);
        ASSERT_LE(far, near);
        float seen_near = 0.0f, seen_far = 1.0f; // what the samples reach
        for (int k = 0; k < 208; ++k) {          // the corners, then points inside
            const glm::vec3 f = k < 8 ? glm::vec3(k & 1, (k >> 1) & 1, (k >> 2) & 1)
                                      : glm::vec3(t(rng), t(rng), t(rng));
            const glm::vec4 c = vp * glm::vec4(lo + (hi - lo) * f, 1.0f);
            if (c.w <= 0.05f) continue; // behind the near plane: never a scene point
            const float z = c.z / c.w;
            EXPECT_GE(z, far * (1.0f - 1e-5f)) << box;
            EXPECT_LE(z, near * (1.0f + 1e-5f)) << box;
            seen_near = std::max(seen_near, z), seen_far = std::min(seen_far, z);
            ++visible;
        }
        // Where the whole box is in front, the range is tight: its corners reach both ends.
        bool in_front = true;
        for (int i = 0; i < 8; ++i)
            in_front &= (vp * glm::vec4((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y,
                                        (i & 4) ? hi.z : lo.z, 1.0f))
                            .w > 0.05f;
        if (in_front) {
            EXPECT_LT(near, 1.0f) << box;
            EXPECT_GT(far, 0.0f) << box;
            EXPECT_NEAR(seen_far, far, 1e-5f * far) << box;
            EXPECT_NEAR(seen_near, near, 1e-5f * near) << box;
        }
    }
    EXPECT_GT(visible, 10000);
}

} // namespace
} // namespace penumbra::shadow
