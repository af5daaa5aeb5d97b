// The exact method's GPU pass against its CPU model (the point query the game reads), against the
// brute-force solid-angle reference, against the hard volumes for a point light, and its two
// accumulations against each other.
#include "../render/scene_fixture.hpp"
#include "gpu/gl_fixture.hpp"

#include "penumbra/core/jobs.hpp"
#include "penumbra/ecs/registry.hpp"
#include "penumbra/pipeline/frame_pipeline.hpp"
#include "penumbra/render/renderer.hpp"
#include "penumbra/scene/instantiate.hpp"
#include "penumbra/shadow/exact_pass.hpp"
#include "penumbra/shadow/reference.hpp"
#include "penumbra/shadow/visibility.hpp"
#include "testing/paths.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace penumbra;

namespace {

class ExactPassTest : public test::GlTest {
protected:
    struct Rig {
        ecs::Registry reg;
        std::unique_ptr<render::Renderer> renderer;
        std::unique_ptr<pipeline::FramePipeline> frame;
        scene::CameraView view;
        int w = 0, h = 0;
        shadow::ShadowSystem& shadows() { return frame->shadows(); }
    };

    std::unique_ptr<Rig> make(test::FixtureOptions fo, int w, int h, const char* method,
                              pipeline::MethodOptions options = {}) {
        auto rig = std::make_unique<Rig>();
        scene::instantiate(rig->reg, test::make_test_scene(fo));
        rig->renderer = test::fixture_renderer(w, h);
        if (!rig->renderer) return nullptr;
        rig->frame = std::make_unique<pipeline::FramePipeline>(*rig->renderer);
        rig->frame->li().mode = shadow::LiMode::Both;
        auto m = shadow::parse_shadow_method(method);
        EXPECT_TRUE(m);
        EXPECT_TRUE(rig->frame->set_method(*m, options));
        rig->view = test::fixture_view(rig->reg, w, h);
        rig->w = w, rig->h = h;
        return rig;
    }
    void run(Rig& rig) { rig.frame->run(rig.reg, jobs_, rig.view); }
    static std::optional<glm::vec3> world(const Rig& rig, const std::vector<float>& depth,
                                          size_t i) {
        return test::pixel_world(rig.view, depth, i);
    }
    JobSystem jobs_{1};
};

// The image is the model: per pixel the GPU's V and the CPU point query at the pixel's point.
TEST_F(ExactPassTest, MatchesTheCpuModel) {
    auto rig = make({0.4f, 2, true}, 128, 96, "exact");
    ASSERT_TRUE(rig);
    run(*rig);
    const auto depth = rig->renderer->read_depth();
    for (int k = 0; k < 2; ++k) {
        const auto li = rig->renderer->read_li(k);
        double sum = 0.0;
        int n = 0, off = 0, penumbra = 0;
        for (size_t i = 0; i < li.size(); i += 2) {
            const auto p = world(*rig, depth, i);
            if (!p) continue;
            // Off the surface a hair towards the camera: a point on a light-facing cap would count
            // it as crossed.
            const glm::vec3 q = *p + glm::normalize(rig->view.position - *p) * 1e-3f;
            const double cpu = rig->shadows().visibility(size_t(k), q);
            const double e = std::abs(li[i] / 255.0 - cpu);
            sum += e, ++n;
            off += e > 0.02;
            penumbra += cpu > 0.02 && cpu < 0.98;
        }
        std::printf(
            "light %d: exact GPU vs CPU model over %d px (%d penumbra): mean %.5f, %d off\n", k, n,
            penumbra, sum / n, off);
        EXPECT_GT(penumbra, 50);
        EXPECT_LT(sum / n, 0.003);
        EXPECT_LT(double(off) / n, 0.01); // ties where a sample ray grazes an edge
    }
}

// exact:256 against 48² stratified rays per pixel, the bound the Heckbert/Herf pass meets.
TEST_F(ExactPassTest, MatchesTheBruteForceSolidAngleReference) {
    auto rig = make({0.4f, 2, true}, 96, 72, "exact:256");
    ASSERT_TRUE(rig);
    run(*rig);
    const auto depth = rig->renderer->read_depth();
    shadow::RayOccluders occ;
    rig->reg.view<scene::WorldGeometry>().each([&](scene::WorldGeometry& g) {
        if (g.casts_shadows) occ.add(g.positions, g.indices);
    });
    const auto& lights = rig->renderer->lights();
    ASSERT_EQ(lights.size(), 2u);
    for (int k = 0; k < 2; ++k) {
        const auto li = rig->renderer->read_li(k);
        const shadow::ShadowLight light{lights[size_t(k)].position, lights[size_t(k)].radius};
        double sum = 0, pen_sum = 0;
        int n = 0, penumbra = 0;
        for (size_t i = 0; i < li.size(); i += 3) {
            const auto p = world(*rig, depth, i);
            if (!p) continue;
            const glm::vec3 q = *p + glm::normalize(rig->view.position - *p) * 1e-3f;
            const double ref = shadow::reference_visibility(occ, light, q, {48, 5});
            const double e = std::abs(li[i] / 255.0 - ref);
            if (ref > 0.02 && ref < 0.98) ++penumbra, pen_sum += e;
            sum += e, ++n;
        }
        std::printf("light %d: exact:256 vs 48^2 rays over %d px: mean %.4f, penumbra (%d px) "
                    "mean %.4f\n",
                    k, n, sum / n, penumbra, pen_sum / std::max(penumbra, 1));
        EXPECT_GT(penumbra, 20);
        EXPECT_LT(sum / n, 0.01);
    }
}

// A point light has no penumbra: exact is the hard shadow.
TEST_F(ExactPassTest, WithRadiusZeroIsTheHardShadow) {
    auto hard = make({0.0f, 1, true}, 160, 120, "hard");
    auto exact = make({0.0f, 1, true}, 160, 120, "exact");
    ASSERT_TRUE(hard && exact);
    run(*hard);
    run(*exact);
    const auto a = hard->renderer->read_li(0), b = exact->renderer->read_li(0);
    size_t differ = 0, shadowed = 0;
    for (size_t i = 0; i < a.size(); ++i)
        differ += std::abs(a[i] - b[i]) > 127.0f, shadowed += a[i] < 127.0f;
    EXPECT_GT(shadowed, 200u);
    EXPECT_LE(double(differ) / double(a.size()), 0.002);
}

// Each light's V clamped on its own, 255/n each: the mix is the per-light layers' mean.
TEST_F(ExactPassTest, MixIsTheMeanOfTheLights) {
    auto rig = make({0.3f, 2, true}, 64, 48, "exact");
    ASSERT_TRUE(rig);
    run(*rig);
    const auto l0 = rig->renderer->read_li(0), l1 = rig->renderer->read_li(1);
    const auto mix = rig->renderer->read_li(render::kMixLayer);
    double max_err = 0;
    for (size_t i = 0; i < mix.size(); ++i)
        max_err = std::max(max_err, double(std::abs(mix[i] - 0.5f * (l0[i] + l1[i]))));
    EXPECT_LT(max_err, 0.01);
}

// A list store too small for the frame loses edges that frame, says so, and is big enough the
// next: the second frame is the image of a store that never overflowed.
TEST_F(ExactPassTest, AnOverflowingListStoreGrows) {
    auto small = make({0.4f, 2, true}, 128, 96, "exact", {.exact_pass = {.initial_nodes = 64}});
    auto normal = make({0.4f, 2, true}, 128, 96, "exact");
    ASSERT_TRUE(small && normal);
    run(*small);
    run(*normal);
    const auto first = small->renderer->read_li(0);
    run(*small);
    for (int k = 0; k < 2; ++k) {
        const auto a = small->renderer->read_li(k), b = normal->renderer->read_li(k);
        size_t differ = 0;
        for (size_t i = 0; i < a.size(); ++i)
            differ += std::abs(a[i] - b[i]) > 0.5f;
        EXPECT_EQ(differ, 0u) << "light " << k;
    }
    size_t lost = 0;
    const auto b0 = normal->renderer->read_li(0);
    for (size_t i = 0; i < first.size(); ++i)
        lost += std::abs(first[i] - b0[i]) > 0.5f;
    EXPECT_GT(lost, 0u) << "64 nodes should not have been enough";
}

// The far hulls by their front faces, by their back faces, chosen by measurement, and the hulls
// cut to their dihedral pieces: each pixel's list holds the same edges every way, so the image
// is the same bit for bit.
TEST_F(ExactPassTest, HullFacesAndPiecesGiveTheSameImage) {
    using shadow::HullFaces;
    const test::FixtureOptions fo{0.4f, 2, true};
    auto front = make(fo, 128, 96, "exact", {.exact_pass = {.far_faces = HullFaces::Front}});
    auto back = make(fo, 128, 96, "exact", {.exact_pass = {.far_faces = HullFaces::Back}});
    auto adaptive = make(fo, 128, 96, "exact");
    auto pieces =
        make(fo, 128, 96, "exact",
             {.exact_pass = {.far_faces = HullFaces::Front}, .exact_dihedral_pieces = true});
    ASSERT_TRUE(front && back && adaptive && pieces);
    auto back_faces = [](Rig& rig) {
        return static_cast<const shadow::ExactLiPass*>(rig.renderer->visibility_pass())
            ->stats()
            .back_faces;
    };
    // The adaptive choice measures the front faces first, then the back faces.
    std::vector<uint32_t> drawn;
    for (Rig* rig : {front.get(), back.get(), pieces.get()})
        run(*rig);
    for (int frame = 0; frame < 3; ++frame) {
        run(*adaptive);
        drawn.push_back(back_faces(*adaptive));
    }
    EXPECT_EQ(drawn[0], 0u);
    EXPECT_EQ(drawn[1], 3u); // both lights
    EXPECT_EQ(back_faces(*back), 3u);
    EXPECT_EQ(back_faces(*front), 0u);
    for (int k = 0; k < 2; ++k) {
        const auto a = front->renderer->read_li(k);
        int shadowed = 0;
        for (float v : a)
            shadowed += v < 254.5f;
        EXPECT_GT(shadowed, 100);
        for (Rig* rig : {back.get(), adaptive.get(), pieces.get()}) {
            const auto b = rig->renderer->read_li(k);
            size_t differ = 0;
            for (size_t i = 0; i < a.size(); ++i)
                differ += a[i] != b[i];
            EXPECT_EQ(differ, 0u) << "light " << k;
        }
    }
}

// The stage diagnostic (the flythrough's `--sweep exact-stages`) runs what it says: the list
// hulls for all but HardCount, lists only where the list shader runs, a resolve only for All.
TEST_F(ExactPassTest, StagesRunWhatTheySay) {
    using shadow::ExactStages;
    const test::FixtureOptions fo{0.4f, 2, true};
    for (ExactStages st : {ExactStages::All, ExactStages::NoResolve, ExactStages::HullRaster,
                           ExactStages::HardCount}) {
        // Back faces: the stats say whether the list hulls were drawn, whatever their shader.
        auto rig = make(fo, 96, 72, "exact",
                        {.exact_pass = {.far_faces = shadow::HullFaces::Back, .stages = st}});
        ASSERT_TRUE(rig);
        run(*rig);
        run(*rig); // the list size is read back a frame later
        const auto* pass =
            static_cast<const shadow::ExactLiPass*>(rig->renderer->visibility_pass());
        const bool lists = st == ExactStages::All || st == ExactStages::NoResolve;
        EXPECT_EQ(pass->stats().list_nodes > 0, lists) << int(st);
        EXPECT_EQ(pass->stats().back_faces != 0u, st != ExactStages::HardCount) << int(st);
        for (int k = 0; k < 2; ++k) {
            int shadowed = 0, written = 0;
            for (float v : rig->renderer->read_li(k)) {
                shadowed += v < 254.5f;
                written += v != 0.0f;
            }
            if (st == ExactStages::All)
                EXPECT_GT(shadowed, 100) << "light " << k;
            else
                EXPECT_EQ(written, 0) << int(st) << ", light " << k; // the cleared layer
        }
    }
}

} // namespace
