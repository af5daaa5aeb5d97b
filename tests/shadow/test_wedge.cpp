// Wedge geometry [§4.1]: planes through their edges, shared side planes and directions,
// s = 1 / 0 on the front / back planes, C0 continuity across side planes, radius 0, corner
// wedges (Fig. 7), parallel-edge removal (§8) and crossed side planes (Fig. 6).
#include "helpers.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace penumbra::shadow::test {
namespace {

float dist(glm::vec4 p, glm::vec3 x) {
    return li::plane_distance(p, x);
}

struct Scene {
    std::vector<std::unique_ptr<Caster>> casters;
    std::vector<ShadowLight> lights;
};

Scene standard_scene() {
    Scene s;
    s.casters.push_back(std::make_unique<Caster>(uv_sphere(glm::vec3(0), 1.0f, 24, 12)));
    s.casters.push_back(std::make_unique<Caster>(box(glm::vec3(-1), glm::vec3(1))));
    s.casters.push_back(std::make_unique<Caster>(torus(glm::vec3(0), 1.0f, 0.35f, 32, 12)));
    s.casters.push_back(std::make_unique<Caster>(humanoid_blob(glm::vec3(0, 0, -1), 2.0f)));
    s.casters.push_back(
        std::make_unique<Caster>(noisy_sphere(glm::vec3(0), 1.0f, 32, 16, 0.3f, 9)));
    s.lights = {{{0.5f, 1.0f, 6.0f}, 0.0f},
                {{3.0f, -2.0f, 5.0f}, 0.3f},
                {{-1.0f, 0.5f, 4.0f}, 1.0f},
                {{2.0f, 2.0f, 3.5f}, 2.5f}};
    return s;
}

// Calls f(run, caster) for every caster x light of the standard scene.
template <class F>
void for_each_run(F f) {
    Scene s = standard_scene();
    for (const auto& c : s.casters)
        for (const ShadowLight& l : s.lights) {
            LightRun run;
            run.run({c.get()}, l);
            ASSERT_GT(run.wedges.wedges.size(), 0u);
            f(run, *c, l);
        }
}

// Wedge index ranges of each loop.
std::vector<std::pair<size_t, size_t>> loop_ranges(const std::vector<Wedge>& w) {
    std::vector<std::pair<size_t, size_t>> r;
    for (size_t i = 0; i < w.size();) {
        size_t j = i;
        while (j < w.size() && w[j].loop == w[i].loop)
            ++j;
        r.push_back({i, j});
        i = j;
    }
    return r;
}

TEST(ShadowWedge, EveryPlaneContainsItsEdgeAndItsLightPoint) {
    for_each_run([](const LightRun& run, const Caster&, const ShadowLight& l) {
        for (const Wedge& w : run.wedges.wedges) {
            const float tol = 2e-5f * (1.0f + glm::length(w.a - l.centre));
            EXPECT_NEAR(dist(w.front, w.a), 0.0f, tol);
            EXPECT_NEAR(dist(w.front, w.b), 0.0f, tol);
            EXPECT_NEAR(dist(w.back, w.a), 0.0f, tol);
            EXPECT_NEAR(dist(w.back, w.b), 0.0f, tol);
            EXPECT_NEAR(dist(w.left, w.a), 0.0f, tol);
            EXPECT_NEAR(dist(w.right, w.b), 0.0f, tol);
            // f = c - r n on the front plane, b = c + r n on the back plane; for an edge whose
            // line passes through the light sphere r is bounded by the line's distance d.
            const float re =
                std::min(l.radius, glm::length(glm::cross(w.a - l.centre, w.edge_dir)));
            EXPECT_NEAR(dist(w.front, l.centre - re * w.quad_normal), 0.0f, tol);
            EXPECT_NEAR(dist(w.back, l.centre + re * w.quad_normal), 0.0f, tol);
            for (glm::vec4 p : {w.front, w.back, w.left, w.right})
                EXPECT_NEAR(glm::length(glm::vec3(p)), 1.0f, 1e-5f);
            // The light centre is outside (lit) for r > 0 and on the quad plane for r = 0.
            if (l.radius > 0.0f) {
                EXPECT_GT(dist(w.front, l.centre), 0.0f);
                EXPECT_FALSE(
                    li::wedge_contains(run.gpu()[&w - run.wedges.wedges.data()], l.centre));
            }
        }
    });
}

// An edge whose line passes through the light sphere (here 0.2 from the centre of a light of
// radius 0.5) has no tangent plane: its front and back planes are bounded at the grazing case's
// 45° from the quad plane instead of opening to atan(r / d) = 68°.
TEST(ShadowWedge, EdgesWhoseLinePiercesTheLightStayWedges) {
    Caster tri(triangle({0, 0.2f, 2}, {1, 0.2f, 3}, {0, 0.2f, 4}));
    LightRun run;
    run.run({&tri}, ShadowLight{glm::vec3(0), 0.5f});
    int through = 0, others = 0;
    for (const Wedge& w : run.wedges.wedges) {
        if (w.kind != WedgeKind::Edge) continue;
        const float d = glm::length(glm::cross(w.a, w.edge_dir)); // the light is at the origin
        const glm::vec3 q = glm::normalize(glm::vec3(w.quad));
        for (glm::vec4 p : {w.front, w.back}) {
            const float c = std::min(1.0f, std::abs(glm::dot(glm::vec3(p), q)));
            const float tilt = std::acos(c) * 57.29578f;
            if (d < 0.5f) {
                EXPECT_NEAR(tilt, 45.0f, 0.05f);
                ++through;
            } else {
                EXPECT_LT(tilt, 45.0f);
                ++others;
            }
        }
    }
    EXPECT_EQ(through, 2); // one edge, its front and back planes
    EXPECT_EQ(others, 4);
}

TEST(ShadowWedge, AdjacentWedgesShareSidePlanesAndDirectionsExactly) {
    for_each_run([](const LightRun& run, const Caster&, const ShadowLight&) {
        const auto& w = run.wedges.wedges;
        for (auto [b, e] : loop_ranges(w)) {
            ASSERT_GE(e - b, 3u);
            for (size_t i = b; i < e; ++i) {
                const Wedge& x = w[i];
                const Wedge& y = w[i + 1 < e ? i + 1 : b];
                // Bit for bit: negated, or as is where the outline folds back seen from the
                // light (both wedges on the same side).
                EXPECT_TRUE(x.right == -y.left || x.right == y.left);
                EXPECT_EQ(x.right_dir, y.left_dir);
                EXPECT_EQ(x.b, y.a);
                EXPECT_EQ(x.right_fallback, y.left_fallback);
                // The direction lies in its side plane and is a unit vector.
                EXPECT_NEAR(glm::dot(glm::vec3(x.right), x.right_dir), 0.0f, 1e-5f);
                EXPECT_NEAR(glm::length(x.right_dir), 1.0f, 1e-5f);
            }
        }
    });
}

TEST(ShadowWedge, SidePlanesContainTheLightRayThroughTheirVertex) {
    // Radial side planes: they contain the light centre and the vertex, so a wedge's two side
    // planes only meet on a line through the light centre, and all planes of a corner fan share
    // the ray. Steered towards the paper's lines front_x ^ front_y and back_x ^ back_y (Fig. 5),
    // whose distance from the plane is reported.
    size_t joints = 0, steered = 0;
    double worst_rel = 0.0;
    for_each_run([&](const LightRun& run, const Caster&, const ShadowLight& l) {
        const auto& w = run.wedges.wedges;
        for (auto [b, e] : loop_ranges(w))
            for (size_t i = b; i < e; ++i) {
                const Wedge& x = w[i];
                const Wedge& y = w[i + 1 < e ? i + 1 : b];
                const float tol = 2e-5f * (1.0f + glm::length(x.b - l.centre));
                EXPECT_NEAR(dist(x.right, l.centre), 0.0f, tol);
                EXPECT_NEAR(dist(x.right, x.b), 0.0f, tol);
                ++joints;
                if (x.right_fallback) continue;
                ++steered;
                glm::dvec3 uf =
                    glm::normalize(glm::cross(glm::dvec3(x.front), glm::dvec3(y.front)));
                glm::dvec3 ub = glm::normalize(glm::cross(glm::dvec3(x.back), glm::dvec3(y.back)));
                glm::dvec3 ray = glm::normalize(glm::dvec3(x.b) - glm::dvec3(l.centre));
                if (glm::dot(uf, ray) < 0) uf = -uf;
                if (glm::dot(ub, ray) < 0) ub = -ub;
                // Relative to how far the lines are from the ray (the wedge's angular width).
                double width = glm::length(uf - ub);
                double off = std::max(std::abs(glm::dot(glm::dvec3(x.right), uf)),
                                      std::abs(glm::dot(glm::dvec3(x.right), ub)));
                worst_rel = std::max(worst_rel, off / std::max(width, 1e-12));
            }
    });
    EXPECT_GT(steered, joints / 2); // radius 0 and hairpins use the bisector
    std::printf("[ side planes ] %zu joints, %zu steered by the front/back lines; those lines lie "
                "within %.3f of the wedge's angular width from the plane\n",
                joints, steered, worst_rel);
}

// Random points inside a wedge: rejection sampling in a box around its edge.
std::vector<glm::vec3> points_inside(const GpuWedge& g, const Wedge& w, glm::vec3 light, Rng& rng,
                                     int wanted) {
    std::vector<glm::vec3> pts;
    glm::vec3 away = glm::normalize(0.5f * (w.a + w.b) - light);
    float len = glm::length(w.b - w.a) + 0.5f;
    for (int tries = 0; tries < wanted * 400 && int(pts.size()) < wanted; ++tries) {
        glm::vec3 p = 0.5f * (w.a + w.b) + away * rng.uniform(0.0f, 4.0f) +
                      rng.in_box(glm::vec3(-len), glm::vec3(len));
        if (li::wedge_contains(g, p)) pts.push_back(p);
    }
    return pts;
}

TEST(ShadowWedge, SIsOneOnTheFrontPlaneAndZeroOnTheBackPlane) {
    Rng rng(3);
    size_t samples = 0;
    for_each_run([&](const LightRun& run, const Caster&, const ShadowLight& l) {
        if (l.radius == 0.0f) return;
        const auto& w = run.wedges.wedges;
        for (size_t i = 0; i < w.size(); i += 7) {
            const GpuWedge& g = run.gpu()[i];
            for (glm::vec3 p : points_inside(g, w[i], l.centre, rng, 4)) {
                float s = li::wedge_s(g, p);
                EXPECT_GE(s, 0.0f);
                EXPECT_LE(s, 1.0f);
                // Projected onto the front (back) plane; kept when still inside the other three
                // planes (a wide wedge's projection can leave it).
                glm::vec3 on_front = p - dist(g.front, p) * glm::vec3(g.front);
                glm::vec3 on_back = p - dist(g.back, p) * glm::vec3(g.back);
                if (dist(g.back, on_front) < 0 && dist(g.left, on_front) < 0 &&
                    dist(g.right, on_front) < 0) {
                    EXPECT_NEAR(li::wedge_s(g, on_front), 1.0f, 1e-3f);
                    ++samples;
                }
                if (dist(g.front, on_back) < 0 && dist(g.left, on_back) < 0 &&
                    dist(g.right, on_back) < 0) {
                    EXPECT_NEAR(li::wedge_s(g, on_back), 0.0f, 1e-3f);
                    ++samples;
                }
            }
        }
    });
    EXPECT_GT(samples, 200u);
}

TEST(ShadowWedge, SAndLiAreContinuousAcrossSharedSidePlanes) {
    // On a shared side plane both wedges evaluate Eq. 3 along the same side direction, but
    // against their own front and back planes, whose traces on a radial side plane differ a
    // little (the paper's non-radial plane would make them meet exactly, at the price of side
    // planes crossing inside wedges and of hard and soft parts that disagree; see README). So s
    // is continuous up to that trace mismatch, and the LI field (hard count + corrections) with
    // it: h is the same on both sides because both quads contain the plane's light ray.
    Rng rng(4);
    size_t samples = 0;
    double worst_s = 0.0, worst_li = 0.0, sum_s = 0.0;
    std::vector<double> all;
    for_each_run([&](const LightRun& run, const Caster&, const ShadowLight& l) {
        if (l.radius == 0.0f) return;
        const auto& w = run.wedges.wedges;
        for (auto [b, e] : loop_ranges(w))
            for (size_t i = b; i < e; i += 2) {
                size_t j = i + 1 < e ? i + 1 : b;
                const GpuWedge& ga = run.gpu()[i];
                const GpuWedge& gb = run.gpu()[j];
                if (ga.right == gb.left) continue; // a fold: both on the same side
                for (glm::vec3 p : points_inside(ga, w[i], l.centre, rng, 6)) {
                    glm::vec3 n(ga.right);
                    glm::vec3 q = p - dist(ga.right, p) * n; // onto the side plane
                    if (!(li::wedge_corrects(ga, q - 1e-5f * n) &&
                          li::wedge_corrects(gb, q + 1e-5f * n)))
                        continue; // not inside both wedges there (crossed side planes, cuts)
                    float width = std::abs(dist(ga.front, q)) + std::abs(dist(ga.back, q));
                    if (dist(ga.left, q) > -0.1f * width || dist(gb.right, q) > -0.1f * width)
                        continue; // near a wedge's own side-plane crossing: s varies steeply
                    double ds = std::abs(li::wedge_s(ga, q) - li::wedge_s(gb, q));
                    float h = 1e-4f * width;
                    double dli =
                        std::abs(run.li_from_light(q - h * n) - run.li_from_light(q + h * n));
                    all.push_back(ds);
                    worst_s = std::max(worst_s, ds);
                    worst_li = std::max(worst_li, dli);
                    sum_s += ds;
                    ++samples;
                }
            }
    });
    EXPECT_GT(samples, 500u);
    std::sort(all.begin(), all.end());
    const double p99 = all[all.size() * 99 / 100];
    std::printf("[ C0 ] %zu points on shared side planes: |s_a - s_b| mean %.1e, 99th percentile "
                "%.1e, max %.1e; LI jump across the plane max %.1e\n",
                samples, sum_s / double(samples), p99, worst_s, worst_li);
    // Measured on these casters and lights (up to r = 2.5 next to a 1-unit sphere): mean 8e-3
    // (2 of 255 levels), 99th percentile about 0.1; the largest jumps sit where a light much
    // larger than the feature makes the inner halves of nearby wedges overlap (README.md).
    EXPECT_LT(sum_s / double(samples), 0.012);
    EXPECT_LT(p99, 0.15);
    EXPECT_LT(worst_li, 0.3);
}

TEST(ShadowWedge, RadiusZeroGivesTheHardShadowVolumeQuads) {
    for_each_run([](const LightRun& run, const Caster&, const ShadowLight& l) {
        if (l.radius != 0.0f) return;
        EXPECT_EQ(run.wedges.stats.corner_wedges, 0u);
        for (const Wedge& w : run.wedges.wedges) {
            EXPECT_EQ(w.back, -w.front); // bit for bit
            EXPECT_NEAR(glm::length(glm::vec3(w.front) - w.quad_normal), 0.0f, 1e-6f);
            // The quad plane contains the light centre and the edge.
            EXPECT_NEAR(dist(w.front, l.centre), 0.0f,
                        2e-5f * (1.0f + glm::length(l.centre - w.a)));
            EXPECT_FALSE(w.crossed_front || w.crossed_back);
        }
    });
}

TEST(ShadowWedge, CornerWedgesGrowWithTheSharpnessOfTheCorner) {
    ShadowLight light{{0.2f, 0.1f, 8.0f}, 0.8f};
    WedgeOptions opt;
    // Corner wedges at the apex of an isosceles triangle with the given apex angle, facing the
    // light: the apex turns by 180 - angle degrees.
    auto corners_of = [&](float angle_deg, const WedgeOptions& o) {
        float a = angle_deg * 3.14159265f / 180.0f;
        std::vector<glm::vec3> loop = {
            {0, 0, 0}, {3, -3 * std::tan(a / 2), 0}, {3, 3 * std::tan(a / 2), 0}};
        WedgeScratch s;
        WedgeOutput out;
        build_loop_wedges(loop, light, o, s, out);
        EXPECT_EQ(out.stats.edge_wedges, 3u);
        uint32_t at_apex = 0;
        for (const Wedge& w : out.wedges)
            at_apex += w.kind == WedgeKind::Corner && w.a == glm::vec3(0);
        return at_apex;
    };
    const uint32_t sharp = corners_of(40.0f, opt), medium = corners_of(60.0f, opt),
                   blunt = corners_of(120.0f, opt);
    EXPECT_GT(sharp, medium);
    EXPECT_GT(medium, blunt);
    EXPECT_EQ(sharp, 6u); // turns ~140 degrees: floor(140 / 20) = 7, seen from the
    EXPECT_GE(sharp, 6u); // light a little less
    EXPECT_EQ(corners_of(150.0f, opt), 0u); // turns 30 degrees: below corner_min_turn_deg
    EXPECT_EQ(corners_of(15.0f, opt), 0u);  // turns 165 degrees: a fold, no fan (see wedge.hpp)
    opt.max_corner_wedges = 3;
    EXPECT_EQ(corners_of(40.0f, opt), 3u);
    WedgeOptions off = opt;
    off.corner_wedges = false;
    EXPECT_EQ(corners_of(40.0f, off), 0u);
    // Corner wedges are zero-length wedges at the vertex, and they still share side planes.
    WedgeScratch s;
    WedgeOutput out;
    build_loop_wedges(std::vector<glm::vec3>{{0, 0, 0}, {3, -1.1f, 0}, {3, 1.1f, 0}}, light, opt, s,
                      out);
    EXPECT_GT(out.stats.corner_wedges, 0u);
    for (size_t i = 0; i < out.wedges.size(); ++i) {
        const Wedge& w = out.wedges[i];
        if (w.kind == WedgeKind::Corner) {
            EXPECT_EQ(w.a, w.b);
            EXPECT_EQ(out.gpu_wedges[i].edge_dir.w, 1.0f);
        }
        const glm::vec4 next_left = out.wedges[(i + 1) % out.wedges.size()].left;
        EXPECT_TRUE(w.right == -next_left || w.right == next_left);
    }
}

TEST(ShadowWedge, EdgesParallelToTheLightAreRemovedAndNeighboursJoined) {
    ShadowLight light{{0.5f, 0.5f, 10.0f}, 0.5f};
    // A square with a spur at B that runs exactly along the light ray through B.
    glm::vec3 a(0, 0, 0), b(1, 0, 0), c(1, 1, 0), d(0, 1, 0);
    glm::vec3 b2 = b + 0.3f * glm::normalize(b - light.centre);
    std::vector<glm::vec3> loop = {a, b, b2, c, d};
    WedgeOptions opt;
    opt.corner_wedges = false;
    WedgeScratch s;
    WedgeOutput out;
    build_loop_wedges(loop, light, opt, s, out);
    EXPECT_EQ(out.stats.parallel_removed, 1u);
    ASSERT_EQ(out.wedges.size(), 4u);
    for (const Wedge& w : out.wedges) {
        EXPECT_NE(w.a, b2); // joined at B, the endpoint nearer the light
        EXPECT_NE(w.b, b2);
    }
    // Nearly parallel (0.2 degrees off) goes too with the default 0.5 degree threshold, and
    // stays when the option is off.
    glm::vec3 ray = glm::normalize(b - light.centre);
    glm::vec3 tilt = glm::normalize(glm::cross(ray, glm::vec3(0, 0, 1)));
    glm::vec3 b3 = b + 0.3f * glm::normalize(ray + std::tan(0.2f * 3.14159265f / 180.0f) * tilt);
    loop = {a, b, b3, c, d};
    out.clear();
    build_loop_wedges(loop, light, opt, s, out);
    EXPECT_EQ(out.stats.parallel_removed, 1u);
    opt.remove_parallel_edges = false;
    out.clear();
    build_loop_wedges(loop, light, opt, s, out);
    EXPECT_EQ(out.stats.parallel_removed, 0u);
    EXPECT_EQ(out.wedges.size(), 5u);
    // A loop that collapses to a sliver seen from the light is dropped.
    out.clear();
    opt.remove_parallel_edges = true;
    build_loop_wedges(std::vector<glm::vec3>{a, b, b2}, light, opt, s, out);
    EXPECT_EQ(out.wedges.size(), 0u);
    EXPECT_EQ(out.stats.loops_dropped, 1u);
}

TEST(ShadowWedge, SidePlanesOfAConvexOutlineCrossOnTheBackPlane) {
    // Fig. 6: when the umbra of a convex occluder closes (light larger than the occluder), each
    // wedge's back plane is cut off by its converging side planes; the front rays diverge.
    std::vector<glm::vec3> square = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    WedgeOptions opt;
    opt.corner_wedges = false;
    // The umbra of a sphere behind a square of half-size 1 closes when r > 1.
    for (float r : {1.5f, 3.0f}) {
        WedgeScratch s;
        WedgeOutput out;
        build_loop_wedges(square, ShadowLight{{0.1f, 0.2f, 5.0f}, r}, opt, s, out);
        ASSERT_EQ(out.wedges.size(), 4u);
        for (const Wedge& w : out.wedges) {
            EXPECT_TRUE(w.crossed_back) << "r = " << r;
            EXPECT_FALSE(w.crossed_front) << "r = " << r;
        }
        EXPECT_EQ(out.stats.crossed, 4u);
    }
    for (float r : {0.0f, 0.5f}) { // the umbra widens: no crossing
        WedgeScratch s;
        WedgeOutput out;
        build_loop_wedges(square, ShadowLight{{0.1f, 0.2f, 5.0f}, r}, opt, s, out);
        EXPECT_EQ(out.stats.crossed, 0u) << "r = " << r;
    }
}

} // namespace
} // namespace penumbra::shadow::test
