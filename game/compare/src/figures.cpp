// The paper's figures, reproduced against the reference: each figure is a sheet of rows, a row is
// the method's LI, the hh:N reference's LI and the |error| heat map (0 → 0.1), with the error
// numbers drawn under each panel (canvas.hpp) and repeated in index.md.
//   Fig. 7  an acute corner, with and without the extra corner wedges (§5, WedgeOptions)
//   Fig. 11 overlapping shadows (grid_spheres)
//   Fig. 12 the light grows, the umbra shrinks (fig12_spheres_logo at three light radii)
//   Fig. 13 two cylinders, wedges against the reference (fig13_cylinders)
//   Fig. 16 two lights: each light's LI and the 255/n mix (fig16_two_lights)
#include "canvas.hpp"
#include "commands.hpp"
#include "session.hpp"

#include "penumbra/meshgen/gltf_writer.hpp"
#include "penumbra/meshgen/primitives.hpp"
#include "penumbra/shadow/image_metrics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <fstream>

namespace penumbra::compare {

namespace fs = std::filesystem;
namespace gltf = meshgen::gltf;

namespace {

struct Panel {
    Image8 image;
    std::string caption;
};

struct Sheet {
    std::string file, title;
    std::vector<std::vector<Panel>> rows;
};

constexpr Rgb kPaper{245, 245, 240}, kInk{20, 20, 24};

Status write_sheet(const Sheet& sheet, const fs::path& path) {
    const int margin = 12;
    int pw = 0, ph = 0, cols = 0;
    for (const auto& row : sheet.rows) {
        cols = std::max(cols, int(row.size()));
        for (const Panel& p : row)
            pw = std::max(pw, p.image.width), ph = std::max(ph, p.image.height);
    }
    const int scale = pw >= 384 ? 2 : 1;
    const int line = Canvas::kLineH * scale;
    auto lines = [](const std::string& s) { return 1 + int(std::count(s.begin(), s.end(), '\n')); };
    std::vector<int> caption_h;
    for (const auto& row : sheet.rows) {
        int n = 0;
        for (const Panel& p : row)
            n = std::max(n, lines(p.caption));
        caption_h.push_back(n * line);
    }
    const int title_h = lines(sheet.title) * line + margin;
    int height = margin + title_h;
    for (int c : caption_h)
        height += ph + 4 + c + margin;
    const int width = margin + cols * (pw + margin);
    Canvas canvas(width, height, kPaper);
    canvas.text(sheet.title, margin, margin, kInk, scale);
    int y = margin + title_h;
    for (size_t r = 0; r < sheet.rows.size(); ++r) {
        int x = margin;
        for (const Panel& p : sheet.rows[r]) {
            canvas.blit(p.image, x, y);
            canvas.text(p.caption, x, y + ph + 4, kInk, scale);
            x += pw + margin;
        }
        y += ph + 4 + caption_h[r] + margin;
    }
    return write_png(path, canvas.image());
}

// One figure's scene in its session, with the reference rendered once.
struct Figure {
    std::unique_ptr<Session> session;
    Rendered ref;
    std::vector<uint8_t> mask;
};

Result<Figure> open_figure(const fs::path& scene, const CompareArgs& a,
                           scene::SceneOverrides ov = {}) {
    auto s = Session::create({scene, a.camera, a.width, a.height, ov});
    if (!s) return s.error();
    Figure f;
    f.session = std::move(*s);
    auto ref = f.session->render(fmt::format("hh:{}", a.reference_samples), {.frames = 0});
    if (!ref) return ref.error();
    f.ref = std::move(*ref);
    f.mask = f.session->mask();
    return f;
}

struct Index {
    std::string md;
    void figure(const std::string& title, const std::string& file) {
        md += fmt::format("\n## {}\n\n![{}]({})\n\n", title, file, file);
        md += "| panel | penumbra MAE | p95 | max | >1/255 | >5% | receivers MAE | >5% | frame ms "
              "| shadow ms |\n|---|---|---|---|---|---|---|---|---|---|\n";
    }
    void row(const std::string& label, const shadow::ImageErrors& e, const Rendered& r) {
        md += fmt::format("| {} | {:.4f} | {:.4f} | {:.3f} | {:.1f}% | {:.1f}% | {:.4f} | {:.1f}% "
                          "| {:.1f} | {:.1f} |\n",
                          label, e.penumbra.mae, e.penumbra.p95, e.penumbra.max,
                          100 * e.penumbra.over_1_255, 100 * e.penumbra.over_5pct, e.receivers.mae,
                          100 * e.receivers.over_5pct, r.frame_ms, r.shadow_ms);
    }
};

// method | reference | |error| for one layer, captions with the numbers; adds the index row.
std::vector<Panel> compare_row(const Figure& f, const Rendered& r, size_t layer,
                               const std::string& label, Index& index,
                               const std::string& ref_label) {
    const int w = f.session->width(), h = f.session->height();
    auto e = shadow::compare_images(r.li[layer], f.ref.li[layer], f.mask);
    auto d = shadow::abs_difference(r.li[layer], f.ref.li[layer], f.mask);
    index.row(label, e, r);
    std::vector<Panel> row;
    row.push_back(
        {li_panel(r.li[layer], f.mask, w, h),
         fmt::format("{}\n{:.1f} MS FRAME, {:.1f} MS SHADOW", label, r.frame_ms, r.shadow_ms)});
    row.push_back({li_panel(f.ref.li[layer], f.mask, w, h), ref_label});
    row.push_back({heat_panel(d, f.mask, w, h, 0.1f),
                   fmt::format("|ERROR| (WHITE = 0.1)\nPENUMBRA MAE {:.4f} P95 {:.3f}\n"
                               "MAX {:.3f}  >5%: {:.1f}%\nALL RECEIVERS MAE {:.4f}",
                               e.penumbra.mae, e.penumbra.p95, e.penumbra.max,
                               100 * e.penumbra.over_5pct, e.receivers.mae)});
    return row;
}

// Fig. 7's caster: a thin horizontal plate whose outline has a 12° tip, 1 m over a ground box,
// under a light of radius 0.3, so the tip's whole shadow is penumbra.
Result<fs::path> write_acute_scene(const fs::path& dir) {
    gltf::Writer w{"penumbra-compare --figures"};
    const float half_tip = glm::radians(6.0f), length = 2.0f;
    const float half_base = length * std::tan(half_tip);
    auto plate = meshgen::extrude({{-1.2f, 0.0f}, {0.8f, -half_base}, {0.8f, half_base}}, 0.06f);
    if (!plate) return plate.error();
    int plate_mat = w.add_material({"plate", {0.8f, 0.3f, 0.2f, 1.0f}, 0.0f, 0.6f, {}});
    int ground_mat = w.add_material({"ground", {0.62f, 0.62f, 0.6f, 1.0f}, 0.0f, 0.9f, {}});
    auto place = [&](const std::string& name, int mesh, glm::vec3 t, glm::quat r) {
        gltf::Node n;
        n.name = name, n.mesh = mesh, n.translation = t, n.rotation = r;
        w.add_root(w.add_node(n));
    };
    place("plate", w.add_mesh("plate", *plate, plate_mat), {0.0f, 1.0f, 0.0f},
          glm::angleAxis(glm::radians(-90.0f), glm::vec3(1, 0, 0)));
    place("ground", w.add_mesh("ground", meshgen::box({4.0f, 0.05f, 4.0f}, 0.02f), ground_mat),
          {0.0f, -0.05f, 0.0f}, {1, 0, 0, 0});
    gltf::Node light;
    light.name = "light";
    light.light = w.add_light({"light", glm::vec3(1.0f), 1.5f * 16.0f, 0.3f});
    light.translation = {0.2f, 4.0f, 0.15f};
    w.add_root(w.add_node(light));
    gltf::Node cam;
    cam.name = "main";
    cam.camera = w.add_camera({"main", 0.7f, 0.05f, 100.0f});
    cam.translation = {-0.6f, 3.2f, 2.6f};
    cam.rotation = gltf::look_at(cam.translation, {-0.9f, 0.0f, 0.0f});
    w.add_root(w.add_node(cam));
    std::error_code ec;
    fs::create_directories(dir, ec);
    fs::path path = dir / "fig7_acute.gltf";
    if (auto st = w.write(path); !st) return st.error();
    return path;
}

} // namespace

int run_figures(const fs::path& content, const CompareArgs& a) {
    std::error_code ec;
    fs::create_directories(a.out, ec);
    if (ec) {
        std::fprintf(stderr, "penumbra-compare: %s: %s\n", a.out.string().c_str(),
                     ec.message().c_str());
        return 1;
    }
    const std::string ref_label = fmt::format("REFERENCE HH:{}", a.reference_samples);
    Index index;
    index.md = fmt::format("# The paper's figures against hh:{} — {}×{}\n\nEach sheet: the "
                           "method's LI, the reference's LI, |error| (black 0, white ≥ 0.1; grey "
                           "where no surface). Written by `penumbra-compare --figures`.\n",
                           a.reference_samples, a.width, a.height);
    int failures = 0;
    auto report = [&](const Error& e, const char* what) {
        std::fprintf(stderr, "penumbra-compare: %s: %s\n", what, e.message.c_str());
        ++failures;
    };
    auto finish = [&](const Sheet& sheet) {
        if (auto st = write_sheet(sheet, a.out / sheet.file); !st)
            report(st.error(), sheet.file.c_str());
        else
            std::fprintf(stderr, "penumbra-compare: wrote %s\n", (a.out / sheet.file).c_str());
    };
    const MethodConfig timed{.frames = 1};

    // Fig. 7: corner wedges on and off.
    if (auto scene = write_acute_scene(a.out / "scenes"); !scene) {
        report(scene.error(), "fig. 7");
    } else if (auto f = open_figure(*scene, a); !f) {
        report(f.error(), "fig. 7");
    } else {
        Sheet sheet{"fig07_acute_corner.png",
                    "FIG. 7: AN ACUTE CORNER (12 DEG), WITH AND WITHOUT CORNER WEDGES",
                    {}};
        index.figure("Fig. 7 — an acute corner, with and without the extra corner wedges",
                     sheet.file);
        for (bool corners : {true, false}) {
            MethodConfig cfg = timed;
            cfg.corner_wedges = corners;
            auto r = f->session->render("wedges", cfg);
            if (!r) {
                report(r.error(), "fig. 7");
                continue;
            }
            sheet.rows.push_back(compare_row(
                *f, *r, 0, corners ? "WEDGES + CORNER WEDGES" : "WEDGES, NO CORNER WEDGES", index,
                ref_label));
        }
        finish(sheet);
    }

    // Fig. 11, 13: one light, wedges against the reference.
    struct Single {
        const char* scene;
        const char* file;
        const char* title;
        const char* heading;
    };
    for (const Single& one :
         {Single{"grid_spheres.gltf", "fig11_overlapping.png", "FIG. 11: OVERLAPPING SHADOWS",
                 "Fig. 11 — overlapping shadows (grid_spheres)"},
          Single{"fig13_cylinders.gltf", "fig13_cylinders.png",
                 "FIG. 13: TWO CYLINDERS, WEDGES AGAINST THE REFERENCE",
                 "Fig. 13 — two cylinders (fig13_cylinders)"}}) {
        auto f = open_figure(content / one.scene, a);
        if (!f) {
            report(f.error(), one.file);
            continue;
        }
        Sheet sheet{one.file, one.title, {}};
        index.figure(one.heading, sheet.file);
        auto r = f->session->render("wedges", timed);
        if (!r) {
            report(r.error(), one.file);
            continue;
        }
        sheet.rows.push_back(compare_row(*f, *r, 0, "PENUMBRA WEDGES", index, ref_label));
        finish(sheet);
    }

    // Fig. 12: the light grows, the umbra shrinks.
    {
        Sheet sheet{"fig12_light_grows.png", "FIG. 12: THE LIGHT GROWS, THE UMBRA SHRINKS", {}};
        index.figure("Fig. 12 — the light grows, the umbra shrinks (fig12_spheres_logo)",
                     sheet.file);
        for (float radius : {0.1f, 0.3f, 0.6f}) {
            scene::SceneOverrides ov;
            ov.light_radius = radius;
            auto f = open_figure(content / "fig12_spheres_logo.gltf", a, ov);
            if (!f) {
                report(f.error(), sheet.file.c_str());
                break;
            }
            auto r = f->session->render("wedges", timed);
            if (!r) {
                report(r.error(), sheet.file.c_str());
                break;
            }
            sheet.rows.push_back(compare_row(
                *f, *r, 0, fmt::format("WEDGES, LIGHT RADIUS {:.1f}", radius), index, ref_label));
        }
        if (!sheet.rows.empty()) finish(sheet);
    }

    // Fig. 16: two lights, each light's LI and the mix.
    if (auto f = open_figure(content / "fig16_two_lights.gltf", a); !f) {
        report(f.error(), "fig. 16");
    } else if (auto r = f->session->render("wedges", timed); !r) {
        report(r.error(), "fig. 16");
    } else {
        Sheet sheet{"fig16_two_lights.png", "FIG. 16: TWO LIGHTS", {}};
        index.figure("Fig. 16 — two lights (fig16_two_lights): light 0, light 1, the 255/n mix",
                     sheet.file);
        const size_t layers = r->li.size();
        for (size_t l = 0; l < layers; ++l) {
            std::string ln = layer_name(l, layers);
            std::transform(ln.begin(), ln.end(), ln.begin(), ::toupper);
            sheet.rows.push_back(compare_row(*f, *r, l, "WEDGES, " + ln, index, ref_label));
        }
        finish(sheet);
    }

    std::ofstream(a.out / "index.md") << index.md;
    return failures == 0 ? 0 : 1;
}

} // namespace penumbra::compare
