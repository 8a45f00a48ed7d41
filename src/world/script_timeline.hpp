#pragma once
// When the entries of an object's script start. An entry is due at its at_s, or after_s after
// the previous entry started; one without `when` starts then. One with `when` waits from then
// and starts at the end of the first loop step at which its condition, read from the signals
// published at the end of the step before, is not 0 — logged `cue` — so that everything after it
// shifts with it. Waiting longer than timeout_s it starts anyway (`cue_timeout`); longer than
// within_s it is skipped (`cue_missed`) and the next entry counts from then. Format and
// examples: scenes/README.md (the actor).
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "neuroloop/core/signal_bus.hpp"
#include "neuroloop/core/signal_expression.hpp"
#include "neuroloop/world/world.hpp"
#include "neuroloop/world/world_spec.hpp"

namespace neuroloop::world {

class script_timeline {
public:
    /// `source` names the object in events.csv ("actor.<name>").
    script_timeline(const std::vector<timed_action>& script, std::string source);

    /// Parses the conditions over the signals every component has declared, read by `who`;
    /// throws input_error at the `when` (naming `owner`) for bad syntax or an unknown signal.
    void connect(core::signal_bus& bus, core::signal_bus::component who, const std::string& owner);

    /// Starts each entry due by t_s, in order: its cue row, if it waited, goes to `events`, then
    /// start(index in the script, start time [s]) is called. Allocates nothing but those rows.
    template <class Start>
    void advance(double t_s, const core::signal_bus& bus, std::vector<world_event>& events, Start&& start) {
        for (; next_ < entries_.size(); ++next_) {
            const auto [what, at_s] = decide(t_s, bus, events);
            if (what == outcome::wait) break;
            last_start_ = at_s;
            if (what == outcome::start) start(next_, at_s);
        }
    }

private:
    struct entry {
        timed_action spec;
        std::unique_ptr<core::signal_expression> when;
    };
    enum class outcome { wait, start, skip };
    /// What the next entry does at t_s, and from when; logs its cue row.
    std::pair<outcome, double> decide(double t_s, const core::signal_bus& bus, std::vector<world_event>& events);

    std::vector<entry> entries_;
    std::string source_;
    std::size_t next_ = 0;
    double last_start_ = 0;  // when the latest entry started (or was skipped) [s]
};

}  // namespace neuroloop::world
