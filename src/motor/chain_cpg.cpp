#include "neuroloop/motor/chain_cpg.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace neuroloop::motor {

namespace {
void check_index(std::size_t i, std::size_t n, const char* what) {
    if (i >= n) throw std::out_of_range(std::string("chain_cpg: ") + what + " index " + std::to_string(i) + " out of range");
}
void check_size(std::size_t got, std::size_t want, const char* what) {
    if (got != want)
        throw std::invalid_argument(std::string("chain_cpg: ") + what + " has " + std::to_string(got) + " values, expected " +
                                    std::to_string(want));
}
}  // namespace

chain_cpg::chain_cpg(std::size_t units, double a_per_s, double mu_per_s) : n_(units), a_(a_per_s), mu_(mu_per_s) {
    if (units == 0) throw std::invalid_argument("chain_cpg: needs at least one unit");
    if (!(a_per_s > 0) || !std::isfinite(a_per_s)) throw std::invalid_argument("chain_cpg: a must be > 0");
    if (!(mu_per_s >= 0) || !std::isfinite(mu_per_s)) throw std::invalid_argument("chain_cpg: mu must be >= 0");
    targets_.amplitude_rad.assign(n_, 0.0);
    targets_.bias_rad.assign(n_, 0.0);
    targets_.frequency_rad_s.assign(n_, 0.0);
    targets_.phase_lag_rad.assign(n_ - 1, 0.0);
    targets_.phase_lag_rate_rad_s.assign(n_ - 1, 0.0);
    for (auto* v : {&y_, &k1_, &k2_, &k3_, &k4_, &tmp_}) v->assign(5 * n_, 0.0);
    x_.assign(n_, 0.0);
}

void chain_cpg::set_amplitude(std::size_t i, double r_rad) {
    check_index(i, n_, "amplitude");
    targets_.amplitude_rad[i] = r_rad;
}

void chain_cpg::set_bias(std::size_t i, double c_rad) {
    check_index(i, n_, "bias");
    targets_.bias_rad[i] = c_rad;
}

void chain_cpg::set_frequency(std::size_t i, double omega_rad_s) {
    check_index(i, n_, "frequency");
    targets_.frequency_rad_s[i] = omega_rad_s;
}

void chain_cpg::set_phase_lag(std::size_t i, double theta_rad, double rate_rad_s) {
    check_index(i, n_ - 1, "phase lag");
    targets_.phase_lag_rad[i] = theta_rad;
    targets_.phase_lag_rate_rad_s[i] = rate_rad_s;
}

void chain_cpg::set_targets(const cpg_targets& t) {
    check_size(t.amplitude_rad.size(), n_, "amplitude_rad");
    check_size(t.bias_rad.size(), n_, "bias_rad");
    check_size(t.frequency_rad_s.size(), n_, "frequency_rad_s");
    check_size(t.phase_lag_rad.size(), n_ - 1, "phase_lag_rad");
    if (!t.phase_lag_rate_rad_s.empty()) check_size(t.phase_lag_rate_rad_s.size(), n_ - 1, "phase_lag_rate_rad_s");
    // element-wise copies keep the buffers: no allocation when called every step
    std::copy(t.amplitude_rad.begin(), t.amplitude_rad.end(), targets_.amplitude_rad.begin());
    std::copy(t.bias_rad.begin(), t.bias_rad.end(), targets_.bias_rad.begin());
    std::copy(t.frequency_rad_s.begin(), t.frequency_rad_s.end(), targets_.frequency_rad_s.begin());
    std::copy(t.phase_lag_rad.begin(), t.phase_lag_rad.end(), targets_.phase_lag_rad.begin());
    if (t.phase_lag_rate_rad_s.empty())
        std::fill(targets_.phase_lag_rate_rad_s.begin(), targets_.phase_lag_rate_rad_s.end(), 0.0);
    else
        std::copy(t.phase_lag_rate_rad_s.begin(), t.phase_lag_rate_rad_s.end(), targets_.phase_lag_rate_rad_s.begin());
}

void chain_cpg::set_phases(std::span<const double> phi_rad) {
    check_size(phi_rad.size(), n_, "phases");
    std::copy(phi_rad.begin(), phi_rad.end(), y_.begin() + static_cast<std::ptrdiff_t>(4 * n_));
    update_outputs();
}

void chain_cpg::derivative(const std::vector<double>& y, double s, std::vector<double>& dy) const {
    const std::size_t n = n_;
    const double* r = y.data();
    const double* rd = r + n;
    const double* c = rd + n;
    const double* cd = c + n;
    const double* phi = cd + n;
    double* d = dy.data();
    const double k = a_ * a_ / 4;
    for (std::size_t i = 0; i < n; ++i) {
        d[i] = rd[i];
        d[n + i] = k * (targets_.amplitude_rad[i] - r[i]) - a_ * rd[i];
        d[2 * n + i] = cd[i];
        d[3 * n + i] = k * (targets_.bias_rad[i] - c[i]) - a_ * cd[i];
        d[4 * n + i] = targets_.frequency_rad_s[i];
    }
    // −∂U/∂φ: each link's error pulls its two ends together with equal and opposite force
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const double theta = targets_.phase_lag_rad[i] + targets_.phase_lag_rate_rad_s[i] * s;
        const double e = mu_ * (phi[i + 1] - phi[i] - theta);
        d[4 * n + i] += e;
        d[4 * n + i + 1] -= e;
    }
}

void chain_cpg::step(double dt_s) {
    const std::size_t m = y_.size();
    const double h = dt_s;
    derivative(y_, 0, k1_);
    for (std::size_t j = 0; j < m; ++j) tmp_[j] = y_[j] + 0.5 * h * k1_[j];
    derivative(tmp_, 0.5 * h, k2_);
    for (std::size_t j = 0; j < m; ++j) tmp_[j] = y_[j] + 0.5 * h * k2_[j];
    derivative(tmp_, 0.5 * h, k3_);
    for (std::size_t j = 0; j < m; ++j) tmp_[j] = y_[j] + h * k3_[j];
    derivative(tmp_, h, k4_);
    for (std::size_t j = 0; j < m; ++j) y_[j] += h / 6 * (k1_[j] + 2 * k2_[j] + 2 * k3_[j] + k4_[j]);
    for (std::size_t i = 0; i + 1 < n_; ++i) targets_.phase_lag_rad[i] += targets_.phase_lag_rate_rad_s[i] * h;
    update_outputs();
}

double chain_cpg::phase_velocity(std::size_t i) const {
    check_index(i, n_, "phase");
    const double* phi = y_.data() + 4 * n_;
    double v = targets_.frequency_rad_s[i];
    if (i + 1 < n_) v += mu_ * (phi[i + 1] - phi[i] - targets_.phase_lag_rad[i]);
    if (i > 0) v -= mu_ * (phi[i] - phi[i - 1] - targets_.phase_lag_rad[i - 1]);
    return v;
}

void chain_cpg::update_outputs() {
    for (std::size_t i = 0; i < n_; ++i) x_[i] = y_[2 * n_ + i] + y_[i] * std::sin(y_[4 * n_ + i]);
}

}  // namespace neuroloop::motor
