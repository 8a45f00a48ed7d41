// `neuroloop info [NAME]`: what is registered by name, and what a neuron model takes and holds.
#include <algorithm>
#include <thread>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "commands.hpp"
#include "neuroloop/brain/model_info.hpp"
#include "neuroloop/brain/neuron_model.hpp"
#include "neuroloop/core/error.hpp"
#include "neuroloop/core/suggest.hpp"
#include "neuroloop/loop/sensor.hpp"
#include "neuroloop/loop/transfer_function.hpp"
#include "neuroloop/motor/program.hpp"
#include "neuroloop/world/world.hpp"

namespace neuroloop::app {

namespace {

std::string listed(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
}

std::string range_of(const brain::parameter_info& p) {
    const bool low = p.lo > -1e300, high = p.hi < 1e300;
    if (low && high) return fmt::format("[{:g}, {:g}]", p.lo, p.hi);
    if (low) return fmt::format(">= {:g}", p.lo);
    if (high) return fmt::format("<= {:g}", p.hi);
    return "";
}

int describe_model(const std::string& name, const brain::neuron_model_info& m) {
    fmt::print("{}: a neuron model (brain file: `model: {}`)\n", name, name);
    if (m.parameters.empty()) fmt::print("parameters: none\n");
    else {
        fmt::print("parameters (`params:`; the unit is the name's suffix):\n");
        fmt::print("  {:<14} {:>10}  {:<7} {}\n", "name", "default", "unit", "allowed");
        for (const auto& p : m.parameters) fmt::print("  {:<14} {:>10.6g}  {:<7} {}\n", p.name, p.fallback, brain::unit_of(p.name), range_of(p));
    }
    if (!m.integrators.empty())
        fmt::print("integrator (`integrator:`): {} (default {})\n", fmt::join(m.integrators, " | "), m.default_integrator);
    if (!m.state.empty()) {
        fmt::print("state variables (recorded as brain.<population>[i].<name>, set by `init:`):\n");
        for (const auto& [var, value] : m.state) fmt::print("  {:<14} {:>10.6g}  (before init)\n", var, value);
    }
    if (!m.needs.empty()) fmt::print("built from more than parameters, so the lists above may be partial: {}\n", m.needs);
    return 0;
}

}  // namespace

int info_command(const std::string& name) {
    const auto models = brain::neuron_model_names(), functions = loop::transfer_function_types(), objects = world::object_kinds(),
               programs = motor::program_kinds(), sensors = loop::sensor_kinds();
    if (name.empty()) {
        fmt::print("neuroloop {}\n", NEUROLOOP_VERSION);
        fmt::print("neuron models:       {}\n", listed(models));
        fmt::print("transfer functions:  {}\n", listed(functions));
        fmt::print("world objects:       {}\n", listed(objects));
        fmt::print("motor programs:      {} (gaits: {})\n", listed(programs), listed(motor::gait_presets()));
        fmt::print("sensors:             {}\n", listed(sensors));
        fmt::print("hardware threads:    {}\n", std::thread::hardware_concurrency());
        fmt::print("`neuroloop info MODEL` lists a neuron model's parameters and state variables\n");
        return 0;
    }
    if (const auto m = brain::describe_neuron_model(name)) return describe_model(name, *m);
    const std::pair<const std::vector<std::string>*, const char*> documented[] = {
        {&functions, "a transfer function: its keys are in scenes/README.md, \"Transfer functions\""},
        {&objects, "a world object: its keys are in scenes/README.md, \"Objects\""},
        {&programs, "a motor program: its keys are in scenes/README.md, \"Motor programs\""},
        {&sensors, "a sensor: its keys are in scenes/README.md, \"Cameras, sensors and the video\""},
    };
    for (const auto& [names, what] : documented)
        if (std::find(names->begin(), names->end(), name) != names->end()) {
            fmt::print("{}: {}\n", name, what);
            return 0;
        }
    std::vector<std::string> all;
    for (const auto& v : {models, functions, objects, programs, sensors}) all.insert(all.end(), v.begin(), v.end());
    fmt::print(stderr, "neuroloop info: no model, transfer function, object, program or sensor '{}'{} (expected one of {})\n",
               core::echo(name), core::did_you_mean(name, all), core::one_of(all));
    return 2;
}

}  // namespace neuroloop::app
