// report.html from a run directory made by hand: a video over the size cap is linked, not
// embedded; one that browsers cannot play is said so; strings and keys of summary.json are
// escaped; the table's order; and the CSV reader the events come through.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "../test_util.hpp"
#include "neuroloop/io/csv.hpp"
#include "neuroloop/io/output_file.hpp"
#include "neuroloop/io/report_html.hpp"

using namespace neuroloop::test;
namespace io = neuroloop::io;

namespace {
io::report_inputs made_up(const temp_dir& d, const std::string& summary) {
    d.file("run/summary.json", summary);
    d.file("run/events.csv", "t_ms,source,event,detail\n0.000,loop,start,seed=1\n5.000,actor,say,\"a, \"\"b\"\"\nc\"\n");
    return io::read_run_directory(d / "run");
}
}  // namespace

TEST(report_html, a_video_over_the_cap_is_linked_beside_the_page_and_the_page_says_so) {
    temp_dir d;
    d.file("run/video.mp4", std::string(4096, 'v'));
    auto in = made_up(d, R"({"name": "x", "status": "completed", "video": {"file": "video.mp4", "frames": 3}})");
    in.video_embed_max_bytes = 1024;
    const std::string html = io::report_html(in);
    EXPECT_NE(html.find(R"(<video id="run-video" controls autoplay muted loop playsinline src="video.mp4"></video>)"), std::string::npos) << html;
    EXPECT_NE(html.find("more than the 1 kB this page embeds: it is linked"), std::string::npos);
    EXPECT_EQ(html.find("data:video/mp4"), std::string::npos);
    in.video_embed_max_bytes = 1 << 20;
    EXPECT_NE(io::report_html(in).find("src=\"data:video/mp4;base64,dnZ2"), std::string::npos);
}

TEST(report_html, a_motion_jpeg_video_is_linked_as_one_browsers_do_not_play) {
    temp_dir d;
    d.file("run/video.avi", "riff");
    const auto in = made_up(d, R"({"name": "x", "status": "completed", "video": {"file": "video.avi", "codec": "MJPG"}})");
    const std::string html = io::report_html(in);
    EXPECT_NE(html.find(R"(The video is <a href="video.avi">video.avi</a> (MJPG, 0 kB), which browsers do not play)"), std::string::npos) << html;
    EXPECT_EQ(html.find("<video"), std::string::npos);
}

TEST(report_html, keys_and_strings_of_the_summary_are_escaped_and_the_metrics_come_first) {
    temp_dir d;
    const auto in = made_up(d, R"({"status": "completed", "name": "<i>dog</i>", "spikes": {"<p>": 3}, "metrics": {"gain": 0.25}, "seed": 7})");
    const std::string html = io::report_html(in);
    EXPECT_EQ(html.find("<i>dog"), std::string::npos);
    EXPECT_NE(html.find("<title>&lt;i&gt;dog&lt;/i&gt; — NeuroLoop run</title>"), std::string::npos);
    EXPECT_NE(html.find("<tr><th>spikes.&lt;p&gt;</th><td class=\"num\">3</td></tr>"), std::string::npos);
    const auto metrics = html.find("<tr><th>metrics.gain</th><td class=\"num\" title=\"0.25\">0.25</td></tr>");
    const auto status = html.find("<tr><th>status</th>"), seed = html.find("<tr><th>seed</th>"), spikes = html.find("<tr><th>spikes.");
    ASSERT_NE(metrics, std::string::npos);
    EXPECT_LT(metrics, status);
    EXPECT_LT(status, seed);
    EXPECT_LT(seed, spikes);  // the headline keys before the rest, whatever their order in the file
    EXPECT_NE(html.find("<td>a, &quot;b&quot;\nc</td>"), std::string::npos);  // the event's detail, read through its quotes
    EXPECT_NE(html.find("No video: the run was made with --no-video"), std::string::npos);
    EXPECT_NE(html.find("Neither figure.png nor raster.png is in the run directory."), std::string::npos);
}

TEST(report_html, a_run_directory_without_a_summary_is_refused_naming_it) {
    temp_dir d;
    std::filesystem::create_directories(d / "run");
    try {
        io::read_run_directory(d / "run");
        FAIL() << "no error";
    } catch (const io::write_error& e) {
        EXPECT_NE(std::string(e.what()).find("run/report.html: there is no summary.json"), std::string::npos) << e.what();
    }
}

TEST(csv, parse_reads_back_what_the_writers_quote) {
    const std::string a = "plain", b = "with, comma", c = "a \"quote\"", e = "two\nlines";
    const std::string text = io::csv_field(a) + "," + io::csv_field(b) + "\n" + io::csv_field(c) + "," + io::csv_field(e) + ",\n" + "last,row";
    const auto rows = io::parse_csv(text);
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[0], (std::vector<std::string>{a, b}));
    EXPECT_EQ(rows[1], (std::vector<std::string>{c, e, ""}));
    EXPECT_EQ(rows[2], (std::vector<std::string>{"last", "row"}));
    EXPECT_TRUE(io::parse_csv("").empty());
}
