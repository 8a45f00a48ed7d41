// The dialogue scene through the CLI and events.csv: whenever the dog starts to growl, the actor
// steps back one control period later, on seeds 1, 2 and 3, whatever each seed makes the dog do
// before; the same seed gives the same events.csv with one thread or two; a bad condition is
// exit 2 at its location.
#include <gtest/gtest.h>

#include "../test_util.hpp"
#include "dog_events.hpp"

namespace neuroloop::test {

namespace {

double first(const trial_events& e, const std::string& action) {
    for (const auto& [t, a] : e.actor)
        if (a == action) return t;
    return -1;
}

// the growl that set off the step back: the behaviour switch at or before it
std::pair<double, std::string> switch_before(const trial_events& e, double t_ms) {
    auto it = e.behaviour.upper_bound(t_ms);
    if (it == e.behaviour.begin()) return {-1, ""};
    return *std::prev(it);
}

// the step back comes one control period (1 ms) after the behaviour switch to lie_growl, and
// was set off by its condition, armed at the squat (8 s)
void expect_step_back_answers_the_growl(const trial_events& e, const std::string& seed) {
    const double back = first(e, "step_back"), cue = first(e, "cue");
    ASSERT_GT(back, 8000) << "seed " << seed << ": no step back after the squat";
    EXPECT_EQ(cue, back) << "seed " << seed << ": the step back was not set off by its condition (timed out?)";
    const auto [growl_ms, behaviour] = switch_before(e, back);
    EXPECT_EQ(behaviour, "lie_growl") << "seed " << seed;
    EXPECT_GT(back, growl_ms) << "seed " << seed;
    EXPECT_LE(back - growl_ms, 1.0) << "seed " << seed << ": growl at " << growl_ms << " ms, step back at " << back << " ms";
    EXPECT_GE(growl_ms, 8000) << "seed " << seed << ": answered a growl from before the squat";
}

}  // namespace

TEST(VnrDogDialogue, the_actor_steps_back_one_step_after_the_dog_growls_for_every_seed) {
    temp_dir d;
    for (const std::string seed : {"1", "2"}) {
        // the dog growls 1.5 s after the squat at 8 s (9.5 s on seeds 1-5); the rest is not needed
        const auto r = run_neuroloop("run " + source("scenes/vnr_dog_dialogue.yaml") + " --duration-s 10.5 --no-video --seed " + seed + " --out " + d / seed);
        ASSERT_EQ(r.status, 0) << r.output;
        expect_step_back_answers_the_growl(parse_dog_events(read_file(d / seed + "/events.csv")), seed);
    }
}

TEST(VnrDogDialogue, the_same_seed_gives_the_same_dialogue_on_one_thread_or_two) {
    temp_dir d;
    for (const auto& [run, threads] : {std::pair{"a", "1"}, std::pair{"b", "2"}})
        ASSERT_EQ(run_neuroloop("run " + source("scenes/vnr_dog_dialogue.yaml") + " --duration-s 16 --no-video --threads " + threads + " --out " + d / run).status, 0);
    const std::string csv = read_file(d / "a" + "/events.csv");
    const auto without_start = [](std::string s) { return s.erase(0, s.find("\n1.000,")); };  // the start row names the threads
    EXPECT_EQ(without_start(csv), without_start(read_file(d / "b" + "/events.csv")));
    // the scene's seed 3 as a third seed; then the bone, and praise once the dog wags
    const trial_events e = parse_dog_events(csv);
    expect_step_back_answers_the_growl(e, "3");
    EXPECT_GT(first(e, "offer_bone"), first(e, "step_back"));
    EXPECT_GT(first(e, "say"), first(e, "offer_bone"));
}

TEST(VnrDogDialogue, a_misspelt_signal_or_bad_syntax_in_a_condition_is_exit_2_at_its_place) {
    temp_dir d;
    const std::string when = "when: \"motor.behaviour.playing.lie_growl > 0.5\"";
    for (const auto& [bad, says] : {std::pair{"when: \"motor.behaviour.playing.lie_grwl > 0.5\"", "did you mean 'motor.behaviour.playing.lie_growl'"},
                                    std::pair{"when: \"motor.behaviour.playing.lie_growl >\"", "Unexpected end of expression"}}) {
        const std::string scene = scene_variant(d, "vnr_dog_dialogue.yaml", {{when, bad}});
        for (const std::string& command : {std::string("check "), "run --no-video --duration-s 0.01 --out " + d / "never "}) {
            const auto r = run_neuroloop(command + scene);
            EXPECT_EQ(r.status, 2) << command << r.output;
            EXPECT_NE(r.output.find("vnr_dog_dialogue.yaml:38:"), std::string::npos) << r.output;
            EXPECT_NE(r.output.find(says), std::string::npos) << r.output;
            EXPECT_NE(r.output.find("(expected "), std::string::npos) << r.output;
        }
    }
}

}  // namespace neuroloop::test
