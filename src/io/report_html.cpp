#include "neuroloop/io/report_html.hpp"

#include <cstdlib>
#include <filesystem>
#include <tuple>

#include <fmt/format.h>

#include "html_text.hpp"
#include "neuroloop/io/csv.hpp"
#include "neuroloop/io/output_file.hpp"
#include "report_tables.hpp"
#include "report_timeline.hpp"

namespace neuroloop::io {

namespace fs = std::filesystem;

namespace {
using json = nlohmann::ordered_json;

std::string file_in(const report_inputs& in, const std::string& name) { return (fs::path(in.run_dir) / name).string(); }

double number_of(const json& j, const char* key) {
    const auto it = j.find(key);
    return it != j.end() && it->is_number() ? it->get<double>() : 0.0;
}

std::string text_of(const json& j, const char* key) {
    const auto it = j.find(key);
    return it != j.end() && it->is_string() ? it->get<std::string>() : "";
}

std::string file_size_text(std::size_t bytes) {
    const auto b = static_cast<double>(bytes);
    return bytes < (1 << 20) ? fmt::format("{:.0f} kB", b / 1024) : fmt::format("{:.1f} MB", b / (1 << 20));
}

// why the run is not a whole one, in the words of summary.json's status
std::string status_notice(const report_inputs& in) {
    const json& j = in.summary;
    const std::string status = text_of(j, "status");
    const double sim_s = number_of(j, "simulated_s");
    std::string what;
    if (status == "stopped")
        what = fmt::format("This run was stopped from its live page at {} s simulated. Its outputs are complete up to there.", readable_number(sim_s));
    else if (status == "interrupted")
        what = fmt::format("This run was interrupted at {} s simulated. Its outputs are complete up to there.", readable_number(sim_s));
    else if (status == "numerical_failure")
        what = fmt::format("This run ended in a numerical failure at {} s simulated: {}. Its outputs are complete up to it.", readable_number(sim_s),
                           html_escape(text_of(j, "failure")));
    else if (status == "failed")
        what = fmt::format("This run broke off at {} s simulated: {}. Its CSV files are left as .part files.", readable_number(sim_s),
                           html_escape(text_of(j, "error")));
    else if (status != "completed")
        what = fmt::format("summary.json gives the status “{}”.", html_escape(status));
    if (!in.events_complete) what += " The events below are those written to events.csv.part before it stopped.";
    return what.empty() ? "" : fmt::format("<p id=\"status-notice\" class=\"notice\">{}</p>\n", what);
}

std::string video_section(const report_inputs& in) {
    const auto v = in.summary.find("video");
    if (v == in.summary.end() || !v->is_object())
        return "<p class=\"note\">No video: the run was made with --no-video, or its scene has video: false or nothing to film.</p>\n";
    const std::string name = text_of(*v, "file");
    std::error_code ec;
    const auto size = static_cast<std::size_t>(fs::file_size(file_in(in, name), ec));
    if (name.empty() || ec)
        return fmt::format("<p class=\"note\">No video: {} was not completed{}.</p>\n", html_escape(name.empty() ? "the video" : name),
                           text_of(*v, "error").empty() ? "" : " (" + html_escape(text_of(*v, "error")) + ")");
    const std::string link = fmt::format(R"(<a href="{}">{}</a>)", html_escape(url_path(name)), html_escape(name));
    if (!name.ends_with(".mp4"))
        return fmt::format("<p class=\"note\">The video is {} ({}, {}), which browsers do not play: open it with a video player.</p>\n", link,
                           html_escape(text_of(*v, "codec")), file_size_text(size));
    const char* attrs = R"(id="run-video" controls autoplay muted loop playsinline)";
    if (size > in.video_embed_max_bytes)
        return fmt::format("<video {} src=\"{}\"></video>\n<p class=\"note\">{} is {}, more than the {} this page embeds: it is linked, so it plays "
                           "only beside this file in the run directory.</p>\n",
                           attrs, html_escape(url_path(name)), link, file_size_text(size), file_size_text(in.video_embed_max_bytes));
    const auto bytes = read_bytes(file_in(in, name));
    if (!bytes) return fmt::format("<p class=\"note\">The video {} could not be read.</p>\n", link);
    return fmt::format("<video {} src=\"{}\"></video>\n<p class=\"note\">{}, {} frames, {}, embedded.</p>\n", attrs, data_uri("video/mp4", *bytes), link,
                       v->value("frames", 0), file_size_text(size));
}

std::string images_section(const report_inputs& in) {
    std::string s;
    const std::tuple<const char*, const char*, const char*> images[] = {{"figure", "figure.png", "The scene's figure"},
                                                                       {"raster", "raster.png", "Spike raster of the whole trial"}};
    for (const auto& [id, name, caption] : images)
        if (const auto bytes = read_bytes(file_in(in, name)))
            s += fmt::format("<figure><img id=\"{}\" src=\"{}\" alt=\"{}\"><figcaption>{} ({})</figcaption></figure>\n", id, data_uri("image/png", *bytes), name,
                             caption, name);
    return s.empty() ? "<p class=\"note\">Neither figure.png nor raster.png is in the run directory.</p>\n" : s;
}

constexpr const char* style = R"(
body { font: 14px/1.45 system-ui, sans-serif; margin: 0 auto; max-width: 1100px; padding: 0 16px 40px; color: #1d2329; }
h1 { margin: 18px 0 4px; } h2 { margin-top: 28px; border-bottom: 1px solid #d5dbe1; }
nav a { margin-right: 12px; } .facts { color: #4a5661; }
.notice { background: #fff3cd; border: 1px solid #e0c36a; padding: 8px 12px; border-radius: 4px; }
.note { color: #4a5661; font-size: 13px; }
video { width: 100%; max-height: 70vh; background: #000; }
figure { margin: 12px 0; } figure img { max-width: 100%; border: 1px solid #d5dbe1; }
figcaption { color: #4a5661; font-size: 13px; }
table { border-collapse: collapse; margin: 8px 0; } th, td { padding: 3px 10px; border-bottom: 1px solid #e6eaee; vertical-align: top; text-align: left; }
table.kv th { font-weight: 500; color: #35414c; white-space: nowrap; }
td.num { text-align: right; font-variant-numeric: tabular-nums; } td.none { color: #98a2ab; }
#events-table td:nth-child(4) { white-space: pre-wrap; } #events-table tr:target { background: #fff3cd; }
code { font: 12px ui-monospace, monospace; } code.hash { font-size: 11px; word-break: break-all; }
pre { background: #f4f6f8; padding: 10px; overflow: auto; font-size: 12px; }
#timeline { width: 100%; height: auto; font: 10px system-ui, sans-serif; }
#timeline .lane-name { font-size: 11px; fill: #35414c; } #timeline .tick { fill: #4a5661; }
#timeline .mark:hover line { stroke-width: 4; } #timeline .mark-name { fill: #1d2329; }
)";
}  // namespace

report_inputs read_run_directory(const std::string& run_dir) {
    report_inputs in;
    in.run_dir = run_dir;
    const auto summary = read_bytes(file_in(in, "summary.json"));
    if (!summary) throw write_error(fmt::format("cannot write {}/report.html: there is no summary.json to make it from", run_dir));
    in.summary = json::parse(*summary, nullptr, false);
    if (in.summary.is_discarded()) throw write_error(fmt::format("cannot write {}/report.html: its summary.json is not JSON", run_dir));
    auto events = read_bytes(file_in(in, "events.csv"));
    if (!events) {
        events = read_bytes(file_in(in, "events.csv.part"));
        in.events_complete = false;
    }
    const auto rows = parse_csv(events.value_or(""));
    for (std::size_t i = 1; i < rows.size(); ++i) {  // row 0 is the header
        const auto& r = rows[i];
        if (r.size() != 4) continue;
        in.events.push_back({std::strtod(r[0].c_str(), nullptr), r[1], r[2], r[3]});
    }
    return in;
}

std::string report_html(const report_inputs& in) {
    const json& j = in.summary;
    const std::string name = html_escape(text_of(j, "name"));
    const double sim_s = number_of(j, "simulated_s");
    std::string s = fmt::format("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                                "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>{} — NeuroLoop run</title>\n"
                                "<style>{}</style>\n</head>\n<body>\n",
                                name, style);
    s += fmt::format("<h1>{}</h1>\n<p class=\"facts\"><span id=\"status\">{}</span> · {} s simulated in {} s wall ({}× real time) · seed {} · {} thread(s)</p>\n",
                     name, html_escape(text_of(j, "status")), readable_number(sim_s), readable_number(number_of(j, "wall_s")),
                     readable_number(number_of(j, "real_time_factor")), readable_number(number_of(j, "seed")), readable_number(number_of(j, "threads")));
    s += status_notice(in);
    s += "<nav><a href=\"#video\">Video</a><a href=\"#figures\">Figures</a><a href=\"#summary\">Summary</a><a href=\"#events\">Events</a>"
         "<a href=\"#provenance\">Provenance</a></nav>\n";
    s += "<section id=\"video\">\n<h2>Video</h2>\n" + video_section(in) + "</section>\n";
    s += "<section id=\"figures\">\n<h2>Figures</h2>\n" + images_section(in) + "</section>\n";
    s += "<section id=\"summary\">\n<h2>Summary</h2>\n<p class=\"note\">summary.json, the scene's metrics first; hover a number for its exact value.</p>\n" +
         summary_table(j) + "</section>\n";
    s += fmt::format("<section id=\"events\">\n<h2>Events</h2>\n<p class=\"note\">{} events, one lane per source; hover a mark for its detail, click it for "
                     "its row.</p>\n",
                     in.events.size());
    s += events_timeline_svg(in.events, sim_s * 1000) + "\n" + events_table(in.events) + "</section>\n";
    s += "<section id=\"provenance\">\n<h2>Provenance</h2>\n" + provenance_section(in) + "</section>\n";
    s += fmt::format("<footer class=\"note\">Written by neuroloop {} ({}) from the files of its run directory.</footer>\n</body>\n</html>\n",
                     html_escape(text_of(j, "version")), html_escape(text_of(j, "revision")));
    return s;
}

void write_report_html(const report_inputs& in) { write_file(file_in(in, "report.html"), report_html(in)); }

void write_run_report(const std::string& run_dir) { write_report_html(read_run_directory(run_dir)); }

}  // namespace neuroloop::io
