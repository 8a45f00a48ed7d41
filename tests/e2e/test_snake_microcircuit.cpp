// The loop through two Potjans–Diesmann columns end to end: rendered LEDs → DVS event ratios →
// each column's thalamus → L4 … L5E rates → head joint. While one LED alone is on, its side's
// column fires more in L5E and the head turns toward it.
#include <gtest/gtest.h>

#include "../test_util.hpp"

namespace neuroloop::test {

TEST(snake_microcircuit, the_l5_readout_turns_the_head_toward_the_lit_side) {
    temp_dir d;
    // seed 2 lights the right LED alone in [1, 2) s and [3, 4) s, the left one alone in [2, 3) s
    const auto r = run_neuroloop("run " + source("scenes/snake_microcircuit.yaml") + " --duration-s 4 --no-video --out " + d / "r");
    ASSERT_EQ(r.status, 0) << r.output;
    auto t = read_traces(d / "r");
    const auto& left = t["world.led_left.enabled"];
    const auto& right = t["world.led_right.enabled"];
    const auto& l5_left = t["brain.L5E_left.rate_hz"];
    const auto& l5_right = t["brain.L5E_right.rate_hz"];
    const auto& cmd = t["cmd.snake.joint_1"];
    const auto& head = t["world.snake.joint_1.angle"];
    int windows[2] = {0, 0};
    for (long w = 0; w + 1000 <= 4000; w += 1000) {
        const int side = left.at(w + 500) > 0.5 && right.at(w + 500) < 0.5 ? 0 : right.at(w + 500) > 0.5 && left.at(w + 500) < 0.5 ? 1 : -1;
        if (side < 0) continue;
        ++windows[side];
        // from 300 ms after the switch: the readout's 50 ms windows have seen the new input
        // the head's angle too as a mean: the slithering body swings it by ±0.1 rad about its aim
        double diff = 0, command = 0, angle = 0;
        int n = 0;
        for (long ms = w + 300; ms < w + 1000; ms += 10, ++n) {
            diff += l5_left.at(ms) - l5_right.at(ms);
            command += cmd.at(ms);
            angle += head.at(ms);
        }
        diff /= n, command /= n, angle /= n;
        const double toward = side == 0 ? 1 : -1;  // left: more L5E on the left, a negative joint_1
        EXPECT_GT(toward * diff, 1.5) << "window at " << w << " ms: L5E left − right " << diff << " Hz";
        EXPECT_LT(toward * command, -0.05) << "window at " << w << " ms: command " << command;
        EXPECT_LT(toward * angle, -0.03) << "window at " << w << " ms: head " << angle;
    }
    EXPECT_EQ(windows[0], 1);
    EXPECT_EQ(windows[1], 2);
}

}  // namespace neuroloop::test
