#include "param_reader.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "neuroloop/core/suggest.hpp"

namespace neuroloop::brain {

double param_reader::get(const std::string& name, double fallback, double lo, double hi) {
    known_.push_back(name);
    if (describing) describing->parameters.push_back({name, fallback, lo, hi});
    const auto it = params_.find(name);
    if (it == params_.end()) return fallback;
    const double v = it->second.value;
    if (!(v >= lo && v <= hi)) {
        std::string range = lo > -1e300 && hi < 1e300 ? fmt::format("a value in [{}, {}]", lo, hi)
                            : lo > -1e300              ? fmt::format("a value >= {}", lo)
                                                       : fmt::format("a value <= {}", hi);
        throw core::input_error(it->second.loc, fmt::format("{} out of range (got {})", name, v), range);
    }
    return v;
}

void param_reader::finish() const {
    for (const auto& [name, p] : params_)
        if (std::find(known_.begin(), known_.end(), name) == known_.end())
            throw core::input_error(p.loc, fmt::format("unknown parameter '{}'{}", name, core::did_you_mean(name, known_)),
                                    "one of " + core::one_of(known_));
}

}  // namespace neuroloop::brain
