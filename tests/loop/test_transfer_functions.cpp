// Transfer functions through a whole trial: a blinking LED drives probability pulses, so the
// column fires while the LED is on and is silent while it is off; population_rate reads it back.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "../test_util.hpp"
#include "neuroloop/loop/trial.hpp"
#include "neuroloop/scenario/scenario.hpp"

using namespace neuroloop::test;

TEST(transfer_functions, led_gates_probability_pulses_and_rate_is_read_back) {
    temp_dir d;
    d.file("brain.yaml", R"(dt_ms: 0.1
populations:
  - {name: col, size: 200, model: lif_cond, params: {t_ref_ms: 2}}
stimuli:
  - {name: eye, target: col, kind: probability_pulses, amplitude_nA: 3, width_ms: 1, period_ms: 1}
)");
    const auto scene = d.file("scene.yaml", R"(brain: brain.yaml
duration_s: 1
world:
  objects:
    - {name: led, kind: blinker, frequency_hz: 5, duty: 0.5}
transfer_functions:
  - {name: eye_tf, type: pulse_probability, rate_hz: 1000, stimulus: eye, signal: world.led.on, gain: 0.05}
  - {name: rate_tf, type: population_rate, rate_hz: 100, population: col}
)");
    neuroloop::loop::run_options o;
    o.out_dir = d / "run";
    ASSERT_EQ(neuroloop::loop::trial(neuroloop::scenario::read_scenario(scene), o).run().exit_code, 0);

    std::istringstream spikes(read_file(d / "run/spikes.csv"));
    std::string line;
    std::getline(spikes, line);
    int on = 0, off = 0;
    while (std::getline(spikes, line)) {
        const double phase = std::fmod(std::stod(line), 200.0);  // LED on for [0, 100) of every 200 ms
        if (phase >= 5 && phase < 95) ++on;
        if (phase >= 105 && phase < 195) ++off;
    }
    EXPECT_GT(on, 3000);  // ≈ 0.05 × 90 ms × 200 neurons × 5 periods = 4500, less refractoriness
    EXPECT_EQ(off, 0);

    // the read-back rate over the 10 ms before: ≈ 50 Hz while on (t = 250), 0 while off (t = 350)
    const std::string traces = read_file(d / "run/traces.csv");
    EXPECT_EQ(traces.find("250.000,brain.col.rate_hz,0\n"), std::string::npos);
    EXPECT_NE(traces.find("350.000,brain.col.rate_hz,0\n"), std::string::npos);
}

TEST(transfer_functions, state_readout_publishes_a_leaky_integrator) {
    temp_dir d;
    d.file("brain.yaml", R"(dt_ms: 0.1
populations:
  - {name: motor, size: 2, model: leaky_integrator}
stimuli:
  - {target: motor, kind: step, amplitude_nA: 1, first: 1, count: 1}
)");
    const auto scene = d.file("scene.yaml", R"(brain: brain.yaml
duration_s: 0.1
transfer_functions:
  - {name: read1, type: state_readout, rate_hz: 1000, population: motor, neuron: 1, gain: 0.01, output: motor.cmd}
  - {name: mean, type: state_readout, rate_hz: 1000, population: motor}
)");
    neuroloop::loop::run_options o;
    o.out_dir = d / "run";
    ASSERT_EQ(neuroloop::loop::trial(neuroloop::scenario::read_scenario(scene), o).run().exit_code, 0);
    const std::string traces = read_file(d / "run/traces.csv");
    // at 20 ms, neuron 1 is at 100 (1 − e^{−1}) mV: 0.632 after the gain; the mean is half of it
    EXPECT_NE(traces.find("20.000,motor.cmd,0.632120559"), std::string::npos);
    EXPECT_NE(traces.find("20.000,brain.motor.v,31.6060279"), std::string::npos);
}
