#pragma once
// A transfer function written in Python (NRP-style): the stage plan runs it at its rate after
// the scene's own, on what the step published, and it counts in the wiring like them.
#include <cstdint>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "neuroloop/core/error.hpp"
#include "neuroloop/loop/transfer_function.hpp"
#include "neuroloop/loop/trial_state.hpp"

namespace neuroloop::python {

namespace py = pybind11;

/// What a Python transfer function reads, resolved once: a signal, the spikes of a population
/// since its last run ("spikes.<population>"), a camera's frame ("camera.<name>"), or a DVS
/// sensor's events since its last run ("events.<sensor>").
struct tf_input {
    enum kind { signal, spikes, camera, events } what = signal;
    std::size_t index = 0;
    std::uint64_t last_count = 0;
};

/// What it writes: a signal, or a state column of a population ("brain.<population>.<column>").
struct tf_output {
    enum kind { signal, brain_column } what = signal;
    std::size_t index = 0;
    std::string column;
};

class python_transfer_function final : public loop::transfer_function {
public:
    /// Resolves and declares what `fn` reads and writes in the trial's wiring, as a component
    /// named `name` declared at `loc` (the function's file and line); throws input_error.
    python_transfer_function(py::function fn, loop::trial_state& s, const std::string& name, double rate_hz, const std::vector<std::string>& reads,
                             const std::vector<std::string>& writes, const core::source_loc& loc);
    ~python_transfer_function() override;
    void run(loop::tf_context& c) override;

private:
    /// Resolves the names and declares them on `bus`; watches the cameras read when `watch`.
    void declare(core::signal_bus& bus, const std::vector<std::string>& reads, const std::vector<std::string>& writes, double rate_hz,
                 const core::source_loc& loc, bool watch);
    void write(loop::tf_context& c, const tf_output& out, py::handle value);

    py::function fn_;
    loop::trial_state& state_;
    std::string name_;
    std::vector<tf_input> in_;
    std::vector<tf_output> out_;
};

}  // namespace neuroloop::python
