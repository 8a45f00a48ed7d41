#pragma once
// Factories of the built-in transfer functions; registry.cpp lists them by type.
#include <memory>

#include "neuroloop/loop/transfer_function.hpp"

namespace neuroloop::loop {

std::unique_ptr<transfer_function> make_population_rate(const tf_args&);
std::unique_ptr<transfer_function> make_poisson_rate(const tf_args&);
std::unique_ptr<transfer_function> make_pulse_probability(const tf_args&);
std::unique_ptr<transfer_function> make_state_readout(const tf_args&);
std::unique_ptr<transfer_function> make_reward(const tf_args&);
std::unique_ptr<transfer_function> make_dominance(const tf_args&);
std::unique_ptr<transfer_function> make_ensemble_input(const tf_args&);
std::unique_ptr<transfer_function> make_decoded_readout(const tf_args&);
std::unique_ptr<transfer_function> make_expression(const tf_args&);
std::unique_ptr<transfer_function> make_tracking(const tf_args&);
std::unique_ptr<transfer_function> make_goal(const tf_args&);
std::unique_ptr<transfer_function> make_stages(const tf_args&);

}  // namespace neuroloop::loop
