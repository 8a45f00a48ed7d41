#pragma once
// Named scalar channels between components, double-buffered: writes during step k become
// readable only after publish() at the end of step k, so no reader sees a half-updated step and
// results do not depend on which thread ran first.
//
// A channel has exactly one writer. Components register by name (`declare_component`) and
// claim what they write (`declare_output`); a second writer, or a second component of the same
// name, is a located input_error at build time, so a clash never corrupts a signal silently.
// Readers declare what they read (`declare`) or look it up (`find`) without claiming it; a robot's
// joint commands and a motor program's inputs are channels of that kind, written by others.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "neuroloop/core/error.hpp"

namespace neuroloop::core {

class signal_bus {
public:
    /// A registered component, by its index.
    using component = std::size_t;

    /// Declares a channel that some component reads (at build time) and returns its index;
    /// declaring twice returns the same index. Claims no writer.
    std::size_t declare(const std::string& name, double initial = 0);
    std::optional<std::size_t> find(const std::string& name) const;
    const std::vector<std::string>& names() const { return names_; }

    /// Registers a component that writes channels, named as messages show it ("robot 'dog'");
    /// throws input_error at `loc` when another component of that name was registered.
    component declare_component(const std::string& who, const source_loc& loc);
    /// Declares a channel that `who` writes, as declare() does, and claims it; throws
    /// input_error (at `where`, or else where `who` was declared) when another component writes
    /// it already, and for a command `cmd.…` that no robot or motor program reads (commands
    /// exist once their reader declared them).
    std::size_t declare_output(const std::string& name, component who, double initial = 0, const source_loc& where = {});

    /// Value published at the end of the previous step.
    double read(std::size_t i) const { return front_[i]; }
    /// Value for the end of this step.
    void write(std::size_t i, double v) { back_[i] = v; }
    /// Makes this step's writes readable; channels not written keep their value.
    void publish() { front_ = back_; }

    /// Notes that channel i carried a value that is not finite at t_ms, where it enters the
    /// world or a motor program; the first one noted is kept (the step never throws, and this
    /// allocates nothing: the loop turns it into a numerical failure).
    void note_not_finite(std::size_t i, double t_ms) {
        if (!not_finite_) not_finite_ = i, not_finite_t_ms_ = t_ms;
    }
    /// The first channel noted, if any, and when.
    std::optional<std::size_t> not_finite() const { return not_finite_; }
    double not_finite_t_ms() const { return not_finite_t_ms_; }

private:
    struct registered {
        std::string who;
        source_loc loc;
    };
    std::vector<std::string> names_;
    std::vector<double> front_, back_;
    std::vector<std::optional<component>> writers_;
    std::vector<registered> components_;
    std::optional<std::size_t> not_finite_;
    double not_finite_t_ms_ = 0;
};

}  // namespace neuroloop::core
