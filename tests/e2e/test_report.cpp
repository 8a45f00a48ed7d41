// report.html through the real executable: it holds the summary's values, every event, the run's
// own raster, figure and video bytes, escapes what the scene says, and tells of a run that did
// not complete.
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../test_util.hpp"

using namespace neuroloop::test;
namespace fs = std::filesystem;

namespace {
using json = nlohmann::ordered_json;

std::string escaped(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '&') out += "&amp;";
        else if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '"') out += "&quot;";
        else if (c == '\'') out += "&#39;";
        else out += c;
    }
    return out;
}

std::string unbase64(const std::string& s) {
    const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    unsigned bits = 0;
    int n = 0;
    for (char c : s) {
        if (c == '=') break;
        const auto v = alphabet.find(c);
        if (v == std::string::npos) return "not base64";
        bits = (bits << 6) | static_cast<unsigned>(v), n += 6;
        if (n >= 8) n -= 8, out += static_cast<char>((bits >> n) & 0xff);
    }
    return out;
}

/// The bytes of the data: URI that follows `opening` (an element's start up to `src="`).
std::string embedded(const std::string& html, const std::string& opening, const std::string& mime) {
    const auto at = html.find(opening);
    if (at == std::string::npos) return "no " + opening;
    const std::string prefix = "data:" + mime + ";base64,";
    const auto start = at + opening.size();
    if (html.compare(start, prefix.size(), prefix) != 0) return "no " + prefix;
    const auto end = html.find('"', start);
    return unbase64(html.substr(start + prefix.size(), end - start - prefix.size()));
}

/// The report's row for each scalar of the summary: the dotted key and the value as shown.
void expect_rows(const std::string& html, const json& v, const std::string& key) {
    if (v.is_object() && !v.empty()) {
        for (const auto& [k, x] : v.items()) expect_rows(html, x, key.empty() ? k : key + "." + k);
    } else if (key == "inputs" || key == "command_line") {
        for (const auto& x : v) {
            if (x.is_string()) EXPECT_NE(html.find(escaped(x.get<std::string>())), std::string::npos) << x;
            else
                for (const auto& [k, y] : x.items()) EXPECT_NE(html.find(escaped(y.get<std::string>())), std::string::npos) << k << " " << y;
        }
    } else if (v.is_string()) {
        EXPECT_NE(html.find("<tr><th>" + key + "</th><td>" + escaped(v.get<std::string>()) + "</td></tr>"), std::string::npos) << key;
    } else if (v.is_number_float()) {
        EXPECT_NE(html.find("<tr><th>" + key + "</th><td class=\"num\" title=\"" + v.dump() + "\">"), std::string::npos) << key << " " << v;
    } else if (v.is_number()) {
        EXPECT_NE(html.find("<tr><th>" + key + "</th><td class=\"num\">" + v.dump() + "</td></tr>"), std::string::npos) << key << " " << v;
    } else if (v.is_boolean()) {
        EXPECT_NE(html.find("<tr><th>" + key + "</th><td>" + v.dump() + "</td></tr>"), std::string::npos) << key;
    }
}

/// events.csv's rows, read by Python's csv module (RFC 4180), not by the reader under test.
std::vector<std::vector<std::string>> csv_rows(const temp_dir& d, const std::string& file) {
    const auto script = d.file("read_csv.py", "import csv, json, sys\nprint(json.dumps(list(csv.reader(open(sys.argv[1], newline='', encoding='utf-8')))))\n");
    const auto r = run_command("/usr/bin/python3 " + script + " '" + file + "'");
    EXPECT_EQ(r.status, 0) << r.output;
    return nlohmann::json::parse(r.output).get<std::vector<std::vector<std::string>>>();
}

const std::string hostile = "<script>document.title='pwned'</script> & <b>bold</b>";
}  // namespace

TEST(report_html, holds_the_summary_the_events_and_the_runs_own_images_and_video) {
    temp_dir d;
    // the dog's scene, cut short, with an actor line that is markup
    const auto scene = scene_variant(d, "vnr_dog.yaml",
                                     {{"duration_s: 16", "duration_s: 0.6"},
                                      {"- {at_s: 0.5, do: walk_to, x_m: 1.8, y_m: 0}",
                                       "- {at_s: 0.3, do: say, text: \"" + hostile + "\"}\n        - {at_s: 0.5, do: walk_to, x_m: 1.8, y_m: 0}"}});
    const std::string out = d / "r";
    const auto r = run_neuroloop("run " + scene + " --out " + out);
    ASSERT_EQ(r.status, 0) << r.output;
    ASSERT_TRUE(fs::exists(out + "/report.html")) << r.output;
    EXPECT_FALSE(fs::exists(out + "/report.html.part"));
    const std::string html = read_file(out + "/report.html");

    const auto summary = json::parse(read_file(out + "/summary.json"));
    expect_rows(html, summary, "");
    // the metrics come first in the summary table
    const auto table = html.find("<table id=\"summary-table\"");
    ASSERT_NE(table, std::string::npos);
    EXPECT_EQ(html.find("<tr><th>", table), html.find("<tr><th>metrics.", table));

    const auto rows = csv_rows(d, out + "/events.csv");
    ASSERT_GE(rows.size(), 4u);
    bool said = false;
    for (std::size_t i = 1; i < rows.size(); ++i) {
        const auto& e = rows[i];
        ASSERT_EQ(e.size(), 4u);
        const std::string row = "<tr id=\"event-" + std::to_string(i - 1) + "\"><td class=\"num\">" + e[0] + "</td><td>" + escaped(e[1]) + "</td><td>" +
                                escaped(e[2]) + "</td><td>" + escaped(e[3]) + "</td></tr>";
        EXPECT_NE(html.find(row), std::string::npos) << row;
        EXPECT_NE(html.find("<a href=\"#event-" + std::to_string(i - 1) + "\"><g class=\"mark\"><title>"), std::string::npos) << i;
        said |= e[2] == "say" && e[3] == hostile;
    }
    EXPECT_TRUE(said);

    // the markup the actor says is text: nowhere a script, on the page or in the timeline's tooltip
    EXPECT_EQ(html.find("<script"), std::string::npos);
    EXPECT_EQ(html.find("<b>bold"), std::string::npos);
    EXPECT_NE(html.find("<td>" + escaped(hostile) + "</td>"), std::string::npos);
    EXPECT_NE(html.find("say: " + escaped(hostile) + "</title>"), std::string::npos);

    EXPECT_EQ(embedded(html, "<img id=\"raster\" src=\"", "image/png"), read_file(out + "/raster.png"));
    EXPECT_EQ(embedded(html, "<img id=\"figure\" src=\"", "image/png"), read_file(out + "/figure.png"));
    ASSERT_TRUE(fs::exists(out + "/video.mp4"));
    EXPECT_EQ(embedded(html, "<video id=\"run-video\" controls autoplay muted loop playsinline src=\"", "video/mp4"), read_file(out + "/video.mp4"));
    // the scene as it was read, with its line of markup escaped
    EXPECT_NE(html.find("text: &quot;" + escaped(hostile)), std::string::npos);
}

TEST(report_html, a_numerical_failure_is_told_with_the_events_up_to_it) {
    temp_dir d;
    const auto scene = d.file("s.yaml", "name: nonfinite\nduration_s: 0.05\nvideo: false\nworld:\n  robots:\n    - name: snake\n      urdf: " +
                                            source("models/neurosnake/neurosnake.urdf") +
                                            "\ntransfer_functions:\n  - {name: t, type: expression, rate_hz: 1000, expression: '0/0', output: cmd.snake.joint_3}\n");
    const auto r = run_neuroloop("run " + scene + " --out " + d / "r");
    ASSERT_EQ(r.status, 3) << r.output;
    const std::string html = read_file(d / "r/report.html");
    EXPECT_NE(html.find("<span id=\"status\">numerical_failure</span>"), std::string::npos);
    EXPECT_NE(html.find("<p id=\"status-notice\" class=\"notice\">This run ended in a numerical failure at "), std::string::npos) << html.substr(0, 3000);
    const std::string failure = nlohmann::json::parse(read_file(d / "r/summary.json"))["failure"];
    EXPECT_NE(failure.find("numerical failure in cmd.snake.joint_3 at t = 1.000 ms"), std::string::npos) << failure;
    EXPECT_NE(html.find(" s simulated: " + escaped(failure) + ". Its outputs are complete up to it.</p>"), std::string::npos);
    EXPECT_NE(html.find("<td>numerical_failure</td><td>" + escaped(failure) + "</td>"), std::string::npos);
    EXPECT_NE(html.find("No video: the run was made with --no-video"), std::string::npos);
}

TEST(report_html, a_run_broken_off_by_a_write_error_says_so_with_the_events_written_before) {
    temp_dir d;
    // as in run_directory's test: 64 blocks hold summary.json and the report, not COBA's spikes
    const auto r = run_command("trap '' XFSZ; ulimit -f 64; exec " + std::string(NEUROLOOP_BINARY) + " run " + source("scenes/coba.yaml") +
                               " --duration-s 2 --no-video --out " + d / "r");
    ASSERT_NE(r.status, 0) << r.output;
    ASSERT_TRUE(fs::exists(d / "r/events.csv.part"));
    const std::string html = read_file(d / "r/report.html");
    EXPECT_NE(html.find("This run broke off at"), std::string::npos) << html.substr(0, 3000);
    EXPECT_NE(html.find("File too large"), std::string::npos);
    EXPECT_NE(html.find("The events below are those written to events.csv.part before it stopped."), std::string::npos);
    EXPECT_NE(html.find("<td>loop</td><td>start</td>"), std::string::npos);
}

TEST(report_html, an_interrupted_run_says_where_it_stopped) {
    temp_dir d;
    const std::string out = d / "r";
    const auto scene = d.file("s.yaml", "name: long\nduration_s: 500\nvideo: false\nworld:\n  robots:\n    - name: snake\n      urdf: " +
                                            source("models/neurosnake/neurosnake.urdf") + "\n");
    const pid_t pid = start_neuroloop({"run", scene, "--out", out});
    ASSERT_GE(pid, 0);
    // interrupted once it is running: the start row is on disk after its first simulated second
    for (int i = 0; i < 300 && read_file(out + "/events.csv.part").find("loop,start") == std::string::npos; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ASSERT_EQ(::kill(pid, SIGINT), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    ASSERT_EQ(WEXITSTATUS(status), 130);
    const std::string html = read_file(out + "/report.html");
    EXPECT_NE(html.find("<span id=\"status\">interrupted</span>"), std::string::npos) << html.substr(0, 3000);
    EXPECT_NE(html.find("<p id=\"status-notice\" class=\"notice\">This run was interrupted at "), std::string::npos);
    EXPECT_NE(html.find("<td>loop</td><td>interrupted</td><td>stopped by signal; outputs flushed</td>"), std::string::npos);
    EXPECT_EQ(html.find("events.csv.part"), std::string::npos);  // its events were published whole
}
