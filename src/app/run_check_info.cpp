#include <unistd.h>

#include <chrono>
#include <optional>
#include <thread>

#include <cstdlib>

#include <fmt/format.h>

#include "commands.hpp"
#include "neuroloop/core/error.hpp"
#include "neuroloop/core/interrupt.hpp"
#include "neuroloop/core/suggest.hpp"
#include "neuroloop/core/wiring.hpp"
#include "neuroloop/io/nwb_file.hpp"
#include "neuroloop/io/report_html.hpp"
#include "neuroloop/loop/brain_ranks.hpp"
#include "neuroloop/loop/live_server.hpp"
#include "neuroloop/loop/trial.hpp"
#include "neuroloop/scenario/scenario.hpp"

namespace neuroloop::app {

namespace {
constexpr const char* out_of_memory_hint =
    "the scene needs more memory than this machine has; make its populations, projections or ensembles smaller";

/// --camera [NAME=]SOURCE: the named camera, or the first on a robot, reads SOURCE instead.
void use_live_camera(const std::string& arg, scenario::scenario_spec& spec) {
    const auto eq = arg.find('=');
    const std::string name = eq == std::string::npos ? "" : arg.substr(0, eq), source = eq == std::string::npos ? arg : arg.substr(eq + 1);
    std::vector<std::string> names;
    for (auto& c : spec.cameras) {
        names.push_back(c.name);
        if (name.empty() ? !c.robot.empty() : c.name == name) {
            c.source = source;
            c.source_loc = {"--camera"};
            return;
        }
    }
    throw core::input_error({"--camera"}, name.empty() ? "the scene has no camera on a robot" : fmt::format("no camera '{}' in {}", name, spec.file),
                            name.empty() || names.empty() ? "a scene whose cameras: list has one with robot: and link:" : core::one_of(names));
}

/// A page on the network is a deliberate choice; a browser's camera needs the page, and a ROS 2 camera the scene on ROS 2.
void check_live_inputs(const run_args& a, const std::string& host, const scenario::scenario_spec& spec) {
    if (!a.serve.empty() && !loop::loopback_address(host)) {
        if (!a.serve_remote)
            throw core::input_error({"--serve"}, fmt::format("'{}' would open the trial's controls and cameras to other machines", a.serve),
                                    "a loopback address (127.0.0.1, the default), or --serve-remote to mean it");
        fmt::print(stderr, "neuroloop: warning: serving on {}: anyone on the network who has the printed address, token included, can drive this trial\n", host);
    }
    for (const auto& c : spec.cameras) {
        if (a.serve.empty() && c.source == render::camera_spec::browser_source)
            throw core::input_error(c.source_loc, fmt::format("camera '{}' takes its frames from a browser, which needs the live page", c.name),
                                    "--serve [HOST:]PORT beside it");
        if (!spec.ros2 && c.source.starts_with(render::camera_spec::ros2_source_prefix))
            throw core::input_error(c.source_loc, fmt::format("camera '{}' reads a ROS 2 topic, which needs the scene on ROS 2", c.name), "a ros2: section, or --ros2");
    }
}

// the scene's figure, a kind the project's own tools/plot_run.py draws (never a program the scene
// names); a figure that cannot be drawn is a warning, the run stands
void draw_figure(const std::string& kind, const std::string& out_dir) {
    const auto quoted = [](const std::string& w) {
        std::string q = "'";
        for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
        return q + "'";
    };
    // the script itself, so its #! picks the system Python that has matplotlib (not a python3 on PATH)
    const std::string line = fmt::format("{} {} {}", quoted(NEUROLOOP_TOOLS_DIR "/plot_run.py"), quoted(kind), quoted(out_dir));
    std::fflush(stdout);  // the run's line before the script's
    if (std::system(line.c_str()) != 0) {
        fmt::print(stderr, "neuroloop: warning: the figure script failed: {}\n", line);
        return;
    }
    // the trial wrote report.html before there was a figure to show in it
    try {
        io::write_run_report(out_dir);
    } catch (const std::exception& e) {
        fmt::print(stderr, "neuroloop: warning: {}\n", e.what());
    }
}

// a warning, never a failure: an output left unread may be meant for traces.csv
void warn_unread_outputs(const loop::trial& t) {
    for (const auto& w : core::unread_outputs(t.signals())) fmt::print(stderr, "{}\n", w);
}

// the formats --export names, made from the finished run directory; each is timed, since a
// long run's export is not free
void export_run(const std::vector<std::string>& formats, const loop::trial& t, const std::string& out_dir) {
    io::export_inputs in{out_dir, {}};
    for (const auto& p : t.state().model().brain.populations) in.populations.push_back({p.name, p.size});
    for (const auto& f : formats) {
        const auto t0 = std::chrono::steady_clock::now();
        const bool nwb = f == "nwb";
        nwb ? io::write_nwb(in) : io::write_sonata_spikes(in);
        const std::chrono::duration<double> took = std::chrono::steady_clock::now() - t0;
        fmt::print("{} → {}/{} ({:.3f} s)\n", f, out_dir, nwb ? "run.nwb" : "spikes.h5", took.count());
    }
}

}  // namespace

scenario::scenario_spec read_run_scene(const run_args& a) {
    return a.set.empty() ? scenario::read_scenario(a.scene) : scenario::read_scenario(a.scene, a.set);
}

int run_command(const run_args& a, const std::atomic<bool>& interrupt, loop::first_rank_session* ranks) {
    try {
        auto spec = read_run_scene(a);
        if (!a.camera.empty()) use_live_camera(a.camera, spec);
        if (a.ros2 && !spec.ros2) spec.ros2 = scenario::ros2_spec{0, "", 50, {}, {"--ros2"}};
        loop::run_options o;
        o.out_dir = a.out;
        o.duration_s = a.duration_s;
        if (a.seed) o.seed = *a.seed;
        o.threads = a.threads;
        o.realtime = a.realtime;
        o.overwrite = a.overwrite;
        o.command_line = a.argv;
        o.video = !a.no_video && spec.video;
        o.progress = isatty(STDERR_FILENO);
        o.interrupt = &interrupt;
        // a bad address is found before the trial is built
        const auto address = a.serve.empty() ? std::pair<std::string, int>{} : loop::parse_serve_address(a.serve, {"--serve"});
        check_live_inputs(a, address.first, spec);
        loop::trial t(spec, o);
        if (ranks) ranks->ready(t.state());
        warn_unread_outputs(t);
        std::optional<loop::live_view> live;
        std::optional<loop::live_server> server;
        if (!a.serve.empty()) {
            const auto& [host, port] = address;
            live.emplace(t.state(), o.realtime, &interrupt);
            t.watch(*live);
            server.emplace(*live, host, port);
            // the address on a line of its own, at once: a script or test waits for it
            fmt::print("serving {} live at {}\n", spec.name, server->url());
            std::fflush(stdout);
        }
        const auto r = t.run();
        // a page polling now sees that the run is over before the server goes
        if (server && live->stats().max_clients > 0) std::this_thread::sleep_for(std::chrono::milliseconds(600));
        server.reset();
        if (r.exit_code == core::exit_numerical)
            fmt::print(stderr, "neuroloop: {}; outputs up to it in {}\n", r.failure, r.out_dir);
        else if (r.exit_code == core::exit_interrupted)
            fmt::print(stderr, "neuroloop: interrupted at {:.3f} s; outputs in {}\n", r.simulated_s, r.out_dir);
        else
            fmt::print("{}: {:.3f} s simulated in {:.3f} s wall → {}\n", spec.name, r.simulated_s, r.wall_s, r.out_dir);
        if (r.exit_code == 0) export_run(a.exports, t, r.out_dir);
        if (!spec.figure.empty() && r.exit_code != core::exit_numerical) draw_figure(spec.figure, r.out_dir);
        return r.exit_code;
    } catch (const core::input_error& e) {
        fmt::print(stderr, "{}\n", e.what());
        return core::exit_bad_input;
    } catch (const core::interrupted_error&) {
        fmt::print(stderr, "neuroloop: interrupted before the run began; no outputs\n");
        return core::exit_interrupted;
    } catch (const std::bad_alloc&) {
        fmt::print(stderr, "neuroloop: out of memory: {}\n", out_of_memory_hint);
        return 1;
    } catch (const std::exception& e) {
        fmt::print(stderr, "neuroloop: {}\n", e.what());
        return 1;
    }
}

int check_command(const std::vector<std::string>& scenes, bool wiring, const std::atomic<bool>& interrupt) {
    int status = 0;
    for (const auto& scene : scenes) {
        if (interrupt.load()) return core::exit_interrupted;
        // each scene is judged on its own: one that cannot be read does not hide the others
        try {
            const auto spec = scenario::read_scenario(scene);
            loop::trial t(spec, {});
            warn_unread_outputs(t);
            fmt::print("{}: ok — {}\n", scene, t.describe());
            if (wiring) fmt::print("{}", core::wiring_table(t.signals()));
        } catch (const core::input_error& e) {
            fmt::print(stderr, "{}\n", e.what());
            status = core::exit_bad_input;
        } catch (const core::interrupted_error&) {
            return core::exit_interrupted;
        } catch (const std::bad_alloc&) {
            fmt::print(stderr, "neuroloop: {}: out of memory: {}\n", core::echo(scene), out_of_memory_hint);
            if (status == 0) status = 1;
        } catch (const std::exception& e) {
            fmt::print(stderr, "neuroloop: {}: {}\n", core::echo(scene), e.what());
            if (status == 0) status = 1;
        }
    }
    return status;
}

}  // namespace neuroloop::app
