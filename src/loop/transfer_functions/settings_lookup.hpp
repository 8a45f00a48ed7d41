#pragma once
// Settings the transfer functions share: a population or a signal named in the scenario, resolved
// with a "did you mean" when it does not exist.
#include <fmt/format.h>

#include "neuroloop/core/settings.hpp"
#include "neuroloop/core/suggest.hpp"
#include "neuroloop/loop/transfer_function.hpp"

namespace neuroloop::loop {

/// The index of the population in setting `population`.
inline std::size_t population_setting(const tf_args& a, core::settings_reader& r) {
    const std::string name = r.text("population");
    const int p = a.brain.find_population(name);
    if (p < 0) {
        std::vector<std::string> names;
        for (const auto& pop : a.brain.populations) names.push_back(pop.name);
        throw core::input_error(r.loc("population"),
                                fmt::format("{}: no population named '{}'{}", a.spec.name, name, core::did_you_mean(name, names)),
                                "one of " + core::one_of(names));
    }
    return static_cast<std::size_t>(p);
}

/// The index of the stimulus in setting `stimulus`, which must be of kind `kind` (`of_kind` tells).
template <class OfKind>
std::size_t stimulus_setting(const tf_args& a, core::settings_reader& r, const char* kind, OfKind of_kind) {
    const std::string name = r.text("stimulus");
    const int k = a.brain.find_stimulus(name);
    std::vector<std::string> names;
    for (const auto& st : a.brain.stimuli)
        if (of_kind(st)) names.push_back(st.name);
    if (k < 0 || !of_kind(a.brain.stimuli[static_cast<std::size_t>(k)]))
        throw core::input_error(r.loc("stimulus"), fmt::format("{}: no {} stimulus named '{}'{}", a.spec.name, kind, name, core::did_you_mean(name, names)),
                                names.empty() ? fmt::format("a stimulus of kind {}", kind) : "one of " + core::one_of(names));
    return static_cast<std::size_t>(k);
}

/// The signal named in setting `output` (`fallback` if it is not given), claimed as what this
/// transfer function writes.
inline std::size_t output_setting(const tf_args& a, core::settings_reader& r, const std::string& fallback) {
    const std::string name = fallback.empty() ? r.text("output") : r.text("output", fallback);
    return a.signals.declare_output(name, a.who, 0, r.loc("output"));
}

/// The index of the signal named in setting `key`, declared as read there.
inline std::size_t signal_setting(const tf_args& a, core::settings_reader& r, const std::string& key = "signal") {
    const std::string signal = r.text(key);
    if (!a.signals.find(signal))
        throw core::input_error(r.loc(key),
                                fmt::format("{}: no signal named '{}'{}", a.spec.name, signal, core::did_you_mean(signal, a.signals.names())),
                                a.signals.names().empty() ? "a signal published by the world or another transfer function"
                                                          : "one of " + core::one_of(a.signals.names()));
    return a.signals.declare_input(signal, a.who, 0, r.loc(key));
}

}  // namespace neuroloop::loop
