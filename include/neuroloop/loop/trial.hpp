#pragma once
// One closed-loop trial: built from a scenario (validated, nothing run), then run to its
// duration, writing the run directory.
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "neuroloop/core/signal_bus.hpp"
#include "neuroloop/loop/run_log.hpp"
#include "neuroloop/loop/trial_state.hpp"
#include "neuroloop/scenario/scenario.hpp"

namespace neuroloop::loop {

class live_view;

struct run_options {
    std::string out_dir;                 ///< empty: runs/<scene>-<UTC time>; must be new or empty
    bool overwrite = false;              ///< out_dir may hold an earlier run, which is deleted first
    std::vector<std::string> command_line;  ///< recorded in summary.json
    std::optional<double> duration_s;    ///< overrides the scenario's
    std::optional<std::uint64_t> seed;   ///< overrides the scenario's
    std::size_t threads = 1;
    bool realtime = false;
    bool video = true;
    bool progress = false;               ///< a progress line on stderr
    const std::atomic<bool>* interrupt = nullptr;  ///< set by Ctrl-C: stop, flush, exit 130
};

struct run_result {
    int exit_code = 0;
    std::string out_dir;
    double wall_s = 0, simulated_s = 0;
    std::string failure;  ///< the numerical failure that ended the run, if any
};

class trial {
public:
    /// Builds brain, world and transfer functions; throws core::input_error.
    trial(const scenario::scenario_spec& spec, const run_options& options);
    ~trial();
    /// Runs to the end (or to an interrupt or numerical failure) and writes the run directory:
    /// start(), advance() until it says the trial is over, finish().
    run_result run();

    /// Opens the run directory and records the start, keeping the rows in `log` too if given.
    void start(run_log* log = nullptr);
    /// Hands the state to `view` after every step from now on (before start()): it can pause,
    /// single-step, stop (exit 0, summary.json's status "stopped") and switch real-time pacing.
    void watch(live_view& view);
    /// One loop step; false once the trial is over: its duration done, an interrupt, or a
    /// numerical failure (failure() says which).
    bool advance();
    /// Ends the run, also before its duration, and writes the rest of the run directory.
    run_result finish();
    bool started() const;
    bool finished() const;
    const std::string& failure() const;
    const std::string& out_dir() const;
    /// The state, to read and to extend before the start (transfer functions from outside).
    trial_state& state();
    const trial_state& state() const;

    /// One line describing what was built (neurons, synapses, signals, transfer functions).
    std::string describe() const;
    /// The trial's channels, with who writes each (what `check --wiring` prints).
    const core::signal_bus& signals() const;

private:
    struct impl;
    std::unique_ptr<impl> impl_;
};

}  // namespace neuroloop::loop
