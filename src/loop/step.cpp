// The step. Loop step k ends at t = (k+1)·Δ and runs these stages, each timed:
//   1. advance   brain by Δ/dt steps ‖ world to t ‖ the renderers draw what cameras took and
//                the sensors read their frames as soon as they are drawn (with one thread, one
//                after the other; the results are the same). Frames a sensor reads are
//                delivered at the end of this stage once their latency is up (their frame
//                period, at most 5 ms, at least this one step); frames only filmed keep drawing
//                over the steps to their camera's next frame
//   2. check     a non-finite brain state, body or command ends the trial, naming the neuron,
//                body or channel (exit 3)
//   3. record    the step's spikes → counts, spikes.csv, raster; what world objects did → events.csv
//   4. sense     sensors write what they read in the frames delivered in 1: a camera's picture
//                reaches the brain after its latency, as a real camera's does
//   5. transfer  what 1 and 4 wrote is published; due transfer functions read it and the spikes,
//                and write brain inputs and signals
//   6. motor     motor programs read what transfer functions published and write joint commands,
//                published for step k+1
//   7. take      cameras due at t copy what they will draw (the world's visuals, their poses),
//                so that the renderer draws them while the world moves on; the filmed frames
//                they replace are delivered
//   8. video     due traces are sampled; a delivered observer frame goes to the encoder
// Every stage reads only what an earlier stage or step published, and each parallel part of 1
// writes what no other part reads, so results are byte-identical for any number of threads.
#include <chrono>

#include "neuroloop/brain/brain.hpp"
#include "neuroloop/brain/rank_exchange.hpp"
#include "trial_parts.hpp"

namespace neuroloop::loop {

namespace {
using clock_type = std::chrono::steady_clock;

/// Adds the wall time of its scope to a stage's total.
class timed {
public:
    explicit timed(double& total) : total_(total), t0_(clock_type::now()) {}
    ~timed() { total_ += std::chrono::duration<double>(clock_type::now() - t0_).count(); }

private:
    double& total_;
    clock_type::time_point t0_;
};

void advance(trial_state::parts& p) {
    timed all(p.times.advance);
    p.world_until = static_cast<core::tick>(p.steps_done + 1) * p.model->step;
    const bool cameras = p.rig->size() > 0;
    if (cameras) p.rig->begin_render();
    if (cameras && p.threads == 1) p.rig->wait_for_drawing();
    // the world on this thread: it is the longest stage of a closed loop, and the serial stages
    // follow it here without waiting for a thread to be woken; the brain beside it, or before it
    // when that is faster (brain_placement.hpp)
    const bool drawing = cameras && p.rig->sensors_drawing();
    const bool beside = p.brain_thread && p.placement.beside(drawing);
    const auto t0 = clock_type::now();
    if (beside) p.brain_thread->start(p.brain_stage);
    else p.advance_brain();
    const auto t1 = clock_type::now();
    if (!p.world.empty()) p.advance_world();
    const auto t2 = clock_type::now();
    if (beside) p.brain_thread->finish();
    p.placement.note(drawing, std::chrono::duration<double>((t1 - t0) + (clock_type::now() - t2)).count());
    if (cameras) p.rig->finish_render(p.world_until);
}

std::optional<std::string> check(trial_state::parts& p) {
    try {
        brain::check_finite(p.model->brain, p.brain);
        if (const auto c = p.bus.not_finite()) throw core::numerical_error(p.bus.names()[*c], p.bus.not_finite_t_ms(), "a command or motor input is not finite");
        if (const auto& f = p.world.failure(); !f.empty()) {
            const auto colon = f.find(": ");
            throw core::numerical_error(f.substr(0, colon), core::to_ms(p.world_until), f.substr(colon + 2));
        }
    } catch (const core::numerical_error& e) {
        return e.what();
    }
    return std::nullopt;
}

void record(trial_state::parts& p, std::uint64_t first_brain_step) {
    timed t(p.times.record);
    const auto& m = *p.model;
    brain::for_each_spike(p.brain, first_brain_step, m.brain_steps_per_step, [&](const brain::spike& sp) {
        ++p.spike_counts[m.brain.population_of(sp.neuron)];
        if (p.out.rec) p.out.rec->spike(sp);
    });
    for (const auto& e : p.world.events()) p.log(e.t_ms, e.source, e.event, e.detail);
    p.world.events().clear();
}

void sense(trial_state::parts& p) {
    timed t(p.times.sense);
    for (auto& [camera, sensor] : p.sensors)
        if (p.rig->delivered(camera)) sensor->deliver(p.rig->delivered_at(camera), p.rig->image(camera), p.bus);
}

void transfer(trial_state::parts& p) {
    timed t(p.times.transfer);
    p.bus.publish();
    tf_context ctx{p.model->brain, p.brain, p.bus, p.world_until, p.spike_counts, p.tf_log};
    for (auto& tf : p.tfs)
        if (p.world_until % tf.period == 0) tf.fn->run(ctx);
}

void motor(trial_state::parts& p) {
    timed t(p.times.motor);
    if (!p.programs.empty()) {
        p.bus.publish();
        for (std::size_t i = 0; i < p.programs.size(); ++i) p.programs[i].second->run(core::to_s(p.world_until), p.bus, p.motor_logs[i]);
    }
    p.bus.publish();
}

void take(trial_state::parts& p) {
    if (!p.rig->size()) return;
    timed t(p.times.take);
    p.rig->take(p.world_until, p.world);
}

/// A delivered observer frame to the encoder, with the inset DVS's events since the last one.
void film(trial_state::parts& p) {
    if (!p.observer || !p.rig->delivered(*p.observer)) return;
    if (p.out.video) p.out.video->frame(p.rig->delivered_at(*p.observer), *p.rig, p.inset_dvs ? &p.inset_events : nullptr);
    p.inset_events.clear();
}

void video(trial_state::parts& p) {
    timed t(p.times.video);
    if (p.out.rec && p.world_until % p.model->trace_period == 0) p.out.rec->traces(core::to_ms(p.world_until), p.brain, p.bus);
    film(p);
}
}  // namespace

void trial_state::parts::advance_brain() {
    timed t(times.brain);
    // on several ranks the others advance their neurons alongside, told here with the inputs
    if (brain.exchange) brain::command_ranks(model->brain, brain, model->brain_steps_per_step);
    brain::advance(model->brain, brain, team, model->brain_steps_per_step);
    if (brain.exchange) brain::report_to_first(model->brain, brain);
}

void trial_state::parts::advance_world() {
    timed t(times.world);
    world.advance(world_until, bus);
}

std::optional<std::string> step(trial_state& s) {
    auto& p = s.engine();
    const std::uint64_t first_brain_step = p.brain.step;
    advance(p);
    if (auto failure = check(p)) {
        ++p.steps_done;
        return failure;
    }
    record(p, first_brain_step);
    sense(p);
    transfer(p);
    motor(p);
    take(p);
    video(p);
    ++p.steps_done;
    return std::nullopt;
}

void finish_frames(trial_state& s) {
    auto& p = s.engine();
    if (!p.rig->size()) return;
    p.rig->begin_render();
    p.rig->finish_all();
    sense(p);
    film(p);
}

}  // namespace neuroloop::loop
