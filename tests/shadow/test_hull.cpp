// Bounding polyhedra of wedges (the triangles the LI pass rasterizes): faces on their planes,
// closed, wound counter-clockwise seen from outside, and covering the wedge: a segment from a
// point outside to a point inside crosses exactly one front-facing triangle.
#include "helpers.hpp"

#include "penumbra/shadow/hull.hpp"

#include <glm/geometric.hpp>

#include <array>
#include <cmath>
#include <map>
#include <random>

namespace penumbra::shadow::test {
namespace {

using glm::dvec3;
using glm::dvec4;

struct HullCase {
    std::vector<Wedge> wedges;
    std::vector<GpuWedge> gpu;
};

// Wedges of every kind: meshes under small and large lights (crossed back planes), corner
// wedges at acute vertices, radius 0.
HullCase hull_cases() {
    HullCase hc;
    std::vector<std::unique_ptr<Caster>> cs;
    cs.push_back(std::make_unique<Caster>(uv_sphere(glm::vec3(0), 1.0f, 16, 8)));
    cs.push_back(std::make_unique<Caster>(torus(glm::vec3(0), 1.0f, 0.35f, 24, 10)));
    cs.push_back(std::make_unique<Caster>(humanoid_blob(glm::vec3(0, 0, -1), 2.0f)));
    cs.push_back(std::make_unique<Caster>(box(glm::vec3(-1), glm::vec3(1))));
    std::vector<ShadowLight> ls = {{{0.5f, 1.0f, 6.0f}, 0.0f},
                                   {{3.0f, -2.0f, 5.0f}, 0.3f},
                                   {{-1.0f, 0.5f, 4.0f}, 1.5f},
                                   {{2.0f, 2.0f, 3.5f}, 4.0f}};
    for (const auto& c : cs)
        for (const ShadowLight& l : ls) {
            LightRun run;
            run.run({c.get()}, l);
            EXPECT_EQ(run.wedges.stats.hull_failures, 0u);
            hc.wedges.insert(hc.wedges.end(), run.wedges.wedges.begin(), run.wedges.wedges.end());
            hc.gpu.insert(hc.gpu.end(), run.gpu().begin(), run.gpu().end());
        }
    for (float r : {0.3f, 2.0f}) { // acute triangles: corner wedges
        WedgeScratch s;
        WedgeOutput out;
        build_loop_wedges(std::vector<glm::vec3>{{0, 0, 0}, {3, -0.5f, 0.2f}, {3, 0.5f, -0.1f}},
                          ShadowLight{{0.5f, 0.2f, 6.0f}, r}, WedgeOptions{}, s, out);
        EXPECT_EQ(out.stats.hull_failures, 0u);
        EXPECT_GT(out.stats.corner_wedges, 0u);
        hc.wedges.insert(hc.wedges.end(), out.wedges.begin(), out.wedges.end());
        hc.gpu.insert(hc.gpu.end(), out.gpu_wedges.begin(), out.gpu_wedges.end());
    }
    return hc;
}

dvec4 plane_of(const Wedge& w, WedgeFace f) {
    switch (f) {
    case WedgeFace::Front:
        return dvec4(w.front);
    case WedgeFace::Back:
        return dvec4(w.back);
    case WedgeFace::Left:
        return dvec4(w.left);
    case WedgeFace::Right:
        return dvec4(w.right);
    default:
        return dvec4(0, 0, 0, -1); // the plane at infinity: finite points inside
    }
}

// Homogeneous point in a plane: finite points by their distance, directions by n . d.
double on_plane(const dvec4& p, const glm::vec4& x) {
    return glm::dot(dvec3(p), dvec3(x)) + p.w * double(x.w);
}

// A finite stand-in for each vertex (directions pushed far out from the wedge's edge).
dvec3 proxy(const Wedge& w, const glm::vec4& v) {
    return v.w != 0.0f ? dvec3(v) / double(v.w) : dvec3(w.a) + 1e4 * dvec3(v);
}

// Segment e -> p against the homogeneous triangle (x0, x1, x2): solve
// e + t (p - e) = l0 x0 + l1 x1 + l2 x2 with l0 w0 + l1 w1 + l2 w2 = 1.
bool segment_hits(const glm::vec4 x[3], const dvec3& e, const dvec3& p) {
    double m[4][5];
    dvec3 d = p - e;
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 3; ++c)
            m[r][c] = x[c][r];
        m[r][3] = r < 3 ? -d[r] : 0.0;
        m[r][4] = r < 3 ? e[r] : 1.0;
    }
    for (int c = 0; c < 4; ++c) { // Gaussian elimination, partial pivoting
        int piv = c;
        for (int r = c + 1; r < 4; ++r)
            if (std::abs(m[r][c]) > std::abs(m[piv][c])) piv = r;
        if (std::abs(m[piv][c]) < 1e-14) return false;
        for (int k = 0; k < 5; ++k)
            std::swap(m[c][k], m[piv][k]);
        for (int r = 0; r < 4; ++r) {
            if (r == c) continue;
            double f = m[r][c] / m[c][c];
            for (int k = c; k < 5; ++k)
                m[r][k] -= f * m[c][k];
        }
    }
    double sol[4];
    for (int c = 0; c < 4; ++c)
        sol[c] = m[c][4] / m[c][c];
    return sol[0] >= 0 && sol[1] >= 0 && sol[2] >= 0 && sol[3] > 0 && sol[3] < 1;
}

TEST(ShadowHull, FacesLieOnTheirPlanesAndVerticesInsideTheWedge) {
    HullCase hc = hull_cases();
    ASSERT_GT(hc.wedges.size(), 500u);
    size_t crossed = 0, corners = 0;
    for (const Wedge& w : hc.wedges) {
        WedgeHull h;
        ASSERT_TRUE(build_wedge_hull(w, h));
        crossed += h.crossed_front || h.crossed_back;
        corners += w.kind == WedgeKind::Corner;
        const double scale = 1.0 + glm::length(dvec3(w.a));
        for (uint32_t i = 0; i < h.vertex_count; ++i) {
            const glm::vec4& v = h.vertices[i];
            const double tol = v.w != 0.0f ? 1e-4 * scale : 1e-5;
            for (WedgeFace f :
                 {WedgeFace::Front, WedgeFace::Back, WedgeFace::Left, WedgeFace::Right})
                EXPECT_LE(on_plane(plane_of(w, f), v), tol); // inside (or on) every plane
        }
        for (uint32_t t = 0; t < h.triangle_count; ++t)
            for (int k = 0; k < 3; ++k) {
                const glm::vec4& v = h.vertices[h.triangles[t][k]];
                if (h.faces[t] == WedgeFace::Far) {
                    EXPECT_EQ(v.w, 0.0f);
                } else {
                    const double tol = v.w != 0.0f ? 1e-4 * scale : 1e-5;
                    EXPECT_NEAR(on_plane(plane_of(w, h.faces[t]), v), 0.0, tol);
                }
            }
    }
    EXPECT_GT(crossed, 50u);
    EXPECT_GT(corners, 10u);
}

TEST(ShadowHull, HullsAreClosedAndWoundOutwards) {
    HullCase hc = hull_cases();
    for (const Wedge& w : hc.wedges) {
        WedgeHull h;
        ASSERT_TRUE(build_wedge_hull(w, h));
        std::map<std::pair<int, int>, int> directed;
        for (uint32_t t = 0; t < h.triangle_count; ++t)
            for (int k = 0; k < 3; ++k)
                ++directed[{h.triangles[t][k], h.triangles[t][(k + 1) % 3]}];
        // Closed: every directed edge is matched by as many reversed ones (a radius-0 hull is
        // the flat quad, both sides, whose two fans share their diagonal).
        for (const auto& [e, n] : directed) {
            if (w.front != -w.back) {
                EXPECT_EQ(n, 1);
            }
            auto rev = directed.find({e.second, e.first});
            EXPECT_TRUE(rev != directed.end() && rev->second == n) << "open hull edge";
        }
        for (uint32_t t = 0; t < h.triangle_count; ++t) {
            dvec3 p[3];
            for (int k = 0; k < 3; ++k)
                p[k] = proxy(w, h.vertices[h.triangles[t][k]]);
            dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
            if (h.faces[t] == WedgeFace::Far) {
                // Outward at infinity: away from the edge.
                EXPECT_GT(glm::dot(n, (p[0] + p[1] + p[2]) / 3.0 - dvec3(w.a)), 0.0);
            } else {
                EXPECT_GT(glm::dot(n, dvec3(plane_of(w, h.faces[t]))), 0.0)
                    << "face " << int(h.faces[t]) << " wound inwards";
            }
        }
    }
}

TEST(ShadowHull, SegmentsIntoTheWedgeCrossExactlyOneFrontFacingTriangle) {
    HullCase hc = hull_cases();
    Rng rng(8);
    size_t checked = 0;
    for (size_t i = 0; i < hc.wedges.size(); i += 3) {
        const Wedge& w = hc.wedges[i];
        const GpuWedge& g = hc.gpu[i];
        WedgeHull h;
        ASSERT_TRUE(build_wedge_hull(w, h));
        if (w.front == -w.back) continue; // radius 0: no interior
        for (int s = 0; s < 12; ++s) {
            // A random interior point: a convex combination of the finite vertices plus a
            // positive combination of the directions at infinity.
            dvec3 finite(0.0), infinite(0.0);
            double weight = 0.0;
            for (uint32_t v = 0; v < h.vertex_count; ++v) {
                double f = 0.05 + rng.uniform();
                if (h.vertices[v].w != 0.0f) {
                    finite += f * dvec3(h.vertices[v]);
                    weight += f;
                } else {
                    infinite += 3.0 * f * dvec3(h.vertices[v]);
                }
            }
            glm::vec3 p(finite / weight + infinite);
            glm::vec3 e = p + rng.in_box(glm::vec3(-6), glm::vec3(6));
            if (!li::wedge_contains(g, p) || li::wedge_contains(g, e)) continue;
            int hits = 0;
            for (uint32_t t = 0; t < h.triangle_count; ++t) {
                if (h.faces[t] == WedgeFace::Far) continue; // never front-facing from a finite eye
                if (li::plane_distance(glm::vec4(plane_of(w, h.faces[t])), e) <= 0.0f) continue;
                glm::vec4 x[3] = {h.vertices[h.triangles[t][0]], h.vertices[h.triangles[t][1]],
                                  h.vertices[h.triangles[t][2]]};
                hits += segment_hits(x, dvec3(e), dvec3(p));
            }
            EXPECT_EQ(hits, 1) << "wedge " << i << (w.kind == WedgeKind::Corner ? " (corner)" : "")
                               << (h.crossed_back ? " (crossed back)" : "");
            ++checked;
        }
    }
    EXPECT_GT(checked, 2000u);
}

TEST(ShadowHull, IndexedTriangleListTagsWedgesAndFaces) {
    Caster c(uv_sphere(glm::vec3(0), 1.0f, 16, 8));
    LightRun run;
    run.run({&c}, ShadowLight{{1.0f, 2.0f, 5.0f}, 0.5f});
    const WedgeOutput& out = run.wedges;
    ASSERT_EQ(out.hull_indices.size() % 3, 0u);
    EXPECT_EQ(out.hull_indices.size(), 3u * out.stats.hull_triangles);
    EXPECT_EQ(out.hull_faces.size(), out.stats.hull_triangles);
    EXPECT_LE(out.hull_vertices.size(), out.wedges.size() * limits::kMaxHullVertices);
    std::vector<uint32_t> per_wedge(out.wedges.size(), 0);
    for (size_t t = 0; t < out.hull_faces.size(); ++t) {
        ASSERT_LE(out.hull_faces[t], uint8_t(WedgeFace::Far));
        uint32_t wedge = out.hull_vertices[out.hull_indices[3 * t]].wedge;
        for (int k = 0; k < 3; ++k) {
            ASSERT_LT(out.hull_indices[3 * t + k], out.hull_vertices.size());
            EXPECT_EQ(out.hull_vertices[out.hull_indices[3 * t + k]].wedge,
                      wedge); // one wedge per triangle
        }
        ASSERT_LT(wedge, out.wedges.size());
        ++per_wedge[wedge];
    }
    for (uint32_t n : per_wedge)
        EXPECT_GE(n, 4u); // every wedge has a hull
    // Each triangle is the one build_wedge_hull gives for its wedge (cut as the builder cuts it),
    // corners and face in the same order, wedge after wedge.
    const WedgeOptions& wo = run.options.wedges;
    size_t t_out = 0;
    for (uint32_t k = 0; k < out.wedges.size(); ++k) {
        WedgeHull h;
        ASSERT_TRUE(build_wedge_hull(out.wedges[k], h));
        if (wo.clip_hulls) clip_hull_to_box(h, wo.receivers_min, wo.receivers_max);
        ASSERT_EQ(per_wedge[k], h.triangle_count) << "wedge " << k;
        for (uint32_t t = 0; t < h.triangle_count; ++t, ++t_out) {
            ASSERT_LT(t_out, out.hull_faces.size());
            EXPECT_EQ(out.hull_faces[t_out], uint8_t(h.faces[t])) << "wedge " << k << " face " << t;
            for (int c = 0; c < 3; ++c) {
                const GpuWedgeVertex& v = out.hull_vertices[out.hull_indices[3 * t_out + c]];
                EXPECT_EQ(v.wedge, k);
                EXPECT_EQ(v.position, h.vertices[h.triangles[t][c]])
                    << "wedge " << k << " triangle " << t << " corner " << c;
            }
        }
    }
    EXPECT_EQ(t_out, out.hull_faces.size());
    // Switched off: no triangles, same wedges.
    LightRun off;
    off.options.wedges.build_hulls = false;
    off.run({&c}, ShadowLight{{1.0f, 2.0f, 5.0f}, 0.5f});
    EXPECT_TRUE(off.wedges.hull_indices.empty());
    EXPECT_TRUE(off.wedges.hull_vertices.empty());
    EXPECT_EQ(off.wedges.wedges.size(), out.wedges.size());
}

// ---- Hulls cut to the receivers' box (clip_hull_to_box, clip_wedge_hull) ----

// A box around the wedge's edge: receivers up to `reach` from it, so the cut is meaningful.
struct ClippedCase {
    WedgeHull hull;
    glm::vec3 lo, hi;
};

bool clipped_case(const Wedge& w, float reach, ClippedCase& out) {
    if (!build_wedge_hull(w, out.hull)) return false;
    out.lo = glm::min(w.a, w.b) - glm::vec3(reach);
    out.hi = glm::max(w.a, w.b) + glm::vec3(reach);
    return clip_hull_to_box(out.hull, out.lo, out.hi);
}

// Every directed edge has its reverse, as often.
bool closed(const WedgeHull& h) {
    std::map<std::pair<int, int>, int> directed;
    for (uint32_t t = 0; t < h.triangle_count; ++t)
        for (int k = 0; k < 3; ++k)
            ++directed[{h.triangles[t][k], h.triangles[t][(k + 1) % 3]}];
    for (const auto& [e, n] : directed) {
        auto rev = directed.find({e.second, e.first});
        if (rev == directed.end() || rev->second != n) return false;
    }
    return true;
}

dvec4 triangle_plane(const WedgeHull& h, uint32_t t) {
    dvec3 p0(h.vertices[h.triangles[t][0]]), p1(h.vertices[h.triangles[t][1]]),
        p2(h.vertices[h.triangles[t][2]]);
    dvec3 n = glm::cross(p1 - p0, p2 - p0);
    return dvec4(n, -glm::dot(n, p0));
}

TEST(ShadowHullClip, CutHullsAreFiniteClosedAndWoundOutwards) {
    HullCase hc = hull_cases();
    size_t clipped = 0, tested = 0;
    for (const Wedge& w : hc.wedges) {
        if (w.front == -w.back) continue; // radius 0: a flat quad, no volume to cut
        ++tested;
        ClippedCase cc;
        if (!clipped_case(w, 3.0f, cc)) continue;
        ++clipped;
        const WedgeHull& h = cc.hull;
        ASSERT_LE(h.vertex_count, limits::kMaxHullVertices);
        dvec3 centroid(0.0);
        for (uint32_t i = 0; i < h.vertex_count; ++i) {
            ASSERT_EQ(h.vertices[i].w, 1.0f) << "a cut hull is finite";
            const glm::vec3 v(h.vertices[i]), slack(0.05f);
            EXPECT_TRUE(glm::all(glm::greaterThanEqual(v, cc.lo - slack)) &&
                        glm::all(glm::lessThanEqual(v, cc.hi + slack)))
                << "a cut hull stays within the box: vertex " << i << " of " << h.vertex_count
                << " at " << v.x << " " << v.y << " " << v.z << ", box " << cc.lo.x << " "
                << cc.lo.y << " " << cc.lo.z << " .. " << cc.hi.x << " " << cc.hi.y << " "
                << cc.hi.z << ", triangles " << h.triangle_count;
            centroid += dvec3(h.vertices[i]) / double(h.vertex_count);
        }
        EXPECT_TRUE(closed(h)) << "open cut hull edge";
        size_t caps = 0;
        for (uint32_t t = 0; t < h.triangle_count; ++t) {
            caps += h.faces[t] == WedgeFace::Far;
            dvec4 pl = triangle_plane(h, t);
            double len = glm::length(dvec3(pl));
            const double extent = glm::length(dvec3(cc.hi - cc.lo));
            if (len < 1e-6 * extent * extent) continue; // a sliver at a vertex on the cut plane
            EXPECT_LT(glm::dot(dvec3(pl), centroid) + pl.w, 1e-6 * len) << "wound inwards";
        }
        EXPECT_GE(caps, 1u);
    }
    // Every wedge whose rays leave the box through one plane is cut; wide corner cones are not.
    EXPECT_GT(clipped, tested * 8 / 10);
}

TEST(ShadowHullClip, SegmentsInsideTheBoxCrossExactlyOneFrontFacingTriangle) {
    HullCase hc = hull_cases();
    Rng rng(11);
    size_t checked = 0;
    for (size_t i = 0; i < hc.wedges.size(); ++i) {
        const Wedge& w = hc.wedges[i];
        const GpuWedge& g = hc.gpu[i];
        if (w.front == -w.back) continue;
        ClippedCase cc;
        if (!clipped_case(w, 3.0f, cc)) continue;
        const WedgeHull& h = cc.hull;
        for (int s = 0; s < 400; ++s) {
            glm::vec3 p = rng.in_box(cc.lo, cc.hi), e = rng.in_box(cc.lo, cc.hi);
            if (!li::wedge_contains(g, p) || li::wedge_contains(g, e)) continue;
            int hits = 0;
            for (uint32_t t = 0; t < h.triangle_count; ++t) {
                dvec4 pl = triangle_plane(h, t);
                if (glm::dot(dvec3(pl), dvec3(e)) + pl.w <= 0.0) continue; // not front-facing
                glm::vec4 x[3] = {h.vertices[h.triangles[t][0]], h.vertices[h.triangles[t][1]],
                                  h.vertices[h.triangles[t][2]]};
                hits += segment_hits(x, dvec3(e), dvec3(p));
            }
            EXPECT_EQ(hits, 1) << "wedge " << i;
            ++checked;
        }
    }
    EXPECT_GT(checked, 1000u);
}

TEST(ShadowHullClip, LeavesHullsAloneWhenNothingIsBeyondThePlaneOrARayDoesNotLeave) {
    Wedge w = hull_cases().wedges.at(40);
    WedgeHull h;
    ASSERT_TRUE(build_wedge_hull(w, h));
    const WedgeHull before = h;
    // A plane behind the light: every finite vertex and ray direction on its negative side.
    glm::vec3 m(0.0f);
    for (uint32_t i = 0; i < h.vertex_count; ++i)
        if (h.vertices[i].w == 0.0f) m += glm::vec3(h.vertices[i]);
    m = glm::normalize(m);
    EXPECT_FALSE(clip_wedge_hull(h, glm::vec4(-m, -1e3f))); // rays run away from the cut
    EXPECT_EQ(h.vertex_count, before.vertex_count);
    EXPECT_EQ(h.triangle_count, before.triangle_count);
    glm::vec4 plane;
    EXPECT_FALSE(hull_clip_plane(h, glm::vec3(1), glm::vec3(-1), plane)); // empty box
}

TEST(ShadowHullClip, BoxHullsCutByPlanesKeepEveryPointOnTheInnerSide) {
    // box_hull then clip_wedge_hull (the exact method's regions for edges without a full
    // influence wedge): each cut keeps exactly the box's part on the negative side, closed and
    // wound outwards, two cuts in a row included.
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    const glm::vec3 lo(-1.0f, -0.5f, -2.0f), hi(2.0f, 1.5f, 0.5f);
    int cut_twice = 0;
    for (int trial = 0; trial < 200; ++trial) {
        WedgeHull h;
        box_hull(lo, hi, h);
        glm::vec4 planes[2];
        for (glm::vec4& pl : planes) {
            const glm::vec3 n = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
            const glm::vec3 through = 0.5f * (lo + hi) + 0.8f * glm::vec3(u(rng), u(rng), u(rng));
            pl = glm::vec4(n, -glm::dot(n, through));
        }
        int cuts = 0;
        for (const glm::vec4& pl : planes)
            cuts += clip_wedge_hull(h, pl);
        cut_twice += cuts == 2;
        ASSERT_TRUE(closed(h)) << "open hull edge, trial " << trial << ", " << cuts << " cuts";
        // Every box point on the inner side of both planes is inside every triangle's plane.
        for (int s = 0; s < 200; ++s) {
            const glm::vec3 p =
                lo + (hi - lo) * 0.5f * (glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(1.0f));
            bool inner = true;
            for (const glm::vec4& pl : planes)
                inner = inner && glm::dot(glm::vec3(pl), p) + pl.w < -1e-3f;
            if (!inner) continue;
            for (uint32_t t = 0; t < h.triangle_count; ++t) {
                const dvec4 tp = triangle_plane(h, t);
                const double len = glm::length(dvec3(tp)), extent = glm::length(dvec3(hi - lo));
                if (len < 1e-6 * extent * extent) continue; // a sliver at a vertex on a cut
                ASSERT_LT(glm::dot(dvec3(tp), dvec3(p)) + tp.w, 1e-4 * len)
                    << "point outside the cut box, trial " << trial << " triangle " << t;
            }
        }
    }
    EXPECT_GT(cut_twice, 50);
}

// append_quad_in_box (the exact method's hard count): a segment inside the box crosses the cut
// quad exactly where it crosses the whole one, and the cut keeps the quad's winding.
TEST(ShadowQuadClip, SegmentsInsideTheBoxCrossTheCutQuadAsTheWholeOne) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    auto point = [&](float r) { return glm::vec3(u(rng), u(rng), u(rng)) * r; };
    const glm::vec3 lo(-2.0f, -1.0f, -1.5f), hi(2.0f, 1.5f, 1.0f);
    size_t crossings = 0, cut = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const glm::vec3 a = point(3.0f), b = point(3.0f), c = point(5.0f);
        const std::array<glm::vec4, 4> quad{glm::vec4(b, 1), glm::vec4(a, 1), glm::vec4(a - c, 0),
                                            glm::vec4(b - c, 0)};
        std::vector<glm::vec4> tris;
        const uint32_t n = append_quad_in_box(quad, lo, hi, tris);
        ASSERT_EQ(n, tris.size());
        ASSERT_EQ(n % 3, 0u);
        cut += n != 6;
        const dvec3 normal = glm::cross(dvec3(a - b), dvec3(a - c));
        for (size_t t = 0; t < tris.size(); t += 3) {
            for (int k = 0; k < 3; ++k)
                ASSERT_EQ(tris[t + k].w, 1.0f);
            const dvec3 tn = glm::cross(dvec3(tris[t + 1] - tris[t]), dvec3(tris[t + 2] - tris[t]));
            EXPECT_GE(glm::dot(tn, normal), -1e-6 * glm::length(tn) * glm::length(normal))
                << "winding flipped, trial " << trial;
        }
        const glm::vec4 whole[2][3] = {{quad[0], quad[1], quad[2]}, {quad[0], quad[2], quad[3]}};
        for (int s = 0; s < 200; ++s) {
            const glm::vec3 e = lo + (hi - lo) * (0.5f * point(1.0f) + 0.5f);
            const glm::vec3 p = lo + (hi - lo) * (0.5f * point(1.0f) + 0.5f);
            int before = 0, after = 0;
            for (const auto& x : whole)
                before += segment_hits(x, dvec3(e), dvec3(p));
            for (size_t t = 0; t < tris.size(); t += 3)
                after += segment_hits(&tris[t], dvec3(e), dvec3(p));
            EXPECT_EQ(before, after) << "trial " << trial << " segment " << s;
            crossings += before;
        }
    }
    EXPECT_GT(crossings, 2000u);
    EXPECT_GT(cut, 200u); // most quads reach past the box (a cut 4-gon also makes 6)
}

TEST(ShadowQuadClip, EmptyBoxesKeepTheQuadAndQuadsOutsideLeaveNothing) {
    const std::array<glm::vec4, 4> quad{glm::vec4(1, 0, 5, 1), glm::vec4(0, 0, 5, 1),
                                        glm::vec4(0, 0, 1, 0), glm::vec4(1, 0, 1, 0)};
    std::vector<glm::vec4> out;
    EXPECT_EQ(append_quad_in_box(quad, glm::vec3(1), glm::vec3(-1), out), 6u);
    EXPECT_EQ(out[2], quad[2]);
    EXPECT_EQ(out[5], quad[3]);
    out.clear();
    // The quad starts at z = 5 and runs up: nothing of it in [-1, 1]^3.
    EXPECT_EQ(append_quad_in_box(quad, glm::vec3(-1), glm::vec3(1), out), 0u);
    EXPECT_TRUE(out.empty());
}

} // namespace
} // namespace penumbra::shadow::test
