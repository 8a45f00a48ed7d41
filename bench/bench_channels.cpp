// What a declared channel costs: 1000 squid neurons, 100 ms, with the K channel compiled or
// declared in the brain file (tabulated from its expressions).
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>

#include "neuroloop/brain/brain.hpp"
#include "neuroloop/scenario/scenario.hpp"

namespace {

using namespace neuroloop;

brain::brain_model squid_population(bool declared) {
    const std::string file = std::string("/tmp/neuroloop_bench_channels_") + (declared ? "d" : "c") + ".yaml";
    std::ofstream(file) << "dt_ms: 0.01\n"
                           "channels:\n"
                           "  - name: kdecl\n"
                           "    e_rev_mV: -77\n"
                           "    gates:\n"
                           "      - {name: n, power: 4, alpha: \"0.01*(v+55)/(1-exp(-(v+55)/10))\", beta: \"0.125*exp(-(v+65)/80)\"}\n"
                           "populations:\n"
                           "  - name: n\n"
                           "    size: 1000\n"
                           "    model: hh\n"
                        << (declared ? "    params: {gK_mS_cm2: 0}\n    channels: [{name: kdecl, g_mS_cm2: 36}]\n" : "")
                        << "    init: {v: {uniform: [-70, -50]}}\n"
                           "stimuli:\n"
                           "  - {target: n, kind: step, amplitude_nA: 1}\n";
    return brain::build_brain(scenario::read_brain_file(file), 1);
}

void hh_k_channel(benchmark::State& st) {
    const auto m = squid_population(st.range(0) == 1);
    core::thread_team team(1);
    brain::brain_state s(m, 1, 10000);
    for (auto _ : st) brain::advance(m, s, team, 10000);
    st.SetLabel(st.range(0) == 1 ? "declared" : "compiled");
    st.counters["neuron_updates/s"] = benchmark::Counter(1000.0 * 10000 * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(hh_k_channel)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
