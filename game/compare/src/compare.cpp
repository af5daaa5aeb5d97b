// The comparison table of one scene: every method against hh:N, per light and the mix.
#include "canvas.hpp"
#include "commands.hpp"
#include "session.hpp"

#include "penumbra/core/clock.hpp"
#include "penumbra/shadow/image_metrics.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace penumbra::compare {

namespace fs = std::filesystem;

namespace {

Image16 to16(const std::vector<float>& v, const std::vector<uint8_t>& mask, int w, int h) {
    Image16 img(w, h, 1);
    for (size_t i = 0; i < v.size(); ++i)
        img.pixels[i] = mask[i] ? uint16_t(std::lround(std::clamp(v[i], 0.0f, 1.0f) * 65535)) : 0;
    return img;
}

nlohmann::json stats_json(const shadow::ErrorStats& s) {
    return {{"pixels", s.pixels},
            {"mae", s.mae},
            {"p95", s.p95},
            {"max", s.max},
            {"over_1_255", s.over_1_255},
            {"over_5pct", s.over_5pct}};
}

int fail(const Error& e) {
    std::fprintf(stderr, "penumbra-compare: %s\n", e.message.c_str());
    return 1;
}

} // namespace

int run_compare(const CompareArgs& opt) {
    auto session = Session::create({opt.scene, opt.camera, opt.width, opt.height, {}});
    if (!session) return fail(session.error());
    Session& s = **session;
    std::error_code ec;
    fs::create_directories(opt.out, ec);
    if (ec) return fail(Error::make(Errc::IoError, "{}: {}", opt.out.string(), ec.message()));

    const std::string ref_name = fmt::format("hh:{}", opt.reference_samples);
    Stopwatch sw;
    auto ref = s.render(ref_name, {.frames = 0});
    if (!ref) return fail(ref.error());
    const double ref_ms = sw.elapsed_ms();
    const auto mask = s.mask();
    const size_t layers = ref->li.size();
    const int w = opt.width, h = opt.height;
    for (size_t l = 0; l < layers; ++l)
        (void)write_png16(opt.out / fmt::format("reference_{}.png", layer_name(l, layers)),
                          to16(ref->li[l], mask, w, h));

    nlohmann::json table;
    table["scene"] = opt.scene.string();
    table["camera"] = opt.camera;
    table["size"] = {w, h};
    table["reference"] = ref_name;
    table["reference_ms"] = ref_ms;
    table["renderer"] = s.renderer_string();
    const auto pcss = tuned_pcss();
    table["pcss"] = {{"map_size", pcss.map_size},         {"blocker_samples", pcss.blocker_samples},
                     {"pcf_samples", pcss.pcf_samples},   {"search_scale", pcss.search_scale},
                     {"filter_scale", pcss.filter_scale}, {"bias", pcss.bias}};
    std::string md =
        fmt::format("# {} — {}×{}, reference {} ({:.0f} ms), {}\n\n", opt.scene.filename().string(),
                    w, h, ref_name, ref_ms, s.renderer_string());
    md += "| method | layer | penumbra MAE | p95 | max | >1/255 | >5% | receivers MAE | p95 | max "
          "| >1/255 | >5% | frame ms | shadow ms |\n";
    md += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const std::string& m : opt.methods) {
        auto r = s.render(m, {.frames = opt.frames});
        if (!r) return fail(r.error());
        std::string safe = m;
        std::replace(safe.begin(), safe.end(), ':', '_');
        for (size_t l = 0; l < layers && l < r->li.size(); ++l) {
            const std::string ln = layer_name(l, layers);
            auto e = shadow::compare_images(r->li[l], ref->li[l], mask);
            auto d = shadow::abs_difference(r->li[l], ref->li[l], mask);
            (void)write_png16(opt.out / fmt::format("{}_{}.png", safe, ln),
                              to16(r->li[l], mask, w, h));
            (void)write_png(opt.out / fmt::format("{}_{}_diff.png", safe, ln),
                            heat_panel(d, mask, w, h, 0.1f));
            table["methods"][m][ln] = {{"penumbra", stats_json(e.penumbra)},
                                       {"receivers", stats_json(e.receivers)}};
            md += fmt::format("| {} | {} | {:.4f} | {:.4f} | {:.3f} | {:.1f}% | {:.1f}% | {:.4f} | "
                              "{:.4f} | {:.3f} | {:.1f}% | {:.1f}% | {:.1f} | {:.1f} |\n",
                              m, ln, e.penumbra.mae, e.penumbra.p95, e.penumbra.max,
                              100 * e.penumbra.over_1_255, 100 * e.penumbra.over_5pct,
                              e.receivers.mae, e.receivers.p95, e.receivers.max,
                              100 * e.receivers.over_1_255, 100 * e.receivers.over_5pct,
                              r->frame_ms, r->shadow_ms);
        }
        table["methods"][m]["frame_ms"] = r->frame_ms;
        table["methods"][m]["shadow_ms"] = r->shadow_ms;
    }
    std::ofstream(opt.out / "table.json") << table.dump(2) << "\n";
    std::ofstream(opt.out / "table.md") << md;
    std::fputs(md.c_str(), stdout);
    return 0;
}

} // namespace penumbra::compare
