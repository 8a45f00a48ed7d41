// A scene chooses the signals traces.csv records (trace_signals: glob patterns); without the key
// it records every signal. A pattern that matches nothing is bad input, located.
#include <set>

#include <gtest/gtest.h>

#include "../scenario/scenario_errors.hpp"

using namespace neuroloop::test;

namespace {

std::string scene(const std::string& extra) {
    return "duration_s: 0.02\ntrace_interval_ms: 5\nbrain: " + source("brains/coba.yaml") +
           "\nworld:\n  objects:\n    - {name: floor, kind: ground}\n    - {name: actor, kind: actor, xyz_m: [2, 0, 0]}\n" + extra;
}

std::set<std::string> traced(const temp_dir& d, const std::string& text) {
    const auto r = run_neuroloop("run " + d.file("scene.yaml", text) + " --no-video --overwrite --out " + d / "run");
    EXPECT_EQ(r.status, 0) << r.output;
    std::set<std::string> probes;
    for (const auto& [probe, values] : read_traces(d / "run")) probes.insert(probe);
    return probes;
}

}  // namespace

TEST(trace_signals, every_signal_without_the_key_and_only_the_chosen_with_it) {
    temp_dir d;
    const auto all = traced(d, scene(""));
    EXPECT_TRUE(all.count("world.actor.pos.x") && all.count("world.actor.bat")) << all.size();
    const auto some = traced(d, scene("trace_signals: [world.actor.pos.*, world.actor.squat]\n"));
    std::set<std::string> signals;
    for (const auto& p : some)
        if (p.rfind("world.", 0) == 0) signals.insert(p);
    EXPECT_EQ(signals, (std::set<std::string>{"world.actor.pos.x", "world.actor.pos.y", "world.actor.squat"}));
    EXPECT_LT(some.size(), all.size());
    for (const auto& p : some) EXPECT_TRUE(all.count(p)) << p;  // the brain's probes stay
}

TEST(trace_signals, a_pattern_that_matches_nothing_is_located_with_a_suggestion) {
    temp_dir d;
    const auto e = error_of(d, scene("trace_signals: [world.actor.pos.*, world.actor.sqat]\n"));
    EXPECT_NE(e.find("scene.yaml:8:36:"), std::string::npos) << e;
    EXPECT_NE(e.find("matches no signal"), std::string::npos) << e;
    EXPECT_NE(e.find("did you mean 'world.actor.squat'"), std::string::npos) << e;
}
