#pragma once
// The NEF parts of a brain file: `ensembles:`, `connections:` and the readouts under
// `record: decoded:`.
#include "neuroloop/brain/brain_spec.hpp"
#include "yaml_value.hpp"

namespace neuroloop::scenario {

brain::ensemble_spec read_ensemble(const yaml_value& v);
brain::connection_spec read_connection(const yaml_value& v);
brain::decoded_spec read_decoded(const yaml_value& v);

}  // namespace neuroloop::scenario
