#pragma once
// The components a trial_state holds, as the engine's stages (step.cpp) and the run loop
// (trial.cpp) see them.
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "brain_placement.hpp"
#include "camera_rig.hpp"
#include "neuroloop/core/stage_thread.hpp"
#include "neuroloop/core/thread_team.hpp"
#include "neuroloop/loop/sensor.hpp"
#include "neuroloop/loop/transfer_function.hpp"
#include "neuroloop/loop/trial_state.hpp"
#include "neuroloop/motor/program.hpp"
#include "recorder.hpp"
#include "trial_video.hpp"

namespace neuroloop::loop {

/// Where the engine's stages send what a run writes; the run loop attaches it, a stepped state
/// without it writes nothing.
struct trial_outputs {
    recorder* rec = nullptr;
    trial_video* video = nullptr;
};

struct trial_state::parts {
    std::shared_ptr<const trial_model> model;
    core::signal_bus bus;
    world::world world;
    std::unique_ptr<camera_rig> rig;
    std::optional<std::size_t> observer, inset;
    std::vector<std::pair<std::size_t, std::unique_ptr<sensor>>> sensors;  ///< with the camera each reads
    std::vector<std::pair<std::size_t, sensor*>> watched;  ///< cameras watched from outside, and their keepers among the sensors
    /// events kept for readers outside, by sensor index; each vector stays where it is, as its sensor appends to it
    std::vector<std::pair<std::size_t, std::unique_ptr<std::vector<sense::dvs_event>>>> kept_events;
    /// the events of the DVS that reads the video's inset camera since the last observer frame
    std::vector<sense::dvs_event> inset_events;
    bool inset_dvs = false;
    struct scheduled_tf {
        std::string name;
        core::tick period;
        std::unique_ptr<transfer_function> fn;
    };
    std::vector<scheduled_tf> tfs;
    std::vector<std::pair<std::string, std::unique_ptr<motor::program>>> programs;
    std::vector<motor::event_sink> motor_logs;  ///< one per program, made once
    tf_event_sink tf_log;

    core::thread_team team;
    std::size_t threads;
    brain::brain_state brain;
    std::vector<std::uint64_t> spike_counts;
    /// with threads ≥ 2 and a world; after what its job touches, so it is destroyed (waiting for
    /// a job in flight) before them
    std::optional<core::stage_thread> brain_thread;
    brain_placement placement;

    std::uint64_t steps_done = 0;
    core::tick world_until = 0;                      ///< the end of the step being advanced
    stage_times times;
    trial_outputs out;

    parts(std::shared_ptr<const trial_model> m, std::size_t threads);
    void set_up_cameras();
    /// A transfer function's period in ticks; throws input_error at `loc` unless it is a whole
    /// number of loop steps.
    core::tick tf_period(const std::string& name, double rate_hz, const core::source_loc& loc) const;
    /// Sends an event to the outputs, if attached: events.csv and the video's labels.
    void log(double t_ms, std::string_view source, std::string_view what, std::string_view detail);
    void advance_brain();
    void advance_world();
    /// The brain's stage as a job for its thread.
    struct brain_job {
        parts& p;
        void operator()() const { p.advance_brain(); }
    } brain_stage{*this};
};

}  // namespace neuroloop::loop
