// Short-term plasticity: the efficacy of each spike of a 20 Hz train against the Tsodyks–Markram
// recursion with augmentation (brain_spec.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "brain_fixture.hpp"

using neuroloop::test::brain_run;

namespace {

// brains/reference/stp_depressing.yaml with other short-term parameters: src fires once per
// 40 nA pulse, in the first step of each 50 ms period; dst's receptor hardly decays (τ = 10⁹ ms),
// so each arrival adds weight · efficacy to g
std::vector<double> efficacies(double U, double tau_rec, double tau_facil, double aug, double tau_aug, int spikes) {
    auto spec = neuroloop::test::reference_brain("stp_depressing");
    spec.projections[0].short_term = neuroloop::brain::short_term_spec{U, tau_rec, tau_facil, aug, tau_aug, {}};
    brain_run b(spec);
    const double decay = std::exp(-0.1 / 1.0e9);
    std::vector<double> out;
    for (int k = 0; k < spikes; ++k) {
        b.steps(1);  // the spike
        const double before = b.state.populations[1].g[0];
        b.steps(1);  // its arrival
        out.push_back(b.state.populations[1].g[0] - before * decay);
        b.steps(498);
    }
    EXPECT_EQ(b.spikes.size(), static_cast<std::size_t>(spikes));
    return out;
}

std::vector<double> recursion(double U, double tau_rec, double tau_facil, double aug, double tau_aug, int spikes) {
    const double gap = 50;
    const auto relax = [&](double tau) { return tau > 0 ? std::exp(-gap / tau) : 0.0; };
    std::vector<double> out;
    double u = U, r = 1, a = 1;
    for (int k = 0; k < spikes; ++k) {
        if (k) {
            const double u0 = u, r0 = r;
            u = U + u0 * (1 - U) * relax(tau_facil);
            r = 1 + (r0 - u0 * r0 - 1) * relax(tau_rec);
            a = 1 + (a + aug - 1) * relax(tau_aug);
        }
        out.push_back(u * r * a);
    }
    return out;
}

void expect_equal(const std::vector<double>& got, const std::vector<double>& want) {
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t k = 0; k < got.size(); ++k) EXPECT_NEAR(got[k], want[k], 1e-9) << "spike " << k;
}

}  // namespace

TEST(short_term, depression) {
    const auto e = efficacies(0.5, 800, 0, 0, 0, 8);
    expect_equal(e, recursion(0.5, 800, 0, 0, 0, 8));
    EXPECT_LT(e.back(), 0.5 * e.front());  // it depresses
}

TEST(short_term, facilitation) {
    const auto e = efficacies(0.1, 100, 1000, 0, 0, 8);
    expect_equal(e, recursion(0.1, 100, 1000, 0, 0, 8));
    EXPECT_GT(e.back(), 2 * e.front());  // it facilitates
}

TEST(short_term, augmentation) {
    const auto e = efficacies(0.5, 0, 0, 0.3, 500, 8);
    expect_equal(e, recursion(0.5, 0, 0, 0.3, 500, 8));
    EXPECT_GT(e.back(), e.front());
}
