// NEF ensembles against Nengo's construction: rate-model decoding of x ∈ [−1, 1], a function
// fitted from 10 samples, and the decoded value of the running spiking ensemble through its
// 5 ms synapse, alone and through a decoded connection.
#include <gtest/gtest.h>

#include <cmath>

#include "brain_fixture.hpp"
#include "neuroloop/brain/nef.hpp"

using namespace neuroloop;
using neuroloop::test::brain_run;

namespace {

brain::ensemble_spec nengo_defaults(std::size_t neurons) {
    brain::ensemble_spec p;
    p.neurons = neurons;
    return p;
}

// x on a uniform grid of [−1, 1], one row per point
Eigen::MatrixXd grid(std::size_t n) {
    Eigen::MatrixXd x(static_cast<Eigen::Index>(n), 1);
    for (std::size_t k = 0; k < n; ++k) x(static_cast<Eigen::Index>(k), 0) = -1 + 2.0 * static_cast<double>(k) / static_cast<double>(n - 1);
    return x;
}

double rms(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return std::sqrt((a - b).squaredNorm() / static_cast<double>(a.size())); }

}  // namespace

TEST(nef, lif_rate_is_the_analytic_rate) {
    // J = 2: 1 / (τ_ref + τ_rc ln 2) = 1 / (2 ms + 20 ms · 0.6931)
    EXPECT_NEAR(brain::nef::lif_rate(2, 20, 2), 1000 / (2 + 20 * std::log(2.0)), 1e-9);
    EXPECT_EQ(brain::nef::lif_rate(1, 20, 2), 0);
}

TEST(nef, gains_and_biases_give_the_drawn_max_rates_and_intercepts) {
    const auto e = brain::nef::make_ensemble(nengo_defaults(200), 7);
    for (Eigen::Index i = 0; i < e.gain.size(); ++i) {
        // at x = e_i (the preferred direction at the radius) the rate is within 200–400 Hz
        const double at_max = brain::nef::lif_rate(e.gain[i] + e.bias[i], 20, 2);
        EXPECT_GE(at_max, 200 - 1e-6);
        EXPECT_LE(at_max, 400 + 1e-6);
        const double intercept = (1 - e.bias[i]) / e.gain[i];  // where J reaches threshold
        EXPECT_GE(intercept, -1 - 1e-9);
        EXPECT_LE(intercept, 0.9 + 1e-9);
    }
}

TEST(nef, rate_decoding_of_200_neurons_is_within_0_02_rms) {
    const auto e = brain::nef::make_ensemble(nengo_defaults(200), 7);
    const Eigen::MatrixXd fit = brain::nef::eval_points(e, brain::nef::default_eval_points(e), 7);
    const Eigen::MatrixXd d = brain::nef::solve_decoders(brain::nef::activities(e, fit), fit);
    const Eigen::MatrixXd x = grid(1001);
    const double err = rms(brain::nef::activities(e, x) * d, x);
    EXPECT_LT(err, 0.02) << err;
    RecordProperty("rms", std::to_string(err));
}

TEST(nef, function_fitted_from_10_samples_is_within_0_1_rms) {
    const auto e = brain::nef::make_ensemble(nengo_defaults(200), 11);
    const auto f = [](double x) { return x * x; };
    Eigen::MatrixXd xs = grid(10), ys(10, 1);
    for (Eigen::Index k = 0; k < 10; ++k) ys(k, 0) = f(xs(k, 0));
    const Eigen::MatrixXd d = brain::nef::solve_decoders(brain::nef::activities(e, xs), ys);
    const Eigen::MatrixXd x = grid(1001);
    Eigen::MatrixXd want(x.rows(), 1);
    for (Eigen::Index k = 0; k < x.rows(); ++k) want(k, 0) = f(x(k, 0));
    const double err = rms(brain::nef::activities(e, x) * d, want);
    EXPECT_LT(err, 0.1) << err;
    RecordProperty("rms", std::to_string(err));
}

namespace {

// a 2 s ramp from −1 to 1 fed into `a`; `a` decoded directly and, through a connection
// computing `function`, decoded from `b`
std::string ramp_brain(const std::string& connection) {
    return R"(
dt_ms: 1
ensembles:
  - {name: a, neurons: 200}
  - {name: b, neurons: 200}
connections:
  - {from: a, to: b, synapse_ms: 5, )" + connection + R"(}
stimuli:
  - {name: x, target: a, kind: value, value: [-1]}
record:
  decoded:
    - {ensemble: a, synapse_ms: 5}
    - {ensemble: b, synapse_ms: 5}
)";
}

struct ramp_result {
    double rms_a = 0, rms_b = 0;
    std::vector<double> decoded_b;
};

template <class F>
ramp_result run_ramp(const std::string& connection, F f, std::size_t threads = 1) {
    brain_run r(ramp_brain(connection), threads);
    ramp_result out;
    double sum_a = 0, sum_b = 0;
    std::size_t n = 0;
    for (int k = 0; k < 2000; ++k) {
        const double x = -1 + 2.0 * k / 2000;
        r.state.stimulus_value[0][0] = x;
        r.steps(1);
        out.decoded_b.push_back(r.state.decoded[1][0]);
        if (k < 100) continue;  // the synapses fill for a few time constants
        // the 5 ms synapse delays a ramp of slope 1/s by 5 ms: 0.005, negligible against 0.1
        sum_a += std::pow(r.state.decoded[0][0] - x, 2);
        sum_b += std::pow(r.state.decoded[1][0] - f(x), 2);
        ++n;
    }
    out.rms_a = std::sqrt(sum_a / static_cast<double>(n));
    out.rms_b = std::sqrt(sum_b / static_cast<double>(n));
    return out;
}

}  // namespace

TEST(nef, spiking_ensemble_decodes_a_slow_ramp_within_0_1_rms) {
    const auto r = run_ramp("function: identity", [](double x) { return x; });
    EXPECT_LT(r.rms_a, 0.1) << r.rms_a;
    EXPECT_LT(r.rms_b, 0.1) << r.rms_b;  // through a second ensemble and synapse
    RecordProperty("rms_a", std::to_string(r.rms_a));
    RecordProperty("rms_b", std::to_string(r.rms_b));
}

TEST(nef, connection_fitted_from_10_samples_computes_its_function_in_the_spiking_network) {
    const std::string samples =
        "samples: {x: [-1, -0.78, -0.56, -0.33, -0.11, 0.11, 0.33, 0.56, 0.78, 1], "
        "y: [1, 0.605, 0.309, 0.111, 0.012, 0.012, 0.111, 0.309, 0.605, 1]}";
    const auto r = run_ramp(samples, [](double x) { return x * x; });
    EXPECT_LT(r.rms_b, 0.1) << r.rms_b;
    RecordProperty("rms_b", std::to_string(r.rms_b));
}

TEST(nef, expression_connection_computes_its_function) {
    const auto r = run_ramp("function: 'x0 > 0.2 ? 1 : (x0 < -0.2 ? -1 : 0)'", [](double x) { return x > 0.2 ? 1.0 : (x < -0.2 ? -1.0 : 0.0); });
    // a step decoded by 200 neurons rings near its edges; away from them it is close
    EXPECT_LT(r.rms_b, 0.25) << r.rms_b;
    RecordProperty("rms_b", std::to_string(r.rms_b));
}

TEST(nef, decoded_values_identical_for_any_thread_count) {
    const auto f = [](double x) { return x; };
    const auto one = run_ramp("function: identity", f, 1), two = run_ramp("function: identity", f, 2);
    EXPECT_EQ(one.decoded_b, two.decoded_b);
}
