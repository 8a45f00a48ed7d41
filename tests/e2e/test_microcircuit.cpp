// The Potjans–Diesmann microcircuit at scale 0.1 through the CLI: each population's rate after the
// initial transient against the published full-scale rate, the layer ordering that a broken wiring
// (a transposed table, swapped E and I) would upset, and identical spikes on 1 and 2 threads in
// at most 12 bytes a synapse.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <sstream>

#include "../test_util.hpp"

namespace neuroloop::test {

namespace {

// full-scale rates [Hz] published with NEST's microcircuit example
const std::map<std::string, double> published{{"L23E", 0.943}, {"L23I", 3.026}, {"L4E", 4.368}, {"L4I", 5.882},
                                              {"L5E", 7.733},  {"L5I", 8.664},  {"L6E", 1.096}, {"L6I", 7.851}};
// sizes at scale 0.1
const std::map<std::string, double> size{{"L23E", 2068}, {"L23I", 583}, {"L4E", 2192}, {"L4I", 548},
                                         {"L5E", 485},   {"L5I", 107},  {"L6E", 1440}, {"L6I", 295}};

std::map<std::string, double> rates_after(const std::string& dir, double from_ms, double to_ms) {
    std::ifstream in(dir + "/spikes.csv");
    std::string line;
    std::getline(in, line);  // header
    std::map<std::string, double> count;
    while (std::getline(in, line)) {
        std::istringstream row(line);
        std::string t, pop;
        std::getline(row, t, ',');
        std::getline(row, pop, ',');
        if (std::stod(t) >= from_ms) ++count[pop];
    }
    std::map<std::string, double> rate;
    for (const auto& [pop, n] : size) rate[pop] = count[pop] / n / ((to_ms - from_ms) / 1000);
    return rate;
}

}  // namespace

TEST(microcircuit, scaled_rates_near_the_published_and_ordered_by_layer) {
    for (const char* seed : {"1", "2"}) {
        temp_dir d;
        const auto r = run_neuroloop("run " + source("scenes/potjans_diesmann.yaml") + " --duration-s 1.2 --threads 2 --seed " + seed + " --out " + d / "r");
        ASSERT_EQ(r.status, 0) << r.output;
        const auto rate = rates_after(d / "r", 200, 1200);
        for (const auto& [pop, want] : published) {
            // scaled to 0.1 the network keeps its mean input but not its correlations: its rates
            // are 10–35 % below the full network's, L2/3E's (the most sensitive, at 1 Hz) 57 %
            // (brains/README.md), so 45 % and 70 %
            const double tolerance = pop == "L23E" ? 0.7 : 0.45;
            EXPECT_NEAR(rate.at(pop), want, tolerance * want) << pop << ", seed " << seed;
        }
        // what the wiring decides: L5E fires several times faster than L2/3E and L6E, and in
        // layers 2/3, 4 and 6 the inhibitory population faster than the excitatory one (in L5 the
        // two are within 12 % of each other)
        EXPECT_GT(rate.at("L5E"), 4 * rate.at("L23E")) << "seed " << seed;
        EXPECT_GT(rate.at("L5E"), 3 * rate.at("L6E")) << "seed " << seed;
        EXPECT_GT(rate.at("L4E"), 2 * rate.at("L6E")) << "seed " << seed;
        for (const char* layer : {"L23", "L4", "L6"})
            EXPECT_GT(rate.at(std::string(layer) + "I"), rate.at(std::string(layer) + "E")) << layer << ", seed " << seed;
    }
}

TEST(microcircuit, same_spikes_on_one_and_two_threads_in_12_bytes_a_synapse) {
    temp_dir d;
    for (const char* threads : {"1", "2"}) {
        const auto r = run_neuroloop("run " + source("scenes/potjans_diesmann.yaml") + " --duration-s 0.2 --threads " + threads + " --out " + d / threads);
        ASSERT_EQ(r.status, 0) << r.output;
        // 3·10^6 synapses of 8 B, and the segments that group each neuron's by delay (about 12
        // synapses a segment at this scale): the target of 12 B
        const double bytes = nlohmann::json::parse(read_file(d / threads + "/summary.json"))["brain"]["bytes_per_synapse"];
        EXPECT_GT(bytes, 8.0);
        EXPECT_LE(bytes, 12.0) << threads << " threads";
    }
    const std::string one = read_file(d / "1/spikes.csv");
    EXPECT_GT(one.size(), 10000u);
    EXPECT_EQ(one, read_file(d / "2/spikes.csv"));
}

}  // namespace neuroloop::test
