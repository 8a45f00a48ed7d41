// The stages transfer function: stages follow each other as their conditions come true, hold
// their signals meanwhile, log their starts, publish the stage index and report when each began;
// bad stage lists are input errors with their place in the file.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../scenario/scenario_errors.hpp"
#include "../test_util.hpp"

using namespace neuroloop::test;

TEST(Stages, stages_hold_their_signals_until_their_conditions) {
    temp_dir d;
    const auto scene = d.file("scene.yaml", R"(duration_s: 1
step_ms: 1
trace_interval_ms: 10
world:
  objects:
    - {name: led, kind: blinker, frequency_hz: 2, duty: 0.5}
transfer_functions:
  - name: plan
    type: stages
    rate_hz: 100
    stages:
      - {stage: at_once, until: "1", out.x: 7}
      - {stage: wait, until: "world.led.on == 0", out.x: "10 + stage_s"}
      - {stage: ramp, until: "stage_s >= 0.2", out.x: "20 + stage_s", out.y: "out.x"}
      - {stage: last, out.x: -1}
)");
    const auto r = run_neuroloop("run " + scene + " --no-video --out " + d / "run");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto m = nlohmann::json::parse(read_file(d / "run/summary.json"))["metrics"];
    // a stage lasts at least one run (10 ms), even when its condition holds from the start
    EXPECT_DOUBLE_EQ(m["plan.at_once_s"].get<double>(), 0.01);
    EXPECT_DOUBLE_EQ(m["plan.wait_s"].get<double>(), 0.02);
    // the 2 Hz LED goes off at 250 ms, published before the transfer functions run
    EXPECT_DOUBLE_EQ(m["plan.ramp_s"].get<double>(), 0.25);
    EXPECT_DOUBLE_EQ(m["plan.last_s"].get<double>(), 0.45);
    const auto tr = read_traces(d / "run", "out.");
    EXPECT_NEAR(tr.at("out.x").at(100), 10.08, 1e-9);  // wait began at 20 ms
    EXPECT_NEAR(tr.at("out.x").at(300), 20.05, 1e-9);
    EXPECT_NEAR(tr.at("out.y").at(300), 20.04, 1e-9);  // what out.x held a run before
    EXPECT_EQ(tr.at("out.x").at(900), -1);
    EXPECT_NEAR(tr.at("out.y").at(900), 20.18, 1e-9);  // the last stage does not hold it: it keeps its value
    EXPECT_EQ(read_traces(d / "run", "plan.stage").at("plan.stage").at(300), 2);
    const std::string events = read_file(d / "run/events.csv");
    EXPECT_NE(events.find("250.000,plan,stage,ramp\n"), std::string::npos) << events;
}

TEST(Stages, bad_stage_lists_name_their_place) {
    temp_dir d;
    auto e = error_of(d, R"(duration_s: 1
transfer_functions:
  - name: plan
    type: stages
    rate_hz: 100
    stages:
      - {stage: first, out.x: 1}
      - {stage: second, out.x: 2}
)");
    EXPECT_NE(e.find("scene.yaml:7:17: plan.first: stage 'first' never ends (expected until: <condition>"), std::string::npos) << e;
    e = error_of(d, R"(duration_s: 1
transfer_functions:
  - name: plan
    type: stages
    rate_hz: 100
    stages:
      - {stage: first, until: "no.such > 1", out.x: 1}
      - {stage: second}
)");
    EXPECT_NE(e.find("scene.yaml:7:31: plan.first: no signal named 'no.such'"), std::string::npos) << e;
    e = error_of(d, R"(duration_s: 1
transfer_functions:
  - name: sum
    type: expression
    rate_hz: 100
    expression: "1"
    output: out.x
    stages:
      - {stage: first}
)");
    EXPECT_NE(e.find("scene.yaml:9:7: sum: only a stages transfer function has stages, not type expression (expected type: stages)"), std::string::npos) << e;
}
