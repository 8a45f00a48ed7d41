// Motor files: poses expanded into keyframes in radians; bad input names file:line:col.
#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "../test_util.hpp"
#include "neuroloop/scenario/motion_file.hpp"

using neuroloop::test::temp_dir;

namespace {
constexpr double deg = std::numbers::pi / 180;

const char* motions = R"(# angles in degrees, times in seconds
robot: dog
poses:
  stand: {neck: -10, leg: 5}
  sit: {neck: 20, leg: 45}
sequences:
  sit_bark:
    keyframes:
      - {at_s: 1.0, pose: sit}
      - {at_s: 1.2, pose: sit, joints: {mouth: 40, leg: 30}, sound: bark}
      - {at_s: 1.4, joints: {mouth: 0}}
    loop_s: [1.0, 1.4]
  stand:
    keyframes:
      - {at_s: 0.5, pose: stand}
)";

std::string error_of(const temp_dir& d, const std::string& text) {
    try {
        neuroloop::scenario::read_motion_file(d.file("motions.yaml", text));
    } catch (const neuroloop::core::input_error& e) {
        return e.what();
    }
    return "no error";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
}
}  // namespace

TEST(MotionFile, reads_poses_and_sequences_in_radians) {
    temp_dir d;
    const auto m = neuroloop::scenario::read_motion_file(d.file("motions.yaml", motions));
    EXPECT_EQ(m.robot, "dog");
    ASSERT_EQ(m.sequences.size(), 2u);
    const auto& s = m.sequences[0];
    EXPECT_EQ(s.name, "sit_bark");
    ASSERT_EQ(s.keyframes.size(), 3u);
    EXPECT_EQ(s.keyframes[0].at_s, 1.0);
    ASSERT_EQ(s.keyframes[0].joints_rad.size(), 2u);
    EXPECT_EQ(s.keyframes[0].joints_rad[0].first, "neck");
    EXPECT_NEAR(s.keyframes[0].joints_rad[0].second, 20 * deg, 1e-15);
    // the pose, then the overrides: leg replaced, mouth added
    const auto& k = s.keyframes[1];
    ASSERT_EQ(k.joints_rad.size(), 3u);
    EXPECT_EQ(k.joints_rad[1].first, "leg");
    EXPECT_NEAR(k.joints_rad[1].second, 30 * deg, 1e-15);
    EXPECT_EQ(k.joints_rad[2].first, "mouth");
    EXPECT_NEAR(k.joints_rad[2].second, 40 * deg, 1e-15);
    EXPECT_EQ(k.sound, "bark");
    EXPECT_EQ(k.loc.line, 10);
    EXPECT_TRUE(s.keyframes[2].sound.empty());
    ASSERT_TRUE(s.loop_s.has_value());
    EXPECT_EQ(s.loop_s->first, 1.0);
    EXPECT_EQ(s.loop_s->second, 1.4);
    EXPECT_FALSE(m.sequences[1].loop_s.has_value());
    EXPECT_NEAR(m.sequences[1].keyframes[0].joints_rad[0].second, -10 * deg, 1e-15);
}

TEST(MotionFile, plays_through_a_motion_player) {
    temp_dir d;
    neuroloop::motor::motion_player p(neuroloop::scenario::read_motion_file(d.file("motions.yaml", motions)), {"neck", "mouth", "leg"});
    std::vector<double> q(3, 0.0);
    p.start("sit_bark", 0, q);
    p.sample(1.2, q);
    EXPECT_NEAR(q[1], 40 * deg, 1e-12);
    EXPECT_NEAR(q[2], 30 * deg, 1e-12);
}

TEST(MotionFile, unknown_pose_names_file_line_col) {
    temp_dir d;
    const auto e = error_of(d, replaced(motions, "{at_s: 1.0, pose: sit}", "{at_s: 1.0, pose: sitt}"));
    EXPECT_NE(e.find("motions.yaml:9:27: sequences.sit_bark.keyframes[0].pose: unknown pose 'sitt', did you mean 'sit'?"), std::string::npos) << e;
    EXPECT_NE(e.find("(expected one of 'stand' or 'sit')"), std::string::npos) << e;
}

TEST(MotionFile, decreasing_at_s_names_file_line_col) {
    temp_dir d;
    const auto e = error_of(d, replaced(motions, "{at_s: 1.4,", "{at_s: 1.1,"));
    EXPECT_NE(e.find("motions.yaml:11:16: sequences.sit_bark.keyframes[2].at_s: at_s 1.1 does not come after the previous keyframe's 1.2"),
              std::string::npos)
        << e;
}

TEST(MotionFile, loops_must_lie_within_the_keyframes) {
    temp_dir d;
    auto e = error_of(d, replaced(motions, "loop_s: [1.0, 1.4]", "loop_s: [0.5, 1.4]"));
    EXPECT_NE(e.find("motions.yaml:12:13: sequences.sit_bark.loop_s: [0.5, 1.4] reaches outside the keyframes"), std::string::npos) << e;
    e = error_of(d, replaced(motions, "loop_s: [1.0, 1.4]", "loop_s: [1.4, 1.2]"));
    EXPECT_NE(e.find("motions.yaml:12:13: sequences.sit_bark.loop_s: start 1.4 is not before end 1.2"), std::string::npos) << e;
}

TEST(MotionFile, unknown_keys_and_empty_keyframes_are_errors) {
    temp_dir d;
    auto e = error_of(d, replaced(motions, "sound: bark", "sond: bark"));
    EXPECT_NE(e.find("motions.yaml:10:62: sequences.sit_bark.keyframes[1]: unknown key 'sond', did you mean 'sound'?"), std::string::npos) << e;
    e = error_of(d, replaced(motions, "{at_s: 1.4, joints: {mouth: 0}}", "{at_s: 1.4}"));
    EXPECT_NE(e.find("motions.yaml:11:9: sequences.sit_bark.keyframes[2]: keyframe does nothing (expected 'pose', 'joints' or 'sound')"),
              std::string::npos)
        << e;
    e = error_of(d, replaced(motions, "mouth: 40", "mouth: loud"));
    EXPECT_NE(e.find("motions.yaml:10:48: sequences.sit_bark.keyframes[1].joints.mouth: got 'loud'"), std::string::npos) << e;
}
