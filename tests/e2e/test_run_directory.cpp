// The run directory through the real executable: write errors fail the run, nothing partial is
// published, a killed run keeps whole rows, CSV fields survive commas and quotes, one directory
// holds one run, and the outputs do not depend on the thread count.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../test_util.hpp"

using namespace neuroloop::test;
namespace fs = std::filesystem;

namespace {
using rows = std::vector<std::vector<std::string>>;

/// The file's rows as Python's csv module (RFC 4180) reads them.
rows csv_rows(const temp_dir& d, const std::string& file) {
    const auto script = d.file("read_csv.py",
                               "import csv, json, sys\n"
                               "print(json.dumps(list(csv.reader(open(sys.argv[1], newline='', encoding='utf-8')))))\n");
    const auto r = run_command("python3 " + script + " '" + file + "'");
    EXPECT_EQ(r.status, 0) << r.output;
    return nlohmann::json::parse(r.output).get<rows>();
}

nlohmann::json summary_of(const std::string& dir) { return nlohmann::json::parse(read_file(dir + "/summary.json")); }

const std::string coba = source("scenes/coba.yaml");
}  // namespace

TEST(run_directory, a_write_error_fails_the_run_and_publishes_nothing_partial) {
    temp_dir d;
    // a file-size limit makes write() fail with EFBIG, as a full disk fails with ENOSPC;
    // 64 blocks hold summary.json but not two seconds of COBA's spikes
    const auto r = run_command("trap '' XFSZ; ulimit -f 64; exec " + std::string(NEUROLOOP_BINARY) + " run " + coba +
                               " --duration-s 2 --no-video --out " + d / "r");
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find(".csv.part"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("File too large"), std::string::npos) << r.output;
    for (const char* f : {"spikes.csv", "traces.csv", "events.csv", "raster.png"}) EXPECT_FALSE(fs::exists(d / "r/" + f)) << f;
    EXPECT_TRUE(fs::exists(d / "r/spikes.csv.part"));
    const auto s = summary_of(d / "r");
    EXPECT_EQ(s["status"], "failed");
    EXPECT_NE(s["error"].get<std::string>().find("File too large"), std::string::npos) << s["error"];
}

TEST(run_directory, a_file_size_limit_ends_the_run_as_a_full_disk_does_not_by_a_signal) {
    // no `trap '' XFSZ` here: the program itself must not die of SIGXFSZ (exit 153)
    temp_dir d;
    const auto r = run_command("ulimit -f 64; exec " + std::string(NEUROLOOP_BINARY) + " run " + coba + " --duration-s 2 --no-video --out " + d / "r");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("File too large"), std::string::npos) << r.output;
    const auto s = summary_of(d / "r");
    EXPECT_EQ(s["status"], "failed");
    // what reached the disk is whole rows, in every file
    const std::pair<const char*, long> files[] = {{"spikes.csv", 2}, {"traces.csv", 2}, {"events.csv", 3}};
    std::size_t written = 0;
    for (const auto& [name, commas] : files) {
        const std::string part = read_file(d / "r/" + name + ".part");
        written += part.size();
        if (part.empty()) continue;
        EXPECT_EQ(part.back(), '\n') << name << ": the last row is cut";
        std::istringstream rows(part);
        for (std::string row; std::getline(rows, row);) EXPECT_EQ(std::count(row.begin(), row.end(), ','), commas) << name << ": " << row;
    }
    EXPECT_GT(written, 0u);
}

TEST(run_directory, a_killed_run_keeps_whole_rows_up_to_its_last_simulated_second) {
    temp_dir d;
    const std::string out = d / "r";
    const pid_t pid = start_neuroloop({"run", coba, "--duration-s", "300", "--no-video", "--out", out});
    ASSERT_GE(pid, 0);
    // kill it once traces reach 2 s of simulated time
    bool reached = false;
    for (int i = 0; i < 1200 && !reached; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        reached = read_file(out + "/traces.csv.part").find("\n2000.000,") != std::string::npos;
    }
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(reached) << "traces never reached 2 s";
    ASSERT_TRUE(WIFSIGNALED(status));
    const std::pair<const char*, std::size_t> files[] = {{"spikes.csv", 3}, {"traces.csv", 3}, {"events.csv", 4}};
    for (const auto& [name, fields] : files) {
        const std::string part = out + "/" + name + ".part";
        const std::string text = read_file(part);
        ASSERT_FALSE(text.empty()) << name << " is empty";
        EXPECT_EQ(text.back(), '\n') << name << " ends inside a row";
        const auto table = csv_rows(d, part);
        ASSERT_GE(table.size(), 2u) << name;
        for (const auto& row : table) ASSERT_EQ(row.size(), fields) << name;
        EXPECT_FALSE(fs::exists(out + "/" + name)) << name << " published by a killed run";
    }
    const auto events = csv_rows(d, out + "/events.csv.part");
    EXPECT_EQ(events[1][1], "loop");
    EXPECT_EQ(events[1][2], "start");
    // spikes were flushed at least through the first simulated second
    const auto spikes = csv_rows(d, out + "/spikes.csv.part");
    EXPECT_GE(std::stod(spikes.back()[0]), 1000.0);
}

TEST(run_directory, commas_quotes_and_line_breaks_in_names_survive_every_csv) {
    temp_dir d;
    d.file("brain.yaml",
           "dt_ms: 0.1\n"
           "populations:\n"
           "  - {name: 'a,b\"c', size: 20, model: poisson, params: {rate_hz: 80}}\n"
           "record:\n"
           "  trace_interval_ms: 10\n"
           "  traces: [{population: 'a,b\"c', neurons: [0], variable: rate_hz}]\n");
    const auto scene = d.file("scene.yaml",
                              "name: csv_fields\n"
                              "brain: brain.yaml\n"
                              "duration_s: 0.3\n"
                              "video: false\n"
                              "world:\n"
                              "  objects:\n"
                              "    - name: actor\n"
                              "      kind: actor\n"
                              "      script:\n"
                              "        - {at_s: 0.1, do: say, text: \"sit, dog\\n\\\"now\\\"\"}\n"
                              "transfer_functions:\n"
                              "  - {name: rate, type: population_rate, rate_hz: 100, population: 'a,b\"c', output: 'motor.x,\"y\"'}\n");
    const auto r = run_neuroloop("run " + scene + " --out " + d / "r");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto spikes = csv_rows(d, d / "r/spikes.csv");
    ASSERT_GT(spikes.size(), 10u);
    for (std::size_t i = 1; i < spikes.size(); ++i) {
        ASSERT_EQ(spikes[i].size(), 3u);
        EXPECT_EQ(spikes[i][1], "a,b\"c");
    }
    bool probe = false, signal = false;
    for (const auto& row : csv_rows(d, d / "r/traces.csv")) {
        ASSERT_EQ(row.size(), 3u);
        probe |= row[1] == "brain.a,b\"c[0].rate_hz";
        signal |= row[1] == "motor.x,\"y\"";
    }
    EXPECT_TRUE(probe);
    EXPECT_TRUE(signal);
    bool said = false;
    for (const auto& row : csv_rows(d, d / "r/events.csv")) {
        ASSERT_EQ(row.size(), 4u);
        said |= row[2] == "say" && row[3] == "sit, dog\n\"now\"";
    }
    EXPECT_TRUE(said) << read_file(d / "r/events.csv");
}

TEST(run_directory, spikes_and_events_are_the_same_bytes_for_any_thread_count) {
    temp_dir d;
    for (const char* threads : {"1", "2"}) {
        const auto r = run_neuroloop("run " + coba + " --duration-s 0.3 --no-video --threads " + threads + " --out " + d / threads);
        ASSERT_EQ(r.status, 0) << r.output;
    }
    EXPECT_EQ(read_file(d / "1/events.csv"), read_file(d / "2/events.csv"));
    EXPECT_EQ(read_file(d / "1/spikes.csv"), read_file(d / "2/spikes.csv"));
    EXPECT_EQ(summary_of(d / "2")["threads"], 2);
}

TEST(run_directory, an_earlier_run_is_replaced_only_with_overwrite) {
    temp_dir d;
    const std::string out = d / "r";
    const std::string run = "run " + coba + " --duration-s 0.1 --no-video --out " + out;
    // an earlier run's video and figure, and a link planted where a .part file will be made
    d.file("r/video.mp4", "old film");
    d.file("r/figure.png", "old figure");
    const auto victim = d.file("victim.txt", "precious\n");
    fs::create_symlink(victim, out + "/spikes.csv.part");
    auto r = run_neuroloop(run);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("--out: " + out + " is not empty"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--overwrite"), std::string::npos) << r.output;
    EXPECT_EQ(read_file(out + "/video.mp4"), "old film");

    r = run_neuroloop(run + " --overwrite");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_FALSE(fs::exists(out + "/video.mp4"));
    EXPECT_FALSE(fs::exists(out + "/figure.png"));
    EXPECT_FALSE(fs::is_symlink(out + "/spikes.csv"));
    EXPECT_EQ(read_file(victim), "precious\n");
    EXPECT_EQ(summary_of(out)["status"], "completed");

    // a file neuroloop did not write: nothing is deleted
    d.file("r/notes.txt", "mine");
    r = run_neuroloop(run + " --overwrite");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("notes.txt, which neuroloop did not write"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(out + "/summary.json"));
    EXPECT_EQ(read_file(out + "/notes.txt"), "mine");
}

TEST(run_directory, a_scene_name_cannot_leave_runs_or_carry_bytes_that_are_not_utf8) {
    temp_dir d;
    d.file("brain.yaml", "dt_ms: 0.1\npopulations:\n  - {name: a, size: 2, model: lif_cond}\n");
    const std::pair<std::string, std::string> bad[] = {
        {"name: ../../x\nbrain: brain.yaml\n", "scene.yaml:1:7: name: '../../x' cannot name a run directory"},
        {"name: a/b\nbrain: brain.yaml\n", "scene.yaml:1:7: name: 'a/b' cannot name a run directory"},
        {"name: dog\xff\nbrain: brain.yaml\n", "scene.yaml:1:7: name: byte 4 is not UTF-8 (0xFF)"},
    };
    for (const auto& [yaml, message] : bad) {
        const auto scene = d.file("scene.yaml", yaml);
        for (const std::string cmd : {"check ", "run "}) {
            const auto r = run_neuroloop(cmd + scene);
            EXPECT_EQ(r.status, 2) << cmd << yaml << r.output;
            EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
        }
    }
    EXPECT_FALSE(fs::exists(d.path.parent_path().parent_path() / "x"));
    // a population name is read the same way
    d.file("brain.yaml", "dt_ms: 0.1\npopulations:\n  - {name: \"a\xc3\", size: 2, model: lif_cond}\n");
    const auto r = run_neuroloop("check " + d.file("scene.yaml", "brain: brain.yaml\n"));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("brain.yaml:3:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("is not UTF-8"), std::string::npos) << r.output;
}

TEST(run_directory, summary_records_the_command_line_revision_and_a_sha256_of_every_input) {
    temp_dir d;
    const std::string scene = source("scenes/vnr_dog.yaml");
    const auto r = run_neuroloop("run " + scene + " --duration-s 0.05 --no-video --out " + d / "r");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto s = summary_of(d / "r");
    EXPECT_EQ(s["command_line"], nlohmann::json({NEUROLOOP_BINARY, "run", scene, "--duration-s", "0.05", "--no-video", "--out", d / "r"}));
    // the commit the binary was built from (taken at build time, not when the build was configured)
    const auto head = run_command("git -C '" + source("") + "' rev-parse --short=7 HEAD 2>/dev/null");
    if (head.status == 0) EXPECT_NE(s["revision"].get<std::string>().find(head.output.substr(0, 7)), std::string::npos) << s["revision"] << " is not HEAD " << head.output;
    else EXPECT_EQ(s["revision"], "unknown");
    std::map<std::string, nlohmann::json> by_role;
    for (const auto& i : s["inputs"]) by_role.emplace(i["role"].get<std::string>(), i);
    for (const char* role : {"scene", "brain", "urdf", "mesh", "motor_file", "image"}) ASSERT_TRUE(by_role.count(role)) << role << s["inputs"];
    for (const auto& i : s["inputs"]) {
        const std::string path = i["path"];
        const auto sum = run_command("sha256sum '" + path + "'");
        ASSERT_EQ(sum.status, 0) << sum.output;
        EXPECT_EQ(sum.output.substr(0, 64), i["sha256"].get<std::string>()) << path;
    }
    // the scene and brain are kept beside the outputs, byte for byte
    for (const char* role : {"scene", "brain"}) {
        const auto& i = by_role.at(role);
        ASSERT_TRUE(i.contains("copy")) << i;
        EXPECT_EQ(read_file(d / "r/" + i["copy"].get<std::string>()), read_file(i["path"])) << role;
    }
    EXPECT_EQ(by_role.at("scene")["path"], scene);
}

TEST(run_directory, a_numerical_failure_is_a_status_with_complete_outputs_up_to_it) {
    temp_dir d;
    // a negative conductance larger than the leak makes v run away: exit 3, outputs published
    d.file("brain.yaml",
           "dt_ms: 0.1\npopulations:\n  - name: n\n    size: 3\n    model: lif_cond\n    integrator: euler\n"
           "    receptors: [{name: e, tau_ms: 1000, e_rev_mV: 0}]\n    init: {g_e: -1000}\n");
    const auto r = run_neuroloop("run " + d.file("scene.yaml", "brain: brain.yaml\nduration_s: 2\n") + " --out " + d / "r");
    ASSERT_EQ(r.status, 3) << r.output;
    const auto s = summary_of(d / "r");
    EXPECT_EQ(s["status"], "numerical_failure");
    EXPECT_EQ(s["error"], "");
    for (const char* f : {"spikes.csv", "traces.csv", "events.csv", "raster.png"}) {
        EXPECT_TRUE(fs::exists(d / "r/" + f)) << f;
        EXPECT_FALSE(fs::exists(d / "r/" + f + ".part")) << f;
    }
}

TEST(run_directory, an_out_that_is_a_link_is_refused) {
    temp_dir d;
    fs::create_directory(d / "real");
    fs::create_directory_symlink(d / "real", d / "link");
    const auto r = run_command(std::string(NEUROLOOP_BINARY) + " run " + coba + " --duration-s 0.01 --no-video --out " + d / "link");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("--out: " + d / "link" + " is a link"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::is_empty(d / "real"));
}

TEST(run_directory, an_existing_out_this_user_may_not_write_in_is_bad_input_not_a_raw_filesystem_error) {
    // as another user than root, who may write anywhere: setpriv's `nobody`, where it can switch
    if (::geteuid() != 0) GTEST_SKIP() << "needs root to run the program as nobody";
    const std::string as_nobody = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
    if (run_command(as_nobody + "test -x " + std::string(NEUROLOOP_BINARY)).status != 0) GTEST_SKIP() << "nobody may not run the program from where it was built";
    temp_dir d;
    fs::permissions(d.path, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
    d.file("b.yaml", "dt_ms: 0.1\npopulations:\n  - {name: a, size: 2, model: lif_cond}\n");
    const auto scene = d.file("s.yaml", "brain: b.yaml\nduration_s: 0.01\n");
    for (const char* f : {"b.yaml", "s.yaml"}) fs::permissions(d / f, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read);
    fs::create_directory(d / "out");
    fs::permissions(d / "out", fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
    const auto r = run_command(as_nobody + std::string(NEUROLOOP_BINARY) + " run " + scene + " --out " + d / "out");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("--out: cannot write in " + d / "out" + ": Permission denied"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("filesystem error"), std::string::npos) << r.output;
}
