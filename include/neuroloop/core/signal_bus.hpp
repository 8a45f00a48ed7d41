#pragma once
// Named scalar channels between components, double-buffered: writes during step k become
// readable only after publish() at the end of step k, so no reader sees a half-updated step and
// results do not depend on which thread ran first.
//
// A channel has exactly one writer. Components register by name (`declare_component`) and
// claim what they write (`declare_output`); a second writer, or a second component of the same
// name, is a located input_error at build time, so a clash never corrupts a signal silently.
// Readers declare themselves too (`declare_input`), with where the scene names what they read, so
// the wiring can be printed (`check --wiring`) and an output nobody reads reported. All of this
// happens at build time; the step only reads, writes and publishes by index.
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

    /// A registered component: its name, where the scene declares it and how often it writes
    /// its outputs [Hz], when that is known.
    struct component_info {
        std::string who;
        source_loc loc;
        std::optional<double> rate_hz;
    };
    /// A component that reads a channel, and where the scene names what it reads.
    struct input {
        component who;
        source_loc loc;
    };

    /// Declares a channel (at build time) and returns its index; declaring twice returns the
    /// same index. Claims no writer and records no reader.
    std::size_t declare(const std::string& name, double initial = 0);
    std::optional<std::size_t> find(const std::string& name) const;
    const std::vector<std::string>& names() const { return names_; }

    /// Registers a component that writes channels, named as messages show it ("robot 'dog'");
    /// throws input_error at `loc` when another component of that name was registered.
    /// `rate_hz` is how often it writes, where one is known.
    component declare_component(const std::string& who, const source_loc& loc, std::optional<double> rate_hz = {});
    /// Declares a channel that `who` writes, as declare() does, and claims it; throws
    /// input_error (at `where`, or else where `who` was declared) when another component writes
    /// it already, and for a command `cmd.…` that no robot or motor program reads (commands
    /// exist once their reader declared them). A `where` of its own means the scene names the
    /// output there, which makes it one that `unread_outputs` reports.
    std::size_t declare_output(const std::string& name, component who, double initial = 0, const source_loc& where = {});
    /// Declares a channel that `who` reads, as declare() does, and records `who` as a reader
    /// (at `where`, or else where `who` was declared); a second record by `who` is ignored.
    std::size_t declare_input(const std::string& name, component who, double initial = 0, const source_loc& where = {});

    /// The wiring as declared: each channel's writer, where it claimed the channel if the
    /// scene names it there, and its readers.
    const component_info& component_of(component c) const { return components_[c]; }
    std::optional<component> writer(std::size_t i) const { return writers_[i]; }
    const std::optional<source_loc>& named_at(std::size_t i) const { return named_[i]; }
    const std::vector<input>& readers(std::size_t i) const { return readers_[i]; }

    /// Value published at the end of the previous step.
    double read(std::size_t i) const { return front_[i]; }
    /// Value for the end of this step.
    void write(std::size_t i, double v) { back_[i] = v; }
    /// Sets a channel between steps, from outside them: readable at once, kept until written.
    void set(std::size_t i, double v) { front_[i] = back_[i] = v; }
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
    std::vector<std::string> names_;
    std::vector<double> front_, back_;
    std::vector<std::optional<component>> writers_;
    std::vector<std::optional<source_loc>> named_;
    std::vector<std::vector<input>> readers_;
    std::vector<component_info> components_;
    std::optional<std::size_t> not_finite_;
    double not_finite_t_ms_ = 0;
};

}  // namespace neuroloop::core
