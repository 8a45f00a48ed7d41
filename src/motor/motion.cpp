#include "neuroloop/motor/motion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "neuroloop/core/assert.hpp"
#include "neuroloop/core/suggest.hpp"

namespace neuroloop::motor {

struct motion_player::compiled {
    struct key {
        double t, v;
    };
    struct track {
        std::size_t joint;
        std::vector<key> keys;
    };
    struct sound {
        double t;
        std::string name;
    };
    struct sequence {
        std::string name;
        std::vector<track> tracks;
        std::vector<sound> sounds;
        double end_s = 0;
        bool loops = false;
        double loop_a = 0, loop_b = 0;
    };
    std::vector<std::string> joints;
    std::vector<sequence> sequences;
};

namespace {

using compiled = motion_player::compiled;

void check_times(const motion_sequence& s) {
    if (s.keyframes.empty()) throw core::input_error(s.loc, fmt::format("sequence '{}' has no keyframes", s.name), "at least one keyframe");
    double prev = -1;
    for (const auto& k : s.keyframes) {
        if (!std::isfinite(k.at_s) || k.at_s < 0)
            throw core::input_error(k.loc, fmt::format("sequence '{}': at_s {} is not a time", s.name, k.at_s), "at_s >= 0");
        if (!(k.at_s > prev))
            throw core::input_error(k.loc, fmt::format("sequence '{}': at_s {} does not come after {}", s.name, k.at_s, prev),
                                    "keyframes in increasing at_s");
        prev = k.at_s;
    }
    if (!s.loop_s) return;
    const auto [a, b] = *s.loop_s;
    const double first = s.keyframes.front().at_s, last = s.keyframes.back().at_s;
    if (!(a < b)) throw core::input_error(s.loc, fmt::format("sequence '{}': loop_s [{}, {}] is empty", s.name, a, b), "loop_s [start, end] with start < end");
    if (a < first || b > last)
        throw core::input_error(s.loc, fmt::format("sequence '{}': loop_s [{}, {}] reaches outside the keyframes", s.name, a, b),
                                fmt::format("a loop within [{}, {}]", first, last));
}

compiled::sequence compile(const motion_sequence& s, const std::vector<std::string>& joints) {
    check_times(s);
    compiled::sequence c;
    c.name = s.name;
    c.end_s = s.keyframes.back().at_s;
    if (s.loop_s) c.loops = true, c.loop_a = s.loop_s->first, c.loop_b = s.loop_s->second;
    for (const auto& k : s.keyframes) {
        if (!k.sound.empty()) c.sounds.push_back({k.at_s, k.sound});
        for (const auto& [name, value] : k.joints_rad) {
            const auto it = std::find(joints.begin(), joints.end(), name);
            if (it == joints.end())
                throw core::input_error(k.loc, fmt::format("sequence '{}': unknown joint '{}'{}", s.name, name, core::did_you_mean(name, joints)),
                                        "a joint of the robot: " + core::one_of(joints));
            const auto j = static_cast<std::size_t>(it - joints.begin());
            auto tr = std::find_if(c.tracks.begin(), c.tracks.end(), [&](const compiled::track& t) { return t.joint == j; });
            if (tr == c.tracks.end()) tr = c.tracks.insert(c.tracks.end(), compiled::track{j, {}});
            // a joint named twice in one keyframe: the later value wins
            if (!tr->keys.empty() && tr->keys.back().t == k.at_s)
                tr->keys.back().v = value;
            else
                tr->keys.push_back({k.at_s, value});
        }
    }
    return c;
}

// smoothstep from (t0, v0) to (t1, v1); the weighted form returns the keys exactly at the ends
double blend(double t0, double v0, double t1, double v1, double t) {
    const double s = (t - t0) / (t1 - t0);
    const double h = s * s * (3 - 2 * s);
    return v0 * (1 - h) + v1 * h;
}

double track_value(const compiled::track& tr, double start_value, double t) {
    double t0 = 0, v0 = start_value;
    for (const auto& k : tr.keys) {
        if (t < k.t) return blend(t0, v0, k.t, k.v, t);
        t0 = k.t, v0 = k.v;
    }
    return v0;
}

// where sequence time `rel` falls: lap 0 is [0, b] (or everything without a loop), lap k ≥ 1
// maps to (a, b]
struct position {
    long long lap;
    double t;
};
position locate(const compiled::sequence& s, double rel) {
    if (!s.loops || rel <= s.loop_b) return {0, rel};
    const double len = s.loop_b - s.loop_a;
    const double lap = std::ceil((rel - s.loop_b) / len);
    return {static_cast<long long>(lap), std::clamp(rel - lap * len, s.loop_a, s.loop_b)};
}

}  // namespace

motion_player::motion_player(const motion_file& file, std::vector<std::string> joint_names) {
    auto c = std::make_shared<compiled>();
    c->joints = std::move(joint_names);
    std::size_t most_sounds = 0;
    for (const auto& s : file.sequences) {
        for (const auto& other : c->sequences)
            if (other.name == s.name) throw core::input_error(s.loc, fmt::format("sequence '{}' defined twice", s.name), "unique sequence names");
        c->sequences.push_back(compile(s, c->joints));
        most_sounds = std::max(most_sounds, c->sequences.back().sounds.size());
    }
    start_values_.assign(c->joints.size(), 0.0);
    // a sample spanning the loop's wrap passes each sound at most twice
    sounds_.reserve(2 * most_sounds + 2);
    c_ = std::move(c);
}

void motion_player::start(const std::string& sequence, double t_s, std::span<const double> current_targets) {
    const auto& seqs = c_->sequences;
    const auto it = std::find_if(seqs.begin(), seqs.end(), [&](const compiled::sequence& s) { return s.name == sequence; });
    if (it == seqs.end()) {
        const auto names = sequence_names();
        throw std::invalid_argument(fmt::format("unknown motion sequence '{}'{} (expected {})", sequence,
                                                core::did_you_mean(sequence, names), names.empty() ? "none: no sequences" : core::one_of(names)));
    }
    if (current_targets.size() != c_->joints.size())
        throw std::invalid_argument(fmt::format("motion_player::start: {} targets given for {} joints", current_targets.size(), c_->joints.size()));
    seq_ = static_cast<int>(it - seqs.begin());
    t0_ = t_s;
    last_rel_ = 0;
    sampled_ = false;
    std::copy(current_targets.begin(), current_targets.end(), start_values_.begin());
    sounds_.clear();
}

void motion_player::sample(double t_s, std::span<double> targets) {
    sounds_.clear();
    if (seq_ < 0) return;
    NEUROLOOP_ASSERT(targets.size() == c_->joints.size());
    const auto& s = c_->sequences[static_cast<std::size_t>(seq_)];
    const double rel = std::max(0.0, t_s - t0_);
    const position now = locate(s, rel);
    for (const auto& tr : s.tracks)
        if (tr.joint < targets.size()) targets[tr.joint] = track_value(tr, start_values_[tr.joint], now.t);

    // sounds passed in (previous, now]; the very first sample includes t = 0
    const auto fire = [&](double lo, bool lo_inclusive, double hi) {
        for (const auto& snd : s.sounds)
            if ((snd.t > lo || (lo_inclusive && snd.t == lo)) && snd.t <= hi) sounds_.push_back(snd.name);
    };
    if (!sampled_ || rel >= last_rel_) {
        const position before = locate(s, last_rel_);
        if (now.lap == before.lap) {
            fire(before.t, !sampled_, now.t);
        } else {
            fire(before.t, !sampled_, s.loop_b);
            for (long long lap = before.lap + 1; lap < now.lap; ++lap) fire(s.loop_a, true, s.loop_b);
            fire(s.loop_a, true, now.t);
        }
    }
    sampled_ = true;
    last_rel_ = std::max(last_rel_, rel);
}

bool motion_player::finished(double t_s) const {
    if (seq_ < 0) return true;
    const auto& s = c_->sequences[static_cast<std::size_t>(seq_)];
    return !s.loops && t_s - t0_ >= s.end_s;
}

const std::string& motion_player::current() const {
    static const std::string none;
    return seq_ < 0 ? none : c_->sequences[static_cast<std::size_t>(seq_)].name;
}

std::vector<std::string> motion_player::sequence_names() const {
    std::vector<std::string> names;
    for (const auto& s : c_->sequences) names.push_back(s.name);
    return names;
}

const std::vector<std::string>& motion_player::joint_names() const { return c_->joints; }

}  // namespace neuroloop::motor
