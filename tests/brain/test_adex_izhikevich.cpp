// AdEx and Izhikevich against reference spike times (tests/reference/README.md). A spike is
// stamped with the start of the step in which the threshold is crossed, so a stamp s stands for
// a crossing in (s, s + dt]: we compare s + dt/2 with the reference, allowing dt/2 plus the
// integrator's error.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "brain_fixture.hpp"

using neuroloop::test::brain_run;

namespace {

std::vector<double> reference_spikes(const std::string& model, const std::string& variant) {
    std::ifstream in(neuroloop::test::source("tests/reference/adex_izh_spikes.csv"));
    std::vector<double> t;
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
        std::stringstream row(line);
        std::string m, v, k, ms;
        std::getline(row, m, ',');
        std::getline(row, v, ',');
        std::getline(row, k, ',');
        std::getline(row, ms, ',');
        if (m == model && v == variant) t.push_back(std::stod(ms));
    }
    return t;
}

// worst |stamp + dt/2 − reference| over all spikes; -1 if the spike counts differ
double worst_error(neuroloop::brain::brain_spec spec, const std::string& model, const std::string& variant, double dt) {
    spec.dt_ms = dt;
    brain_run b(spec);
    b.steps(static_cast<std::uint64_t>(std::llround(450 / dt)));
    const auto ref = reference_spikes(model, variant);
    EXPECT_FALSE(ref.empty());
    if (ref.size() != b.spikes.size()) {
        ADD_FAILURE() << model << "/" << variant << ": " << b.spikes.size() << " spikes, reference has " << ref.size();
        return -1;
    }
    double worst = 0;
    for (std::size_t k = 0; k < ref.size(); ++k)
        worst = std::max(worst, std::abs(static_cast<double>(b.spikes[k].step) * dt + dt / 2 - ref[k]));
    return worst;
}

// brains/reference/adex_tonic.yaml with another V_cut or integrator
neuroloop::brain::brain_spec adex(double v_cut, const std::string& integrator) {
    auto spec = neuroloop::test::reference_brain("adex_tonic");
    spec.populations[0].params["V_cut_mV"].value = v_cut;
    spec.populations[0].integrator = integrator;
    return spec;
}

neuroloop::brain::brain_spec izh_rs() { return neuroloop::test::reference_brain("izhikevich_rs"); }

}  // namespace

// The reset happens at the end of the step in which the threshold is crossed, which delays each
// interval by up to dt: a first-order error that accumulates over the 400 ms. At dt 5 µs it stays
// within 0.1 ms, under 1 % of the shortest interval (13.6 ms for AdEx, 44.8 ms for Izhikevich).
TEST(adex, spike_times_match_the_reference_for_each_v_cut) {
    const double dt = 0.005;
    EXPECT_LE(worst_error(adex(20, "rk2"), "adex", "vcut20", dt), 0.1);
    EXPECT_LE(worst_error(adex(0, "rk2"), "adex", "vcut0", dt), 0.1);
    EXPECT_LE(worst_error(adex(-40.4, "rk2"), "adex", "vcutVT5DT", dt), 0.1);
}

TEST(adex, error_shrinks_with_the_step_and_euler_is_worse) {
    const double e10 = worst_error(adex(20, "rk2"), "adex", "vcut20", 0.01);
    const double e5 = worst_error(adex(20, "rk2"), "adex", "vcut20", 0.005);
    EXPECT_LT(e5, 0.7 * e10);  // first order: about half
    EXPECT_GT(worst_error(adex(20, "euler"), "adex", "vcut20", 0.01), e10);
}

TEST(izhikevich, regular_spiking_matches_the_reference) {
    EXPECT_LE(worst_error(izh_rs(), "izh", "rs", 0.005), 0.1);
    EXPECT_LT(worst_error(izh_rs(), "izh", "rs", 0.01), 0.5 * worst_error(izh_rs(), "izh", "rs", 0.02));
}
