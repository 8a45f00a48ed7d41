// Key-framed motor sequences: exact keys, continuity, loops, sound events, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "neuroloop/motor/motion.hpp"

using namespace neuroloop::motor;

namespace {
const std::vector<std::string> joints = {"neck", "mouth", "tail", "leg"};

keyframe key(double at_s, std::vector<std::pair<std::string, double>> j, std::string sound = {}) {
    return {at_s, std::move(j), std::move(sound), {"dog.yaml", 7, 9}};
}

motion_file demo() {
    motion_file f;
    f.robot = "dog";
    f.sequences.push_back({"nod", {key(0.5, {{"neck", 1.0}}), key(1.0, {{"neck", -0.5}, {"mouth", 0.3}}), key(2.0, {{"neck", 0.2}})}, {}, {}});
    f.sequences.push_back({"bark",
                           {key(0.5, {{"mouth", 0}}, "start"), key(1.0, {{"mouth", 0.7}}, "bark"), key(1.5, {{"mouth", 0}}, "close")},
                           std::pair{0.5, 1.5},
                           {}});
    return f;
}
}  // namespace

TEST(Motion, reaches_each_keyframe_exactly_and_moves_continuously) {
    motion_player p(demo(), joints);
    std::vector<double> q = {0.1, 0.2, 0.7, 9.0};
    p.start("nod", 0, q);
    EXPECT_EQ(p.current(), "nod");
    p.sample(0, q);
    EXPECT_EQ(q[0], 0.1);  // starts from where the joints were
    p.sample(0.5, q);
    EXPECT_EQ(q[0], 1.0);
    EXPECT_DOUBLE_EQ(q[1], 0.25);  // mouth halfway through its first segment, 0.2 → 0.3 over [0, 1]
    p.sample(1.0, q);
    EXPECT_EQ(q[0], -0.5);
    EXPECT_EQ(q[1], 0.3);
    p.sample(2.0, q);
    EXPECT_EQ(q[0], 0.2);

    std::vector<double> prev = {0.1, 0.2, 0.7, 9.0};
    q = prev;
    p.start("nod", 10, q);
    double worst = 0;
    for (int k = 0; k <= 3000; ++k) {
        p.sample(10 + k * 1e-3, q);
        for (std::size_t j = 0; j < q.size(); ++j) worst = std::max(worst, std::abs(q[j] - prev[j]));
        prev = q;
    }
    // steepest segment: 1.0 → −0.5 in 0.5 s, smoothstep peaks at 1.5× the mean slope, 4.5 rad/s
    EXPECT_LT(worst, 4.6e-3);
    EXPECT_GT(worst, 4.0e-3);
    EXPECT_EQ(q[2], 0.7);  // tail and leg not in the sequence: untouched
    EXPECT_EQ(q[3], 9.0);
    EXPECT_NEAR(q[0], 0.2, 1e-15);  // the last key is held
    EXPECT_FALSE(p.finished(11.9));
    EXPECT_TRUE(p.finished(12.0));
}

TEST(Motion, never_overshoots_the_keys) {
    motion_player p(demo(), joints);
    std::vector<double> q = {0.1, 0.2, 0.7, 9.0};
    p.start("nod", 0, q);
    for (int k = 0; k <= 2000; ++k) {
        p.sample(k * 1e-3, q);
        ASSERT_LE(q[0], 1.0);
        ASSERT_GE(q[0], -0.5);
    }
}

TEST(Motion, loops_and_fires_each_sound_once_per_pass) {
    motion_player p(demo(), joints);
    std::vector<double> q(4, 0.0);
    q[1] = 0.4;
    p.start("bark", 0, q);
    std::map<std::string, std::vector<double>> fired;
    double worst = 0, prev = q[1];
    for (int k = 0; k <= 5600; ++k) {
        const double t = k * 1e-3;
        p.sample(t, q);
        for (auto s : p.sounds_since_last_sample()) fired[std::string(s)].push_back(t);
        if (k > 0) worst = std::max(worst, std::abs(q[1] - prev));
        prev = q[1];
        if (k == 2000 || k == 4000) {
            EXPECT_NEAR(q[1], 0.7, 1e-12) << "t " << t;
        }
        if (k == 2500 || k == 4500) {
            EXPECT_NEAR(q[1], 0.0, 1e-12) << "t " << t;
        }
    }
    EXPECT_LT(worst, 2.2e-3);  // across the wrap too: the loop's ends agree
    EXPECT_FALSE(p.finished(100));

    const auto near = [](const std::vector<double>& got, std::vector<double> want) {
        ASSERT_EQ(got.size(), want.size());
        for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 1.01e-3);
    };
    near(fired["bark"], {1.0, 2.0, 3.0, 4.0, 5.0});
    near(fired["close"], {1.5, 2.5, 3.5, 4.5, 5.5});
    near(fired["start"], {0.5, 1.5, 2.5, 3.5, 4.5, 5.5});
}

TEST(Motion, a_long_sample_interval_still_fires_every_pass) {
    motion_player p(demo(), joints);
    std::vector<double> q(4, 0.0);
    p.start("bark", 2, q);
    p.sample(2, q);
    EXPECT_TRUE(p.sounds_since_last_sample().empty());
    p.sample(5.25, q);  // sequence time 3.25: bark at 1, 2, 3
    int barks = 0;
    for (auto s : p.sounds_since_last_sample()) barks += s == "bark";
    EXPECT_EQ(barks, 3);
    p.sample(5.3, q);
    EXPECT_TRUE(p.sounds_since_last_sample().empty());
}

TEST(Motion, a_new_sequence_starts_from_the_present_targets) {
    motion_player p(demo(), joints);
    std::vector<double> q(4, 0.0);
    p.start("bark", 0, q);
    p.sample(0.8, q);
    const double mouth = q[1];
    ASSERT_GT(mouth, 0.1);
    p.start("nod", 0.8, q);
    p.sample(0.8, q);
    EXPECT_EQ(q[1], mouth);
    p.sample(1.8, q);
    EXPECT_EQ(q[1], 0.3);
}

TEST(Motion, an_unknown_joint_is_an_input_error_at_the_keyframe) {
    auto f = demo();
    f.sequences[1].keyframes[1].joints_rad[0].first = "mouht";
    try {
        motion_player p(f, joints);
        FAIL() << "no error";
    } catch (const neuroloop::core::input_error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("dog.yaml:7:9: sequence 'bark': unknown joint 'mouht', did you mean 'mouth'?"), std::string::npos) << m;
    }
}

TEST(Motion, an_unknown_sequence_lists_the_known_ones) {
    motion_player p(demo(), joints);
    std::vector<double> q(4, 0.0);
    try {
        p.start("barc", 0, q);
        FAIL() << "no error";
    } catch (const std::invalid_argument& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("unknown motion sequence 'barc', did you mean 'bark'?"), std::string::npos) << m;
        EXPECT_NE(m.find("'nod' or 'bark'"), std::string::npos) << m;
    }
    EXPECT_TRUE(p.finished(0));
    EXPECT_EQ(p.current(), "");
}

TEST(Motion, times_and_loops_are_checked) {
    auto f = demo();
    f.sequences[0].keyframes[2].at_s = 0.9;
    EXPECT_THROW(motion_player(f, joints), neuroloop::core::input_error);
    f = demo();
    f.sequences[1].loop_s = std::pair{0.5, 1.6};
    EXPECT_THROW(motion_player(f, joints), neuroloop::core::input_error);
}
