// Micro-benchmarks of the brain step on the COBA network: warm up, snapshot the state, restore it
// outside the timed region, time the advance.
#include <benchmark/benchmark.h>

#include <map>

#include "neuroloop/brain/brain.hpp"
#include "neuroloop/scenario/scenario.hpp"

namespace {

using namespace neuroloop;

// COBA, optionally scaled up `scale` times at a constant in-degree (p / scale), so the
// working set outgrows the caches the two workers share
const brain::brain_model& coba(int scale) {
    static std::map<int, brain::brain_model> built;
    if (!built.count(scale)) {
        auto spec = scenario::read_brain_file(NEUROLOOP_SOURCE_DIR "/brains/coba.yaml");
        for (auto& p : spec.populations) p.size *= static_cast<std::size_t>(scale);
        for (auto& p : spec.projections) p.probability /= scale;
        built.emplace(scale, brain::build_brain(spec, 1));
    }
    return built.at(scale);
}

// 100 ms of COBA (1000 brain steps) per iteration; args: threads, scale
void coba_advance(benchmark::State& st) {
    const auto threads = static_cast<std::size_t>(st.range(0));
    const auto& m = coba(static_cast<int>(st.range(1)));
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
BENCHMARK(coba_advance)->Args({1, 1})->Args({2, 1})->Args({1, 10})->Args({2, 10})->Unit(benchmark::kMillisecond)->UseRealTime();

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
