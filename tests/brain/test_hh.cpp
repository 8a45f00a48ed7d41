// brains/reference/hh_squid.yaml against the reference (tests/reference/README.md): 10 µA/cm²
// from 10 to 60 ms; at area 10⁴ µm² that is 1 nA.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "brain_fixture.hpp"

using neuroloop::test::brain_run;

namespace {

std::vector<double> column(const std::string& file, int col) {
    std::ifstream in(neuroloop::test::source("tests/reference/" + file));
    std::vector<double> out;
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
        for (int c = 0; c < col; ++c) line = line.substr(line.find(',') + 1);
        out.push_back(std::stod(line));
    }
    return out;
}

struct hh_result {
    double worst_spike_ms = 1e9;  ///< worst |stamp + dt/2 − reference|
    double rms_v_mV = 1e9;        ///< over the 0.1 ms samples of the reference trace
};

hh_result run_hh(const std::string& integrator, double dt) {
    auto spec = neuroloop::test::reference_brain("hh_squid");
    spec.dt_ms = dt;
    spec.populations[0].integrator = integrator;
    brain_run b(spec);
    const auto ref_v = column("hh_squid_step10_trace.csv", 1);
    const auto ref_t = column("hh_squid_step10_spikes.csv", 1);
    const auto per_sample = static_cast<std::uint64_t>(std::llround(0.1 / dt));
    double sq = 0;
    for (std::size_t k = 0; k < ref_v.size(); ++k) {
        if (k) b.steps(per_sample);
        sq += std::pow(b.var("n", "v", 0) - ref_v[k], 2);
    }
    hh_result r;
    r.rms_v_mV = std::sqrt(sq / static_cast<double>(ref_v.size()));
    EXPECT_EQ(b.spikes.size(), ref_t.size()) << integrator << " at dt " << dt;
    if (b.spikes.size() != ref_t.size()) return r;
    r.worst_spike_ms = 0;
    for (std::size_t k = 0; k < ref_t.size(); ++k)
        r.worst_spike_ms = std::max(r.worst_spike_ms, std::abs(static_cast<double>(b.spikes[k].step) * dt + dt / 2 - ref_t[k]));
    return r;
}

}  // namespace

TEST(hh, crank_nicolson_matches_the_reference_at_second_order) {
    const auto r10 = run_hh("crank_nicolson", 0.01), r5 = run_hh("crank_nicolson", 0.005);
    EXPECT_LE(r10.worst_spike_ms, 0.01);  // measured 0.006 ms
    EXPECT_LE(r10.rms_v_mV, 0.05);        // measured 0.022 mV
    EXPECT_LT(r5.rms_v_mV, 0.35 * r10.rms_v_mV);  // second order: a quarter
}

TEST(hh, crank_nicolson_at_a_coarse_step) {
    EXPECT_LE(run_hh("crank_nicolson", 0.05).worst_spike_ms, 0.1);
}

TEST(hh, exponential_euler_is_first_order) {
    // the reference's note: Brian 2's exponential Euler misses the spikes by 0.25 ms at dt 10 µs
    const auto r10 = run_hh("exponential_euler", 0.01), r5 = run_hh("exponential_euler", 0.005);
    EXPECT_LE(r10.worst_spike_ms, 0.3);
    EXPECT_GT(r10.worst_spike_ms, 0.1);  // and no better: this is the first-order scheme
    EXPECT_GT(r5.rms_v_mV, 0.4 * r10.rms_v_mV);
    EXPECT_LT(r5.rms_v_mV, 0.6 * r10.rms_v_mV);
}
