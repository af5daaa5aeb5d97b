// Tuning PCSS fairly: every combination of depth bias, blocker-search scale, filter scale and
// cube-face size, on several scenes, against the same hh:N reference the table uses. The score is
// the mean over scenes of (penumbra MAE + receivers MAE) on the mix layer: the penumbra term alone
// rewards blurring shadows out into lit regions (those pixels are outside the reference's
// penumbra), the receivers term alone is dominated by the large fully lit/unlit areas.
#include "commands.hpp"
#include "session.hpp"

#include "penumbra/core/clock.hpp"
#include "penumbra/shadow/image_metrics.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>

namespace penumbra::compare {

namespace fs = std::filesystem;

namespace {

struct Candidate {
    shadow::PcssOptions o;
    std::vector<double> penumbra, receivers, ms; // per scene
    double score = 0.0;
};

std::vector<shadow::PcssOptions> grid() {
    std::vector<shadow::PcssOptions> g;
    for (int map : {512, 1024})
        for (float bias : {0.01f, 0.02f, 0.04f})
            for (float search : {0.5f, 0.75f, 1.0f, 1.5f})
                for (float filter : {0.5f, 0.75f, 1.0f, 1.25f}) {
                    shadow::PcssOptions o;
                    o.map_size = map, o.bias = bias, o.search_scale = search;
                    o.filter_scale = filter;
                    g.push_back(o);
                }
    return g;
}

} // namespace

int run_pcss_sweep(const std::vector<fs::path>& scenes, const CompareArgs& opt) {
    auto cands = grid();
    std::vector<Candidate> res(cands.size());
    for (size_t i = 0; i < cands.size(); ++i)
        res[i].o = cands[i];
    for (const fs::path& scene : scenes) {
        auto session = Session::create({scene, opt.camera, opt.width, opt.height, {}});
        if (!session) {
            std::fprintf(stderr, "penumbra-compare: %s\n", session.error().message.c_str());
            return 1;
        }
        Session& s = **session;
        auto ref = s.render(fmt::format("hh:{}", opt.reference_samples), {.frames = 0});
        if (!ref) {
            std::fprintf(stderr, "penumbra-compare: %s\n", ref.error().message.c_str());
            return 1;
        }
        const auto mask = s.mask();
        for (Candidate& c : res) {
            Stopwatch sw;
            auto r = s.render("pcss", {.pcss = c.o, .frames = 0});
            if (!r) return 1;
            auto e = shadow::compare_images(r->li.back(), ref->li.back(), mask);
            c.penumbra.push_back(e.penumbra.mae);
            c.receivers.push_back(e.receivers.mae);
            c.ms.push_back(sw.elapsed_ms());
        }
        std::fprintf(stderr, "penumbra-compare: swept %zu PCSS settings on %s\n", res.size(),
                     scene.filename().string().c_str());
    }
    for (Candidate& c : res) {
        for (size_t k = 0; k < scenes.size(); ++k)
            c.score += (c.penumbra[k] + c.receivers[k]) / double(scenes.size());
    }
    std::stable_sort(res.begin(), res.end(),
                     [](const Candidate& a, const Candidate& b) { return a.score < b.score; });

    std::error_code ec;
    fs::create_directories(opt.out, ec);
    std::string md =
        fmt::format("# PCSS sweep — {}×{}, reference hh:{}, mix layer\n\nscenes:", opt.width,
                    opt.height, opt.reference_samples);
    for (const auto& sc : scenes)
        md += " " + sc.filename().string();
    md += "\n\n| rank | map | bias | search | filter | score |";
    for (const auto& sc : scenes)
        md += fmt::format(" {} pen. MAE | rec. MAE | ms |", sc.stem().string());
    md += "\n|---|---|---|---|---|---|";
    for (size_t k = 0; k < scenes.size(); ++k)
        md += "---|---|---|";
    md += "\n";
    nlohmann::json js = nlohmann::json::array();
    for (size_t i = 0; i < res.size(); ++i) {
        const Candidate& c = res[i];
        md += fmt::format("| {} | {} | {} | {} | {} | {:.4f} |", i + 1, c.o.map_size, c.o.bias,
                          c.o.search_scale, c.o.filter_scale, c.score);
        for (size_t k = 0; k < scenes.size(); ++k)
            md +=
                fmt::format(" {:.4f} | {:.4f} | {:.0f} |", c.penumbra[k], c.receivers[k], c.ms[k]);
        md += "\n";
        js.push_back({{"map_size", c.o.map_size},
                      {"bias", c.o.bias},
                      {"search_scale", c.o.search_scale},
                      {"filter_scale", c.o.filter_scale},
                      {"score", c.score},
                      {"penumbra_mae", c.penumbra},
                      {"receivers_mae", c.receivers},
                      {"ms", c.ms}});
    }
    std::ofstream(opt.out / "sweep.md") << md;
    std::ofstream(opt.out / "sweep.json") << js.dump(2) << "\n";
    // The top of the ranking to stdout; the whole of it is in sweep.md.
    size_t lines = 0, pos = 0;
    while (pos < md.size() && lines < 20)
        if (md[pos++] == '\n') ++lines;
    std::fputs(md.substr(0, pos).c_str(), stdout);
    return 0;
}

} // namespace penumbra::compare
