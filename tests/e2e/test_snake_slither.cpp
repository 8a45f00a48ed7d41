// Seed 001's slithering toward an LED through the CLI: steered by the DVS's event centroid, and by
// the turning rule learnt from exploration (brains/snake_turning.yaml) from placements that no
// exploration episode used; with the rule's sign reversed the snake turns away and never gets
// there. The exploration tool itself records only pairs that turn toward the LED.
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../test_util.hpp"

namespace neuroloop::test {

namespace {

nlohmann::json metrics_of_run(const std::string& scene, const std::string& dir) {
    const auto r = run_neuroloop("run " + scene + " --no-video --out " + dir);
    EXPECT_EQ(r.status, 0) << r.output;
    return nlohmann::json::parse(read_file(dir + "/summary.json"))["metrics"];
}

}  // namespace

TEST(SnakeSlither, the_dvs_steers_the_snake_to_the_led) {
    temp_dir d;
    const auto m = metrics_of_run(source("scenes/snake_slither.yaml"), d / "r");
    EXPECT_GE(m["reach.reached_s"].get<double>(), 0) << "closest " << m["reach.min"];
    EXPECT_TRUE(std::filesystem::exists(d / "r" + "/figure.png"));
}

TEST(SnakeSlither, the_learnt_turning_rule_reaches_leds_it_was_not_trained_on) {
    temp_dir d;
    // 20° left at 1.1 m (the scene's own), and 15° right at 0.95 m; training used ±8 … ±27° at 1 m
    const auto left = metrics_of_run(source("scenes/snake_turning.yaml"), d / "left");
    EXPECT_GE(left["reach.reached_s"].get<double>(), 0) << "closest " << left["reach.min"];
    // the rule steers every 10 ms: that is a trace, not thousands of events
    EXPECT_EQ(read_file(d / "left" + "/events.csv").find(",motor.gait,gait,"), std::string::npos);
    const auto right = metrics_of_run(scene_variant(d, "snake_turning.yaml", {{"xyz_m: [1.034, 0.376, 0.05]", "xyz_m: [0.918, -0.246, 0.05]"}}), d / "right");
    EXPECT_GE(right["reach.reached_s"].get<double>(), 0) << "closest " << right["reach.min"];
    const auto reversed = metrics_of_run(scene_variant(d, "snake_turning.yaml", {{"gain: 20", "gain: -20"}}), d / "reversed");
    EXPECT_EQ(reversed["reach.reached_s"].get<double>(), -1) << "closest " << reversed["reach.min"];
}

TEST(SnakeSlither, exploration_records_turns_toward_the_led) {
    temp_dir d;
    const auto r = run_command(source("tools/learn_turning.py") + " --bearings -20 20 --episodes 3 --seed 7 --out " + d / "rule.yaml");
    ASSERT_EQ(r.status, 0) << r.output;
    // each recorded pair: "#   <bearing>°  <centroid>  <bias>°  <time> s"; an LED to the left
    // (negative centroid) is centred by a left turn (negative bias), unless the bias is too small to matter
    std::istringstream in(read_file(d / "rule.yaml"));
    int recorded = 0;
    bool in_log = false;
    for (std::string line; std::getline(in, line);) {
        if (line.find("Every recorded pair") != std::string::npos) in_log = true;
        if (!in_log || line.find(" s") == std::string::npos || line.find("°") == std::string::npos || line[0] != '#') continue;
        std::istringstream row(line.substr(1));
        std::string bearing, bias;
        double centroid = 0;
        row >> bearing >> centroid >> bias;
        const double b = std::stod(bias);
        if (std::abs(b) > 5) EXPECT_EQ(b > 0, centroid > 0) << line;
        ++recorded;
    }
    EXPECT_GE(recorded, 2);
    EXPECT_EQ(run_neuroloop("check " + scene_variant(d, "snake_turning.yaml", {{source("brains/snake_turning.yaml"), d / "rule.yaml"}})).status, 0);
}

}  // namespace neuroloop::test
