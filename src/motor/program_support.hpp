#pragma once
// What motion and cpg programs share: the command channels of a robot's joints, and a script
// that writes the program's inputs at given times.
#include <cmath>

#include <fmt/format.h>

#include "neuroloop/core/suggest.hpp"
#include "neuroloop/motor/program.hpp"

namespace neuroloop::motor {

/// The command channel of each named joint of the robot, claimed by the program `me` as their
/// one writer (its inputs motor.<name>.… are read, not claimed: transfer functions write them).
inline std::vector<std::size_t> command_channels(const program_spec& s, const std::vector<std::string>& joints, core::signal_bus& bus,
                                                 core::signal_bus::component me) {
    std::vector<std::size_t> out;
    for (const auto& j : joints) out.push_back(bus.declare_output(fmt::format("cmd.{}.{}", s.robot, j), me));
    return out;
}

/// The published input on `channel` at t_s, or `held` when it is not finite: a transfer
/// function's 0/0 is noted on the bus, which the loop turns into a numerical failure.
inline double finite_input(core::signal_bus& bus, std::size_t channel, double t_s, double held) {
    const double v = bus.read(channel);
    if (std::isfinite(v)) return v;
    bus.note_not_finite(channel, t_s * 1000);
    return held;
}

/// Plays a program's script: each entry once, when the step's time passes it.
class script_player {
public:
    script_player(const program_spec& s, core::signal_bus& bus, const std::vector<std::string>& inputs) : entries_(s.script) {
        for (const auto& e : entries_)
            for (const auto& [input, value] : e.set) {
                bool known = false;
                for (const auto& i : inputs) known |= i == input;
                if (!known)
                    throw core::input_error(e.loc, fmt::format("{}: no input '{}'{}", s.name, input, core::did_you_mean(input, inputs)), core::one_of(inputs));
                channels_.push_back(*bus.find(fmt::format("motor.{}.{}", s.name, input)));
            }
    }
    /// Writes the inputs of entries due by t_s; returns the sequence to play, or nullptr.
    const std::string* run(double t_s, core::signal_bus& bus) {
        const std::string* play = nullptr;
        wrote_ = false;
        for (; next_ < entries_.size() && entries_[next_].at_s <= t_s + 1e-9; ++next_) {
            for (const auto& [input, value] : entries_[next_].set) bus.write(channels_[written_++], value), wrote_ = true;
            if (!entries_[next_].play.empty()) play = &entries_[next_].play;
        }
        return play;
    }
    /// True if the last run() set an input.
    bool wrote() const { return wrote_; }

private:
    std::vector<script_entry> entries_;
    std::vector<std::size_t> channels_;
    std::size_t next_ = 0, written_ = 0;
    bool wrote_ = false;
};

}  // namespace neuroloop::motor
