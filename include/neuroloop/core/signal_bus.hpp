#pragma once
// Named scalar channels between components, double-buffered: writes during step k become
// readable only after publish() at the end of step k, so no reader sees a half-updated step and
// results do not depend on which thread ran first.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace neuroloop::core {

class signal_bus {
public:
    /// Declares a channel (at build time) and returns its index; declaring twice returns the same index.
    std::size_t declare(const std::string& name, double initial = 0);
    std::optional<std::size_t> find(const std::string& name) const;
    const std::vector<std::string>& names() const { return names_; }

    /// Value published at the end of the previous step.
    double read(std::size_t i) const { return front_[i]; }
    /// Value for the end of this step.
    void write(std::size_t i, double v) { back_[i] = v; }
    /// Makes this step's writes readable; channels not written keep their value.
    void publish() { front_ = back_; }

private:
    std::vector<std::string> names_;
    std::vector<double> front_, back_;
};

}  // namespace neuroloop::core
