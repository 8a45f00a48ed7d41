// Seed 001's head turning end to end: rendered LEDs → DVS event ratios → NEF ensembles →
// decoded motor command → head joint. In settled 100 ms windows of each LED state the decoded
// command matches eq. (1): left only → 1, right only → −1, both or none → 0.
#include <gtest/gtest.h>

#include <cmath>

#include "../test_util.hpp"

namespace neuroloop::test {

TEST(snake_headturn, decoded_command_follows_eq_1_in_settled_windows) {
    temp_dir d;
    const auto r = run_neuroloop("run " + source("scenes/snake_headturn.yaml") + " --no-video --out " + d / "r");
    ASSERT_EQ(r.status, 0) << r.output;
    auto t = read_traces(d / "r");
    const auto& cmd = t["brain.command.decoded[0]"];
    const auto& left = t["world.led_left.enabled"];
    const auto& right = t["world.led_right.enabled"];
    const auto& head = t["world.snake.joint_1.angle"];
    ASSERT_FALSE(cmd.empty());
    std::map<int, int> windows, matching;  // by desired command
    std::size_t head_right = 0, head_windows = 0;
    for (long w = 0; w + 100 <= cmd.rbegin()->first; w += 100) {
        // settled: the LED state has held since 300 ms before the window (it switches each second)
        if (w % 1000 < 300) continue;
        const int want = static_cast<int>(left.at(w) - right.at(w));
        double sum = 0;
        int n = 0;
        for (auto it = cmd.lower_bound(w); it != cmd.end() && it->first < w + 100; ++it) sum += it->second, ++n;
        ++windows[want];
        matching[want] += std::abs(sum / n - want) < 0.5;
        // the head turns to the side of M: M = 1 (left) is a negative joint_1
        ++head_windows;
        head_right += std::abs(head.at(w + 50) + 0.2 * want) < 0.05;
    }
    for (int want : {-1, 0, 1}) {
        ASSERT_GT(windows[want], 0) << "no settled window wanting " << want << ": the seed's LED schedule must cover every state";
        EXPECT_GE(matching[want], 0.9 * windows[want]) << "M = " << want << ": " << matching[want] << " of " << windows[want];
    }
    EXPECT_GE(head_right, 0.9 * static_cast<double>(head_windows)) << head_right << " of " << head_windows;
    // both LEDs on and both off each occur (they are the two cases of M = 0)
    bool both = false, none = false;
    for (const auto& [ms, on] : left) {
        both |= on > 0.5 && right.at(ms) > 0.5;
        none |= on < 0.5 && right.at(ms) < 0.5;
    }
    EXPECT_TRUE(both && none);
}

}  // namespace neuroloop::test
