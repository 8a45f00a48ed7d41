#pragma once
// Everything about a trial that changes as it runs (as MuJoCo's mjData): the brain's state, the
// signals, the world, the components, the threads. step() advances it by one loop step along
// the model's schedule; tests and bindings step it and read it directly.
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>

#include <opencv2/core/mat.hpp>

#include "neuroloop/brain/brain_state.hpp"
#include "neuroloop/core/signal_bus.hpp"
#include "neuroloop/loop/trial_model.hpp"
#include "neuroloop/sense/dvs_emulator.hpp"
#include "neuroloop/world/world.hpp"

namespace neuroloop::loop {

class transfer_function;

/// Wall seconds spent in each stage so far. Stages that run at once overlap: `advance` is the
/// wall time of brain ‖ world ‖ render together; `render` is the renderer thread's drawing,
/// `take` the loop thread's copying of what cameras will draw.
struct stage_times {
    double advance = 0, brain = 0, world = 0, render = 0, sense = 0, record = 0, transfer = 0, motor = 0, video = 0, take = 0;
    double render_sensors = 0, render_filmed = 0;  ///< render, per renderer thread: frames sensors read, frames only filmed
    double sense_read = 0;  ///< the sensors reading their frames (sensor::read), mostly on the sensors' renderer thread
};

class trial_state {
public:
    /// Builds the world and every component of the scene; throws core::input_error with the
    /// scene location. With threads ≥ 2 and a world, the loop's thread steps the world while
    /// threads − 1 brain partitions advance beside it; the results do not depend on it.
    trial_state(std::shared_ptr<const trial_model> model, std::size_t threads);
    ~trial_state();
    trial_state(const trial_state&) = delete;
    trial_state& operator=(const trial_state&) = delete;

    const trial_model& model() const;
    std::uint64_t steps_done() const;
    core::tick now() const;  ///< simulated time at the end of the last step
    std::size_t threads() const;

    brain::brain_state& brain();
    const brain::brain_state& brain() const;
    core::signal_bus& signals();
    const core::signal_bus& signals() const;
    const world::world& world() const;
    /// Spikes so far, per population.
    std::span<const std::uint64_t> spike_counts() const;
    const stage_times& times() const;

    /// Keeps a copy of each frame camera `name` delivers, from the first step on (before it), as a
    /// sensor reading it would: a camera nothing in the scene reads is then rendered too. Returns
    /// its index for camera_frame(); throws input_error when there is no camera of that name.
    std::size_t watch_camera(const std::string& name);
    /// The last frame a watched camera delivered (8-bit BGR; black before the first), and when
    /// it was taken.
    const cv::Mat& camera_frame(std::size_t watched) const;
    core::tick camera_frame_taken(std::size_t watched) const;

    /// Keeps every event sensor `name` emits (a dvs), from the first step on (before it);
    /// returns its index for kept_events(); throws input_error for a sensor that emits none.
    std::size_t keep_events(const std::string& sensor);
    const std::vector<sense::dvs_event>& kept_events(std::size_t kept) const;

    /// Adds a transfer function made outside the scene (the Python module's) after the scene's,
    /// before the first step: throws input_error at `loc` when its rate is not a whole number of
    /// loop steps, else calls `make`, which declares what it reads and writes on signals().
    void add_transfer_function(const std::string& name, double rate_hz, const core::source_loc& loc,
                               const std::function<std::unique_ptr<transfer_function>()>& make);

    /// The components, for the engine's own stages (src/loop).
    struct parts;
    parts& engine() { return *parts_; }
    const parts& engine() const { return *parts_; }

private:
    std::unique_ptr<parts> parts_;
};

/// Advances the state by one loop step: brain ‖ world ‖ rendering, then checks, records, senses,
/// transfers and drives the motors (src/loop/step.cpp says the schedule). A numerical blow-up
/// comes back as its message (the state holds the failed step); anything else throws.
std::optional<std::string> step(trial_state& s);

/// Renders and senses what the cameras took but step() has not delivered yet (frames reach
/// their sensors after a latency, filmed frames when the next is taken): the end of a trial.
void finish_frames(trial_state& s);

}  // namespace neuroloop::loop
