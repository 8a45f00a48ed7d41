#pragma once
// Reads a model's parameters from a param_map, with defaults and ranges, and rejects names the
// model does not know.
#include <string>
#include <vector>

#include "neuroloop/brain/brain_spec.hpp"
#include "neuroloop/brain/model_info.hpp"

namespace neuroloop::brain {

/// While set (by describe_neuron_model, on its own thread), readers note every parameter asked
/// for and pick_integrator the integrators offered.
inline thread_local neuron_model_info* describing = nullptr;

class param_reader {
public:
    param_reader(const param_map& params, const source_loc& where) : params_(params), where_(where) {}

    /// The value of `name`, or `fallback`; throws input_error unless lo <= value <= hi.
    double get(const std::string& name, double fallback, double lo = -1e300, double hi = 1e300);
    /// Throws input_error naming the first parameter that no get() asked for.
    void finish() const;

private:
    const param_map& params_;
    source_loc where_;
    std::vector<std::string> known_;
};

}  // namespace neuroloop::brain
