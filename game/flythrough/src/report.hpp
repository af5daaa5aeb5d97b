// report.html: one self-contained page (inline SVG plots, thumbnails as base64 PNG data URIs,
// no scripts, no external files). Per scene: frame time along the path (one line per method),
// median stage breakdown (stacked bars: CPU stages, then GPU passes), thumbnails at the path's
// marks; for sweeps, each cost against its parameter; and a table of every run.
#pragma once

#include "outputs.hpp"

#include <string>

namespace penumbra::flythrough {

std::string report_html(const std::vector<RunResult>& runs, const nlohmann::json& summary,
                        const std::optional<SweepInfo>& sweep, const std::string& title);

// Pieces, exposed for tests.
std::string base64(const std::vector<uint8_t>& bytes);
std::string html_escape(const std::string& s);

struct PlotSeries {
    std::string name;
    std::vector<double> x, y;
};
// A line plot as an <svg> element; log axes for values spanning decades.
std::string svg_line_plot(const std::vector<PlotSeries>& series, const std::string& x_label,
                          const std::string& y_label, bool log_x = false, bool log_y = false);

// Stacked areas over a shared x (each layer's y parallel to x): per-frame stage breakdown.
std::string svg_stacked_area(const std::vector<double>& x, const std::vector<PlotSeries>& layers,
                             const std::string& x_label, const std::string& y_label);

struct BarSegment {
    std::string name;
    double value = 0.0;
};
struct Bar {
    std::string name;
    std::vector<BarSegment> segments;
};
// Horizontal stacked bars (one per method), segments coloured by name consistently.
std::string svg_stacked_bars(const std::vector<Bar>& bars, const std::string& x_label);

} // namespace penumbra::flythrough
