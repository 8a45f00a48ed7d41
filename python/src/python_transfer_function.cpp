#include "python_transfer_function.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <pybind11/numpy.h>

#include "neuroloop/brain/brain.hpp"
#include "neuroloop/core/suggest.hpp"
#include "frames.hpp"

namespace neuroloop::python {

namespace {

std::size_t population_named(const brain::brain_model& b, const std::string& name, const core::source_loc& loc, const std::string& tf) {
    std::vector<std::string> names;
    for (std::size_t p = 0; p < b.populations.size(); ++p) {
        if (b.populations[p].name == name) return p;
        names.push_back(b.populations[p].name);
    }
    throw core::input_error(loc, fmt::format("{}: no population '{}'{}", tf, core::echo(name), core::did_you_mean(name, names)),
                            names.empty() ? "a brain with populations" : "one of " + core::one_of(names));
}

}  // namespace

python_transfer_function::python_transfer_function(py::function fn, loop::trial_state& s, const std::string& name, double rate_hz,
                                                   const std::vector<std::string>& reads, const std::vector<std::string>& writes,
                                                   const core::source_loc& loc)
    : fn_(std::move(fn)), state_(s), name_(name) {
    // declared on a copy of the wiring first: a function refused for one of its names leaves
    // the trial's wiring as it was
    core::signal_bus trial_copy = s.signals();
    declare(trial_copy, reads, writes, rate_hz, loc, false);
    declare(s.signals(), reads, writes, rate_hz, loc, true);
}

void python_transfer_function::declare(core::signal_bus& bus, const std::vector<std::string>& reads, const std::vector<std::string>& writes,
                                       double rate_hz, const core::source_loc& loc, bool watch) {
    const auto& b = state_.model().brain;
    const auto& name = name_;
    in_.clear(), out_.clear();
    // cameras and event logs first: an unknown one is refused before anything is declared
    std::vector<std::size_t> kept;
    if (watch)
        for (const auto& r : reads) {
            if (r.starts_with("camera.")) kept.push_back(state_.watch_camera(r.substr(7)));
            if (r.starts_with("events.")) kept.push_back(state_.keep_events(r.substr(7)));
        }
    const auto next_kept = [&] { return kept[static_cast<std::size_t>(std::count_if(in_.begin(), in_.end(), [](const auto& x) { return x.what == tf_input::camera || x.what == tf_input::events; }))]; };
    const auto who = bus.declare_component(name, loc, rate_hz);
    for (const auto& r : reads) {
        tf_input in;
        if (r.starts_with("spikes.")) {
            in.what = tf_input::spikes, in.index = population_named(b, r.substr(7), loc, name);
        } else if (r.starts_with("camera.")) {
            in.what = tf_input::camera;
            if (watch) in.index = next_kept();
        } else if (r.starts_with("events.")) {
            in.what = tf_input::events;
            if (watch) in.index = next_kept();
        } else {
            // a signal read must exist: a misspelt name would otherwise read a channel no one writes
            if (!bus.find(r))
                throw core::input_error(loc, fmt::format("{}: no signal '{}'{}", name, core::echo(r), core::did_you_mean(r, bus.names())),
                                        "a signal of the trial (Trial.signals), spikes.<population>, camera.<name> or events.<sensor>");
            in.index = bus.declare_input(r, who, 0, loc);
        }
        in_.push_back(in);
    }
    for (const auto& w : writes) {
        tf_output out;
        if (w.starts_with("brain.")) {
            const auto dot = w.find('.', 6);
            if (dot == std::string::npos)
                throw core::input_error(loc, fmt::format("{}: '{}' names no state column", name, core::echo(w)), "brain.<population>.<column>, e.g. brain.led.rate_hz");
            out.what = tf_output::brain_column, out.index = population_named(b, w.substr(6, dot - 6), loc, name), out.column = w.substr(dot + 1);
            if (!brain::find_column(b, state_.brain(), out.index, out.column))
                throw core::input_error(loc, fmt::format("{}: population '{}' has no state column '{}'", name, b.populations[out.index].name, core::echo(out.column)),
                                        "a column of its neuron model, e.g. rate_hz of a Poisson source");
        } else {
            out.index = bus.declare_output(w, who, 0, loc);
        }
        out_.push_back(out);
    }
}

python_transfer_function::~python_transfer_function() {
    // the trial may be destroyed while Python does not hold the lock (a run broken off)
    py::gil_scoped_acquire gil;
    fn_ = py::function();
}

void python_transfer_function::run(loop::tf_context& c) {
    py::gil_scoped_acquire gil;
    py::tuple args(in_.size() + 1);
    args[0] = py::float_(core::to_s(c.now));
    for (std::size_t k = 0; k < in_.size(); ++k) {
        auto& in = in_[k];
        switch (in.what) {
        case tf_input::signal: args[k + 1] = py::float_(c.signals.read(in.index)); break;
        case tf_input::spikes:
            args[k + 1] = py::int_(c.spike_counts[in.index] - in.last_count);
            in.last_count = c.spike_counts[in.index];
            break;
        case tf_input::camera: args[k + 1] = rgb_array(state_.camera_frame(in.index)); break;
        case tf_input::events: {
            const auto& log = state_.kept_events(in.index);
            args[k + 1] = events_array(log, in.last_count);
            in.last_count = log.size();
            break;
        }
        }
    }
    const py::object result = fn_(*args);
    if (out_.empty() || result.is_none()) return;
    if (out_.size() == 1) return write(c, out_[0], result);
    const auto values = py::reinterpret_borrow<py::sequence>(result);
    if (!py::isinstance<py::sequence>(result) || py::len(values) != out_.size())
        throw py::value_error(fmt::format("transfer function '{}' writes {} outputs: it must return a sequence of {} values (or None)", name_, out_.size(), out_.size()));
    for (std::size_t k = 0; k < out_.size(); ++k) write(c, out_[k], values[k]);
}

void python_transfer_function::write(loop::tf_context& c, const tf_output& out, py::handle value) {
    if (value.is_none()) return;
    if (out.what == tf_output::signal) return c.signals.write(out.index, value.cast<double>());
    auto& col = *brain::find_column(c.brain, c.state, out.index, out.column);
    if (py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value)) return std::fill(col.begin(), col.end(), value.cast<double>());
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
    if (!a || a.ndim() != 1 || static_cast<std::size_t>(a.shape(0)) != col.size())
        throw py::value_error(fmt::format("transfer function '{}': a value for {} must be a number or {} numbers, one per neuron", name_, out.column, col.size()));
    std::copy(a.data(), a.data() + col.size(), col.begin());
}

}  // namespace neuroloop::python
