// A run: the loop around step() (step.cpp) that owns the run directory — provenance, the
// recorder and the video attached as the state's outputs, rows flushed every simulated second,
// --realtime pacing, Ctrl-C, the live view between steps (--serve), and summary.json at the end,
// also when the run breaks off.
#include "neuroloop/loop/trial.hpp"

#include <chrono>
#include <ctime>
#include <thread>

#include <fmt/chrono.h>
#include <fmt/format.h>

#include "neuroloop/core/interrupt.hpp"
#include "neuroloop/core/thread_roles.hpp"
#include "neuroloop/io/report_html.hpp"
#include "neuroloop/loop/live_view.hpp"
#include "progress.hpp"
#include "ros2_bridge.hpp"
#include "provenance.hpp"
#include "run_directory.hpp"
#include "summary.hpp"
#include "neuroloop/core/interrupt.hpp"
#include "trial_parts.hpp"

namespace neuroloop::loop {

using clock_type = std::chrono::steady_clock;

namespace {
double seconds_since(clock_type::time_point t0) { return std::chrono::duration<double>(clock_type::now() - t0).count(); }

// the CPU time all of the process's threads have used (the encoder's and renderers' with the loop's)
double process_cpu_s() {
    timespec t{};
    ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::string default_out_dir(const std::string& scene) {
    const auto now = std::chrono::system_clock::now();
    return fmt::format("runs/{}-{:%Y%m%dT%H%M%S}Z", scene, fmt::gmtime(std::chrono::system_clock::to_time_t(now)));
}
}  // namespace

struct trial::impl {
    run_options opt;
    trial_state state;
    // kept here rather than in run(), so that a run ending in an exception can still say so in
    // summary.json before its outputs are closed as .part files
    std::string out_dir;
    std::optional<recorder> rec;
    std::optional<trial_video> video;
    run_profile prof;
    std::optional<progress_line> progress;
    clock_type::time_point t_run;
    double cpu_at_run = 0;
    // real-time pacing keeps step k's end at t_pace + k·Δ; it starts afresh after a pause or
    // when the live view switches it on
    clock_type::time_point t_pace;
    bool paced = false;
    bool prompt = false;  ///< the loop's thread is scheduled promptly (thread_roles.hpp) while paced
    std::string failure;
    bool finished = false, stopped = false;
    live_view* live = nullptr;
    std::unique_ptr<ros2_bridge> ros2;

    impl(const scenario::scenario_spec& s, const run_options& o)
        : opt(o),
          state(build_trial(s, {o.duration_s, o.seed, o.video}), o.threads) {
        // before the traced signals are chosen: its command channels are outputs the wiring shows
        if (s.ros2) ros2 = std::make_unique<ros2_bridge>(*s.ros2, state);
        recorder::traced_signals(state.model().spec, state.signals());  // a pattern that matches nothing is bad input now, not at the start
    }

    void start(run_log* log);
    bool advance();
    run_result finish();
    void pace(core::tick t_end);
    void fill_profile();
    /// Writes summary.json with the error, if it can, and leaves the outputs as .part files.
    void abandon(const std::exception& e);
    template <typename F>
    auto guarded(F&& f) {
        try {
            return f();
        } catch (const std::exception& e) {
            abandon(e);
            throw;
        }
    }
};

trial::trial(const scenario::scenario_spec& spec, const run_options& options) : impl_(std::make_unique<impl>(spec, options)) {}
trial::~trial() = default;


run_result trial::run() {
    return impl_->guarded([&] {
        impl_->start(nullptr);
        while (impl_->advance()) {
        }
        return impl_->finish();
    });
}

void trial::start(run_log* log) {
    impl_->guarded([&] { impl_->start(log); });
}

void trial::watch(live_view& view) {
    if (started()) throw std::logic_error("a trial is watched from before its start");
    impl_->live = &view;
}

bool trial::advance() {
    return impl_->guarded([&] { return impl_->advance(); });
}

run_result trial::finish() {
    return impl_->guarded([&] { return impl_->finish(); });
}

bool trial::started() const { return impl_->rec.has_value() || impl_->finished; }
bool trial::finished() const { return impl_->finished; }
const std::string& trial::failure() const { return impl_->failure; }
trial_state& trial::state() { return impl_->state; }
const trial_state& trial::state() const { return impl_->state; }
const std::string& trial::out_dir() const { return impl_->out_dir; }

void trial::impl::abandon(const std::exception& e) {
    if (!rec) return;
    fill_profile();
    prof.error = e.what();
    try {
        write_summary(out_dir + "/summary.json", state, *rec, prof);
    } catch (const std::exception&) {
    }
    state.engine().out = {};
    video.reset();
    rec.reset();
    finished = true;
    try {
        io::write_run_report(out_dir);  // says how the run broke off, with the events it had
    } catch (const std::exception&) {
    }
}

std::string trial::describe() const {
    const auto& p = impl_->state.engine();
    const auto& b = p.model->brain;
    std::string robots;
    for (const auto& r : p.world.robot_names()) robots += fmt::format("{}{} ({} joints)", robots.empty() ? "" : ", ", r, p.world.joint_names(r).size());
    return fmt::format("{}: {} populations, {} neurons, {} synapses, dt {} ms, step {} ms, {} signals, {} transfer functions, "
                       "robots: {}, {} motor programs",
                       p.model->spec.name, b.populations.size(), b.n_neurons, b.synapses.size(), b.dt_ms, core::to_ms(p.model->step),
                       p.bus.names().size(), p.tfs.size(), robots.empty() ? "none" : robots, p.programs.size());
}

const core::signal_bus& trial::signals() const { return impl_->state.signals(); }

void trial::impl::fill_profile() {
    auto& p = state.engine();
    prof.steps = p.steps_done;
    prof.stages = p.times;
    prof.stages.render_sensors = p.rig->render_seconds(0), prof.stages.render_filmed = p.rig->render_seconds(1);
    prof.stages.render = prof.stages.render_sensors + prof.stages.render_filmed;
    prof.stages.sense_read = p.rig->reading_seconds();
    prof.world_ode_s = p.world.ode_seconds();
    prof.render_frames = p.rig->frames_rendered();
    prof.filmed_skipped = p.rig->filmed_skipped();
    if (ros2) prof.ros2 = ros2->counts();
    if (video) prof.encode_s = video->writer().encode_seconds();
}

void trial::impl::pace(core::tick t_end) {
    if (!paced) t_pace = clock_type::now() - std::chrono::microseconds(t_end - state.model().step), paced = true;
    const auto deadline = t_pace + std::chrono::microseconds(t_end);
    const auto now = clock_type::now();
    const double lag_ms = std::chrono::duration<double, std::milli>(now - deadline).count();
    prof.max_lag_ms = std::max(prof.max_lag_ms, lag_ms);
    prof.lag.add(lag_ms);
    const bool behind = lag_ms > realtime_lag::bound_ms;
    // said once: a loaded machine would otherwise fill events.csv
    if (behind && !prof.fell_behind)
        rec->event(core::to_ms(t_end), "loop", "behind_real_time",
                   fmt::format("{:.1f} ms behind the wall clock (the bound is {} ms): while behind, filmed frames are dropped; sensor frames never are",
                               lag_ms, realtime_lag::bound_ms));
    prof.fell_behind |= behind;
    state.engine().rig->hold_filming(behind);
    if (now > deadline + std::chrono::microseconds(state.model().step)) ++prof.deadline_misses;
    else std::this_thread::sleep_until(deadline);
}

void trial::impl::start(run_log* log) {
    if (rec || finished) throw std::logic_error("the trial was started already");
    const auto t_setup = clock_type::now();
    auto& p = state.engine();
    const auto& m = *p.model;
    out_dir = opt.out_dir.empty() ? default_out_dir(m.spec.name) : opt.out_dir;
    prepare_run_directory(out_dir, opt.overwrite);
    prof.provenance = record_provenance(m.spec, opt.command_line, out_dir);
    // chosen now, so that signals added after the build (Python transfer functions) are recorded too
    rec.emplace(out_dir, m.brain, p.bus, recorder::traced_signals(m.spec, p.bus), m.duration_ms());
    rec->keep(log);
    if (live) rec->tell(live);
    if (p.observer) {
        video.emplace(out_dir, *p.rig, *p.observer, p.inset, m.brain, m.sounds, opt.realtime, p.threads > 1);
        rec->feed(&video->strip());
    }
    p.out = {&*rec, video ? &*video : nullptr};
    for (auto& [camera, sensor] : p.sensors) sensor->start(out_dir);
    prof.seed = m.seed;
    prof.threads = p.threads;
    prof.brain_steps_per_step = m.brain_steps_per_step;
    prof.realtime = opt.realtime;
    rec->event(0, "loop", "start", fmt::format("seed={} steps={}", m.seed, m.n_steps));
    rec->traces(0, p.brain, p.bus);
    progress.emplace(opt.progress);
    p.rig->warm_up(p.world);
    prof.setup_s = seconds_since(t_setup);
    t_run = t_pace = clock_type::now();
    cpu_at_run = process_cpu_s();
    paced = true;
}

bool trial::impl::advance() {
    if (!rec) throw std::logic_error(finished ? "the trial is over" : "the trial was not started");
    auto& p = state.engine();
    const auto& m = *p.model;
    if (p.steps_done >= m.n_steps || !failure.empty()) return false;
    // a signal may also come from another rank's report (brain::report_to_first), which sets only the pending signal
    if (opt.interrupt && (opt.interrupt->load(std::memory_order_relaxed) || core::pending_signal().load(std::memory_order_relaxed) != 0)) return false;
    if (auto f = step(state)) {
        failure = std::move(*f);
        return false;
    }
    const core::tick t_end = state.now();
    // whole rows reach the disk every simulated second: a killed run keeps what it had
    if (t_end / core::ticks_per_s != (t_end - m.step) / core::ticks_per_s) {
        rec->flush();
        for (auto& [camera, sensor] : p.sensors) sensor->flush();
    }
    if (ros2) ros2->between_steps(state);
    const bool pacing = live ? live->realtime() : opt.realtime;
    if (pacing != prompt) {
        // a paced step is late by however long its thread waits for a core once woken: on
        // cores shared with a browser, the encoder and the renderers, that is the lag's tail
        prompt = pacing;
        prompt ? (void)core::run_this_thread_promptly() : core::run_this_thread_plainly();
    }
    p.rig->film_without_waiting(pacing);
    if (pacing) pace(t_end);
    else paced = false, p.rig->hold_filming(false);
    progress->update(core::to_s(t_end), m.duration_ms() / 1000, seconds_since(t_run));
    if (live) switch (live->between_steps(state, prof.lag)) {
        case live_view::verdict::stop: return stopped = true, false;
        case live_view::verdict::held: paced = false; break;
        case live_view::verdict::go: break;
    }
    return p.steps_done < m.n_steps;
}

run_result trial::impl::finish() {
    if (!rec) throw std::logic_error(finished ? "the trial is over" : "the trial was not started");
    if (prompt) core::run_this_thread_plainly(), prompt = false;  // what follows (figures, exports) is not paced
    auto& p = state.engine();
    const auto& m = *p.model;
    if (failure.empty()) finish_frames(state);
    if (live) {
        live->finish();
        prof.live = live->stats();
        prof.live->stopped = stopped && p.steps_done < m.n_steps;
    }
    progress->done();
    const double sim_ms = core::to_ms(state.now());
    prof.stopped = prof.live && prof.live->stopped;
    prof.interrupted = p.steps_done < m.n_steps && failure.empty() && !prof.stopped;
    prof.failure = failure;
    if (prof.stopped) rec->event(sim_ms, "loop", "stopped", "stopped from the live page; outputs flushed");
    if (prof.interrupted) rec->event(sim_ms, "loop", "interrupted", opt.interrupt && (opt.interrupt->load() || core::pending_signal().load() != 0) ? "stopped by signal; outputs flushed" : "ended before its duration; outputs flushed");
    if (!failure.empty()) rec->event(sim_ms, "loop", "numerical_failure", failure);
    rec->event(sim_ms, "loop", "end", fmt::format("{} steps", p.steps_done));
    // the video first: a video the disk or encoder refused fails the run, whose CSVs then stay .part
    if (video) {
        video->close();
        const auto& w = video->writer();
        prof.video = {w.path(), w.codec(), w.error(), w.frames(), w.dropped(), w.lost(), video->start_s(), video->has_sound(), video->sound_seconds()};
        if (!prof.video.error.empty()) throw io::write_error(fmt::format("cannot write {}: {}", prof.video.path, prof.video.error));
    }
    // the run ends when its video is written: the encoder's backlog is the run's work too
    prof.run_s = seconds_since(t_run);
    prof.run_cpu_s = process_cpu_s() - cpu_at_run;
    if (prof.live) prof.run_s -= prof.live->paused_s;  // the loop's own time: a held loop does no work
    rec->finish(sim_ms);
    for (auto& [camera, sensor] : p.sensors) sensor->finish();
    fill_profile();
    for (const auto& tf : p.tfs)
        for (const auto& x : tf.fn->metrics()) prof.metrics.emplace_back(tf.name + "." + x.name, x.value);
    write_summary(out_dir + "/summary.json", state, *rec, prof);
    io::write_run_report(out_dir);  // last: it shows the files above
    p.out = {};
    video.reset();
    rec.reset();
    finished = true;

    run_result result;
    result.out_dir = out_dir;
    result.wall_s = prof.setup_s + prof.run_s;
    result.simulated_s = sim_ms / 1000;
    result.failure = failure;
    // a run stopped from the page ended as asked: exit 0, and summary.json says "stopped"
    result.exit_code = !failure.empty() ? core::exit_numerical : prof.interrupted ? core::exit_interrupted : core::exit_ok;
    return result;
}

}  // namespace neuroloop::loop
