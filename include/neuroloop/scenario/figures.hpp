#pragma once
// A scene's `figure:` names one of the figures tools/plot_run.py draws. Only these kinds, never
// a command: a scene file from someone else must not be able to run code.
#include <string>
#include <vector>

namespace neuroloop::scenario {

/// The KINDs of `tools/plot_run.py KIND RUN_DIR`, as its `figures` table lists them.
std::vector<std::string> figure_kinds();

}  // namespace neuroloop::scenario
