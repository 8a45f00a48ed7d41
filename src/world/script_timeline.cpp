#include "script_timeline.hpp"

#include "neuroloop/core/assert.hpp"

namespace neuroloop::world {

namespace {
constexpr double eps_s = 1e-9;  // a time written in the script is reached at the step ending then
}

script_timeline::script_timeline(const std::vector<timed_action>& script, std::string source) : source_(std::move(source)) {
    for (const auto& a : script) entries_.push_back({a, nullptr});
}

void script_timeline::connect(core::signal_bus& bus, core::signal_bus::component who, const std::string& owner) {
    for (auto& e : entries_)
        if (!e.spec.when.empty()) e.when = std::make_unique<core::signal_expression>(e.spec.when, e.spec.when_loc, owner, bus, who);
}

std::pair<script_timeline::outcome, double> script_timeline::decide(double t_s, const core::signal_bus& bus, std::vector<world_event>& events) {
    const auto& e = entries_[next_];
    const timed_action& a = e.spec;
    const double due = a.after ? last_start_ + a.at_s : a.at_s;
    if (t_s + eps_s < due) return {outcome::wait, 0};
    NEUROLOOP_ASSERT(a.when.empty() || e.when);  // world::connect binds every condition first
    if (!e.when) return {outcome::start, due};
    if (e.when->evaluate(bus) != 0) {
        events.push_back({1000 * t_s, source_, "cue", a.when});
        return {outcome::start, t_s};
    }
    if (t_s + eps_s >= due + a.timeout_s) {
        events.push_back({1000 * (due + a.timeout_s), source_, "cue_timeout", a.when});
        return {outcome::start, due + a.timeout_s};
    }
    if (t_s + eps_s >= due + a.within_s) {
        events.push_back({1000 * (due + a.within_s), source_, "cue_missed", a.when});
        return {outcome::skip, due + a.within_s};
    }
    return {outcome::wait, 0};
}

}  // namespace neuroloop::world
