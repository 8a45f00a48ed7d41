// Seed 000 end to end through the CLI: the dog's behaviour, read from events.csv, answers the
// actor — sit and bark within 300 ms of each bat action, stand and wag within 300 ms of the
// bone, lie and growl while nothing moves — and the same seed gives the same events.csv with
// one thread or two.
#include <gtest/gtest.h>

#include "../render/bar_video.hpp"
#include "../test_util.hpp"
#include "dog_events.hpp"

namespace neuroloop::test {


TEST(VnrDog, the_dog_answers_the_actor_and_repeats_itself) {
    temp_dir d;
    for (const auto& [run, threads] : {std::pair{"a", "1"}, std::pair{"b", "2"}})
        ASSERT_EQ(run_neuroloop("run " + source("scenes/vnr_dog.yaml") + " --no-video --threads " + threads + " --out " + d / run).status, 0);
    const std::string csv = read_file(d / "a" + "/events.csv");
    // identical but for the start row, which says how many threads ran
    const auto without_start = [](std::string s) { return s.erase(0, s.find("\n1.000,")); };
    EXPECT_EQ(without_start(csv), without_start(read_file(d / "b" + "/events.csv")));
    EXPECT_EQ(read_file(d / "a" + "/spikes.csv"), read_file(d / "b" + "/spikes.csv"));
    const trial_events e = parse_dog_events(csv);
    int threats = 0, offers = 0;
    for (const auto& [t, action] : e.actor) {
        if (action == "raise_bat" || action == "swing_bat") {
            EXPECT_EQ(e.at(t + 300), "sit_bark") << action << " at " << t << " ms";
            ++threats;
        }
        if (action == "offer_bone") {
            EXPECT_EQ(e.at(t + 300), "stand_wag_breathe") << action << " at " << t << " ms";
            ++offers;
        }
    }
    EXPECT_EQ(threats, 2);
    EXPECT_EQ(offers, 1);
    // the actor squats at 8 s and keeps still until the bone at 11 s: nothing dominates
    EXPECT_EQ(e.at(10500), "lie_growl");
}

TEST(VnrDog, a_person_before_a_real_camera_gets_the_same_answers) {
    // --camera puts a video in place of the dog's camera: 3 s of vertical motion, 3 s of
    // stillness, 3 s of horizontal motion, at the camera's 10 frames a second
    temp_dir d;
    const std::string video = d / "actor.avi";
    ASSERT_TRUE(write_bar_video(video, 10, {{bars::vertical, 30}, {bars::still, 30}, {bars::horizontal, 30}}));
    ASSERT_EQ(run_neuroloop("run " + source("scenes/vnr_dog.yaml") + " --duration-s 9 --no-video --camera nose=" + video + " --out " + d / "r").status, 0);
    const trial_events e = parse_dog_events(read_file(d / "r" + "/events.csv"));
    EXPECT_EQ(e.at(2500), "sit_bark");
    EXPECT_EQ(e.at(5500), "lie_growl");
    EXPECT_EQ(e.at(8500), "stand_wag_breathe");
}

}  // namespace neuroloop::test
