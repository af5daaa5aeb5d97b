// Robustness scenes: each renders the penumbra wedges and the in-engine reference
// (Heckbert/Herf, hh_pass.hpp) of the same view and checks that the wedges' LI is finite, that
// its mean error over the receivers is small and that no region is grossly wrong (a light leak or
// a missing shadow shows as many pixels off by more than half the light). The scenes are the
// render fixture (ground, box, sphere) changed per case: camera inside an umbra and inside a
// penumbra (the near plane crosses wedges there), a light inside a caster, open and non-manifold
// casters, very large and very small scales, a light moving through a caster, 8 overlapping
// lights, a skinned character mid-walk.
//
// Each scene also checks the game's visibility query (ShadowSystem::visibility, what the rules
// read every step) at receiver points of the same frame: bit for bit equal to point_visibility
// over the same lights and caster data, and near the brute-force area-light reference
// (reference.hpp). The exact method renders each scene too: finite, within [0, 1] and at
// least as close to the reference as the wedges. The wedges read the scene depth both ways
// (DepthCopy: the depth buffer itself, and a copy) with bit-identical LI.
#include "../render/scene_fixture.hpp"
#include "gpu/gl_fixture.hpp"

#include "penumbra/animation/animation_system.hpp"
#include "penumbra/assets/gltf.hpp"
#include "penumbra/core/jobs.hpp"
#include "penumbra/ecs/registry.hpp"
#include "penumbra/gpu/caps.hpp"
#include "penumbra/pipeline/frame_pipeline.hpp"
#include "penumbra/render/renderer.hpp"
#include "penumbra/scene/components.hpp"
#include "penumbra/scene/instantiate.hpp"
#include "penumbra/shadow/adjacency.hpp"
#include "penumbra/shadow/enclosure.hpp"
#include "penumbra/shadow/hh_pass.hpp"
#include "penumbra/shadow/reference.hpp"
#include "penumbra/shadow/visibility.hpp"
#include "penumbra/shadow/wedge_pass.hpp"
#include "testing/paths.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <functional>

using namespace penumbra;

namespace {

constexpr int kW = 128, kH = 96;

struct Scenario {
    std::string name;
    std::shared_ptr<assets::Model> model;
    glm::vec3 eye, target;
    float znear = 0.05f;
    uint32_t hh_samples = 256;
    double max_mae = 0.02;   // mean |wedges - reference| over receiver pixels, per light
    double max_gross = 0.01; // share of receiver pixels off by more than 0.5
    double max_lit = 1.0;    // mean wedge LI over the receivers (1: not checked)
    // Pixels whose surface point this returns true for are left out: the outside of a caster
    // that encloses the light, where the LI is ambiguous (a point on the cap) and N·L < 0
    // darkens it in every method.
    std::function<bool(glm::vec3)> skip = {};
    // Runs once after the scene is instantiated (clips to play before the frame).
    std::function<void(ecs::Registry&)> prepare = {};
};

struct QueryStats {
    int points = 0;
    double mae = 0.0, gross = 0.0;
};

struct Outcome {
    double mae = 0.0, gross = 0.0, lit = 0.0;
    bool finite = true;
    double exact_mae = 0.0, exact_gross = 0.0; // the exact method against the same reference
    bool exact_in_range = true;                // finite and within [0, 255]
    int receivers = 0;
    // The visibility query against reference_visibility, at points spread over the view and
    // at points in the pass's penumbra.
    QueryStats query, query_soft;
    int query_mismatches = 0; // not bit for bit point_visibility's value
};

// This frame's casters as the shadow system gathers them (ShadowSystem::gather_casters: every
// WorldGeometry with casts_shadows and a triangle, in registry order), adjacency built anew
// from the same positions and options: the caster data point_visibility is given.
struct QueryCasters {
    std::deque<shadow::MeshAdjacency> adjacency;
    std::vector<shadow::ShadowCaster> casters;

    QueryCasters(ecs::Registry& reg, const shadow::AdjacencyOptions& options) {
        reg.view<scene::WorldGeometry>().each([&](const scene::WorldGeometry& g) {
            if (!g.casts_shadows || g.positions.empty() || g.indices.size() < 3) return;
            auto adj = shadow::build_adjacency(g.positions, g.indices, options);
            if (!adj) return;
            adjacency.push_back(std::move(*adj));
            casters.push_back({&adjacency.back(), g.positions, g.bounds.min, g.bounds.max});
        });
    }

    // What blocks `light` for the brute-force reference: closed casters entire, open (single
    // sided) ones only where they face the light centre. That is the shadow module's documented
    // policy (modules/shadow/README.md, "What it does not do"; stencil volumes and Heckbert/Herf
    // share it), so the comparison measures the wedges' approximation, not the policy.
    shadow::RayOccluders occluders(const shadow::LightShadow& light) const {
        shadow::RayOccluders occ;
        for (size_t c = 0; c < casters.size(); ++c) {
            const shadow::MeshAdjacency& adj = *casters[c].adjacency;
            if (shadow::is_closed(adj)) {
                occ.add(casters[c].positions, adj.triangles);
                continue;
            }
            std::vector<uint32_t> lit;
            for (uint32_t t = 0; t < adj.triangle_count; ++t)
                if (light.casters[c].lit[t])
                    lit.insert(lit.end(), &adj.triangles[3 * t], &adj.triangles[3 * t] + 3);
            occ.add(casters[c].positions, lit);
        }
        return occ;
    }
};

class RobustnessTest : public test::GlTest {
protected:
    // Wedges and the reference of one view, light by light.
    std::vector<Outcome> run(const Scenario& s) {
        ecs::Registry reg;
        scene::instantiate(reg, s.model);
        if (s.prepare) s.prepare(reg);
        scene::update_world_transforms(reg);
        render::RendererOptions o;
        o.width = kW, o.height = kH;
        o.shader_dirs = {test::content_dir() / "shaders"};
        o.hot_reload = false;
        auto r = render::Renderer::create(o);
        EXPECT_TRUE(r) << (r ? "" : r.error().message);
        if (!r) return {};
        const scene::CameraView view = scene::look_at(s.eye, s.target, {0.9f, s.znear}, kW, kH);
        pipeline::FramePipeline frame(**r);
        frame.li().mode = shadow::LiMode::PerLight;
        EXPECT_TRUE(frame.set_method({.kind = shadow::MethodKind::Wedges}));
        frame.run(reg, jobs_, view);
        const size_t lights = frame.shadows().frame().lights.size();
        std::vector<std::vector<float>> w;
        for (size_t k = 0; k < lights; ++k)
            w.push_back((*r)->read_li(int(k)));
        // Read from a copy (a texture fetch after early depth tests) instead of the depth
        // buffer itself (DepthCopy), the scene depth is the same and so is every pixel's LI,
        // unrounded too (a depth off by an ulp would show there).
        if (!gpu::has_extension(shadow::kDepthFetchExtension))
            std::printf("[ robustness ] no depth fetch here: both runs read the copy\n");
        const bool round = frame.li().round;
        frame.li().round = false;
        std::vector<std::vector<float>> fetched;
        for (bool fetch : {true, false}) {
            EXPECT_TRUE(frame.set_method({.kind = shadow::MethodKind::Wedges},
                                         {.wedge_pass = {.depth_fetch = fetch}}));
            frame.run(reg, jobs_, view);
            for (size_t k = 0; k < lights; ++k) {
                const auto li = (*r)->read_li(int(k));
                if (fetch) {
                    fetched.push_back(li);
                    continue;
                }
                size_t differ = 0;
                for (size_t i = 0; i < li.size(); ++i)
                    differ +=
                        std::bit_cast<uint32_t>(li[i]) != std::bit_cast<uint32_t>(fetched[k][i]);
                EXPECT_EQ(differ, 0u) << s.name << " light " << k << ": depth copy against fetch";
            }
        }
        frame.li().round = round;
        const auto depth = (*r)->read_depth();
        // Top row first; reversed-Z depth is z_ndc (clip control zero to one).
        auto surface_point = [&](size_t i) {
            const int x = int(i % kW), y = int(i / kW);
            const glm::vec4 ndc(2.0f * (float(x) + 0.5f) / kW - 1.0f,
                                1.0f - 2.0f * (float(y) + 0.5f) / kH, depth[i], 1.0f);
            const glm::vec4 wp = view.inv_view_proj * ndc;
            return glm::vec3(wp) / wp.w;
        };
        std::vector<Outcome> out(lights);
        check_query(s, reg, frame.shadows(), depth, w, surface_point, view.position, out);
        EXPECT_TRUE(frame.set_method({.kind = shadow::MethodKind::Exact, .samples = 128}));
        frame.run(reg, jobs_, view);
        std::vector<std::vector<float>> x;
        for (size_t k = 0; k < lights; ++k)
            x.push_back((*r)->read_li(int(k)));
        EXPECT_TRUE(frame.set_method(
            {.kind = shadow::MethodKind::HeckbertHerf, .samples = int(s.hh_samples)}));
        frame.run(reg, jobs_, view);
        for (size_t k = 0; k < lights; ++k) {
            const auto ref = (*r)->read_li(int(k));
            Outcome& oc = out[k];
            for (size_t i = 0; i < ref.size(); ++i) {
                if (depth[i] <= 0.0f) continue;
                if (s.skip && s.skip(surface_point(i))) continue;
                if (!std::isfinite(w[k][i])) oc.finite = false;
                const double a = std::clamp(double(w[k][i]) / 255.0, 0.0, 1.0);
                const double b = std::clamp(double(ref[i]) / 255.0, 0.0, 1.0);
                oc.mae += std::abs(a - b);
                oc.gross += std::abs(a - b) > 0.5;
                oc.lit += a;
                ++oc.receivers;
                const float xv = x[k][i];
                if (!(xv >= 0.0f && xv <= 255.0f)) oc.exact_in_range = false;
                const double e = std::clamp(double(xv) / 255.0, 0.0, 1.0);
                oc.exact_mae += std::abs(e - b);
                oc.exact_gross += std::abs(e - b) > 0.5;
            }
            if (oc.receivers) {
                oc.mae /= oc.receivers, oc.gross /= oc.receivers, oc.lit /= oc.receivers;
                oc.exact_mae /= oc.receivers, oc.exact_gross /= oc.receivers;
            }
        }
        return out;
    }

    // The game's query at receiver points of this frame, each a hair off its surface towards
    // the camera (as the depth sample is): about 300 spread over the view, and up to 200 more
    // where the pass drew a penumbra (li: the pass's LI per light), where the wedges' error
    // lives. Against point_visibility over the same frame's lights (the shadow system's frame)
    // and the same caster data, and against the brute-force reference.
    template <class SurfacePoint>
    static void
    check_query(const Scenario& s, ecs::Registry& reg, const shadow::ShadowSystem& shadows,
                const std::vector<float>& depth, const std::vector<std::vector<float>>& li,
                const SurfacePoint& surface_point, glm::vec3 eye, std::vector<Outcome>& out) {
        const QueryCasters qc(reg, shadows.settings().adjacency);
        const auto& frame_lights = shadows.shadow_frame().lights;
        ASSERT_EQ(frame_lights.size(), out.size());
        ASSERT_EQ(li.size(), out.size());
        std::vector<size_t> pixels;
        for (size_t i = 0; i < depth.size(); ++i)
            if (depth[i] > 0.0f && !(s.skip && s.skip(surface_point(i)))) pixels.push_back(i);
        auto every = [](const std::vector<size_t>& v, size_t n) {
            std::vector<size_t> picked;
            const size_t stride = std::max<size_t>(1, v.size() / n);
            for (size_t i = 0; i < v.size(); i += stride)
                picked.push_back(v[i]);
            return picked;
        };
        const std::vector<size_t> spread = every(pixels, 300);
        for (size_t k = 0; k < out.size(); ++k) {
            const shadow::LightShadow& light = frame_lights[k];
            const shadow::RayOccluders occluders = qc.occluders(light);
            Outcome& oc = out[k];
            std::vector<size_t> soft;
            for (size_t i : pixels)
                if (li[k][i] > 2.0f && li[k][i] < 253.0f) soft.push_back(i);
            auto query = [&](size_t i, QueryStats& st) {
                const glm::vec3 p = surface_point(i);
                const glm::vec3 q = p + (eye - p) * 1e-3f;
                const float v = shadows.visibility(k, q);
                const float pv =
                    shadow::point_visibility(light, qc.casters, q, shadows.li().falloff);
                oc.query_mismatches += std::bit_cast<uint32_t>(v) != std::bit_cast<uint32_t>(pv);
                const double ref = shadow::reference_visibility(occluders, light.light, q, {16, 3});
                const double e = std::abs(double(v) - ref);
                st.mae += e;
                st.gross += e > 0.5;
                ++st.points;
            };
            for (size_t i : spread)
                query(i, oc.query);
            for (size_t i : every(soft, 200))
                query(i, oc.query_soft);
            for (QueryStats* st : {&oc.query, &oc.query_soft})
                if (st->points) st->mae /= st->points, st->gross /= st->points;
        }
    }

    void check(const Scenario& s) {
        const auto out = run(s);
        ASSERT_FALSE(out.empty()) << s.name;
        for (size_t k = 0; k < out.size(); ++k) {
            const Outcome& o = out[k];
            std::printf("[ robustness ] %-28s light %zu: %5d px, MAE %.4f, off > 0.5: %.2f%%, "
                        "lit %.2f\n[ robustness ] %-28s query: %d points MAE %.4f, off > 0.5: "
                        "%.2f%%; %d in the penumbra MAE %.4f, off > 0.5: %.2f%%\n",
                        s.name.c_str(), k, o.receivers, o.mae, 100.0 * o.gross, o.lit, "",
                        o.query.points, o.query.mae, 100.0 * o.query.gross, o.query_soft.points,
                        o.query_soft.mae, 100.0 * o.query_soft.gross);
            std::printf("[ robustness ] %-28s exact:128 MAE %.4f, off > 0.5: %.2f%%\n", "",
                        o.exact_mae, 100.0 * o.exact_gross);
            SCOPED_TRACE(s.name + ", light " + std::to_string(k));
            EXPECT_GT(o.receivers, 1000);
            EXPECT_TRUE(o.finite);
            EXPECT_LT(o.mae, s.max_mae);
            EXPECT_LT(o.gross, s.max_gross);
            EXPECT_LE(o.lit, s.max_lit);
            EXPECT_GT(o.query.points, 200);
            EXPECT_EQ(o.query_mismatches, 0) << "ShadowSystem::visibility is not point_visibility";
            // The query evaluates the wedges exactly as the pass does (li_eval.hpp; from the
            // light centre, and the form is path independent to 2.4e-7), so against the truth it
            // gets the scene's budget for the pass against Heckbert/Herf. Those budgets come from
            // modules/shadow/README.md "Accuracy": a straight edge's penumbra is off by at most
            // 0.067, whole scenes by 0.003-0.006 on average for lights small against the
            // casters (0.02 here, with room for the reference's own noise), more where the view
            // is mostly penumbra; an error above 0.5 is no interpolation error but a leak or a
            // missing shadow.
            EXPECT_LT(o.query.mae, s.max_mae);
            EXPECT_LT(o.query.gross, s.max_gross);
            // In the penumbra itself the straight-edge bound holds on average (measured
            // 0.042-0.061 here): 0.067 plus the reference's noise (16x16 rays, about 0.01).
            EXPECT_LT(o.query_soft.mae, 0.08);
            EXPECT_LT(o.query_soft.gross, s.max_gross);
            // The exact method is never NaN or outside [0, 1], and agrees with the reference at
            // least as well as the wedges (the reference's own noise, ~0.001, as slack). Its
            // gross pixels are points on a caster's terminator facet, with the light's centre
            // in the facet's plane: exact gives them the upper half of the light, the reference
            // all of it (0.27 % against the wedges' 0.14 % with the camera in the penumbra,
            // where N·L ~ 0 darkens them in every method anyway).
            EXPECT_TRUE(o.exact_in_range);
            EXPECT_LE(o.exact_mae, o.mae + 0.002);
            EXPECT_LE(o.exact_gross, o.gross + 0.002);
        }
    }

    JobSystem jobs_{1};
};

std::shared_ptr<assets::Model> fixture(float radius, int lights) {
    return test::make_test_scene({radius, lights, false});
}

int light_node(const assets::Model& m, int light) {
    for (size_t i = 0; i < m.nodes.size(); ++i)
        if (m.nodes[i].light == light) return int(i);
    return -1;
}

void add_light(assets::Model& m, glm::vec3 p, float radius) {
    m.lights.push_back(
        {"extra" + std::to_string(m.lights.size()), glm::vec3(0.4f), 20.0f, 0.0f, radius});
    assets::Node n;
    n.name = m.lights.back().name;
    n.light = int(m.lights.size()) - 1;
    n.local.translation = p;
    m.nodes.push_back(n);
    m.roots.push_back(int(m.nodes.size()) - 1);
}

// Box at (-1, 0.9, 0.2), sphere r 0.6 at (1.1, 1.0, -0.3), light 0 at (-1.5, 4, 2) r 0.3.
const glm::vec3 kSphere(1.1f, 1.0f, -0.3f);

TEST_F(RobustnessTest, CameraInsideTheUmbra) {
    // On the ground in the box's shadow (light 0 through the box centre to y = 0.12).
    const glm::vec3 l(-1.5f, 4.0f, 2.0f), box(-1.0f, 0.9f, 0.2f);
    const glm::vec3 eye = box + (box - l) * ((0.9f - 0.12f) / 3.1f);
    // Near the ground most of this view is penumbra, where the wedges' interpolation error lives
    // (~6 % mean there): the mean bound is looser, the gross-error bound is not. A wrong
    // clear value for the camera would put most pixels off by a whole light.
    check({"camera in umbra", fixture(0.3f, 1), eye, kSphere, 0.03f, 256, 0.06});
}

TEST_F(RobustnessTest, CameraInsideAPenumbraWithWedgesCrossingTheNearPlane) {
    // Along the ground from the umbra outwards until light 0 is partly visible.
    auto model = fixture(0.4f, 1);
    ecs::Registry reg;
    scene::instantiate(reg, model);
    scene::update_world_transforms(reg);
    shadow::ShadowSystem shadows;
    const glm::vec3 l(-1.5f, 4.0f, 2.0f), box(-1.0f, 0.9f, 0.2f);
    const glm::vec3 umbra = box + (box - l) * ((0.9f - 0.12f) / 3.1f);
    glm::vec3 eye = umbra;
    float vis = 0.0f;
    for (float t = 0.0f; t < 1.5f; t += 0.01f) {
        eye = umbra + glm::vec3(t, 0.0f, 0.0f);
        shadows.update(reg, jobs_, scene::frame_lights(reg), eye, 0.1f);
        vis = shadows.visibility(0, eye);
        if (vis > 0.3f && vis < 0.7f) break;
    }
    ASSERT_GT(vis, 0.3f);
    ASSERT_LT(vis, 0.7f);
    std::printf("[ robustness ] camera at visibility %.2f\n", vis);
    check({"camera in penumbra", model, eye, kSphere, 0.05f, 256, 0.06});
}

// A light inside a closed caster sees only the caster's back faces: its volumes are capped by
// them, reversed (enclosure.hpp), in the wedges and the reference alike, so everything outside
// the sphere is dark. (Before, both let the back faces pass light and lit the whole scene.) The
// sphere's own outside is left out of the comparison (see Scenario::skip).
TEST_F(RobustnessTest, LightInsideACaster) {
    auto m = fixture(0.2f, 1);
    m->nodes[size_t(light_node(*m, 0))].local.translation = kSphere;
    Scenario s{"light inside the sphere", m, {0.0f, 3.2f, 6.0f}, {0, 0, 0}, 0.05f, 64};
    s.max_lit = 0.001;
    s.skip = [](glm::vec3 p) { return glm::length(p - kSphere) < 0.6f + 0.01f; };
    check(s);
}

TEST_F(RobustnessTest, OpenAndNonManifoldCasters) {
    auto m = fixture(0.3f, 1);
    // Three fins sharing one edge (a non-manifold edge) and a single open quad, in the light.
    assets::Primitive fins;
    const glm::vec3 a(0.0f, 0.6f, 1.2f), b(0.0f, 1.4f, 1.2f);
    for (int f = 0; f < 3; ++f) {
        const float ang = 2.1f * float(f);
        const glm::vec3 d = 0.5f * glm::vec3(std::cos(ang), 0.0f, std::sin(ang));
        const uint32_t base = uint32_t(fins.positions.size());
        for (glm::vec3 p : {a, b, b + d, a + d}) {
            fins.positions.push_back(p);
            fins.normals.push_back(glm::vec3(0, 1, 0));
        }
        fins.indices.insert(fins.indices.end(),
                            {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    // Weld the shared edge: fins 1 and 2 reuse fin 0's a and b.
    for (size_t i = 6; i < fins.indices.size(); ++i) {
        const uint32_t v = fins.indices[i];
        if (fins.positions[v] == a) fins.indices[i] = 0;
        if (fins.positions[v] == b) fins.indices[i] = 1;
    }
    fins.material = 1;
    assets::Primitive open;
    for (glm::vec3 p : {glm::vec3(1.6f, 1.8f, 1.0f), glm::vec3(2.4f, 1.8f, 1.0f),
                        glm::vec3(2.4f, 1.8f, 0.2f), glm::vec3(1.6f, 1.8f, 0.2f)}) {
        open.positions.push_back(p);
        open.normals.push_back(glm::vec3(0, 1, 0));
    }
    open.indices = {0, 1, 2, 0, 2, 3};
    open.material = 2;
    m->meshes.push_back({"fins", {fins}, {}});
    m->meshes.push_back({"open", {open}, {}});
    for (int i : {int(m->meshes.size()) - 2, int(m->meshes.size()) - 1}) {
        assets::Node n;
        n.name = m->meshes[size_t(i)].name;
        n.mesh = i;
        m->nodes.push_back(n);
        m->roots.push_back(int(m->nodes.size()) - 1);
    }
    check({"open + non-manifold casters",
           m,
           {0.0f, 3.2f, 6.0f},
           {0, 0.5f, 0},
           0.05f,
           256,
           0.03,
           0.015});
}

TEST_F(RobustnessTest, VeryLargeAndVerySmallScales) {
    for (float s : {1000.0f, 0.001f}) {
        auto m = fixture(0.3f, 1);
        for (auto& n : m->nodes) {
            n.local.translation *= s;
            if (n.mesh >= 0) n.local.scale *= s;
        }
        for (auto& l : m->lights)
            l.radius *= s;
        check({"scale x" + std::to_string(s), m, glm::vec3(0.0f, 3.2f, 6.0f) * s,
               glm::vec3(0.0f) * s, 0.05f * s});
    }
}

TEST_F(RobustnessTest, LightMovingThroughACaster) {
    // Light 0 descends through the box (centre (-1, 0.9, 0.2), half size 0.5).
    for (float y : {2.5f, 1.6f, 1.2f, 0.9f, 0.6f}) {
        auto m = fixture(0.15f, 1);
        m->nodes[size_t(light_node(*m, 0))].local.translation = glm::vec3(-1.0f, y, 0.2f);
        // Inside the box (0.4 < y < 1.4) everything outside it is dark, like LightInsideACaster.
        Scenario s{"light through the box y=" + std::to_string(y),
                   m,
                   {0.0f, 3.2f, 6.0f},
                   {0, 0, 0},
                   0.05f,
                   128,
                   0.03,
                   0.02};
        if (y > 0.4f && y < 1.4f) {
            s.max_lit = 0.001;
            s.skip = [](glm::vec3 p) { // the fixture's box: half size 0.5, turned 0.6 about y
                const glm::vec3 local = glm::inverse(glm::angleAxis(0.6f, glm::vec3(0, 1, 0))) *
                                        (p - glm::vec3(-1.0f, 0.9f, 0.2f));
                const glm::vec3 d = glm::abs(local);
                return d.x < 0.51f && d.y < 0.51f && d.z < 0.51f;
            };
        }
        check(s);
    }
}

// A skinned caster: the generated humanoid (about 5k triangles, 21 joints) 0.3 s into its walk,
// standing between the fixture's box and sphere. What casts is what skinning wrote (DESIGN), and
// its limbs are features about as wide as the light.
TEST_F(RobustnessTest, SkinnedCharacterMidWalk) {
    auto loaded =
        assets::load_gltf(std::filesystem::path(PENUMBRA_GENERATED_CONTENT_DIR) / "humanoid.gltf");
    ASSERT_TRUE(loaded) << loaded.error().message << " (build penumbra_content)";
    auto humanoid = std::make_shared<assets::Model>(std::move(*loaded));
    const int walk = animation::find_animation(*humanoid, "walk");
    ASSERT_GE(walk, 0);
    // Close on the character and its shadow (towards +x, -z from light 0).
    Scenario s{
        "skinned humanoid mid-walk", fixture(0.3f, 1), {1.0f, 2.2f, 2.6f}, {0.3f, 0.5f, -0.3f}};
    s.prepare = [humanoid, walk](ecs::Registry& reg) {
        scene::instantiate(reg, humanoid);
        animation::add_default_animators(reg);
        size_t animators = 0, skinned = 0;
        reg.view<animation::Animator>().each([&](animation::Animator& a) {
            a.clips = {animation::ClipState{.animation = walk}};
            a.weights = {1.0f};
            ++animators;
        });
        reg.view<scene::DeformedMesh>().each(
            [&](const scene::DeformedMesh& d) { skinned += d.skin >= 0; });
        EXPECT_GT(animators, 0u);
        EXPECT_GT(skinned, 0u);
        for (int i = 0; i < 9; ++i)
            animation::animate(reg, 1.0f / 30.0f);
    };
    check(s);
}

TEST_F(RobustnessTest, EightOverlappingLights) {
    auto m = fixture(0.3f, 2);
    for (int i = 0; i < 6; ++i) {
        const float a = 1.05f * float(i);
        add_light(*m, {2.5f * std::cos(a), 3.0f + 0.2f * float(i), 2.5f * std::sin(a)}, 0.25f);
    }
    check({"8 overlapping lights", m, {0.0f, 3.2f, 6.0f}, {0, 0, 0}, 0.05f, 64});
}

} // namespace
