// Building a trial: the model (brain and schedule) once, then the state's components in the order
// their channels need — the world and motor programs declare what they read, sensors and transfer
// functions then claim what they write.
#include "neuroloop/loop/trial_state.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "neuroloop/core/ranks.hpp"
#include "neuroloop/core/suggest.hpp"

#include "trial_parts.hpp"
#include "trial_sound.hpp"

namespace neuroloop::loop {

std::shared_ptr<const trial_model> build_trial(const scenario::scenario_spec& spec, const trial_options& options) {
    auto m = std::make_shared<trial_model>();
    m->spec = spec;
    m->seed = options.seed.value_or(spec.seed);
    m->step = spec.step;
    m->n_steps = static_cast<std::uint64_t>(std::llround(options.duration_s.value_or(spec.duration_s) * core::ticks_per_s / static_cast<double>(spec.step)));
    m->video = options.video && spec.video;
    const auto& ranks = core::ranks::world();  // under mpirun, this rank's share of the brain
    m->brain = brain::build_brain(spec.brain, m->seed, {ranks.rank(), ranks.size(), ranks.on_this_node()});
    if (spec.step % m->brain.dt_ticks != 0)
        throw core::input_error(spec.step_loc,
                                fmt::format("loop step {} ms is not a whole number of brain steps of {} ms", core::to_ms(spec.step), m->brain.dt_ms),
                                "step_ms a multiple of the brain's dt_ms");
    m->brain_steps_per_step = static_cast<std::uint64_t>(spec.step / m->brain.dt_ticks);
    if (m->video) m->sounds = load_sounds(spec);
    const core::tick interval = spec.trace_interval.value_or(m->brain.trace_interval);
    m->trace_period = std::max(spec.step, (interval + spec.step - 1) / spec.step * spec.step);
    return m;
}

namespace {
std::size_t brain_workers(std::size_t threads, const world::world& w) { return threads >= 2 && !w.empty() ? threads - 1 : std::max<std::size_t>(threads, 1); }
}  // namespace

trial_state::parts::parts(std::shared_ptr<const trial_model> m, std::size_t n_threads)
    : model(std::move(m)),
      world(model->spec.world, model->spec.step, model->seed, bus),
      team(brain_workers(n_threads, world)),
      threads(std::max<std::size_t>(n_threads, 1)),
      brain(model->brain, team.size(), model->brain_steps_per_step),
      spike_counts(model->brain.populations.size(), 0) {
    const auto& s = model->spec;
    if (threads >= 2 && !world.empty()) brain_thread.emplace();
    // motor programs and sensors first: transfer functions read and drive their channels
    for (const auto& p : s.motor) programs.emplace_back("motor." + p.name, motor::make_program(p, world.joint_names(p.robot), bus, 1 / core::to_s(s.step)));
    set_up_cameras();
    for (const auto& x : s.sensors) {
        const auto cam = rig->find(x.camera);
        if (!cam) throw core::input_error(x.camera_loc, fmt::format("sensor '{}': no camera '{}'", x.name, x.camera), "the name of a camera in cameras");
        sensors.emplace_back(*cam, make_sensor({x, rig->spec(*cam), bus, model->seed}));
        rig->read_by(*cam, *sensors.back().second);
    }
    if (observer && inset)
        for (auto& [cam, sensor] : sensors)
            if (cam == *inset && !inset_dvs) inset_dvs = sensor->keep_events(&inset_events);
    // a camera nothing reads (no sensor, not filmed) costs its frames for nothing
    for (std::size_t i = 0; i < rig->size(); ++i) {
        const bool sensed = std::any_of(sensors.begin(), sensors.end(), [i](const auto& x) { return x.first == i; });
        if (!sensed && i != observer && !(observer && i == inset)) rig->ignore(i);
        const bool blind = sensed && std::none_of(sensors.begin(), sensors.end(), [i](const auto& x) { return x.first == i && x.second->reads_pixels(); });
        if (blind && i != observer && !(observer && i == inset && !inset_dvs)) rig->clock_only(i);
    }
    for (const auto& t : s.transfer_functions) declare_stage_signals(t, bus);
    for (const auto& t : s.transfer_functions) {
        const auto period = tf_period(t.name, t.rate_hz, t.rate_loc);
        tfs.push_back({t.name, period, make_transfer_function({t, model->brain, bus, period})});
    }
    // every channel is declared now: the world's objects may read any of them
    world.connect(bus);
    // events are stamped with the end of the step that produced them
    const auto stamp = [this] { return core::to_ms(static_cast<core::tick>(steps_done + 1) * model->step); };
    for (const auto& [source, p] : programs)
        motor_logs.push_back([this, stamp, source = source](std::string_view what, std::string_view detail) { log(stamp(), source, what, detail); });
    tf_log = [this, stamp](const std::string& source, std::string_view what, std::string_view detail) { log(stamp(), source, what, detail); };
}

core::tick trial_state::parts::tf_period(const std::string& name, double rate_hz, const core::source_loc& loc) const {
    const core::tick step = model->step;
    const auto period = static_cast<core::tick>(std::llround(core::ticks_per_s / rate_hz));
    if (!(rate_hz > 0) || period <= 0 || period % step != 0)
        throw core::input_error(loc, fmt::format("{}: rate {} Hz is not a whole number of loop steps of {} ms", name, rate_hz, core::to_ms(step)),
                                fmt::format("a rate of 1000/(n · {}) Hz", core::to_ms(step)));
    return period;
}

void trial_state::parts::set_up_cameras() {
    const auto& spec = model->spec;
    auto cameras = spec.cameras;
    const std::string filmed = spec.video_camera.empty() ? "observer" : spec.video_camera;
    bool found = false;
    for (const auto& c : cameras) found |= c.name == filmed;
    if (!found && !spec.video_camera.empty())
        throw core::input_error(spec.video_loc, fmt::format("video.camera: no camera '{}'", filmed), "the name of a camera in cameras");
    if (!found && model->video && !world.robot_names().empty()) cameras.push_back(default_observer(world)), found = true;
    rig = std::make_unique<camera_rig>(cameras, world, spec.step);
    if (model->video && found) observer = rig->find(filmed);
    if (observer) trial_video::check_size(rig->spec(*observer), model->brain);
    // the video keeps its inset off the robot
    if (observer && !world.robot_names().empty()) rig->track(*observer, world.robot_names().front(), world);
    if (!spec.video_inset.empty()) {
        inset = rig->find(spec.video_inset);
        if (!inset) throw core::input_error(spec.video_loc, fmt::format("video.inset: no camera '{}'", spec.video_inset), "the name of a camera in cameras");
    } else {
        for (std::size_t i = 0; i < rig->size() && !inset; ++i)
            if (!rig->spec(i).robot.empty()) inset = i;
    }
    // the video reads the inset when an observer frame is delivered: it must not be drawing then
    if (observer && inset) rig->deliver_to_sensors(*inset);
}

void trial_state::parts::log(double t_ms, std::string_view source, std::string_view what, std::string_view detail) {
    if (out.rec) out.rec->event(t_ms, source, what, detail);
    if (!out.video) return;
    if (const auto warning = out.video->note(t_ms, source, what, detail)) log(t_ms, "video", "warning", *warning);
}

trial_state::trial_state(std::shared_ptr<const trial_model> model, std::size_t threads) : parts_(std::make_unique<parts>(std::move(model), threads)) {}
trial_state::~trial_state() = default;

const trial_model& trial_state::model() const { return *parts_->model; }
std::uint64_t trial_state::steps_done() const { return parts_->steps_done; }
core::tick trial_state::now() const { return static_cast<core::tick>(parts_->steps_done) * parts_->model->step; }
std::size_t trial_state::threads() const { return parts_->threads; }
brain::brain_state& trial_state::brain() { return parts_->brain; }
const brain::brain_state& trial_state::brain() const { return parts_->brain; }
core::signal_bus& trial_state::signals() { return parts_->bus; }
const core::signal_bus& trial_state::signals() const { return parts_->bus; }
const world::world& trial_state::world() const { return parts_->world; }
std::span<const std::uint64_t> trial_state::spike_counts() const { return parts_->spike_counts; }
const stage_times& trial_state::times() const { return parts_->times; }

namespace {
/// Keeps the frames of a camera watched from outside (frames are drawn into the camera's own
/// image, which the renderer overwrites while the world moves on).
class frame_keeper final : public sensor {
public:
    void deliver(core::tick t, const cv::Mat& frame, core::signal_bus&) override {
        frame.copyTo(frame_);
        taken_ = t;
    }
    cv::Mat frame_;
    core::tick taken_ = 0;
};
}  // namespace

std::size_t trial_state::watch_camera(const std::string& name) {
    auto& p = *parts_;
    if (p.steps_done > 0) throw std::logic_error("cameras are watched before the first step");
    const auto cam = p.rig->find(name);
    if (!cam) {
        std::vector<std::string> names;
        for (std::size_t i = 0; i < p.rig->size(); ++i) names.push_back(p.rig->spec(i).name);
        throw core::input_error({p.model->spec.file}, fmt::format("no camera '{}'{}", core::echo(name), core::did_you_mean(name, names)),
                                names.empty() ? "a scene with cameras" : "one of " + core::one_of(names));
    }
    for (std::size_t w = 0; w < p.watched.size(); ++w)
        if (p.watched[w].first == *cam) return w;
    auto keeper = std::make_unique<frame_keeper>();
    const auto& spec = p.rig->spec(*cam);
    keeper->frame_ = cv::Mat(spec.height, spec.width, CV_8UC3, cv::Scalar(0, 0, 0));
    p.watched.emplace_back(*cam, keeper.get());
    p.sensors.emplace_back(*cam, std::move(keeper));
    p.rig->read_by(*cam, *p.sensors.back().second);
    return p.watched.size() - 1;
}

const cv::Mat& trial_state::camera_frame(std::size_t watched) const { return static_cast<const frame_keeper*>(parts_->watched.at(watched).second)->frame_; }
core::tick trial_state::camera_frame_taken(std::size_t watched) const { return static_cast<const frame_keeper*>(parts_->watched.at(watched).second)->taken_; }

std::size_t trial_state::keep_events(const std::string& name) {
    auto& p = *parts_;
    if (p.steps_done > 0) throw std::logic_error("events are kept from before the first step");
    const auto& specs = p.model->spec.sensors;
    std::vector<std::string> names;
    for (std::size_t i = 0; i < specs.size(); ++i) {
        if (specs[i].name != name) {
            names.push_back(specs[i].name);
            continue;
        }
        for (std::size_t k = 0; k < p.kept_events.size(); ++k)
            if (p.kept_events[k].first == i) return k;
        auto log = std::make_unique<std::vector<sense::dvs_event>>();
        if (!p.sensors[i].second->keep_events(log.get()))
            throw core::input_error(specs[i].loc, fmt::format("sensor '{}' ({}) emits no events", name, specs[i].kind), "a dvs sensor");
        p.kept_events.emplace_back(i, std::move(log));
        return p.kept_events.size() - 1;
    }
    throw core::input_error({p.model->spec.file}, fmt::format("no sensor '{}'{}", core::echo(name), core::did_you_mean(name, names)),
                            names.empty() ? "a scene with sensors" : "one of " + core::one_of(names));
}

const std::vector<sense::dvs_event>& trial_state::kept_events(std::size_t kept) const { return *parts_->kept_events.at(kept).second; }

void trial_state::add_transfer_function(const std::string& name, double rate_hz, const core::source_loc& loc,
                                        const std::function<std::unique_ptr<transfer_function>()>& make) {
    if (parts_->steps_done > 0) throw std::logic_error("transfer functions are added before the first step");
    const auto period = parts_->tf_period(name, rate_hz, loc);
    parts_->tfs.push_back({name, period, make()});
}

}  // namespace neuroloop::loop
