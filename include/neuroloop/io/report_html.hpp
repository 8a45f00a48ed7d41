#pragma once
// report.html: a run directory as one page that opens from disk with no network — the video,
// the figure and raster, summary.json as a table, the events as a timeline and a table, and
// what the run was made from. Images (and the video, under a size cap) are embedded as data:
// URIs, so the page can be mailed or archived on its own. It is made from the files of the run
// directory, not from the loop, so it can be written again once a figure is drawn.
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace neuroloop::io {

/// One row of events.csv.
struct event_row {
    double t_ms = 0;
    std::string source, event, detail;
};

/// What a report is made from.
struct report_inputs {
    std::string run_dir;           ///< where figure.png, raster.png, the video and inputs/ are read
    nlohmann::ordered_json summary;  ///< summary.json as parsed, in its own key order
    std::vector<event_row> events;
    bool events_complete = true;   ///< false: the events came from events.csv.part (the run broke off)
    /// a larger video is linked by its relative name instead of embedded
    std::size_t video_embed_max_bytes = std::size_t{50} << 20;
};

/// Reads run_dir's summary.json and events.csv, or events.csv.part when the run broke off before
/// publishing it. Throws write_error when summary.json is missing or not JSON.
report_inputs read_run_directory(const std::string& run_dir);

/// The page. Every string from the summary and the events is HTML-escaped.
std::string report_html(const report_inputs& in);

/// Writes run_dir/report.html, complete or not at all (through output_file); throws write_error.
void write_report_html(const report_inputs& in);

/// read_run_directory then write_report_html.
void write_run_report(const std::string& run_dir);

}  // namespace neuroloop::io
