#pragma once
// Sizes that cannot be built are refused before anything is allocated: a 10^8-neuron population
// or all-to-all between two 10^6 populations is a located input error that gives the estimate,
// not a bad_alloc (or the OOM killer) minutes into the build.
#include <cstdint>
#include <string>

#include "neuroloop/core/error.hpp"

namespace neuroloop::core {

/// What one brain may take: half of the machine's physical memory (sysconf), leaving the rest to
/// the world, the renderer, the outputs and the system.
double memory_budget_bytes();

/// "3.2 GiB": a byte count for messages.
std::string human_bytes(double bytes);

/// Adds `bytes`, what the entry at `loc` (described by `what`) needs, to the running `total`;
/// throws input_error at `loc` once the total exceeds memory_budget_bytes().
void reserve_memory(double& total, double bytes, const source_loc& loc, const std::string& what);

}  // namespace neuroloop::core
