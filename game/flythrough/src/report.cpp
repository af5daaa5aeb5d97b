#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace penumbra::flythrough {

using nlohmann::json;

namespace {

const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#393b79",
                                "#637939", "#8c6d31", "#843c39", "#7b4173", "#7f7f7f"};

std::string colour(size_t i) {
    return kPalette[i % (sizeof kPalette / sizeof kPalette[0])];
}

// Method colours fixed by name so every plot agrees.
std::string method_colour(const std::string& m) {
    if (m == "wedges") return "#1f77b4";
    if (m == "hard") return "#d62728";
    if (m == "none") return "#7f7f7f";
    if (m == "pcss") return "#2ca02c";
    if (m.rfind("hh:", 0) == 0) return "#9467bd";
    if (m.rfind("exact", 0) == 0) return "#17becf";
    return "#ff7f0e";
}

std::string fmt_num(double v) {
    if (v == 0.0) return "0";
    double a = std::abs(v);
    if (a >= 1000.0) return fmt::format("{:.0f}", v);
    if (a >= 10.0) return fmt::format("{:.1f}", v);
    if (a >= 1.0) return fmt::format("{:.2f}", v);
    return fmt::format("{:.3f}", v);
}

// "Nice" tick values covering [lo, hi].
std::vector<double> ticks(double lo, double hi, int want = 5) {
    std::vector<double> t;
    if (!(hi > lo)) return {lo};
    double step = std::pow(10.0, std::floor(std::log10((hi - lo) / want)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if ((hi - lo) / (step * m) <= want) {
            step *= m;
            break;
        }
    for (double v = std::ceil(lo / step) * step; v <= hi + step * 1e-9; v += step)
        t.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
    return t;
}

} // namespace

std::string base64(const std::vector<uint8_t>& bytes) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        uint32_t v = uint32_t(bytes[i]) << 16 | uint32_t(bytes[i + 1]) << 8 | bytes[i + 2];
        out += k[v >> 18], out += k[(v >> 12) & 63], out += k[(v >> 6) & 63], out += k[v & 63];
    }
    if (i + 1 == bytes.size()) {
        uint32_t v = uint32_t(bytes[i]) << 16;
        out += k[v >> 18], out += k[(v >> 12) & 63], out += "==";
    } else if (i + 2 == bytes.size()) {
        uint32_t v = uint32_t(bytes[i]) << 16 | uint32_t(bytes[i + 1]) << 8;
        out += k[v >> 18], out += k[(v >> 12) & 63], out += k[(v >> 6) & 63], out += '=';
    }
    return out;
}

std::string html_escape(const std::string& s) {
    std::string o;
    for (char c : s) {
        switch (c) {
        case '&':
            o += "&amp;";
            break;
        case '<':
            o += "&lt;";
            break;
        case '>':
            o += "&gt;";
            break;
        case '"':
            o += "&quot;";
            break;
        default:
            o += c;
        }
    }
    return o;
}

std::string svg_line_plot(const std::vector<PlotSeries>& series, const std::string& x_label,
                          const std::string& y_label, bool log_x, bool log_y) {
    const double W = 640, H = 300, L = 60, R = 150, T = 14, B = 44;
    auto fx = [&](double x) { return log_x ? std::log10(std::max(x, 1e-12)) : x; };
    auto fy = [&](double y) { return log_y ? std::log10(std::max(y, 1e-3)) : y; };
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& s : series)
        for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
            x0 = std::min(x0, fx(s.x[i]));
            x1 = std::max(x1, fx(s.x[i]));
            if (log_y && !(s.y[i] > 0)) continue; // drawn on the bottom edge
            y0 = std::min(y0, fy(s.y[i]));
            y1 = std::max(y1, fy(s.y[i]));
        }
    if (x0 > x1) x0 = 0, x1 = 1;
    if (x1 == x0) x1 = x0 + 1;
    if (log_y) {
        if (y0 > y1) y0 = 0, y1 = 1;
        y0 = std::floor(y0), y1 = std::max(std::ceil(y1), y0 + 1);
    } else {
        y0 = 0.0;
        if (!(y1 > 0)) y1 = 1;
        y1 *= 1.08;
    }
    auto px = [&](double x) { return L + (fx(x) - x0) / (x1 - x0) * (W - L - R); };
    auto py = [&](double y) {
        return T + (1.0 - std::clamp((fy(y) - y0) / (y1 - y0), 0.0, 1.0)) * (H - T - B);
    };
    std::string o = fmt::format("<svg xmlns='http://www.w3.org/2000/svg' width='{}' height='{}' "
                                "viewBox='0 0 {} {}' class='plot'>",
                                W, H, W, H);
    o += fmt::format("<rect x='{}' y='{}' width='{}' height='{}' fill='#fff' stroke='#999'/>", L, T,
                     W - L - R, H - T - B);
    std::vector<double> yt;
    if (log_y)
        for (double e = y0; e <= y1 + 1e-9; e += 1.0)
            yt.push_back(std::pow(10.0, e));
    else
        yt = ticks(0, y1);
    for (double v : yt)
        o +=
            fmt::format("<line x1='{}' x2='{}' y1='{:.1f}' y2='{:.1f}' stroke='#eee'/><text x='{}' "
                        "y='{:.1f}' text-anchor='end' font-size='11'>{}</text>",
                        L, W - R, py(v), py(v), L - 4, py(v) + 4, fmt_num(v));
    std::vector<double> xt;
    if (log_x)
        for (double e = std::ceil(x0); e <= x1 + 1e-9; e += 1.0)
            xt.push_back(std::pow(10.0, e));
    else
        xt = ticks(x0, x1);
    for (double v : xt)
        o += fmt::format("<text x='{:.1f}' y='{}' text-anchor='middle' font-size='11'>{}</text>",
                         px(v), H - B + 16, fmt_num(v));
    o += fmt::format("<text x='{}' y='{}' text-anchor='middle' font-size='12'>{}</text>",
                     (L + W - R) / 2, H - 6, html_escape(x_label));
    o += fmt::format("<text x='14' y='{}' text-anchor='middle' font-size='12' "
                     "transform='rotate(-90 14 {})'>{}</text>",
                     (T + H - B) / 2, (T + H - B) / 2,
                     html_escape(y_label + (log_y ? " (log)" : "")));
    for (size_t k = 0; k < series.size(); ++k) {
        const auto& s = series[k];
        std::string c = method_colour(s.name);
        if (c == "#ff7f0e") c = colour(k);
        std::string pts;
        for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
            pts += fmt::format("{:.1f},{:.1f} ", px(s.x[i]), py(s.y[i]));
        o += fmt::format("<polyline fill='none' stroke='{}' stroke-width='1.6' points='{}'/>", c,
                         pts);
        if (s.x.size() <= 24)
            for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
                o += fmt::format("<circle cx='{:.1f}' cy='{:.1f}' r='2.5' fill='{}'/>", px(s.x[i]),
                                 py(s.y[i]), c);
        o += fmt::format("<rect x='{}' y='{}' width='12' height='3' fill='{}'/><text x='{}' y='{}' "
                         "font-size='12'>{}</text>",
                         W - R + 10, T + 10 + 18 * k, c, W - R + 26, T + 15 + 18 * k,
                         html_escape(s.name));
    }
    return o + "</svg>";
}

std::string svg_stacked_area(const std::vector<double>& x, const std::vector<PlotSeries>& layers,
                             const std::string& x_label, const std::string& y_label) {
    const double W = 640, H = 300, L = 60, R = 150, T = 14, B = 44;
    std::vector<double> top(x.size(), 0.0);
    for (const auto& l : layers)
        for (size_t i = 0; i < x.size() && i < l.y.size(); ++i)
            top[i] += std::max(0.0, l.y[i]);
    double x0 = x.empty() ? 0.0 : *std::min_element(x.begin(), x.end());
    double x1 = x.empty() ? 1.0 : *std::max_element(x.begin(), x.end());
    if (x1 <= x0) x1 = x0 + 1;
    double y1 = top.empty() ? 1.0 : *std::max_element(top.begin(), top.end()) * 1.08;
    if (!(y1 > 0)) y1 = 1;
    auto px = [&](double v) { return L + (v - x0) / (x1 - x0) * (W - L - R); };
    auto py = [&](double v) { return T + (1.0 - v / y1) * (H - T - B); };
    std::string o = fmt::format("<svg xmlns='http://www.w3.org/2000/svg' width='{}' height='{}' "
                                "viewBox='0 0 {} {}' class='plot'>",
                                W, H, W, H);
    o += fmt::format("<rect x='{}' y='{}' width='{}' height='{}' fill='#fff' stroke='#999'/>", L, T,
                     W - L - R, H - T - B);
    std::vector<double> base(x.size(), 0.0);
    for (size_t k = 0; k < layers.size(); ++k) {
        std::string pts;
        std::vector<double> next = base;
        for (size_t i = 0; i < x.size(); ++i) {
            next[i] += i < layers[k].y.size() ? std::max(0.0, layers[k].y[i]) : 0.0;
            pts += fmt::format("{:.1f},{:.1f} ", px(x[i]), py(next[i]));
        }
        for (size_t i = x.size(); i-- > 0;)
            pts += fmt::format("{:.1f},{:.1f} ", px(x[i]), py(base[i]));
        o += fmt::format("<polygon fill='{}' fill-opacity='0.85' points='{}'><title>{}</title>"
                         "</polygon>",
                         colour(k), pts, html_escape(layers[k].name));
        o +=
            fmt::format("<rect x='{}' y='{}' width='10' height='10' fill='{}'/><text x='{}' y='{}' "
                        "font-size='11'>{}</text>",
                        W - R + 10, T + 4 + 15 * k, colour(k), W - R + 24, T + 13 + 15 * k,
                        html_escape(layers[k].name));
        base = std::move(next);
    }
    for (double v : ticks(0, y1))
        o += fmt::format("<text x='{}' y='{:.1f}' text-anchor='end' font-size='11'>{}</text>",
                         L - 4, py(v) + 4, fmt_num(v));
    for (double v : ticks(x0, x1))
        o += fmt::format("<text x='{:.1f}' y='{}' text-anchor='middle' font-size='11'>{}</text>",
                         px(v), H - B + 16, fmt_num(v));
    o += fmt::format("<text x='{}' y='{}' text-anchor='middle' font-size='12'>{}</text>",
                     (L + W - R) / 2, H - 6, html_escape(x_label));
    o += fmt::format("<text x='14' y='{}' text-anchor='middle' font-size='12' "
                     "transform='rotate(-90 14 {})'>{}</text>",
                     (T + H - B) / 2, (T + H - B) / 2, html_escape(y_label));
    return o + "</svg>";
}

std::string svg_stacked_bars(const std::vector<Bar>& bars, const std::string& x_label) {
    const double W = 700, L = 90, R = 80, T = 10, bar_h = 22, gap = 8;
    std::vector<std::string> names;
    double xmax = 0.0;
    for (const auto& b : bars) {
        double sum = 0.0;
        for (const auto& s : b.segments) {
            sum += s.value;
            if (std::find(names.begin(), names.end(), s.name) == names.end())
                names.push_back(s.name);
        }
        xmax = std::max(xmax, sum);
    }
    if (xmax <= 0) xmax = 1;
    xmax *= 1.05;
    double plot_h = double(bars.size()) * (bar_h + gap);
    int legend_rows = int((names.size() + 4) / 5);
    double H = T + plot_h + 30 + 18.0 * legend_rows + 6;
    auto px = [&](double v) { return L + v / xmax * (W - L - R); };
    std::string o = fmt::format("<svg xmlns='http://www.w3.org/2000/svg' width='{}' height='{}' "
                                "viewBox='0 0 {} {}' class='plot'>",
                                W, H, W, H);
    for (double v : ticks(0, xmax))
        o += fmt::format("<line x1='{:.1f}' x2='{:.1f}' y1='{}' y2='{}' stroke='#eee'/><text "
                         "x='{:.1f}' y='{}' text-anchor='middle' font-size='11'>{}</text>",
                         px(v), px(v), T, T + plot_h, px(v), T + plot_h + 13, fmt_num(v));
    o += fmt::format("<text x='{}' y='{}' text-anchor='middle' font-size='12'>{}</text>",
                     (L + W - R) / 2, T + plot_h + 27, html_escape(x_label));
    for (size_t i = 0; i < bars.size(); ++i) {
        double y = T + double(i) * (bar_h + gap), x = 0.0;
        o += fmt::format("<text x='{}' y='{:.1f}' text-anchor='end' font-size='12'>{}</text>",
                         L - 6, y + bar_h * 0.7, html_escape(bars[i].name));
        for (const auto& s : bars[i].segments) {
            size_t ci = size_t(std::find(names.begin(), names.end(), s.name) - names.begin());
            o += fmt::format("<rect x='{:.1f}' y='{:.1f}' width='{:.1f}' height='{}' fill='{}'>"
                             "<title>{}: {} ms</title></rect>",
                             px(x), y, px(x + s.value) - px(x), bar_h, colour(ci),
                             html_escape(s.name), fmt_num(s.value));
            x += s.value;
        }
        o += fmt::format("<text x='{:.1f}' y='{:.1f}' font-size='11'>{} ms</text>", px(x) + 4,
                         y + bar_h * 0.7, fmt_num(x));
    }
    for (size_t k = 0; k < names.size(); ++k) {
        double lx = L + double(k % 5) * 105, ly = T + plot_h + 40 + 18.0 * double(k / 5);
        o += fmt::format("<rect x='{:.1f}' y='{:.1f}' width='10' height='10' fill='{}'/><text "
                         "x='{:.1f}' y='{:.1f}' font-size='11'>{}</text>",
                         lx, ly - 9, colour(k), lx + 14, ly, html_escape(names[k]));
    }
    return o + "</svg>";
}

namespace {

// A reference method (hh:N) can be 100x the others: a log axis keeps every line readable.
bool wide_range(const std::vector<PlotSeries>& series) {
    double lo = INFINITY, hi = 0.0;
    for (const PlotSeries& ps : series)
        for (double y : ps.y)
            if (y > 0.0) lo = std::min(lo, y), hi = std::max(hi, y);
    return hi > 10.0 * lo;
}

} // namespace

std::string report_html(const std::vector<RunResult>& runs, const json& summary,
                        const std::optional<SweepInfo>& sweep, const std::string& title) {
    std::string o =
        "<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>" + html_escape(title) +
        "</title><style>"
        "body{font-family:sans-serif;margin:24px;max-width:1100px;color:#222}"
        "table{border-collapse:collapse;font-size:13px;margin:8px 0}"
        "td,th{border:1px solid #ccc;padding:3px 7px;text-align:right}"
        "th{background:#f3f3f3}td.l,th.l{text-align:left}"
        ".thumbs figure{display:inline-block;margin:4px;font-size:11px;text-align:center}"
        ".note{color:#555;font-size:13px}h2{border-top:1px solid #ddd;padding-top:12px}"
        "</style></head><body>\n";
    o += "<h1>" + html_escape(title) + "</h1>\n";
    auto s = [&](const char* k) {
        return summary.contains(k)
                   ? html_escape(summary[k].is_string() ? summary[k].get<std::string>()
                                                        : summary[k].dump())
                   : std::string();
    };
    o += "<table><tr><th class='l'>renderer</th><td class='l'>" + s("renderer") +
         "</td></tr><tr><th class='l'>GL version</th><td class='l'>" + s("gl_version") +
         "</td></tr><tr><th class='l'>Mesa</th><td class='l'>" + s("mesa_version") +
         "</td></tr><tr><th class='l'>CPU</th><td class='l'>" + s("cpu") + " (" + s("cpu_threads") +
         " threads)</td></tr><tr><th class='l'>build</th><td class='l'>" + s("build_type") +
         ", revision " + s("git_revision") + "</td></tr><tr><th class='l'>date</th><td class='l'>" +
         s("date") + "</td></tr></table>\n";
    std::string gpu_source = runs.empty() ? "" : runs[0].gpu_source;
    o += "<p class='note'>Frame time: wall clock of each frame (animation, skinning, shadow "
         "construction, render) ending with glFinish. CPU stages: Stopwatch per stage (silhouettes "
         "and wedges summed over jobs). GPU passes: <b>" +
         html_escape(gpu_source) + "</b>" +
         (gpu_source == "glFinish-wall"
              ? " (glFinish before and after each pass, CPU clock between: llvmpipe's timer "
                "queries miss its raster work)"
              : " (GL_TIME_ELAPSED timer queries)") +
         ". Medians over measured frames unless labelled. Compare figures only as ratios within "
         "one report.</p>\n";

    // Table of every run.
    const json& list = summary["runs"];
    o += "<h2>Runs</h2><table><tr><th class='l'>scene</th><th class='l'>method</th>";
    if (sweep && !sweep->param.empty()) o += "<th>" + html_escape(sweep->param) + "</th>";
    o += "<th>size</th><th>lights</th><th>frames</th><th>frame median</th><th>p95</th>"
         "<th>p99</th><th>fps</th><th>silhouettes</th><th>wedges (CPU)</th><th>shadow CPU "
         "wall</th><th>GPU shadow passes</th><th>GPU total</th><th>triangles</th><th>silhouette "
         "edges</th><th>wedges</th></tr>\n";
    for (const auto& r : list) {
        o += "<tr><td class='l'>" + html_escape(r["label"].get<std::string>()) +
             "</td><td class='l'>" + html_escape(r["method"].get<std::string>()) + "</td>";
        if (sweep && !sweep->param.empty())
            o += "<td>" + fmt_num(r.value(sweep->param, 0.0)) + "</td>";
        o += fmt::format("<td>{}×{}</td><td>{}</td><td>{}</td>", r["width"].get<int>(),
                         r["height"].get<int>(), r["lights"].get<int>(), r["frames"].get<size_t>());
        const json& f = r["frame_ms"];
        for (const char* k : {"median", "p95", "p99"})
            o += "<td>" + fmt_num(f[k].get<double>()) + "</td>";
        o += "<td>" + fmt_num(r["fps_median"].get<double>()) + "</td>";
        for (const char* k : {"silhouettes", "wedges", "shadow_wall"})
            o += "<td>" + fmt_num(r["stages_ms"][k].get<double>()) + "</td>";
        o += "<td>" + fmt_num(r["shadow_gpu_ms"].get<double>()) + "</td><td>" +
             fmt_num(r["gpu_ms"]["total"].get<double>()) + "</td>";
        for (const char* k : {"triangles", "silhouette_edges", "wedges"})
            o += "<td>" + fmt_num(r["counts"][k].get<double>()) + "</td>";
        o += "</tr>\n";
    }
    o += "</table><p class='note'>Times in ms.</p>\n";

    // Ratios of methods per scene / sweep point.
    std::map<std::string, std::map<std::string, double>> by_label; // label → method → median
    std::vector<std::string> labels;
    for (const auto& r : list) {
        std::string l = r["label"].get<std::string>();
        if (!by_label.count(l)) labels.push_back(l);
        by_label[l][r["method"].get<std::string>()] = r["frame_ms"]["median"].get<double>();
    }
    std::vector<std::pair<std::string, std::string>> ratios = {
        {"wedges", "hard"}, {"wedges", "none"}, {"exact", "hard"}};
    for (const auto& [l, m] : by_label)
        for (const auto& [name, v] : m)
            if (name.rfind("hh:", 0) == 0 &&
                std::find(ratios.begin(), ratios.end(),
                          std::pair<std::string, std::string>{name, "wedges"}) == ratios.end())
                ratios.push_back({name, "wedges"});
    if (!by_label.empty()) {
        o += "<h2>Ratios of median frame times</h2><table><tr><th class='l'>scene / point</th>";
        for (const auto& [a, b] : ratios)
            o += "<th>" + html_escape(a + " / " + b) + "</th>";
        o += "</tr>\n";
        for (const auto& l : labels) {
            o += "<tr><td class='l'>" + html_escape(l) + "</td>";
            for (const auto& [a, b] : ratios) {
                auto& m = by_label[l];
                o += m.count(a) && m.count(b) && m[b] > 0 ? "<td>" + fmt_num(m[a] / m[b]) + "</td>"
                                                          : "<td>–</td>";
            }
            o += "</tr>\n";
        }
        o += "</table>\n";
    }

    // Sweep: each cost against the parameter, one line per method.
    if (sweep && !sweep->param.empty()) {
        std::map<std::string, PlotSeries> frame, cpu, gpu;
        for (const auto& r : list) {
            std::string m = r["method"].get<std::string>();
            double x = r.value(sweep->param, 0.0);
            for (auto* p : {&frame, &cpu, &gpu})
                (*p)[m].name = m;
            frame[m].x.push_back(x);
            frame[m].y.push_back(r["frame_ms"]["median"].get<double>());
            cpu[m].x.push_back(x);
            cpu[m].y.push_back(r["stages_ms"]["shadow_wall"].get<double>());
            gpu[m].x.push_back(x);
            gpu[m].y.push_back(r["shadow_gpu_ms"].get<double>());
        }
        auto vec = [](const std::map<std::string, PlotSeries>& m) {
            std::vector<PlotSeries> v; // series that are zero throughout (none) are left out
            for (const auto& [k, s] : m)
                if (std::any_of(s.y.begin(), s.y.end(), [](double y) { return y > 0.0; }))
                    v.push_back(s);
            return v;
        };
        bool log_x = sweep->param == "triangles";
        auto plot = [&](const std::vector<PlotSeries>& v) {
            return svg_line_plot(v, sweep->param, "ms", log_x, log_x || wide_range(v));
        };
        o += "<h2>Sweep: " + html_escape(sweep->param) + "</h2>\n<h3>Frame time (median)</h3>" +
             plot(vec(frame)) + "<h3>Shadow construction on the CPU (wall, median)</h3>" +
             plot(vec(cpu)) + "<h3>GPU shadow passes (median, " + html_escape(gpu_source) +
             ")</h3>" + plot(vec(gpu)) + "\n";
    }

    // Per scene: frame time along the path, stage breakdown, thumbnails.
    for (const auto& l : labels) {
        std::vector<const RunResult*> group;
        for (const auto& r : runs)
            if (r.label == l) group.push_back(&r);
        o += "<h2>" + html_escape(l) + "</h2><p class='note'>" + html_escape(group[0]->scene) +
             (group[0]->path.empty() ? ", scene camera" : ", path " + html_escape(group[0]->path)) +
             fmt::format(", {}×{}, {} light(s), step {:.4f} s</p>\n", group[0]->width,
                         group[0]->height, group[0]->lights, group[0]->dt);
        std::vector<PlotSeries> lines;
        std::vector<Bar> bars;
        for (const RunResult* r : group) {
            PlotSeries ps{r->method, {}, {}};
            for (const auto& f : r->frames)
                if (f.repeat == 0) ps.x.push_back(f.time), ps.y.push_back(f.frame_ms);
            lines.push_back(std::move(ps));
            json rs = run_summary(*r);
            Bar b{r->method, {}};
            for (const char* k : {"animation", "skinning", "silhouettes", "wedges", "upload"})
                b.segments.push_back({std::string("cpu ") + k, rs["stages_ms"][k].get<double>()});
            for (auto it = rs["gpu_ms"].begin(); it != rs["gpu_ms"].end(); ++it)
                if (it.key() != "total")
                    b.segments.push_back({"gpu " + it.key(), it->get<double>()});
            bars.push_back(std::move(b));
        }
        o += "<h3>Frame time along the path (first repeat)</h3>" +
             svg_line_plot(lines, "path time (s)", "frame ms", false, wide_range(lines)) +
             "<h3>Stage breakdown (medians; CPU silhouettes/wedges are summed over jobs, so "
             "they can exceed their wall share)</h3>" +
             svg_stacked_bars(bars, "ms") + "\n";
        for (const RunResult* r : group) {
            if (r->method == "none") continue;
            std::vector<double> xs;
            std::vector<PlotSeries> layers;
            auto layer = [&](const std::string& name) -> PlotSeries& {
                for (auto& l : layers)
                    if (l.name == name) return l;
                layers.push_back({name, {}, {}});
                return layers.back();
            };
            size_t n = 0;
            for (const auto& f : r->frames) {
                if (f.repeat != 0) continue;
                xs.push_back(f.time);
                for (const char* k : {"skinning", "silhouettes", "wedges", "upload"}) {
                    auto it = f.cpu_ms.find(k);
                    auto& l = layer(std::string("cpu ") + k);
                    l.y.resize(n, 0.0);
                    l.y.push_back(it != f.cpu_ms.end() ? it->second : 0.0);
                }
                for (const auto& [name, ms] : f.gpu_ms) {
                    auto& l = layer("gpu " + name);
                    l.y.resize(n, 0.0);
                    l.y.push_back(ms);
                }
                ++n;
            }
            o += "<h3>" + html_escape(r->method) + ": stages along the path (first repeat)</h3>" +
                 svg_stacked_area(xs, layers, "path time (s)", "ms") + "\n";
        }
        for (const RunResult* r : group) {
            if (r->thumbnails.empty()) continue;
            o += "<div class='thumbs'><b>" + html_escape(r->method) + "</b><br>";
            for (const auto& t : r->thumbnails)
                o += fmt::format("<figure><img width='{}' height='{}' alt='{}' "
                                 "src='data:image/png;base64,{}'><figcaption>{:.2f} s: "
                                 "{}</figcaption></figure>",
                                 t.width, t.height, html_escape(t.label), base64(t.png), t.time,
                                 html_escape(t.label));
            o += "</div>\n";
        }
    }
    return o + "</body></html>\n";
}

} // namespace penumbra::flythrough
