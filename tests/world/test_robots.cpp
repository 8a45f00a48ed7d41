// The two robots end to end through the CLI: the dog stands and reaches the key poses of its
// motor sequences; the snake's gaits slither it forward, roll it sideways and turn it.
#include <cmath>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "../test_util.hpp"
#include "neuroloop/scenario/motion_file.hpp"

namespace neuroloop::test {

namespace {

/// The sample nearest to t_ms.
double sample_near(const std::map<long, double>& trace, double t_ms) {
    auto hi = trace.lower_bound(std::lround(t_ms));
    if (hi == trace.end()) return std::prev(hi)->second;
    if (hi == trace.begin()) return hi->second;
    const auto lo = std::prev(hi);
    return t_ms - static_cast<double>(lo->first) < static_cast<double>(hi->first) - t_ms ? lo->second : hi->second;
}

/// The scene's text with its relative model paths made absolute, so a variant can live anywhere.
std::string scene_text(const std::string& name) {
    std::string s = read_file(source("scenes/" + name));
    for (std::size_t p; (p = s.find("../models/")) != std::string::npos;) s.replace(p, 10, source("models/"));
    return s;
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
    const auto p = s.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    return p == std::string::npos ? s : s.replace(p, from.size(), to);
}

}  // namespace

TEST(Robots, dog_holds_its_standing_pose_for_a_minute) {
    temp_dir d;
    ASSERT_EQ(run_neuroloop("run " + source("scenes/dog_stand.yaml") + " --no-video --out " + d / "r").status, 0);
    auto t = read_traces(d / "r", "world.dog.");
    const auto& z = t["world.dog.pos.z"];
    const double reference = sample_near(z, 3000);  // stood up by 1.5 s, settled by 3 s
    double lo = reference, hi = reference;
    for (const auto& [ms, v] : z)
        if (ms >= 3000) lo = std::min(lo, v), hi = std::max(hi, v);
    EXPECT_EQ(z.rbegin()->first, 60000);
    EXPECT_LT(hi - lo, 0.01) << "body height varied from " << lo << " to " << hi << " m";
    EXPECT_GT(lo, 0.12) << "it sank";
    for (const char* a : {"world.dog.imu.roll", "world.dog.imu.pitch"}) EXPECT_LT(std::abs(sample_near(t[a], 60000)), 0.05) << a;
}

TEST(Robots, dog_reaches_the_key_poses_of_every_sequence) {
    temp_dir d;
    ASSERT_EQ(run_neuroloop("run " + source("scenes/dog_motions.yaml") + " --no-video --out " + d / "r").status, 0);
    const auto motions = scenario::read_motion_file(source("models/aibo/motions.yaml"));
    auto angles = read_traces(d / "r", ".angle");
    // each sequence start in events.csv, then each of its keyframes at start + at_s
    std::istringstream events(read_file(d / "r" + "/events.csv"));
    std::string line;
    int checked_sequences = 0, sounds = 0;
    while (std::getline(events, line)) {
        if (line.find(",sound,") != std::string::npos) ++sounds;
        const auto at = line.find(",motor.behaviour,sequence,");
        if (at == std::string::npos) continue;
        const double start_ms = std::stod(line.substr(0, at));
        const std::string name = line.substr(at + 26);
        const motor::motion_sequence* seq = nullptr;
        for (const auto& s : motions.sequences)
            if (s.name == name) seq = &s;
        ASSERT_TRUE(seq) << name;
        ++checked_sequences;
        for (const auto& k : seq->keyframes) {
            const double ms = start_ms + 1000 * k.at_s;
            if (ms > 35000) continue;
            for (const auto& [joint, value] : k.joints_rad) {
                const auto& trace = angles["world.dog." + joint + ".angle"];
                ASSERT_FALSE(trace.empty()) << joint;
                EXPECT_LT(std::abs(sample_near(trace, ms) - value), 0.05) << name << " at " << k.at_s << " s: " << joint;
            }
        }
    }
    EXPECT_EQ(checked_sequences, 7);
    EXPECT_GE(sounds, 4);  // barks and growls
}

namespace {
struct travel {
    double forward_bl_per_cycle, sideways_m, turn_deg_per_s;
};

// From the head's pose at whole cycles of the lateral wave, so the head's own swing cancels.
travel measure(const std::string& dir, double cycle_s, int cycles) {
    auto t = read_traces(dir, "world.snake.");
    const double a = 1000 * cycle_s, b = 1000 * cycle_s * (cycles + 1);
    const auto& x = t["world.snake.pos.x"];
    const auto& y = t["world.snake.pos.y"];
    double turned = 0, last = sample_near(t["world.snake.imu.yaw"], a);
    for (const auto& [ms, yaw] : t["world.snake.imu.yaw"])
        if (static_cast<double>(ms) > a && static_cast<double>(ms) <= b) turned += std::remainder(yaw - last, 2 * M_PI), last = yaw;
    return {(sample_near(x, b) - sample_near(x, a)) / 0.70 / cycles, sample_near(y, b) - sample_near(y, a), turned * 180 / M_PI / (cycle_s * cycles)};
}
}  // namespace

TEST(Robots, snake_slithers_forward_and_a_lateral_bias_turns_it) {
    temp_dir d;
    const double cycle = 2 * M_PI;  // ω_odd = 1 rad/s
    ASSERT_EQ(run_neuroloop("run " + source("scenes/snake_slithering.yaml") + " --no-video --out " + d / "straight").status, 0);
    const auto biased = d.file("biased.yaml", replaced(scene_text("snake_slithering.yaml"), "gait: slithering}",
                                                        "gait: slithering, script: [{at_s: 0, set: {bias_deg: 20}}]}"));
    ASSERT_EQ(run_neuroloop("run " + biased + " --no-video --out " + d / "biased").status, 0);
    const travel s = measure(d / "straight", cycle, 3), b = measure(d / "biased", cycle, 3);
    std::printf("slithering: %.3f body lengths/cycle, %.1f deg/s; with 20 deg bias %.1f deg/s\n", s.forward_bl_per_cycle, s.turn_deg_per_s, b.turn_deg_per_s);
    EXPECT_GT(s.forward_bl_per_cycle, 0.05);
    EXPECT_LT(std::abs(s.turn_deg_per_s), 1.0);
    EXPECT_LT(b.turn_deg_per_s, -2.0);  // positive lateral angles bend toward −y: a right turn
}

TEST(Robots, snake_rolls_sideways) {
    temp_dir d;
    ASSERT_EQ(run_neuroloop("run " + source("scenes/snake_rolling.yaml") + " --no-video --out " + d / "r").status, 0);
    const travel r = measure(d / "r", 2.0, 4);  // ω = π rad/s: a 2 s period
    const double per_roll = r.sideways_m / 4, ideal = M_PI * 0.060;
    std::printf("rolling: %.3f m sideways per cycle (a Ø60 mm cylinder rolls %.3f m)\n", per_roll, ideal);
    EXPECT_GT(std::abs(per_roll), 0.5 * ideal);
}

}  // namespace neuroloop::test
