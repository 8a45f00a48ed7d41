// The `neuroloop._neuroloop` extension: a trial built from a scene, stepped with the GIL
// released, its records and signals read as arrays, and Python transfer functions added to its
// stage plan. python/neuroloop/ wraps it in the documented Python API.
#include <algorithm>
#include <atomic>
#include <map>
#include <memory>
#include <thread>
#include <tuple>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "frames.hpp"
#include "neuroloop/brain/brain.hpp"
#include "neuroloop/brain/model_info.hpp"
#include "neuroloop/core/suggest.hpp"
#include "neuroloop/core/wiring.hpp"
#include "neuroloop/loop/trial.hpp"
#include "neuroloop/scenario/scenario.hpp"
#include "python_transfer_function.hpp"

namespace py = pybind11;

namespace neuroloop::python {

namespace {

template <typename T>
py::array_t<T> array_of(const std::vector<T>& v) {
    py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
}

/// A trial, its in-memory records, and the component that owns what Python writes between steps.
class trial_handle {
public:
    trial_handle(const scenario::scenario_spec& spec, const loop::run_options& o) : trial_(spec, with_interrupt(o)) {}
    ~trial_handle() {
        if (trial_.started() && !trial_.finished()) {
            py::gil_scoped_release r;
            try {
                trial_.finish();
            } catch (const std::exception&) {
                // the outputs stay .part files, as after any failed run
            }
        }
    }

    void start() {
        if (!trial_.started()) trial_.start(&log_);
    }

    /// Advances up to n steps (fewer when the trial ends); Ctrl-C interrupts between steps.
    std::uint64_t step(std::uint64_t n) {
        not_stepping();
        if (trial_.finished()) throw std::logic_error(error_.empty() ? "the trial is closed" : "the trial was ended by an error in a step: " + error_);
        start();
        auto& s = trial_.state();
        const std::uint64_t before = s.steps_done();
        stepping_ = true;
        const struct done_stepping {
            bool& flag;
            ~done_stepping() { flag = false; }
        } guard{stepping_};
        try {
            for (std::uint64_t done = 0; done < n && !trial_.finished();) {
                const std::uint64_t chunk = std::min<std::uint64_t>(n - done, 1000);
                bool more = true;
                {
                    py::gil_scoped_release r;
                    for (std::uint64_t k = 0; k < chunk && (more = trial_.advance()); ++k) {
                    }
                }
                done += chunk;
                if (PyErr_CheckSignals() != 0) throw py::error_already_set();
                if (!more) break;
            }
        } catch (const std::exception& e) {
            // an error inside a step ended the trial (its summary says why): its failure from now
            // on; Ctrl-C between steps leaves the trial to go on or be closed
            if (trial_.finished()) error_ = std::string(e.what()).substr(0, std::string_view(e.what()).find('\n'));  // without pybind11's traceback
            throw;
        }
        return s.steps_done() - before;
    }

    const std::string& error() const { return error_; }

    py::dict finish() {
        not_stepping();
        start();
        loop::run_result r;
        {
            py::gil_scoped_release g;
            r = trial_.finish();
        }
        py::dict d;
        d["exit_code"] = r.exit_code, d["out_dir"] = r.out_dir, d["wall_s"] = r.wall_s, d["simulated_s"] = r.simulated_s, d["failure"] = r.failure;
        return d;
    }

    std::size_t signal(const std::string& name) const {
        const auto& bus = trial_.state().signals();
        if (const auto i = bus.find(name)) return *i;
        throw py::key_error(fmt::format("no signal '{}'{}", name, core::did_you_mean(name, bus.names())));
    }

    /// Writes a channel between steps; Python becomes its writer unless another component is.
    void set_signal(const std::string& name, double value) {
        not_stepping();
        auto& bus = trial_.state().signals();
        auto i = bus.find(name);
        if (!i && trial_.started()) throw py::key_error(fmt::format("no signal '{}'{}: new channels are made before the first step", name, core::did_you_mean(name, bus.names())));
        if (!python_) python_ = bus.declare_component("python", {"python"});
        if (!i || bus.writer(*i) != python_) i = bus.declare_output(name, *python_);
        bus.set(*i, value);
    }

    void add_transfer(py::function fn, const std::string& name, double rate_hz, const std::vector<std::string>& reads, const std::vector<std::string>& writes,
                      const std::string& file, int line) {
        if (trial_.started()) throw std::logic_error("transfer functions are added before the trial's first step");
        const core::source_loc loc{file, line, 1};
        auto& s = trial_.state();
        s.add_transfer_function(name, rate_hz, loc, [&] { return std::make_unique<python_transfer_function>(std::move(fn), s, name, rate_hz, reads, writes, loc); });
    }

    loop::trial& trial() { return trial_; }
    const loop::run_log& log() const { return log_; }

private:
    // a transfer function runs inside a step: what it returns is its output
    void not_stepping() const {
        if (stepping_) throw std::logic_error("the trial is stepping: a transfer function returns its outputs instead");
    }
    loop::run_options with_interrupt(loop::run_options o) {
        o.interrupt = &interrupt_;
        return o;
    }

    std::atomic<bool> interrupt_{false};
    loop::run_log log_;
    loop::trial trial_;
    std::optional<core::signal_bus::component> python_;
    bool stepping_ = false;
    std::string error_;  ///< what an exception inside a step said, which ended the trial
};

/// An explicit projection's pairs given as arrays (pre, post, weight, delay_ms), as the PyNN
/// backend hands over what PyNN's connectors drew: a million pairs are not worth a YAML text.
using pair_arrays = std::tuple<py::array_t<std::uint32_t>, py::array_t<std::uint32_t>, py::array_t<double>, py::array_t<double>>;

void fill_pairs(brain::brain_spec& brain, const std::map<std::string, pair_arrays>& given) {
    for (const auto& [name, arrays] : given) {
        const auto it = std::find_if(brain.projections.begin(), brain.projections.end(), [&](const auto& p) { return p.name == name; });
        if (it == brain.projections.end() || it->rule != brain::connect_rule::explicit_list || !it->pairs.empty())
            throw py::value_error(fmt::format("pairs for '{}', which is no explicit projection with `pairs: []`", name));
        const auto& [pre, post, weight, delay] = arrays;
        const auto n = static_cast<std::size_t>(pre.size());
        if (static_cast<std::size_t>(post.size()) != n || static_cast<std::size_t>(weight.size()) != n || static_cast<std::size_t>(delay.size()) != n)
            throw py::value_error(fmt::format("pairs for '{}' of unequal lengths", name));
        const auto i = pre.unchecked<1>();
        const auto j = post.unchecked<1>();
        const auto w = weight.unchecked<1>();
        const auto d = delay.unchecked<1>();
        it->pairs.resize(n), it->pair_weight.resize(n), it->pair_delay_ms.resize(n);
        for (std::size_t k = 0; k < n; ++k) {
            const auto kk = static_cast<py::ssize_t>(k);
            it->pairs[k] = {i(kk), j(kk)};
            it->pair_weight[k] = w(kk), it->pair_delay_ms[k] = d(kk);
        }
    }
}

std::unique_ptr<trial_handle> build(const std::string& file, const std::string& text, const std::string& overrides, const std::string& out_dir,
                                    bool overwrite, std::size_t threads, bool video, std::vector<std::string> command_line,
                                    const std::map<std::string, pair_arrays>& pairs) {
    auto spec = !text.empty() ? scenario::read_scenario_text(text, file) : overrides.empty() ? scenario::read_scenario(file) : scenario::read_scenario(file, overrides);
    fill_pairs(spec.brain, pairs);
    loop::run_options o;
    o.out_dir = out_dir, o.overwrite = overwrite, o.video = video, o.command_line = std::move(command_line);
    o.threads = threads ? threads : std::max(1u, std::thread::hardware_concurrency());
    py::gil_scoped_release r;
    return std::make_unique<trial_handle>(spec, o);
}

}  // namespace

}  // namespace neuroloop::python

using namespace neuroloop;
using neuroloop::python::array_of;
using neuroloop::python::trial_handle;

PYBIND11_MODULE(_neuroloop, m) {
    m.doc() = "NeuroLoop's engine; use the neuroloop package, which wraps it.";
    const py::object errors = py::module_::import("neuroloop.errors");
    // kept for the life of the process: the translator may run at any time before exit
    static const py::handle py_input_error = py::object(errors.attr("InputError")).release();
    static const py::handle py_numerical_error = py::object(errors.attr("NumericalError")).release();
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const core::input_error& e) {
            const auto& l = e.loc();
            PyErr_SetObject(py_input_error.ptr(), py::make_tuple(e.what(), l.file, l.line, l.col).ptr());
        } catch (const core::numerical_error& e) {
            PyErr_SetString(py_numerical_error.ptr(), e.what());
        }
    });

    m.def("model_info", [](const std::string& name) -> py::object {
        const auto info = brain::describe_neuron_model(name);
        if (!info) return py::none();
        py::list parameters;
        for (const auto& p : info->parameters) parameters.append(py::make_tuple(p.name, p.fallback));
        return py::make_tuple(parameters, info->state, info->needs);
    });

    m.def("build", &python::build, py::arg("file"), py::arg("text"), py::arg("overrides"), py::arg("out_dir"), py::arg("overwrite"), py::arg("threads"),
          py::arg("video"), py::arg("command_line"), py::arg("pairs") = std::map<std::string, python::pair_arrays>{});

    py::class_<trial_handle>(m, "TrialCore")
        .def("start", &trial_handle::start)
        .def("step", &trial_handle::step, py::arg("n"))
        .def("finish", &trial_handle::finish)
        .def_property_readonly("started", [](trial_handle& h) { return h.trial().started(); })
        .def_property_readonly("finished", [](trial_handle& h) { return h.trial().finished(); })
        .def_property_readonly("failure", [](trial_handle& h) { return h.trial().failure(); })
        .def_property_readonly("error", &trial_handle::error)
        .def_property_readonly("out_dir", [](trial_handle& h) { return h.trial().out_dir(); })
        .def_property_readonly("describe", [](trial_handle& h) { return h.trial().describe(); })
        .def_property_readonly("steps_done", [](trial_handle& h) { return h.trial().state().steps_done(); })
        .def_property_readonly("n_steps", [](trial_handle& h) { return h.trial().state().model().n_steps; })
        .def_property_readonly("step_s", [](trial_handle& h) { return core::to_s(h.trial().state().model().step); })
        .def_property_readonly("time_s", [](trial_handle& h) { return core::to_s(h.trial().state().now()); })
        .def_property_readonly("seed", [](trial_handle& h) { return h.trial().state().model().seed; })
        .def_property_readonly("threads", [](trial_handle& h) { return h.trial().state().threads(); })
        .def_property_readonly("dt_ms", [](trial_handle& h) { return h.trial().state().model().brain.dt_ms; })
        .def_property_readonly("populations",
                               [](trial_handle& h) {
                                   py::list out;
                                   for (const auto& p : h.trial().state().model().brain.populations) out.append(py::make_tuple(p.name, p.first, p.size, p.recorded));
                                   return out;
                               })
        .def_property_readonly("spike_counts", [](trial_handle& h) { const auto c = h.trial().state().spike_counts(); return array_of(std::vector<std::uint64_t>(c.begin(), c.end())); })
        .def_property_readonly("wiring", [](trial_handle& h) { return core::wiring_table(h.trial().state().signals()); })
        .def_property_readonly("signal_names", [](trial_handle& h) { return h.trial().state().signals().names(); })
        .def("signal_writer",
             [](trial_handle& h, const std::string& name) -> std::optional<std::string> {
                 const auto& bus = h.trial().state().signals();
                 const auto w = bus.writer(h.signal(name));
                 return w ? std::optional<std::string>(bus.component_of(*w).who) : std::nullopt;
             })
        .def("read_signal", [](trial_handle& h, const std::string& name) { return h.trial().state().signals().read(h.signal(name)); })
        .def("set_signal", &trial_handle::set_signal)
        .def("add_transfer", &trial_handle::add_transfer, py::arg("fn"), py::arg("name"), py::arg("rate_hz"), py::arg("reads"), py::arg("writes"),
             py::arg("file"), py::arg("line"))
        .def("watch", [](trial_handle& h, const std::string& camera) { return h.trial().state().watch_camera(camera); })
        .def("frame", [](trial_handle& h, std::size_t watched) { return python::rgb_array(h.trial().state().camera_frame(watched)); })
        .def("frame_taken_s", [](trial_handle& h, std::size_t watched) { return core::to_s(h.trial().state().camera_frame_taken(watched)); })
        .def("keep_events", [](trial_handle& h, const std::string& sensor) { return h.trial().state().keep_events(sensor); })
        .def("kept_events", [](trial_handle& h, std::size_t kept) { return python::events_array(h.trial().state().kept_events(kept), 0); })
        .def("spikes", [](trial_handle& h) { return py::make_tuple(array_of(h.log().spike_step), array_of(h.log().spike_neuron)); })
        .def("events",
             [](trial_handle& h) {
                 const auto& l = h.log();
                 return py::make_tuple(array_of(l.event_t_ms), l.event_source, l.event_what, l.event_detail);
             })
        .def("connections",
             [](trial_handle& h, std::uint32_t projection) {
                 const auto c = brain::connections_of(h.trial().state().model().brain, h.trial().state().brain(), projection);
                 return py::make_tuple(array_of(c.pre), array_of(c.post), array_of(c.weight), array_of(c.delay_steps));
             })
        .def("adopt_dynamics",
             [](trial_handle& h, trial_handle& from) {
                 try {
                     brain::adopt_dynamics(h.trial().state().brain(), from.trial().state().brain());
                 } catch (const std::invalid_argument& e) {
                     throw py::value_error(e.what());
                 }
             })
        .def("stimulus_current",
             [](trial_handle& h, const std::string& name, std::uint64_t first_step, std::uint64_t n) {
                 const auto& brain = h.trial().state().model().brain;
                 const int k = brain.find_stimulus(name);
                 if (k < 0) throw py::key_error(fmt::format("no stimulus '{}'", name));
                 const auto& st = brain.stimuli[static_cast<std::size_t>(k)];
                 std::vector<double> nA(n, 0.0);
                 for (std::uint64_t i = 0; i < n; ++i)
                     if (!st.probabilistic && st.active(first_step + i)) nA[i] = st.current_pA(first_step + i) / 1000;
                 return array_of(nA);
             })
        .def("state_column",
             [](trial_handle& h, std::size_t population, const std::string& variable) {
                 auto& s = h.trial().state();
                 const auto* column = brain::find_column(s.model().brain, s.brain(), population, variable);
                 if (!column) throw py::key_error(fmt::format("no state variable '{}'", variable));
                 return array_of(*column);
             })
        .def("set_state_column",
             [](trial_handle& h, std::size_t population, const std::string& variable, const std::vector<double>& values) {
                 auto& s = h.trial().state();
                 auto* column = brain::find_column(s.model().brain, s.brain(), population, variable);
                 if (!column) throw py::key_error(fmt::format("no state variable '{}'", variable));
                 if (values.size() != column->size()) throw py::value_error(fmt::format("{} values for {} neurons", values.size(), column->size()));
                 std::copy(values.begin(), values.end(), column->begin());
             })
        .def("traces", [](trial_handle& h) {
            const auto& l = h.log();
            return py::make_tuple(l.trace_names, array_of(l.trace_t_ms), array_of(l.trace_column), array_of(l.trace_value));
        });
}
