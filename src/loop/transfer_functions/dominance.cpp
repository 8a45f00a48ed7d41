// dominance (neuron→robot): seed 000's BRAINSTEM decision. Over a sliding window, the population
// that fired most wins if it fired `min_spikes` and out-fired every other by `margin` (a single
// population wins on min_spikes alone); when one winner — or no winner —
// has held for `hold_ms`, its behaviour is played by setting motor.<program>.play.<behaviour>.
//   populations  "a b c"        the competing columns
//   behaviours   "x y z"        what each one's dominance plays (a sequence of the motion program)
//   otherwise    w              what no dominance plays
//   program      the motion program; window_ms 50, hold_ms 50, margin 1.5, min_spikes 3, and
//   idle_ms      how long nobody must dominate before `otherwise` plays (default hold_ms): the
//                pauses within one gesture are shorter than this
#include <sstream>

#include <fmt/format.h>

#include "settings_lookup.hpp"
#include "transfer_functions.hpp"

namespace neuroloop::loop {

namespace {

std::vector<std::string> words(const std::string& s) {
    std::istringstream in(s);
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

class dominance final : public transfer_function {
public:
    explicit dominance(const tf_args& a) : period_(a.period) {
        core::settings_reader r(a.spec.settings, a.spec.name);
        const auto pops = words(r.text("populations")), behaviours = words(r.text("behaviours"));
        if (pops.size() != behaviours.size() || pops.empty())
            throw core::input_error(r.loc("behaviours"), fmt::format("{}: {} populations but {} behaviours", a.spec.name, pops.size(), behaviours.size()),
                                    "one behaviour for each population");
        std::vector<std::string> names;
        for (const auto& p : a.brain.populations) names.push_back(p.name);
        for (const auto& p : pops) {
            const int k = a.brain.find_population(p);
            if (k < 0)
                throw core::input_error(r.loc("populations"), fmt::format("{}: no population named '{}'{}", a.spec.name, p, core::did_you_mean(p, names)),
                                        "one of " + core::one_of(names));
            populations_.push_back(static_cast<std::size_t>(k));
        }
        const std::string program = r.text("program");
        const auto play = [&](const std::string& behaviour, const std::string& key) {
            const auto ch = a.signals.find(fmt::format("motor.{}.play.{}", program, behaviour));
            if (!ch)
                throw core::input_error(r.loc(key), fmt::format("{}: motion program '{}' has no sequence '{}'", a.spec.name, program, behaviour),
                                        "a motion program's name and sequences of its motor file");
            return a.signals.declare_output(fmt::format("motor.{}.play.{}", program, behaviour), a.who, 0, r.loc(key));
        };
        for (const auto& b : behaviours) plays_.push_back(play(b, "behaviours"));
        plays_.push_back(play(r.text("otherwise"), "otherwise"));
        window_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(r.number("window_ms", 50, 0.001, 1e6) * 1000 / static_cast<double>(period_))));
        const double hold_ms = r.number("hold_ms", 50, 0.001, 1e6);
        hold_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(hold_ms * 1000 / static_cast<double>(period_))));
        idle_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(r.number("idle_ms", hold_ms, 0.001, 1e6) * 1000 / static_cast<double>(period_))));
        margin_ = r.number("margin", 1.5, 1, 1e6);
        min_spikes_ = r.number("min_spikes", 3, 0, 1e9);
        r.finish();
        history_.assign((window_ + 1) * populations_.size(), 0);
    }

    void run(tf_context& c) override {
        // counts at this run go into a ring; the window's spikes are now − window runs ago
        const std::size_t n = populations_.size(), slot = runs_ % (window_ + 1), old = (runs_ + 1) % (window_ + 1);
        for (std::size_t i = 0; i < n; ++i) history_[slot * n + i] = c.spike_counts[populations_[i]];
        ++runs_;
        if (runs_ <= window_) return;
        std::size_t best = 0;
        double first = -1, second = -1;
        for (std::size_t i = 0; i < n; ++i) {
            const double spikes = static_cast<double>(history_[slot * n + i] - history_[old * n + i]);
            if (spikes > first) second = first, first = spikes, best = i;
            else if (spikes > second) second = spikes;
        }
        const std::size_t winner = first >= min_spikes_ && first >= margin_ * second && first > second ? best : n;  // n: nobody
        held_ = winner == candidate_ ? held_ + 1 : 1;
        candidate_ = winner;
        if (held_ >= (winner == n ? idle_ : hold_) && winner != playing_) {
            playing_ = winner;
            c.signals.write(plays_[winner], 1);
        }
    }

private:
    core::tick period_;
    std::vector<std::size_t> populations_, plays_;
    std::size_t window_, hold_, idle_;
    double margin_, min_spikes_;
    std::vector<std::uint64_t> history_;
    std::size_t runs_ = 0, candidate_ = SIZE_MAX, held_ = 0, playing_ = SIZE_MAX;
};

}  // namespace

std::unique_ptr<transfer_function> make_dominance(const tf_args& a) { return std::make_unique<dominance>(a); }

}  // namespace neuroloop::loop
