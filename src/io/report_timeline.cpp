#include "report_timeline.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "html_text.hpp"

namespace neuroloop::io {

namespace {
constexpr double width = 1000, left = 110, right = 20, top = 8, lane_h = 34, axis_h = 34;
constexpr double char_w = 6.0;  // of the 10-unit label font, to keep labels in a lane apart
const char* const lane_colours[] = {"#1f6fb4", "#c0392b", "#2e8b3a", "#8e44ad", "#d68910", "#566573"};

// a tick spacing of 1, 2 or 5 times a power of ten giving about eight ticks
double tick_step(double span) {
    const double raw = span / 8, p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0})
        if (raw <= m * p) return m * p;
    return 10 * p;
}
}  // namespace

std::string events_timeline_svg(const std::vector<event_row>& events, double end_ms) {
    std::vector<std::string> lanes;
    for (const auto& e : events)
        if (std::find(lanes.begin(), lanes.end(), e.source) == lanes.end()) lanes.push_back(e.source);
    for (const auto& e : events) end_ms = std::max(end_ms, e.t_ms);
    end_ms = std::max(end_ms, 1.0);
    const double plot_w = width - left - right, height = top + lane_h * static_cast<double>(lanes.size()) + axis_h;
    const auto x_of = [&](double t_ms) { return left + plot_w * t_ms / end_ms; };

    std::string s = fmt::format(R"(<svg id="timeline" xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {} {}" role="img" aria-label="events over time">)",
                                width, height);
    s += "\n";
    for (std::size_t l = 0; l < lanes.size(); ++l) {
        const double y = top + lane_h * static_cast<double>(l);
        s += fmt::format(R"(<rect class="lane" x="{}" y="{}" width="{}" height="{}" fill="{}"/>)", left, y, plot_w, lane_h, l % 2 ? "#f4f6f8" : "#fbfcfd");
        s += fmt::format(R"(<text class="lane-name" x="{}" y="{}" text-anchor="end">{}</text>)", left - 8, y + lane_h / 2 + 4, html_escape(lanes[l]));
        s += "\n";
    }
    const double axis_y = top + lane_h * static_cast<double>(lanes.size());
    s += fmt::format(R"(<line x1="{}" y1="{}" x2="{}" y2="{}" stroke="#333"/>)", left, axis_y, left + plot_w, axis_y);
    const double step = tick_step(end_ms);
    for (double t = 0; t <= end_ms + step * 1e-9; t += step)
        s += fmt::format(R"(<line x1="{0:.1f}" y1="{1}" x2="{0:.1f}" y2="{2}" stroke="#333"/><text class="tick" x="{0:.1f}" y="{3}" text-anchor="middle">{4:g}</text>)",
                         x_of(t), axis_y, axis_y + 5, axis_y + 17, t / 1000);
    s += fmt::format(R"(<text class="tick" x="{}" y="{}" text-anchor="middle">time [s]</text>)", left + plot_w / 2, axis_y + 31);
    s += "\n";

    std::vector<double> label_end(lanes.size(), -1e9);
    for (std::size_t i = 0; i < events.size(); ++i) {
        const auto& e = events[i];
        const auto l = static_cast<std::size_t>(std::find(lanes.begin(), lanes.end(), e.source) - lanes.begin());
        const double x = x_of(e.t_ms), y = top + lane_h * static_cast<double>(l);
        const char* colour = lane_colours[l % std::size(lane_colours)];
        const std::string tip = fmt::format("{:.1f} ms · {} · {}{}{}", e.t_ms, e.source, e.event, e.detail.empty() ? "" : ": ", e.detail);
        s += fmt::format(R"(<a href="#event-{}"><g class="mark"><title>{}</title><line x1="{:.1f}" y1="{}" x2="{:.1f}" y2="{}" stroke="{}" stroke-width="2"/><circle cx="{:.1f}" cy="{}" r="3" fill="{}"/>)",
                         i, html_escape(tip), x, y + 14, x, y + lane_h - 4, colour, x, y + lane_h - 4, colour);
        // a name only where it does not run into the one before it in its lane; the mark keeps its tooltip
        // (near the right edge a name ends at its mark rather than run off the picture)
        const double label_w = char_w * static_cast<double>(e.event.size());
        const bool flip = x + 2 + label_w > width;
        if (x - (flip ? label_w + 2 : 0) >= label_end[l]) {
            s += fmt::format(R"(<text class="mark-name" x="{:.1f}" y="{}"{}>{}</text>)", flip ? x - 2 : x + 2, y + 11, flip ? R"( text-anchor="end")" : "",
                             html_escape(e.event));
            label_end[l] = (flip ? x : x + 2 + label_w) + 4;
        }
        s += "</g></a>\n";
    }
    return s + "</svg>";
}

}  // namespace neuroloop::io
