// No light leaks: the LI reached at a point does not depend on the path taken to it. From the
// light centre (caps counted) and from a random camera (quads crossed, caps crossed), the sums
// must agree: this is the closure of the hard shadow volume (caps + quads, side planes shared)
// on which the soft corrections sit, so points in no wedge are exactly lit (1) or umbra (0)
// whatever wedges the path crossed. Closed casters of every kind, lights small and large, and
// > 2 silhouette edges at a vertex. The paper's entry/exit form is measured alongside: it is not
// path independent (see li_eval.hpp), which is why it is only the reference.
#include "helpers.hpp"

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>

namespace penumbra::shadow::test {
namespace {

struct LeakStats {
    int samples = 0, outside = 0, bad = 0;
    double worst = 0.0, worst_outside = 0.0;
};

// Random pairs (E, P) in `lo..hi`; E outside every caster (it must see the scene, as a camera).
LeakStats check_paths(const std::vector<const Caster*>& cs, const ShadowLight& light, glm::vec3 lo,
                      glm::vec3 hi, int n, uint64_t seed, bool falloff = false) {
    LightRun run;
    run.run(cs, light);
    EXPECT_GT(run.gpu().size(), 0u);
    Rng rng(seed);
    LeakStats st;
    for (int i = 0; i < n; ++i) {
        glm::vec3 p = rng.in_box(lo, hi), e = rng.in_box(lo, hi);
        float from_light = run.li_from_light(p, falloff);
        float via_eye = run.li_via(e, p, falloff);
        double d = std::abs(double(from_light) - double(via_eye));
        EXPECT_TRUE(std::isfinite(from_light) && std::isfinite(via_eye));
        st.worst = std::max(st.worst, d);
        st.bad += d > 1e-3;
        ++st.samples;
        if (!run.inside_any_wedge(p)) { // lit or umbra, nothing in between
            ++st.outside;
            double off = std::abs(double(from_light) - std::round(double(from_light)));
            st.worst_outside = std::max(st.worst_outside, off);
            EXPECT_LT(off, 1e-4) << "point in no wedge with LI " << from_light;
        }
    }
    return st;
}

void expect_no_leak(const char* name, const LeakStats& st) {
    std::printf("[ no leak ] %-28s %5d paths (%4d ending in no wedge): max |LI_light - LI_eye| = "
                "%.2e, %d above 1e-3\n",
                name, st.samples, st.outside, st.worst, st.bad);
    // Path independence is exact up to float rounding; allow a handful of grazing cases.
    EXPECT_LE(st.bad, st.samples / 500) << name;
    EXPECT_LT(st.worst, 0.02) << name;
}

TEST(ShadowLeak, ClosedCastersTelescope) {
    std::vector<std::pair<const char*, TestMesh>> meshes;
    meshes.emplace_back("sphere", uv_sphere(glm::vec3(0), 1.0f, 24, 12));
    meshes.emplace_back("box", box(glm::vec3(-1), glm::vec3(1)));
    meshes.emplace_back("torus", torus(glm::vec3(0), 1.0f, 0.35f, 32, 12));
    meshes.emplace_back("humanoid blob", humanoid_blob(glm::vec3(0, 0, -1), 2.0f));
    meshes.emplace_back("noisy sphere", noisy_sphere(glm::vec3(0), 1.0f, 32, 16, 0.35f, 4));
    const ShadowLight lights[] = {
        {{0.7f, 0.4f, 5.0f}, 0.2f}, {{-1.5f, 1.0f, 4.0f}, 1.0f}, {{2.0f, -1.0f, 3.0f}, 2.5f}};
    uint64_t seed = 1;
    for (auto& [name, mesh] : meshes) {
        Caster c(mesh);
        for (const ShadowLight& l : lights) {
            char label[64];
            std::snprintf(label, sizeof label, "%s, r = %.1f", name, l.radius);
            expect_no_leak(label, check_paths({&c}, l, glm::vec3(-4, -4, -6), glm::vec3(4, 4, 1.5f),
                                              800, seed++));
        }
    }
}

TEST(ShadowLeak, PaperEntryExitFormIsCameraDependent) {
    // The same points reached from different cameras: ours is exact, the paper's form is not
    // (the reason this module evaluates the path-independent form: modules/shadow/README.md).
    Caster c(humanoid_blob(glm::vec3(0, 0, -1), 2.0f));
    LightRun run;
    run.run({&c}, ShadowLight{{-1.5f, 1.0f, 4.0f}, 1.0f});
    const auto& g = run.gpu();
    Rng rng(21);
    int n = 0, ours_off = 0, paper_off = 0;
    double paper_worst = 0.0;
    for (int i = 0; i < 4000 && n < 800; ++i) {
        glm::vec3 p = rng.in_box(glm::vec3(-4, -4, -6), glm::vec3(4, 4, 1.5f));
        glm::vec3 e = rng.in_box(glm::vec3(-4, -4, -6), glm::vec3(4, 4, 1.5f));
        if (cap_crossings(run.out, run.casters, e, p) != 0) continue; // a camera seeing p
        ++n;
        float truth = run.li_from_light(p);
        float ours = run.li_via(e, p);
        float paper = run.li_from_light(e) +
                      li::sum_contributions_paper(g.data(), uint32_t(g.size()), e, p, false, false);
        ours_off += std::abs(ours - truth) > 1e-3f;
        double d = std::abs(double(li::clamp01(paper)) - li::clamp01(truth));
        paper_off += d > 0.01;
        paper_worst = std::max(paper_worst, d);
    }
    std::printf("[ no leak ] blob, r = 1: path-independent form off in %d of %d camera paths; the "
                "paper's entry/exit form in %d (worst %.2f)\n",
                ours_off, n, paper_off, paper_worst);
    EXPECT_EQ(n, 800);
    EXPECT_EQ(ours_off, 0);
    // Measured 198 of 800 paths off by more than 0.01, worst 0.74 (README); a paper form that
    // agreed with itself here would make the path-independent evaluation needless. The bounds
    // leave room for changes to the wedges, not for the form to become consistent.
    EXPECT_GT(paper_off, 80);
    EXPECT_GT(paper_worst, 0.25);
}

TEST(ShadowLeak, FalloffTelescopesToo) {
    Caster c(torus(glm::vec3(0), 1.0f, 0.35f, 32, 12));
    expect_no_leak("torus, falloff",
                   check_paths({&c}, ShadowLight{{0.5f, 0.5f, 4.0f}, 1.0f}, glm::vec3(-4, -4, -6),
                               glm::vec3(4, 4, 1.5f), 800, 77, true));
}

TEST(ShadowLeak, SeveralCastersAndOverlappingShadows) {
    Caster a(uv_sphere(glm::vec3(-0.6f, 0, 0), 0.8f, 20, 10));
    Caster b(box(glm::vec3(0.2f, -0.5f, -1.5f), glm::vec3(1.2f, 0.5f, -0.8f)));
    expect_no_leak("sphere over box",
                   check_paths({&a, &b}, ShadowLight{{0.3f, 0.2f, 5.0f}, 0.7f},
                               glm::vec3(-4, -4, -6), glm::vec3(4, 4, 1.5f), 800, 5));
}

TEST(ShadowLeak, MoreThanTwoSilhouetteEdgesAtAVertex) {
    {
        TestMesh m = box(glm::vec3(0), glm::vec3(1));
        append(m, box(glm::vec3(1), glm::vec3(2))); // touching at a corner
        Caster c(std::move(m));
        for (ShadowLight l :
             {ShadowLight{{-5.0f, 1.5f, 0.5f}, 0.5f}, ShadowLight{{1.0f, 1.0f, 9.0f}, 0.8f}}) {
            LightRun probe;
            probe.run({&c}, l);
            expect_no_leak("boxes touching at a corner",
                           check_paths({&c}, l, glm::vec3(-3, -3, -6), glm::vec3(5, 5, 3), 800, 9));
        }
        LightRun probe;
        probe.run({&c}, ShadowLight{{-5.0f, 1.5f, 0.5f}, 0.5f});
        EXPECT_GE(probe.out.casters[0].loops.branch_vertices, 1u);
    }
    {
        TestMesh m = box(glm::vec3(0), glm::vec3(1));
        append(m, box(glm::vec3(1, 1, 0), glm::vec3(2, 2, 1))); // touching along an edge
        Caster c(std::move(m));
        expect_no_leak("boxes touching along an edge",
                       check_paths({&c}, ShadowLight{{-2.0f, 0.5f, 6.0f}, 0.6f},
                                   glm::vec3(-3, -3, -6), glm::vec3(5, 5, 3), 800, 10));
    }
    {
        Caster c(bow_tie(glm::vec3(0, 0, 1), 1.0f)); // open, facing the light
        LightRun probe;
        probe.run({&c}, ShadowLight{{0.2f, 0.1f, 5.0f}, 0.5f});
        EXPECT_EQ(probe.out.casters[0].loops.branch_vertices, 1u);
        expect_no_leak("bow-tie",
                       check_paths({&c}, ShadowLight{{0.2f, 0.1f, 5.0f}, 0.5f},
                                   glm::vec3(-3, -3, -5), glm::vec3(3, 3, 0.9f), 800, 11));
    }
}

TEST(ShadowLeak, EnteringTheUmbraThroughAnyWedgesGivesZeroLeavingGivesOne) {
    // Segments from a lit point to an umbra point that pass no caster: whatever wedges (and
    // however many) they cross, the contributions add up to exactly -1, and back to +1.
    Caster c(noisy_sphere(glm::vec3(0), 1.0f, 32, 16, 0.35f, 8));
    LightRun run;
    run.run({&c}, ShadowLight{{0.4f, -0.3f, 4.0f}, 0.9f});
    const auto& g = run.gpu();
    Rng rng(12);
    int checked = 0;
    for (int i = 0; i < 20000 && checked < 300; ++i) {
        glm::vec3 lit = rng.in_box(glm::vec3(-4, -4, -6), glm::vec3(4, 4, 0));
        glm::vec3 dark = rng.in_box(glm::vec3(-1, -1, -6), glm::vec3(1, 1, -1.2f));
        if (run.inside_any_wedge(lit) || run.inside_any_wedge(dark)) continue;
        if (std::round(run.li_from_light(lit)) != 1.0f ||
            std::round(run.li_from_light(dark)) != 0.0f)
            continue;
        if (cap_crossings(run.out, run.casters, lit, dark) != 0) continue; // passes the caster
        float down = li::sum_contributions(g.data(), uint32_t(g.size()), lit, dark, false);
        float up = li::sum_contributions(g.data(), uint32_t(g.size()), dark, lit, false);
        EXPECT_NEAR(down, -1.0f, 1e-4f);
        EXPECT_NEAR(up, 1.0f, 1e-4f);
        ++checked;
    }
    EXPECT_GE(checked, 300);
}

} // namespace
} // namespace penumbra::shadow::test
