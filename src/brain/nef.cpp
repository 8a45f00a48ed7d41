// GCC 12 warns inside its own AVX-512 intrinsics when Eigen's dense solvers are built with
// -march=native (a known false positive of -Wmaybe-uninitialized); before any include, as
// the intrinsics arrive with the first Eigen header
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "neuroloop/brain/nef.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "neuroloop/core/rng.hpp"

namespace neuroloop::brain::nef {

double lif_rate(double j, double tau_rc_ms, double tau_ref_ms) {
    if (!(j > 1)) return 0;
    return 1000 / (tau_ref_ms + tau_rc_ms * std::log1p(1 / (j - 1)));
}

namespace {

// a direction uniform on the unit sphere: normalised Gaussian draws
Eigen::VectorXd unit_vector(std::size_t d, core::rng_stream& rng) {
    Eigen::VectorXd v(static_cast<Eigen::Index>(d));
    do {
        for (Eigen::Index k = 0; k < v.size(); ++k) v[k] = rng.normal();
    } while (v.norm() < 1e-12);
    return v / v.norm();
}

}  // namespace

ensemble make_ensemble(const ensemble_spec& p, std::uint64_t rng_key) {
    if (p.max_rate_hi_hz >= 1000 / p.tau_ref_ms)
        throw std::invalid_argument(fmt::format("a max rate of {} Hz is beyond 1/tau_ref = {} Hz", p.max_rate_hi_hz, 1000 / p.tau_ref_ms));
    ensemble e;
    e.dimensions = p.dimensions;
    e.radius = p.radius;
    e.tau_rc_ms = p.tau_rc_ms;
    e.tau_ref_ms = p.tau_ref_ms;
    const auto n = static_cast<Eigen::Index>(p.neurons), d = static_cast<Eigen::Index>(p.dimensions);
    e.encoders.resize(n, d);
    e.gain.resize(n);
    e.bias.resize(n);
    core::rng_stream rng(rng_key, "nef.ensemble");
    for (Eigen::Index i = 0; i < n; ++i) {
        const double max_rate = rng.uniform(p.max_rate_lo_hz, p.max_rate_hi_hz);
        const double intercept = rng.uniform(p.intercept_lo, p.intercept_hi);
        // the current that fires at max_rate when x = e_i, and reaches threshold at the intercept
        const double x = 1 / (1 - std::exp((p.tau_ref_ms - 1000 / max_rate) / p.tau_rc_ms));
        e.gain[i] = (1 - x) / (intercept - 1);
        e.bias[i] = 1 - e.gain[i] * intercept;
        e.encoders.row(i) = unit_vector(p.dimensions, rng).transpose();
    }
    e.scaled_encoders = (e.encoders.array().colwise() * e.gain.array()).matrix() / p.radius;
    return e;
}

std::size_t default_eval_points(const ensemble& e) {
    const std::size_t by_dims = std::clamp<std::size_t>(500 * e.dimensions, 750, 2500);
    return std::max(by_dims, 2 * e.size());
}

Eigen::MatrixXd eval_points(const ensemble& e, std::size_t n, std::uint64_t rng_key) {
    core::rng_stream rng(rng_key, "nef.eval_points");
    Eigen::MatrixXd x(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(e.dimensions));
    for (Eigen::Index k = 0; k < x.rows(); ++k) {
        // radius · u^{1/d} makes the density uniform over the ball's volume
        const double r = e.radius * std::pow(rng.uniform(), 1.0 / static_cast<double>(e.dimensions));
        x.row(k) = r * unit_vector(e.dimensions, rng).transpose();
    }
    return x;
}

Eigen::MatrixXd activities(const ensemble& e, const Eigen::MatrixXd& points) {
    Eigen::MatrixXd j = points * e.scaled_encoders.transpose();
    j.rowwise() += e.bias.transpose();
    return j.unaryExpr([&](double v) { return lif_rate(v, e.tau_rc_ms, e.tau_ref_ms); });
}

Eigen::MatrixXd solve_decoders(const Eigen::MatrixXd& a, const Eigen::MatrixXd& y, double reg) {
    const double sigma = reg * a.maxCoeff();
    Eigen::MatrixXd g = a.transpose() * a;
    g.diagonal().array() += static_cast<double>(a.rows()) * sigma * sigma;
    return g.llt().solve(a.transpose() * y);
}

}  // namespace neuroloop::brain::nef
