#pragma once
// A transfer function as the scene declares it: spec only, so the scenario reader needs nothing of
// the brain or the loop (transfer_function.hpp says what each kind does).
#include <string>
#include <vector>

#include "neuroloop/core/error.hpp"
#include "neuroloop/core/settings.hpp"

namespace neuroloop::loop {

struct transfer_function_spec {
    std::string name, type;
    double rate_hz = 1000;
    core::settings settings;
    std::vector<core::settings> stages;  ///< a `stages` list, for the transfer functions that take one
    core::source_loc loc, type_loc, rate_loc, stages_loc;
};

}  // namespace neuroloop::loop
