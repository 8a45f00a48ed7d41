// The lockstep engine. One loop step k of length Δ:
//   1. advance   brain by Δ/dt steps ‖ world to t+Δ   (one job on the thread team)
//   2. check     a non-finite brain state or body ends the trial with exit 3, naming the neuron or body
//   3. record    the step's spikes → spikes.csv, raster, counts; what world objects did → events.csv
//   4. publish   what the world wrote becomes readable; cameras due render the world as it is
//                now and their sensors publish what they see
//   5. transfer  due transfer functions read it and the spikes, and write brain inputs and signals
//   6. motor     motor programs read what the transfer functions published and write joint commands
//   7. publish   what they wrote becomes readable in step k+1; due traces are sampled; the
//                observer's frame goes to the video encoder
//   8. pace      --realtime sleeps to the wall clock and counts missed deadlines
// Each stage reads only what an earlier stage published, so the result is the same for any
// number of threads. Each stage is timed into the profile that summary.json reports.
#include "neuroloop/loop/trial.hpp"

#include <chrono>
#include <filesystem>
#include <thread>

#include <fmt/chrono.h>
#include <fmt/format.h>

#include "neuroloop/brain/brain.hpp"
#include "neuroloop/core/thread_team.hpp"
#include "neuroloop/loop/sensor.hpp"
#include "neuroloop/motor/program.hpp"
#include "neuroloop/world/world.hpp"
#include "camera_rig.hpp"
#include "progress.hpp"
#include "provenance.hpp"
#include "recorder.hpp"
#include "run_directory.hpp"
#include "summary.hpp"
#include "trial_video.hpp"

namespace neuroloop::loop {

using clock_type = std::chrono::steady_clock;

namespace {
double seconds_since(clock_type::time_point t0) { return std::chrono::duration<double>(clock_type::now() - t0).count(); }

std::string default_out_dir(const std::string& scene) {
    const auto now = std::chrono::system_clock::now();
    return fmt::format("runs/{}-{:%Y%m%dT%H%M%S}Z", scene, fmt::gmtime(std::chrono::system_clock::to_time_t(now)));
}

struct scheduled_tf {
    std::string name;
    core::tick period;
    std::unique_ptr<transfer_function> fn;
};
}  // namespace

struct trial::impl {
    scenario::scenario_spec spec;
    run_options opt;
    std::uint64_t seed;
    double duration_s;
    brain::brain_model brain;
    core::signal_bus bus;
    world::world world;
    std::vector<scheduled_tf> tfs;
    std::vector<std::pair<std::string, std::unique_ptr<motor::program>>> programs;
    std::unique_ptr<camera_rig> rig;
    std::optional<std::size_t> observer, inset;
    std::vector<std::pair<std::size_t, std::unique_ptr<sensor>>> sensors;  ///< with the camera each reads
    std::uint64_t brain_steps_per_step;
    // kept here rather than in run(), so that a run ending in an exception can still say so
    // in summary.json before its outputs are closed as .part files
    std::string out_dir;
    std::optional<brain::brain_state> state_;
    std::optional<recorder> rec_;
    run_profile prof_;
    std::uint64_t done_steps_ = 0;

    impl(const scenario::scenario_spec& s, const run_options& o)
        : spec(s),
          opt(o),
          seed(o.seed.value_or(s.seed)),
          duration_s(o.duration_s.value_or(s.duration_s)),
          brain(brain::build_brain(s.brain, seed)),
          world(s.world, s.step, seed, bus) {
        if (s.step % brain.dt_ticks != 0)
            throw core::input_error(s.step_loc,
                                    fmt::format("loop step {} ms is not a whole number of brain steps of {} ms", core::to_ms(s.step), brain.dt_ms),
                                    "step_ms a multiple of the brain's dt_ms");
        brain_steps_per_step = static_cast<std::uint64_t>(s.step / brain.dt_ticks);
        // motor programs and sensors first: transfer functions read and drive their channels
        for (const auto& m : s.motor) programs.emplace_back("motor." + m.name, motor::make_program(m, world.joint_names(m.robot), bus));
        set_up_cameras();
        for (const auto& x : s.sensors) {
            const auto cam = rig->find(x.camera);
            if (!cam) throw core::input_error(x.camera_loc, fmt::format("sensor '{}': no camera '{}'", x.name, x.camera), "the name of a camera in cameras");
            sensors.emplace_back(*cam, make_sensor({x, rig->spec(*cam), bus, seed}));
        }
        for (const auto& t : s.transfer_functions) declare_stage_signals(t, bus);
        for (const auto& t : s.transfer_functions) {
            const auto period = static_cast<core::tick>(std::llround(core::ticks_per_s / t.rate_hz));
            if (period % s.step != 0)
                throw core::input_error(t.rate_loc,
                                        fmt::format("{}: rate {} Hz is not a whole number of loop steps of {} ms", t.name, t.rate_hz, core::to_ms(s.step)),
                                        fmt::format("a rate of 1000/(n · {}) Hz", core::to_ms(s.step)));
            tfs.push_back({t.name, period, make_transfer_function({t, brain, bus, period})});
        }
    }

    run_result run();

    void set_up_cameras() {
        auto cameras = spec.cameras;
        const std::string filmed = spec.video_camera.empty() ? "observer" : spec.video_camera;
        bool found = false;
        for (const auto& c : cameras) found |= c.name == filmed;
        if (!found && !spec.video_camera.empty())
            throw core::input_error(spec.video_loc, fmt::format("video.camera: no camera '{}'", filmed), "the name of a camera in cameras");
        const bool want_video = opt.video && spec.video;
        if (!found && want_video && !world.robot_names().empty()) cameras.push_back(default_observer(world)), found = true;
        rig = std::make_unique<camera_rig>(cameras, world, spec.step);
        if (want_video && found) observer = rig->find(filmed);
        if (observer) trial_video::check_size(rig->spec(*observer), brain);
        if (!spec.video_inset.empty()) {
            inset = rig->find(spec.video_inset);
            if (!inset) throw core::input_error(spec.video_loc, fmt::format("video.inset: no camera '{}'", spec.video_inset), "the name of a camera in cameras");
        } else {
            for (std::size_t i = 0; i < rig->size() && !inset; ++i)
                if (!rig->spec(i).robot.empty()) inset = i;
        }
    }
};

trial::trial(const scenario::scenario_spec& spec, const run_options& options) : impl_(std::make_unique<impl>(spec, options)) {}
trial::~trial() = default;
run_result trial::run() {
    try {
        return impl_->run();
    } catch (const std::exception& e) {
        // the outputs stay <name>.part; summary.json says why, if it can still be written
        auto& m = *impl_;
        if (m.rec_) {
            m.prof_.steps = m.done_steps_;
            m.prof_.error = e.what();
            try {
                write_summary(m.out_dir + "/summary.json", m.spec, m.brain, *m.state_, *m.rec_, m.prof_);
            } catch (const std::exception&) {
            }
            m.rec_.reset();
        }
        throw;
    }
}

std::string trial::describe() const {
    const auto& b = impl_->brain;
    std::string robots;
    for (const auto& r : impl_->world.robot_names())
        robots += fmt::format("{}{} ({} joints)", robots.empty() ? "" : ", ", r, impl_->world.joint_names(r).size());
    return fmt::format("{}: {} populations, {} neurons, {} synapses, dt {} ms, step {} ms, {} signals, {} transfer functions, "
                       "robots: {}, {} motor programs",
                       impl_->spec.name, b.populations.size(), b.n_neurons, b.synapses.size(), b.dt_ms, core::to_ms(impl_->spec.step),
                       impl_->bus.names().size(), impl_->tfs.size(), robots.empty() ? "none" : robots, impl_->programs.size());
}

const core::signal_bus& trial::signals() const { return impl_->bus; }

run_result trial::impl::run() {
    const auto t_setup = clock_type::now();
    run_result result;
    result.out_dir = opt.out_dir.empty() ? default_out_dir(spec.name) : opt.out_dir;
    prepare_run_directory(result.out_dir, opt.overwrite);
    auto inputs = record_provenance(spec, opt.command_line, result.out_dir);

    const core::tick step = spec.step;
    const auto n_steps = static_cast<std::uint64_t>(std::llround(duration_s * core::ticks_per_s / static_cast<double>(step)));
    const double duration_ms = static_cast<double>(n_steps) * core::to_ms(step);
    core::thread_team team(opt.threads);
    auto& state = state_.emplace(brain, team.size(), brain_steps_per_step);
    out_dir = result.out_dir;
    auto& rec = rec_.emplace(result.out_dir, brain, bus, duration_ms);
    progress_line progress(opt.progress);
    const core::tick trace_interval = spec.trace_interval.value_or(brain.trace_interval);
    const core::tick trace_period = std::max(step, (trace_interval + step - 1) / step * step);

    rec.event(0, "loop", "start", fmt::format("seed={} steps={}", seed, n_steps));
    rec.traces(0, state, bus);
    auto& prof = prof_;
    prof.seed = seed;
    prof.threads = team.size();
    prof.brain_steps_per_step = brain_steps_per_step;
    prof.realtime = opt.realtime;
    prof.provenance = std::move(inputs);
    for (auto& [camera, sensor] : sensors) sensor->start(result.out_dir);
    auto& done_steps = done_steps_;
    std::optional<trial_video> video;
    if (observer) {
        video.emplace(result.out_dir, *rig, *observer, inset, brain, opt.realtime);
        rec.feed(&video->strip());
    }
    const auto log = [&](double t_ms, const std::string& source, const std::string& what, const std::string& detail) {
        rec.event(t_ms, source, what, detail);
        if (video) video->note(source, what, detail);
    };
    const std::function<void()> world_step = [&] {
        const auto t0 = clock_type::now();
        world.advance(static_cast<core::tick>(done_steps + 1) * step, bus);
        prof.world_s += seconds_since(t0);
    };
    const std::function<void()> no_world;
    std::vector<motor::event_sink> motor_logs;
    for (const auto& [source, p] : programs)
        motor_logs.push_back([&, source = source](std::string_view what, std::string_view detail) {
            log(core::to_ms(static_cast<core::tick>(done_steps + 1) * step), source, std::string(what), std::string(detail));
        });
    const tf_event_sink tf_log = [&](const std::string& source, std::string_view what, std::string_view detail) {
        log(core::to_ms(static_cast<core::tick>(done_steps + 1) * step), source, std::string(what), std::string(detail));
    };
    if (opt.realtime) rig->warm_up(world);
    const double setup_s = prof.setup_s = seconds_since(t_setup);
    const auto t_run = clock_type::now();
    std::string failure;
    for (; done_steps < n_steps; ++done_steps) {
        if (opt.interrupt && opt.interrupt->load(std::memory_order_relaxed)) break;
        const core::tick t_end = static_cast<core::tick>(done_steps + 1) * step;
        auto t0 = clock_type::now();
        const std::uint64_t first = state.step;
        brain::advance(brain, state, team, brain_steps_per_step, world.empty() ? no_world : world_step);
        auto t1 = clock_type::now();
        prof.advance_s += std::chrono::duration<double>(t1 - t0).count();
        try {
            brain::check_finite(brain, state);
            if (const auto c = bus.not_finite()) throw core::numerical_error(bus.names()[*c], bus.not_finite_t_ms(), "a command or motor input is not finite");
            if (const auto& f = world.failure(); !f.empty()) {
                const auto colon = f.find(": ");
                throw core::numerical_error(f.substr(0, colon), core::to_ms(t_end), f.substr(colon + 2));
            }
        } catch (const core::numerical_error& e) {
            failure = e.what();
            ++done_steps;
            break;
        }
        rec.spikes(state, first, brain_steps_per_step);
        for (const auto& e : world.events()) log(e.t_ms, e.source, e.event, e.detail);
        world.events().clear();
        auto t2 = clock_type::now();
        prof.record_s += std::chrono::duration<double>(t2 - t1).count();
        bus.publish();
        if (rig->size()) {
            rig->capture(t_end, world);
            for (auto& [camera, sensor] : sensors)
                if (rig->fresh(camera)) sensor->process(t_end, rig->image(camera), bus);
            if (!sensors.empty()) bus.publish();
            const auto t_rendered = clock_type::now();
            prof.render_s += std::chrono::duration<double>(t_rendered - t2).count();
            t2 = t_rendered;
        }
        tf_context ctx{brain, state, bus, t_end, rec.counts(), tf_log};
        for (auto& tf : tfs)
            if (t_end % tf.period == 0) tf.fn->run(ctx);
        if (!programs.empty()) {
            bus.publish();
            for (std::size_t i = 0; i < programs.size(); ++i) programs[i].second->run(core::to_s(t_end), bus, motor_logs[i]);
        }
        bus.publish();
        auto t3 = clock_type::now();
        prof.transfer_s += std::chrono::duration<double>(t3 - t2).count();
        if (t_end % trace_period == 0) rec.traces(core::to_ms(t_end), state, bus);
        if (video) video->frame(t_end, *rig);
        // whole rows reach the disk every simulated second: a killed run keeps what it had
        if (t_end / core::ticks_per_s != (t_end - step) / core::ticks_per_s) {
            rec.flush();
            for (auto& [camera, sensor] : sensors) sensor->flush();
        }
        prof.record_s += seconds_since(t3);
        if (opt.realtime) {
            const auto deadline = t_run + std::chrono::microseconds(t_end);
            const auto now = clock_type::now();
            prof.max_lag_ms = std::max(prof.max_lag_ms, std::chrono::duration<double, std::milli>(now - deadline).count());
            if (now > deadline + std::chrono::microseconds(step)) {
                if (++prof.deadline_misses <= 10) rec.event(core::to_ms(t_end), "loop", "deadline_miss", "behind the wall clock by more than one step");
            } else {
                std::this_thread::sleep_until(deadline);
            }
        }
        progress.update(core::to_s(t_end), duration_ms / 1000, seconds_since(t_run));
    }
    const double run_s = seconds_since(t_run);
    progress.done();
    const double sim_ms = static_cast<double>(done_steps) * core::to_ms(step);
    const bool interrupted = done_steps < n_steps && failure.empty();
    if (interrupted) rec.event(sim_ms, "loop", "interrupted", "stopped by signal; outputs flushed");
    if (!failure.empty()) rec.event(sim_ms, "loop", "numerical_failure", failure);
    if (prof.deadline_misses > 10) rec.event(sim_ms, "loop", "deadline_misses", fmt::format("{} in all", prof.deadline_misses));
    rec.event(sim_ms, "loop", "end", fmt::format("{} steps", done_steps));
    // the video first: a video the disk or encoder refused fails the run, whose CSVs then stay .part
    if (video) {
        video->close();
        prof.video = {video->writer().path(), video->writer().codec(), video->writer().error(), video->writer().frames(), video->writer().dropped(), video->writer().lost()};
        if (!prof.video.error.empty()) throw io::write_error(fmt::format("cannot write {}: {}", prof.video.path, prof.video.error));
    }
    rec.finish(sim_ms);
    for (auto& [camera, sensor] : sensors) sensor->finish();
    prof.render_frames = rig->frames_rendered();

    prof.run_s = run_s;
    prof.world_ode_s = world.ode_seconds();
    prof.steps = done_steps;
    prof.interrupted = interrupted;
    prof.failure = failure;
    for (const auto& tf : tfs)
        for (const auto& m : tf.fn->metrics()) prof.metrics.emplace_back(tf.name + "." + m.name, m.value);
    write_summary(result.out_dir + "/summary.json", spec, brain, state, rec, prof);

    result.wall_s = setup_s + run_s;
    result.simulated_s = sim_ms / 1000;
    result.failure = failure;
    result.exit_code = !failure.empty() ? core::exit_numerical : interrupted ? core::exit_interrupted : core::exit_ok;
    return result;
}

}  // namespace neuroloop::loop
