#include "report_tables.hpp"

#include <algorithm>
#include <cctype>
#include <string_view>
#include <utility>
#include <filesystem>

#include <fmt/format.h>

#include "html_text.hpp"

namespace neuroloop::io {

namespace {
using json = nlohmann::ordered_json;

// what provenance_section shows, kept out of the summary table so it is not there twice
constexpr const char* provenance_keys[] = {"inputs", "command_line"};
// after the metrics, what a reader looks for first; the rest follows in summary.json's order
constexpr const char* headline_keys[] = {"status", "name", "simulated_s", "wall_s", "real_time_factor", "steps_per_s", "seed", "threads"};

template <std::size_t N>
bool is_one_of(const std::string& k, const char* const (&keys)[N]) {
    return std::find(std::begin(keys), std::end(keys), k) != std::end(keys);
}

// a <td> for one JSON value: numbers readable with the exact value in the title
std::string value_cell(const json& v) {
    if (v.is_string()) return fmt::format("<td>{}</td>", html_escape(v.get<std::string>()));
    if (v.is_number_float()) return fmt::format(R"(<td class="num" title="{}">{}</td>)", html_escape(v.dump()), readable_number(v.get<double>()));
    if (v.is_number()) return fmt::format(R"(<td class="num">{}</td>)", v.dump());
    if (v.is_null() || (v.is_structured() && v.empty())) return R"(<td class="none">—</td>)";
    return fmt::format("<td>{}</td>", html_escape(v.dump()));
}

bool all_scalars(const json& a) {
    return std::all_of(a.begin(), a.end(), [](const json& x) { return x.is_primitive(); });
}

void flatten(const json& v, const std::string& key, std::string& rows) {
    if (v.is_object() && !v.empty()) {
        for (const auto& [k, x] : v.items()) flatten(x, key.empty() ? k : key + "." + k, rows);
    } else if (v.is_array() && !v.empty() && !all_scalars(v)) {
        for (std::size_t i = 0; i < v.size(); ++i) flatten(v[i], fmt::format("{}[{}]", key, i), rows);
    } else if (v.is_array() && !v.empty()) {
        std::string joined;
        for (const auto& x : v) joined += (joined.empty() ? "" : ", ") + (x.is_string() ? x.get<std::string>() : x.dump());
        rows += fmt::format("<tr><th>{}</th><td>{}</td></tr>\n", html_escape(key), html_escape(joined));
    } else {
        rows += fmt::format("<tr><th>{}</th>{}</tr>\n", html_escape(key), value_cell(v));
    }
}

// a word as a POSIX shell reads it back, so the command line can be pasted to repeat the run
std::string shell_word(const std::string& w) {
    const bool plain = !w.empty() && std::all_of(w.begin(), w.end(), [](unsigned char c) {
        return std::isalnum(c) || std::string_view("_./:=@%+-,").find(static_cast<char>(c)) != std::string_view::npos;
    });
    if (plain) return w;
    std::string q = "'";
    for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::string text_of(const json& j, const char* key) {
    const auto it = j.find(key);
    return it == j.end() ? "" : it->is_string() ? it->get<std::string>() : it->dump();
}
}  // namespace

std::string summary_table(const json& summary) {
    std::string rows;
    if (summary.contains("metrics")) flatten(summary["metrics"], "metrics", rows);
    for (const char* k : headline_keys)
        if (summary.contains(k)) flatten(summary[k], k, rows);
    for (const auto& [k, v] : summary.items())
        if (k != "metrics" && !is_one_of(k, headline_keys) && !is_one_of(k, provenance_keys)) flatten(v, k, rows);
    return "<table id=\"summary-table\" class=\"kv\">\n" + rows + "</table>\n";
}

std::string events_table(const std::vector<event_row>& events) {
    std::string s = "<table id=\"events-table\">\n<thead><tr><th>t [ms]</th><th>source</th><th>event</th><th>detail</th></tr></thead>\n<tbody>\n";
    for (std::size_t i = 0; i < events.size(); ++i) {
        const auto& e = events[i];
        s += fmt::format(R"(<tr id="event-{}"><td class="num">{:.3f}</td><td>{}</td><td>{}</td><td>{}</td></tr>)", i, e.t_ms, html_escape(e.source),
                         html_escape(e.event), html_escape(e.detail));
        s += "\n";
    }
    return s + "</tbody>\n</table>\n";
}

std::string provenance_section(const report_inputs& in) {
    const json& j = in.summary;
    std::string command;
    if (const auto it = j.find("command_line"); it != j.end() && it->is_array())
        for (const auto& w : *it) command += (command.empty() ? "" : " ") + shell_word(w.is_string() ? w.get<std::string>() : w.dump());
    std::string s = "<table id=\"provenance-table\" class=\"kv\">\n";
    const std::pair<const char*, std::string> facts[] = {
        {"scene file", text_of(j, "scenario")}, {"command line", command}, {"version", text_of(j, "version")}, {"revision", text_of(j, "revision")},
        {"seed", text_of(j, "seed")}};
    for (const auto& [label, value] : facts)
        s += fmt::format("<tr><th>{}</th><td><code>{}</code></td></tr>\n", label, html_escape(value));
    s += "</table>\n";

    s += "<table id=\"inputs-table\">\n<thead><tr><th>role</th><th>path</th><th>sha256</th><th>copy in the run directory</th></tr></thead>\n<tbody>\n";
    std::string scene_copy;
    if (const auto it = j.find("inputs"); it != j.end() && it->is_array()) {
        for (const auto& x : *it) {
            if (!x.is_object()) continue;
            const std::string copy = text_of(x, "copy");
            if (scene_copy.empty() && text_of(x, "role") == "scene") scene_copy = copy;
            s += fmt::format("<tr><td>{}</td><td><code>{}</code></td><td><code class=\"hash\">{}</code></td><td>{}</td></tr>\n", html_escape(text_of(x, "role")),
                             html_escape(text_of(x, "path")), html_escape(text_of(x, "sha256")),
                             copy.empty() ? "—" : fmt::format(R"(<a href="{}">{}</a>)", html_escape(url_path(copy)), html_escape(copy)));
        }
    }
    s += "</tbody>\n</table>\n";
    // the scene as the run read it, overrides applied: the page alone says what was run
    if (!scene_copy.empty())
        if (const auto text = read_bytes((std::filesystem::path(in.run_dir) / scene_copy).string()))
            s += fmt::format("<details id=\"scene-text\"><summary>The scene as it was read ({})</summary>\n<pre>{}</pre>\n</details>\n", html_escape(scene_copy),
                             html_escape(*text));
    return s;
}

}  // namespace neuroloop::io
