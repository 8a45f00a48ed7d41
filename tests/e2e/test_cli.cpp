// End to end through the real executable and the run directory.
#include <filesystem>

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "../test_util.hpp"

using namespace neuroloop::test;

namespace {
nlohmann::json summary_of(const std::string& dir) { return nlohmann::json::parse(read_file(dir + "/summary.json")); }
}  // namespace

TEST(cli, coba_one_second_is_asynchronous_irregular_and_deterministic) {
    temp_dir d;
    const std::string scene = source("scenes/coba.yaml");
    for (const char* run : {"t1", "t2", "t1b"}) {
        const std::string threads = std::string(run) == "t2" ? "2" : "1";
        const auto r = run_neuroloop("run " + scene + " --duration-s 1 --no-video --threads " + threads + " --out " + d / run);
        ASSERT_EQ(r.status, 0) << r.output;
    }
    const auto s = summary_of(d / "t1");
    const double rate = s["metrics"]["mean_rate_hz"], cv = s["metrics"]["isi_cv"];
    EXPECT_GE(rate, 15.0);  // Brian 2 gives 19–20 Hz on this network
    EXPECT_LE(rate, 25.0);
    EXPECT_GE(cv, 1.2);  // irregular firing; Brian 2 gives 1.5–1.8
    EXPECT_EQ(s["simulated_s"], 1.0);
    EXPECT_EQ(s["steps"], 1000);
    for (const char* key : {"scenario", "seed", "wall_s", "real_time_factor", "steps_per_s", "component_s", "deadline_misses", "spikes", "version", "metrics"})
        EXPECT_TRUE(s.contains(key)) << key;
    const std::string spikes = read_file(d / "t1" + "/spikes.csv");
    EXPECT_EQ(spikes.rfind("t_ms,population,neuron\n", 0), 0u);
    EXPECT_EQ(spikes, read_file(d / "t2" + "/spikes.csv")) << "1 and 2 threads differ";
    EXPECT_EQ(spikes, read_file(d / "t1b" + "/spikes.csv")) << "two runs with one seed differ";
    EXPECT_EQ(read_file(d / "t1" + "/traces.csv").rfind("t_ms,probe,value\n", 0), 0u);
    EXPECT_EQ(read_file(d / "t1" + "/events.csv").rfind("t_ms,source,event,detail\n", 0), 0u);
    EXPECT_EQ(read_file(d / "t1" + "/raster.png").substr(1, 3), "PNG");
}

TEST(cli, spikes_are_sorted_by_time) {
    temp_dir d;
    ASSERT_EQ(run_neuroloop("run " + source("scenes/coba.yaml") + " --duration-s 0.2 --out " + d / "r").status, 0);
    std::istringstream in(read_file(d / "r" + "/spikes.csv"));
    std::string line;
    std::getline(in, line);
    double last = -1;
    std::size_t n = 0;
    while (std::getline(in, line)) {
        const double t = std::stod(line.substr(0, line.find(',')));
        ASSERT_GE(t, last) << line;
        last = t;
        ++n;
    }
    EXPECT_GT(n, 100u);
}

TEST(cli, bad_scenarios_exit_2_with_a_position) {
    temp_dir d;
    d.file("brain.yaml", "dt_ms: 0.1\npopulations:\n  - {name: a, size: 2, model: lif_cond}\n");
    const std::string bad[][2] = {
        {"brain: brain.yaml\nseeed: 3\n", "scene.yaml:2:1: unknown key 'seeed', did you mean 'seed'?"},
        {"brain: brain.yaml\nseed: three\n", "scene.yaml:2:7: seed: got 'three'"},
        {"brain: missing.yaml\n", "scene.yaml:1:8: brain: brain file"},
    };
    for (const auto& [yaml, message] : bad) {
        const auto scene = d.file("scene.yaml", yaml);
        for (const char* cmd : {"check ", "run "}) {
            const auto r = run_neuroloop(cmd + scene + (std::string(cmd) == "run " ? " --out " + d / "out" : ""));
            EXPECT_EQ(r.status, 2) << cmd << yaml;
            EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
        }
    }
}

TEST(cli, check_accepts_every_shipped_scene) {
    std::string scenes;
    int n = 0;
    for (const auto& f : std::filesystem::directory_iterator(source("scenes")))
        if (f.path().extension() == ".yaml") scenes += " " + f.path().string(), ++n;
    ASSERT_GE(n, 7);
    const auto r = run_neuroloop("check" + scenes);
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("ok"), std::string::npos);
}

TEST(cli, interrupt_leaves_valid_flushed_outputs) {
    temp_dir d;
    const std::string scene = source("scenes/coba.yaml"), out = d / "r";
    const pid_t pid = start_neuroloop({"run", scene, "--duration-s", "500", "--out", out});
    ASSERT_GE(pid, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    ASSERT_EQ(::kill(pid, SIGINT), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 130);
    const auto s = summary_of(out);
    EXPECT_TRUE(s["interrupted"].get<bool>());
    EXPECT_GT(s["simulated_s"].get<double>(), 0.0);
    EXPECT_LT(s["simulated_s"].get<double>(), 500.0);
    const std::string spikes = read_file(out + "/spikes.csv");
    ASSERT_FALSE(spikes.empty());
    EXPECT_EQ(spikes.back(), '\n');  // no half-written row
    EXPECT_NE(read_file(out + "/events.csv").find("interrupted"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(out + "/spikes.csv.part"));
}

TEST(cli, info_and_version) {
    auto r = run_neuroloop("--version");
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.output.find("neuroloop"), std::string::npos);
    r = run_neuroloop("info");
    EXPECT_NE(r.output.find("lif_cond"), std::string::npos);
    EXPECT_NE(r.output.find("poisson_rate"), std::string::npos);
    EXPECT_EQ(run_neuroloop("frobnicate").status, 2);
}

TEST(cli, numerical_blow_up_exits_3_naming_the_neuron_and_time) {
    temp_dir d;
    // a negative conductance larger than the leak makes v run away exponentially
    d.file("brain.yaml", R"(dt_ms: 0.1
populations:
  - name: n
    size: 3
    model: lif_cond
    integrator: euler
    receptors: [{name: e, tau_ms: 1000, e_rev_mV: 0}]
    init: {g_e: -1000}
)");
    const auto scene = d.file("scene.yaml", "brain: brain.yaml\nduration_s: 2\n");
    const auto r = run_neuroloop("run " + scene + " --out " + d / "r");
    EXPECT_EQ(r.status, 3) << r.output;
    EXPECT_NE(r.output.find("numerical failure in neuron n[0] at t = "), std::string::npos) << r.output;
    const std::string events = read_file(d / "r" + "/events.csv");
    EXPECT_NE(events.find("numerical_failure,numerical failure in neuron n[0] at t = "), std::string::npos) << events;
    const auto s = summary_of(d / "r");
    EXPECT_LT(s["simulated_s"].get<double>(), 2.0);  // it stopped where it failed
    EXPECT_NE(s["failure"].get<std::string>().find("n[0]"), std::string::npos);
}

TEST(cli, realtime_paces_to_the_wall_clock) {
    temp_dir d;
    const auto r = run_neuroloop("run " + source("scenes/closed_loop_demo.yaml") + " --realtime --duration-s 0.5 --out " + d / "r");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto s = summary_of(d / "r");
    EXPECT_TRUE(s["realtime"].get<bool>());
    // as fast as possible this scene runs over 10x real time; paced, it never runs ahead of the
    // wall clock (how far it falls behind depends on the machine's load: the misses say)
    EXPECT_GE(s["run_wall_s"].get<double>(), 0.5 - 0.002);
    EXPECT_LE(s["real_time_factor"].get<double>(), 1.02);
    // paced, the loop sleeps most of the wall time away: its CPU time says so
    EXPECT_GT(s["run_cpu_s"].get<double>(), 0.0);
    EXPECT_LT(s["run_cpu_s"].get<double>(), 0.8 * s["run_wall_s"].get<double>());
    // a miss is a lag beyond one 1 ms step, so misses imply the worst lag says so
    const double lag = s["max_lag_ms"].get<double>();
    EXPECT_TRUE(s["deadline_misses"].get<std::size_t>() == 0 || lag > 1.0) << lag;
    EXPECT_LT(lag, 500.0);
    // the distribution has every step, ordered quantiles, the same maximum
    const auto& q = s["realtime_lag_ms"];
    EXPECT_EQ(q["steps"].get<std::size_t>(), 500u);
    EXPECT_LE(q["median"].get<double>(), q["p99"].get<double>());
    EXPECT_LE(q["p99"].get<double>(), q["p99_9"].get<double>());
    EXPECT_LE(q["p99_9"].get<double>(), q["max"].get<double>());
    EXPECT_NEAR(q["max"].get<double>(), std::max(0.0, lag), 1e-9);
    // falling behind the 5 ms bound is said once in events.csv, and only when it happened
    const std::string events = read_file(d / "r" + "/events.csv");
    std::size_t said = 0;
    for (std::size_t p = 0; (p = events.find(",behind_real_time,", p)) != std::string::npos; ++p) ++said;
    EXPECT_EQ(said, q["max"].get<double>() > 5 ? 1u : 0u) << events;
    EXPECT_EQ(q["fell_behind"].get<bool>(), said == 1);
}

TEST(cli, set_overrides_scene_keys_as_if_written_in_the_scene) {
    temp_dir d;
    const std::string scene = source("scenes/coba.yaml");
    ASSERT_EQ(run_neuroloop("run " + scene + " --no-video --duration-s 0.1 --seed 7 --out " + d / "flags").status, 0);
    const auto r = run_neuroloop("run " + scene + " --no-video --set '{seed: 7, duration_s: 0.1}' --out " + d / "set");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(summary_of(d / "set")["seed"], 7);
    EXPECT_EQ(summary_of(d / "set")["simulated_s"], 0.1);
    EXPECT_EQ(read_file(d / "set" + "/spikes.csv"), read_file(d / "flags" + "/spikes.csv"));
    EXPECT_NE(read_file(d / "set" + "/spikes.csv"), "t_ms,population,neuron\n");

    const auto typo = run_neuroloop("run " + scene + " --set '{seeed: 3}' --out " + d / "typo");
    EXPECT_EQ(typo.status, 2);
    EXPECT_NE(typo.output.find("unknown key 'seeed', did you mean 'seed'?"), std::string::npos) << typo.output;
    const auto broken = run_neuroloop("run " + scene + " --set '{seed: [3' --out " + d / "broken");
    EXPECT_EQ(broken.status, 2);
    EXPECT_NE(broken.output.find("overrides:1:1: invalid YAML"), std::string::npos) << broken.output;
}
