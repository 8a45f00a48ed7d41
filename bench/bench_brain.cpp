// Micro-benchmarks of the brain step on the COBA network: warm up, snapshot the state, restore it
// outside the timed region, time the advance.
#include <benchmark/benchmark.h>

#include "neuroloop/brain/brain.hpp"
#include "neuroloop/scenario/scenario.hpp"

namespace {

using namespace neuroloop;

const brain::brain_model& coba() {
    static const brain::brain_model m = brain::build_brain(scenario::read_brain_file(NEUROLOOP_SOURCE_DIR "/brains/coba.yaml"), 1);
    return m;
}

// 100 ms of COBA (1000 brain steps) per iteration
void coba_advance(benchmark::State& st) {
    const auto threads = static_cast<std::size_t>(st.range(0));
    const auto& m = coba();
    core::thread_team team(threads);
    brain::brain_state warm(m, threads, 1000);
    brain::advance(m, warm, team, 2000);  // settle into the asynchronous-irregular regime
    brain::brain_state s = warm;
    for (auto _ : st) {
        st.PauseTiming();
        s = warm;
        st.ResumeTiming();
        brain::advance(m, s, team, 1000);
    }
    st.counters["neuron_updates/s"] = benchmark::Counter(static_cast<double>(m.n_neurons) * 1000 * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
    st.counters["sim_s/s"] = benchmark::Counter(0.1 * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(coba_advance)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void thread_team_barrier(benchmark::State& st) {
    core::thread_team team(static_cast<std::size_t>(st.range(0)));
    for (auto _ : st) team.run([&](std::size_t) {
            for (int k = 0; k < 1000; ++k) team.sync();
        });
    st.counters["barriers/s"] = benchmark::Counter(1000.0 * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(thread_team_barrier)->Arg(1)->Arg(2)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
