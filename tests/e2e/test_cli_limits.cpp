// Bad input through the real executable never crashes or hangs: a directory, FIFO, device or
// over-long name where a file belongs, sizes no machine can build, command-line values out of
// range; each is a located error and exit 2. The hang cases run under `timeout -s KILL 20` (an
// open() blocked on a FIFO outlives SIGTERM), so a regression fails instead of blocking the suite.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "../test_util.hpp"

using namespace neuroloop::test;

namespace {

const char* brain_yaml = "dt_ms: 0.1\npopulations:\n  - {name: a, size: 2, model: lif_cond}\n";

command_result check(const std::string& args) { return run_command("timeout -s KILL 20 " + std::string(NEUROLOOP_BINARY) + " check " + args); }

void expect_error(const command_result& r, const std::string& message) {
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
}

}  // namespace

TEST(cli_limits, a_directory_as_scene_is_reported_and_check_goes_on) {
    temp_dir d;
    d.file("brain.yaml", brain_yaml);
    const auto ok = d.file("ok.yaml", "brain: brain.yaml\n");
    std::filesystem::create_directory(d / "folder");
    const auto r = check(d / "folder/" + " " + ok);
    expect_error(r, d / "folder/" + ": scene file '" + d / "folder/" + "' is a directory (expected a readable regular file)");
    EXPECT_NE(r.output.find(ok + ": ok"), std::string::npos) << r.output;
}

TEST(cli_limits, a_fifo_as_scene_does_not_block) {
    temp_dir d;
    ASSERT_EQ(::mkfifo((d / "fifo").c_str(), 0600), 0);
    expect_error(check(d / "fifo"), "scene file '" + d / "fifo" + "' is a FIFO");
}

TEST(cli_limits, a_device_as_brain_file_is_not_read_forever) {
    temp_dir d;
    expect_error(check(d.file("scene.yaml", "brain: /dev/zero\n")), "scene.yaml:1:8: brain: brain file '/dev/zero' is a device");
}

TEST(cli_limits, directories_where_motor_channel_and_urdf_files_belong) {
    temp_dir d;
    std::filesystem::create_directory(d / "dir");
    expect_error(check(d.file("brain_scene.yaml", "brain: b.yaml\n")), "brain: brain file");
    d.file("b.yaml", "dt_ms: 0.1\nchannel_files: [dir]\npopulations:\n  - {name: a, size: 2, model: lif_cond}\n");
    expect_error(check(d / "brain_scene.yaml"), "b.yaml:2:17: channel_files[0]: channel library '" + d / "dir" + "' is a directory");
    expect_error(check(d.file("urdf.yaml", "world:\n  robots:\n    - {name: r, urdf: dir}\n")),
                 "urdf.yaml:3:23: robot file '" + d / "dir" + "' is a directory with no model.config");
    const std::string snake = source("models/neurosnake/neurosnake.urdf");
    expect_error(check(d.file("motor.yaml", "world:\n  robots:\n    - {name: snake, urdf: " + snake + "}\nmotor:\n  - {name: m, kind: motion, robot: snake, file: dir}\n")),
                 "motor.yaml:5:49: motor[0].file: motor file '" + d / "dir" + "' is a directory");
}

TEST(cli_limits, an_image_or_a_camera_file_that_is_a_fifo) {
    temp_dir d;
    ASSERT_EQ(::mkfifo((d / "fifo").c_str(), 0600), 0);
    expect_error(check(d.file("image.yaml", "world:\n  objects:\n    - {name: board, kind: image, file: fifo}\n")),
                 "image.yaml:3:40: board.file: image '" + d / "fifo" + "' is a FIFO");
    d.file("text.png", "not an image\n");
    expect_error(check(d.file("text.yaml", "world:\n  objects:\n    - {name: board, kind: image, file: text.png}\n")),
                 "text.yaml:3:40: board.file: '" + d / "text.png" + "' is not an image OpenCV can read");
    const auto r = run_command("timeout -s KILL 20 " + std::string(NEUROLOOP_BINARY) + " run " + source("scenes/vnr_dog.yaml") + " --duration-s 0.01 --no-video --camera nose=" +
                               d / "fifo" + " --out " + d / "run");
    expect_error(r, "--camera: video source '" + d / "fifo" + "' is a FIFO");
}

TEST(cli_limits, an_over_long_name_is_refused_and_echoed_short) {
    temp_dir d;
    const std::string name(5000, 'a');
    const auto r = check(d.file("scene.yaml", "brain: " + name + "\n"));
    expect_error(r, "scene.yaml:1:8: brain: brain file '" + d / std::string(80 - d.path.string().size() - 1, 'a') + "…' has a name too long");
    EXPECT_LT(r.output.size(), 500u) << "the name is echoed whole";
    expect_error(check(name), "scene file '" + name.substr(0, 80) + "…' has a name too long");
}

TEST(cli_limits, deep_nesting_is_a_located_error_not_a_stack_overflow) {
    temp_dir d;
    expect_error(check(d.file("scene.yaml", "brain: " + std::string(100000, '[') + "\n")), "nested too deeply");
}

TEST(cli_limits, command_line_values_out_of_range) {
    temp_dir d;
    const auto scene = d.file("scene.yaml", "brain: brain.yaml\n");
    d.file("brain.yaml", brain_yaml);
    const auto run = [&](const std::string& args) {
        return run_command("timeout -s KILL 20 " + std::string(NEUROLOOP_BINARY) + " run " + scene + " --no-video --out " + d / "run " + args);
    };
    expect_error(run("--duration-s nan"), "nan: expected a number of seconds in (0, 1e7]");
    expect_error(run("--duration-s 1e12"), "1e12: expected a number of seconds in (0, 1e7]");
    const auto inf = run("--duration-s inf");
    expect_error(inf, "inf: expected a number of seconds");
    EXPECT_LT(inf.output.size(), 300u) << "a 310-digit bound";
    expect_error(run("--seed -1"), "-1: expected a whole number in [0, 2^53]");
    const auto many = run("--duration-s 0.01 --threads 256");
    EXPECT_EQ(many.status, 0) << many.output;
    EXPECT_NE(many.output.find("warning: --threads 256 is more than the " + std::to_string(std::thread::hardware_concurrency()) + " cores this process may use"),
              std::string::npos)
        << many.output;
    // bound to one core (as taskset, Slurm or mpirun --bind-to core do), it counts that one
    const auto bound = run_command("taskset -c 0 " + std::string(NEUROLOOP_BINARY) + " run " + scene + " --no-video --duration-s 0.01 --threads 2 --overwrite --out " + d / "run");
    EXPECT_EQ(bound.status, 0) << bound.output;
    EXPECT_NE(bound.output.find("warning: --threads 2 is more than the 1 cores this process may use; using 1"), std::string::npos) << bound.output;
}

TEST(cli_limits, sizes_that_cannot_be_built_are_refused_with_an_estimate) {
    temp_dir d;
    d.file("huge.yaml", "dt_ms: 0.1\npopulations:\n  - {name: a, size: 100000000, model: lif_cond}\n");
    expect_error(check(d.file("s1.yaml", "brain: huge.yaml\n")), "huge.yaml:3:5: population 'a' of 100000000 neurons needs about");
    d.file("dense.yaml", R"(dt_ms: 0.1
populations:
  - {name: a, size: 1000000, model: lif_cond, receptors: [{name: e, tau_ms: 5, e_rev_mV: 0}]}
  - {name: b, size: 1000000, model: lif_cond, receptors: [{name: e, tau_ms: 5, e_rev_mV: 0}]}
projections:
  - {name: ab, from: a, to: b, receptor: e, rule: all_to_all, weight_nS: 1, delay_ms: 1}
)");
    const auto r = check(d.file("s2.yaml", "brain: dense.yaml\n"));
    expect_error(r, "dense.yaml:6:5: projection 'ab' with about 1e+12 synapses needs about");
    EXPECT_NE(r.output.find("more than the"), std::string::npos) << r.output;
    d.file("nef.yaml", "dt_ms: 1\nensembles:\n  - {name: big, neurons: 30000, dimensions: 1}\n");
    expect_error(check(d.file("s3.yaml", "brain: nef.yaml\n")), "nef.yaml:3:5: ensemble 'big' of 30000 neurons (its decoder solve) needs about");
    // an ensemble's all-to-all connection to itself needs less than its decoder solve (32 B a
    // pair since the synapse builder takes 20 B a synapse, against about 48 B a neuron squared for
    // the solve), so a connection is never what refuses a single ensemble: the solve's, above, is
}

namespace {
// The exit status of neuroloop `args` sent `sig` after `delay_ms`; fails if it is still running 5 s later.
int status_after_signal(const std::vector<std::string>& args, int sig, int delay_ms) {
    const pid_t pid = start_neuroloop(args);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    ::kill(pid, sig);
    int st = 0;
    const auto sent = std::chrono::steady_clock::now();
    while (::waitpid(pid, &st, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() - sent > std::chrono::seconds(5)) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &st, 0);
            ADD_FAILURE() << "signal " << sig << " was ignored";
            return -1;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_TRUE(WIFEXITED(st)) << "ended by signal " << WTERMSIG(st);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}
}  // namespace

TEST(cli_limits, sigint_and_sigterm_stop_a_long_brain_build) {
    temp_dir d;
    // about 8·10^7 synapses: under the memory limit, but many seconds to draw
    d.file("slow.yaml", R"(dt_ms: 0.1
populations:
  - {name: a, size: 40000, model: lif_cond, receptors: [{name: e, tau_ms: 5, e_rev_mV: 0}]}
projections:
  - {name: aa, from: a, to: a, receptor: e, rule: fixed_probability, p: 0.05, weight_nS: 1, delay_ms: 1}
)");
    const auto scene = d.file("scene.yaml", "brain: slow.yaml\n");
    EXPECT_EQ(status_after_signal({"check", scene}, SIGTERM, 1500), 143);
    EXPECT_EQ(status_after_signal({"check", scene}, SIGINT, 1500), 130);
    EXPECT_EQ(status_after_signal({"run", scene, "--out", d / "r1"}, SIGTERM, 1500), 143);
}

TEST(cli_limits, sigterm_ends_a_run_like_ctrl_c_with_143) {
    temp_dir d;
    const std::string out = d / "r";
    EXPECT_EQ(status_after_signal({"run", source("scenes/coba.yaml"), "--duration-s", "500", "--out", out}, SIGTERM, 2000), 143);
    EXPECT_NE(read_file(out + "/events.csv").find("interrupted"), std::string::npos);
    EXPECT_TRUE(std::filesystem::exists(out + "/summary.json"));
}

TEST(cli_limits, a_huge_value_is_echoed_cut_short) {
    temp_dir d;
    const std::string huge(100000, 'x');
    d.file("brain.yaml", "dt_ms: 0.1\npopulations:\n  - {name: " + huge + ", size: 2, model: lif_cond}\n  - {name: " + huge + ", size: 2, model: lif_cond}\n");
    for (const std::string& scene : {"seed: " + huge + "\n", "? " + huge + "\n: 1\n", std::string("brain: brain.yaml\n")}) {
        const auto r = check(d.file("scene.yaml", scene));
        EXPECT_EQ(r.status, 2) << r.output.substr(0, 300);
        EXPECT_LT(r.output.size(), 1500u) << r.output.substr(0, 300);
        EXPECT_NE(r.output.find(std::string(80, 'x') + "…"), std::string::npos) << r.output.substr(0, 300);
    }
}

TEST(cli_limits, an_empty_out_is_refused_not_taken_for_the_default_folder) {
    temp_dir d;
    d.file("brain.yaml", brain_yaml);
    const auto scene = d.file("s.yaml", "brain: brain.yaml\nduration_s: 0.01\n");
    const auto r = run_command("cd " + d.path.string() + " && " + std::string(NEUROLOOP_BINARY) + " run " + scene + " --out ''");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("--out"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("an empty path"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(d / "runs")) << "it ran into the default folder";
}

TEST(cli_limits, a_delay_longer_than_a_synapse_holds_is_refused_and_long_delays_count_in_the_memory_estimate) {
    temp_dir d;
    const auto brain = [&](const std::string& name, int size, const std::string& delay) {
        return d.file(name, "dt_ms: 0.1\npopulations:\n  - {name: a, size: " + std::to_string(size) +
                                ", model: lif_cond, receptors: [{name: e, tau_ms: 5, e_rev_mV: 0}]}\nprojections:\n  - {name: aa, from: a, to: a, receptor: e, rule: one_to_one, "
                                "weight_nS: 1, delay_ms: " + delay + "}\n");
    };
    // 1e300 ms was clamped to 65535 steps without a word; a normal of mean 1e6 ms likewise
    brain("far.yaml", 10, "1e300");
    expect_error(check(d.file("s1.yaml", "brain: far.yaml\n")), "far.yaml:5:87: a delay of up to 1e+300 ms, longer than the 65535 time steps of 0.1 ms a synapse holds");
    brain("normal.yaml", 10, "{normal: [1.0e6, 1.0e5]}");
    expect_error(check(d.file("s2.yaml", "brain: normal.yaml\n")), "a delay of up to 1.5e+06 ms");
    // within reach, 6 s of delays for 10^5 inputs is a ring of 48 GB: refused by the estimate,
    // naming the delays rather than the population sizes
    brain("ring.yaml", 100000, "6000");
    expect_error(check(d.file("s3.yaml", "brain: ring.yaml\n")), "delays of up to 60000 steps (projection 'aa'), held for all 1e+05 synaptic inputs needs about");
    brain("near.yaml", 10, "6000");
    EXPECT_EQ(check(d.file("s4.yaml", "brain: near.yaml\n")).status, 0);
}

TEST(cli_limits, a_long_decoder_solve_says_what_it_solves_before_the_wait) {
    temp_dir d;
    d.file("nef.yaml", "dt_ms: 1\nensembles:\n  - {name: wide, neurons: 1024, dimensions: 1}\n  - {name: small, neurons: 50, dimensions: 1}\n"
                       "connections:\n  - {name: wide_to_small, from: wide, to: small}\n");
    const auto r = check(d.file("s.yaml", "brain: nef.yaml\n"));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("ensemble 'wide' (its decoders): solving for 1024 neurons"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("connection 'wide_to_small' (the decoders of its function): solving for 1024 neurons"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("solved in"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("ensemble 'small'"), std::string::npos) << "a quick solve is not reported";
}
