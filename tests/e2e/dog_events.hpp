#pragma once
// The dog's side of events.csv: which behaviour ran when, and what the actor did.
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace neuroloop::test {

struct trial_events {
    std::map<double, std::string> behaviour;            ///< time → sequence started
    std::vector<std::pair<double, std::string>> actor;  ///< actions in order
    /// The behaviour running at t_ms.
    std::string at(double t_ms) const {
        auto it = behaviour.upper_bound(t_ms);
        return it == behaviour.begin() ? "" : std::prev(it)->second;
    }
    /// The fraction of [a_ms, b_ms) spent in behaviour `name`, sampled every millisecond.
    double fraction(const std::string& name, double a_ms, double b_ms) const {
        int in = 0, all = 0;
        for (double t = a_ms; t < b_ms; t += 1, ++all) in += at(t) == name;
        return all ? static_cast<double>(in) / all : 0;
    }
};

inline trial_events parse_dog_events(const std::string& csv) {
    trial_events e;
    std::istringstream in(csv);
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::istringstream row(line);
        for (std::string x; std::getline(row, x, ',');) f.push_back(x);
        if (f.size() < 3 || f[0] == "t_ms") continue;
        const double t = std::stod(f[0]);
        if (f[1] == "motor.behaviour" && f[2] == "sequence") e.behaviour[t] = f.size() > 3 ? f[3] : "";
        if (f[1] == "actor.actor") e.actor.emplace_back(t, f[2]);
    }
    return e;
}

}  // namespace neuroloop::test
