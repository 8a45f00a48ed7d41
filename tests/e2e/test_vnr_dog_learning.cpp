// Seed 000's reward learning through the CLI: over eight offers of the bone, each followed by a
// pet, the dog goes from ignoring the bone to standing and wagging; the learned weights move
// only at the rewards, and in the rewarded direction — scolding instead moves them the other way.
#include <algorithm>

#include <gtest/gtest.h>

#include "../test_util.hpp"
#include "dog_events.hpp"

namespace neuroloop::test {

namespace {

struct learning_run {
    trial_events events;
    std::vector<std::pair<double, double>> trials;  ///< offer → reward, ms
    std::map<long, double> weight;                  ///< mean weight of the learned synapses
    std::vector<double> pets;
};

learning_run run_learning(const std::string& scene, const std::string& dir) {
    const auto r = run_neuroloop("run " + scene + " --no-video --out " + dir);
    EXPECT_EQ(r.status, 0) << r.output;
    learning_run out;
    out.events = parse_dog_events(read_file(dir + "/events.csv"));
    double offer = -1;
    for (const auto& [t, action] : out.events.actor) {
        if (action == "offer_bone") offer = t;
        if (action == "pet") {
            out.pets.push_back(t);
            if (offer >= 0) out.trials.emplace_back(offer, t);
            offer = -1;
        }
    }
    out.weight = read_traces(dir, "bone_to_stand.weight")["brain.bone_to_stand.weight"];
    return out;
}

}  // namespace

TEST(VnrDogLearning, petting_teaches_the_dog_to_greet_the_bone) {
    temp_dir d;
    const learning_run run = run_learning(source("scenes/vnr_dog_learning.yaml"), d / "pet");
    ASSERT_EQ(run.trials.size(), 8u);
    const auto standing = [&](std::size_t k) { return run.events.fraction("stand_wag_breathe", run.trials[k].first, run.trials[k].second); };
    EXPECT_LT(standing(0), 0.2) << "the untrained dog already greets the bone";
    EXPECT_GT(standing(6), 0.7);
    EXPECT_GT(standing(7), 0.7);
    // the weight rises, and only in the step of a reward
    ASSERT_FALSE(run.weight.empty());
    const double w0 = run.weight.begin()->second, w1 = run.weight.rbegin()->second;
    EXPECT_GT(w1, w0 + 1.0) << "from " << w0 << " nS";
    double before = w0;
    for (const auto& [t, w] : run.weight) {
        if (w != before) {
            const bool at_a_pet = std::any_of(run.pets.begin(), run.pets.end(), [t = t](double p) { return t >= p && t <= p + 10; });
            EXPECT_TRUE(at_a_pet) << "the weight moved at " << t << " ms without a reward";
        }
        before = w;
    }
    EXPECT_TRUE(std::filesystem::exists(d / "pet" + "/figure.png"));
}

TEST(VnrDogLearning, scolding_moves_the_weights_the_other_way) {
    temp_dir d;
    const learning_run run = run_learning(scene_variant(d, "vnr_dog_learning.yaml", {{"signal: world.actor.reward, gain: 1", "signal: world.actor.reward, gain: -1"}}), d / "scold");
    ASSERT_FALSE(run.weight.empty());
    EXPECT_LT(run.weight.rbegin()->second, run.weight.begin()->second);
    EXPECT_LT(run.events.fraction("stand_wag_breathe", run.trials.back().first, run.trials.back().second), 0.2);
}

}  // namespace neuroloop::test
