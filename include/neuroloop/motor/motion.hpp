#pragma once
// Key-framed motor sequences (sit, bark, wag, …): joint targets at given times, blended
// smoothly, with sound events and an optional loop. The spec types below are what a motor file
// holds (format: models/README.md); motion_player plays them onto a robot's joint targets.
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "neuroloop/core/error.hpp"
#include "neuroloop/motor/sound_spec.hpp"

namespace neuroloop::motor {

/// Joint targets to reach at a time, and an event to fire when passing it.
struct keyframe {
    double at_s = 0;                                          ///< from the sequence start
    std::vector<std::pair<std::string, double>> joints_rad;  ///< poses already expanded
    std::string sound;                                        ///< "" for none
    core::source_loc loc;
};

/// A named behaviour: keyframes at strictly increasing times, optionally looping.
struct motion_sequence {
    std::string name;
    std::vector<keyframe> keyframes;
    std::optional<std::pair<double, double>> loop_s;  ///< [start, end] within the keyframes' times
    core::source_loc loc;
};

/// The sequences of one robot.
struct motion_file {
    std::string robot;
    std::vector<motion_sequence> sequences;
    std::optional<sound_bank_spec> sounds;  ///< what its sounds sound like, if it says
};

/// Plays one sequence at a time onto a robot's joint targets.
///
/// Each joint a sequence names follows its own track through the keyframes that name it, from
/// the value it had at start() (the first segment ends at that joint's first keyframe). Between
/// keys the blend is a cubic with zero velocity at both ends (smoothstep): continuous, reaching
/// each key exactly at its at_s, and never overshooting the keys, so targets stay within the
/// joint limits that the keyframes respect. Joints the sequence does not name are left alone.
///
/// Without a loop the last keyframe's values are held. With loop_s = [a, b] the sequence plays
/// to b once, then repeats [a, b]; the loop is seamless when every track has the same value at a
/// and b. A sound fires each time its keyframe is passed: in the first play-through, and again on
/// every lap for keyframes within [a, b] (one at a as a lap begins, one at b as it ends).
///
/// The compiled sequences are immutable and shared between copies; start() and sample()
/// allocate nothing.
class motion_player {
public:
    /// Checks every keyframe against the robot's joints (core::input_error at the keyframe,
    /// with a did-you-mean), and times and loops against each other.
    motion_player(const motion_file& file, std::vector<std::string> joint_names);

    /// Starts `sequence` at time t_s from the present targets of all joints (in joint_names
    /// order). Throws std::invalid_argument naming the known sequences if there is none such.
    void start(const std::string& sequence, double t_s, std::span<const double> current_targets);

    /// Writes the targets at t_s of the joints the sequence names (all joints, in joint_names
    /// order) and collects the sounds passed since the previous sample (or since start()).
    void sample(double t_s, std::span<double> targets);

    /// Sounds passed by the last sample(), in order; valid until the next sample() or start().
    std::span<const std::string_view> sounds_since_last_sample() const { return sounds_; }

    /// True when no sequence runs, or a sequence without a loop has reached its last keyframe.
    bool finished(double t_s) const;
    /// The running sequence, or "" before the first start().
    const std::string& current() const;
    /// The names of the sequences, in file order.
    std::vector<std::string> sequence_names() const;
    const std::vector<std::string>& joint_names() const;

    struct compiled;  ///< opaque: the sequences as per-joint tracks, shared by copies

private:
    std::shared_ptr<const compiled> c_;
    int seq_ = -1;
    double t0_ = 0;
    double last_rel_ = 0;  // sequence time of the last sample
    bool sampled_ = false;
    std::vector<double> start_values_;  // per joint, captured at start()
    std::vector<std::string_view> sounds_;
};

}  // namespace neuroloop::motor
