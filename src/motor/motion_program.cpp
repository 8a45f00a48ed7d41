// A motion program: the robot plays one key-framed sequence at a time. The sequence changes
// when the published input `motor.<name>.sequence` changes, when a trigger
// `motor.<name>.play.<sequence>` is set (a behaviour chosen by a transfer function), or when the
// script says `play`. `motor.<name>.playing.<sequence>` is 1 while that sequence plays and 0
// otherwise, so that others (an actor's `when`) can answer what the robot does.
#include <cmath>

#include "program_support.hpp"

namespace neuroloop::motor {

namespace {

class motion_program final : public program {
public:
    motion_program(const program_spec& s, const std::vector<std::string>& joints, core::signal_bus& bus, core::signal_bus::component me)
        : name_(s.name), player_(s.motions, joints), commands_(command_channels(s, joints, bus, me)), targets_(joints.size()),
          names_(player_.sequence_names()) {
        const int initial = s.initial.empty() ? -1 : index_of(s.initial, s.loc);
        for (const auto& e : s.script)
            if (!e.play.empty()) index_of(e.play, e.loc);
        input_ = bus.declare_input(fmt::format("motor.{}.sequence", s.name), me, initial);
        for (const auto& n : names_) play_.push_back(bus.declare_input(fmt::format("motor.{}.play.{}", s.name, n), me));
        for (std::size_t i = 0; i < names_.size(); ++i)
            playing_channels_.push_back(bus.declare_output(fmt::format("motor.{}.playing.{}", s.name, names_[i]), me, static_cast<int>(i) == initial));
        script_ = std::make_unique<script_player>(s, bus, std::vector<std::string>{"sequence"});
        for (std::size_t j = 0; j < commands_.size(); ++j) targets_[j] = bus.read(commands_[j]);
    }

    void run(double t_s, core::signal_bus& bus, const event_sink& log) override {
        int wanted = static_cast<int>(std::lround(finite_input(bus, input_, t_s, playing_)));
        for (std::size_t i = 0; i < play_.size(); ++i)
            if (bus.read(play_[i]) > 0.5) {
                wanted = static_cast<int>(i);
                bus.write(play_[i], 0);  // a trigger: consumed
                bus.write(input_, wanted);
            }
        if (const std::string* play = script_->run(t_s, bus)) {
            wanted = index_of(*play, {});
            bus.write(input_, wanted);
        }
        const auto known = [this](int i) { return i >= 0 && i < static_cast<int>(names_.size()); };
        if (wanted != playing_ && known(playing_)) bus.write(playing_channels_[playing_], 0);
        if (wanted != playing_ && known(wanted)) {
            player_.start(names_[wanted], t_s, targets_);
            log("sequence", names_[wanted]);
            bus.write(playing_channels_[wanted], 1);
        }
        playing_ = wanted;
        if (playing_ < 0) return;
        player_.sample(t_s, targets_);
        for (const auto& sound : player_.sounds_since_last_sample()) log("sound", sound);
        for (std::size_t j = 0; j < commands_.size(); ++j) bus.write(commands_[j], targets_[j]);
    }

private:
    int index_of(const std::string& sequence, const core::source_loc& loc) const {
        for (std::size_t i = 0; i < names_.size(); ++i)
            if (names_[i] == sequence) return static_cast<int>(i);
        throw core::input_error(loc, fmt::format("{}: no sequence '{}'{}", name_, sequence, core::did_you_mean(sequence, names_)), core::one_of(names_));
    }

    std::string name_;
    motion_player player_;
    std::vector<std::size_t> commands_;
    std::vector<double> targets_;
    std::vector<std::string> names_;
    std::size_t input_;
    std::vector<std::size_t> play_, playing_channels_;
    std::unique_ptr<script_player> script_;
    int playing_ = -1;
};

}  // namespace

std::unique_ptr<program> make_motion_program(const program_spec& s, const std::vector<std::string>& joints, core::signal_bus& bus,
                                       core::signal_bus::component me) {
    return std::make_unique<motion_program>(s, joints, bus, me);
}

}  // namespace neuroloop::motor
