// An actor's script entry that waits on a condition (`when`): it fires once, at the end of the
// first step after its condition was published true, never before the entry is due; what follows
// counts from when it fired; timeout_s acts anyway, within_s skips; bad conditions are located.
#include <gtest/gtest.h>

#include <functional>

#include <fmt/format.h>

#include "neuroloop/world/world.hpp"

namespace neuroloop::world {
namespace {

timed_action entry(double at_s, bool after, const std::string& what, const std::string& when = "") {
    timed_action a;
    a.at_s = at_s, a.after = after, a.action = what, a.when = when, a.when_loc = {"scene.yaml", 9, 14};
    return a;
}

// the actor in a world of its own, beside a component that publishes `cue`
struct stage {
    core::signal_bus bus;
    std::size_t cue;
    std::unique_ptr<world> w;
    explicit stage(std::vector<timed_action> script, const std::string& cue_name = "test.cue") {
        cue = bus.declare_output(cue_name, bus.declare_component("test", {}));
        world_spec spec;
        object_spec o;
        o.name = "actor", o.kind = "actor", o.settings = {{"xyz_m", {"2 0 0", {}}}}, o.script = std::move(script);
        spec.objects.push_back(o);
        w = std::make_unique<world>(spec, 1000, 1, bus);
        w->connect(bus);
        bus.publish();
    }
    // steps of 1 ms to until_s; the cue's value for each step is published at its end
    std::vector<std::string> run(double until_s, const std::function<double(double)>& cue_at) {
        for (core::tick t = 1000; t <= static_cast<core::tick>(until_s * 1e6); t += 1000) {
            w->advance(t, bus);
            bus.write(cue, cue_at(core::to_s(t)));
            bus.publish();
        }
        std::vector<std::string> seen;
        for (const auto& e : w->events()) seen.push_back(fmt::format("{}@{:.0f}", e.event, e.t_ms));
        return seen;
    }
};

const std::string cue = "test.cue > 0.5";

}  // namespace

TEST(ActorCues, fires_once_the_step_after_its_condition_and_what_follows_shifts_with_it) {
    stage s({entry(0.5, false, "raise_bat"), entry(1.0, true, "step_back", cue), entry(1.0, true, "lower_bat")});
    // true before the entry is due (1.5 s) and again from 2.2 s on, for good
    const auto seen = s.run(4, [](double t) { return (t >= 0.2 && t < 0.4) || t >= 2.2 ? 1.0 : 0.0; });
    EXPECT_EQ(seen, (std::vector<std::string>{"raise_bat@500", "cue@2201", "step_back@2201", "lower_bat@3201"}));
    // stepped back 0.5 m (in 0.71 s) from 2 m, away from the origin it faces
    EXPECT_NEAR(s.bus.read(*s.bus.find("world.actor.pos.x")), 2.5, 1e-9);
}

TEST(ActorCues, a_condition_already_true_when_the_entry_is_due_fires_then_and_not_before) {
    stage s({entry(0.5, false, "raise_bat"), entry(1.0, true, "step_back", cue)});
    const auto seen = s.run(3, [](double) { return 1.0; });
    EXPECT_EQ(seen, (std::vector<std::string>{"raise_bat@500", "cue@1500", "step_back@1500"}));
}

TEST(ActorCues, at_s_waits_from_then_and_two_cues_in_a_row_read_the_same_step) {
    stage s({entry(1.0, false, "raise_bat", cue), entry(0, true, "say", "test.cue > 1.5")});
    const auto seen = s.run(3, [](double t) { return t >= 2 ? 2.0 : t >= 0.5 ? 1.0 : 0.0; });
    EXPECT_EQ(seen, (std::vector<std::string>{"cue@1000", "raise_bat@1000", "cue@2001", "say@2001"}));
}

TEST(ActorCues, timeout_s_acts_anyway_and_within_s_skips) {
    auto waits = entry(1.0, true, "step_back", cue);
    waits.timeout_s = 1.0;
    stage late({entry(0.5, false, "raise_bat"), waits, entry(0.5, true, "lower_bat")});
    EXPECT_EQ(late.run(4, [](double) { return 0.0; }),
              (std::vector<std::string>{"raise_bat@500", "cue_timeout@2500", "step_back@2500", "lower_bat@3000"}));
    waits.timeout_s = 1e300, waits.within_s = 1.0;
    stage missed({entry(0.5, false, "raise_bat"), waits, entry(0.5, true, "lower_bat")});
    EXPECT_EQ(missed.run(4, [](double t) { return t >= 2.8 ? 1.0 : 0.0; }),
              (std::vector<std::string>{"raise_bat@500", "cue_missed@2500", "lower_bat@3000"}));
}

TEST(ActorCues, an_unknown_signal_or_bad_syntax_is_located_with_a_suggestion) {
    for (const auto& [when, says] : {std::pair{"test.cu > 0.5", "no signal named 'test.cu', did you mean 'test.cue'"},
                                     std::pair{"test.cue >", "Unexpected end of expression"}}) {
        try {
            stage s({entry(0.5, false, "step_back", when)});
            ADD_FAILURE() << when;
        } catch (const core::input_error& e) {
            EXPECT_NE(std::string(e.what()).find("scene.yaml:9:14:"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
        }
    }
}

}  // namespace neuroloop::world
