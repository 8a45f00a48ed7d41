// Short-term plasticity: the efficacy of each spike of a 20 Hz train against the Tsodyks–Markram
// recursion with augmentation (brain_spec.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "brain_fixture.hpp"

using neuroloop::test::brain_run;

namespace {

// src fires once per 40 nA pulse, in the first step of each 50 ms period; dst's receptor hardly
// decays (τ = 10⁹ ms), so each arrival adds weight · efficacy to g
std::vector<double> efficacies(const std::string& short_term, int spikes) {
    brain_run b(R"(
dt_ms: 0.1
populations:
  - {name: src, size: 1, model: lif_cond, integrator: euler, params: {t_ref_ms: 2}}
  - {name: dst, size: 1, model: lif_cond, params: {V_th_mV: 1000}, receptors: [{name: r, tau_ms: 1.0e9, e_rev_mV: 0}]}
projections:
  - {from: src, to: dst, receptor: r, rule: one_to_one, weight_nS: 1, delay_ms: 0.1, short_term: )" + short_term + R"(}
stimuli:
  - {target: src, kind: pulse_train, amplitude_nA: 40, width_ms: 0.1, period_ms: 50}
)");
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
    const auto e = efficacies("{U: 0.5, tau_rec_ms: 800}", 8);
    expect_equal(e, recursion(0.5, 800, 0, 0, 0, 8));
    EXPECT_LT(e.back(), 0.5 * e.front());  // it depresses
}

TEST(short_term, facilitation) {
    const auto e = efficacies("{U: 0.1, tau_rec_ms: 100, tau_facil_ms: 1000}", 8);
    expect_equal(e, recursion(0.1, 100, 1000, 0, 0, 8));
    EXPECT_GT(e.back(), 2 * e.front());  // it facilitates
}

TEST(short_term, augmentation) {
    const auto e = efficacies("{U: 0.5, aug_delta: 0.3, tau_aug_ms: 500}", 8);
    expect_equal(e, recursion(0.5, 0, 0, 0.3, 500, 8));
    EXPECT_GT(e.back(), e.front());
}
