#include "neuroloop/core/signal_bus.hpp"

#include <algorithm>

namespace neuroloop::core {

std::size_t signal_bus::declare(const std::string& name, double initial) {
    if (auto i = find(name)) return *i;
    names_.push_back(name);
    front_.push_back(initial);
    back_.push_back(initial);
    return names_.size() - 1;
}

std::optional<std::size_t> signal_bus::find(const std::string& name) const {
    const auto it = std::find(names_.begin(), names_.end(), name);
    if (it == names_.end()) return std::nullopt;
    return static_cast<std::size_t>(it - names_.begin());
}

}  // namespace neuroloop::core
