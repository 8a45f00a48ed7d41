// tracking (an observer): how well a response signal follows a sinusoidal target between from_s
// and to_s. Both are fitted by least squares with a·sin ωt + b·cos ωt + c at the target's
// frequency; summary.json gets the gain |R|/|T|, the phase lag arg T − arg R [deg], the RMS of
// response − target and the target's fitted amplitude (seed 001's pursuit, Fig. 7c).
#include <cmath>

#include <Eigen/Dense>

#include "settings_lookup.hpp"
#include "transfer_functions.hpp"

namespace neuroloop::loop {

namespace {

class tracking final : public transfer_function {
public:
    explicit tracking(const tf_args& a) {
        core::settings_reader r(a.spec.settings, a.spec.name);
        target_ = signal_setting(a, r, "target");
        response_ = signal_setting(a, r, "response");
        omega_ = 2 * M_PI * r.number("frequency_hz", 1e-6, 1e6);
        from_ = static_cast<core::tick>(std::llround(core::ticks_per_s * r.number("from_s", 0, 0, 1e9)));
        to_ = static_cast<core::tick>(std::llround(core::ticks_per_s * r.number("to_s", 1e9, 0, 1e9)));
        r.finish();
    }
    void run(tf_context& c) override {
        if (c.now < from_ || c.now >= to_) return;
        const double t = core::to_s(c.now), x = c.signals.read(target_), y = c.signals.read(response_);
        const Eigen::Vector3d phi(std::sin(omega_ * t), std::cos(omega_ * t), 1);
        gram_ += phi * phi.transpose();
        xt_ += phi * x;
        yt_ += phi * y;
        err2_ += (y - x) * (y - x);
        ++n_;
    }
    std::vector<metric> metrics() const override {
        if (n_ < 3) return {};
        const Eigen::Vector3d x = gram_.ldlt().solve(xt_), y = gram_.ldlt().solve(yt_);
        const double amp_x = std::hypot(x[0], x[1]), amp_y = std::hypot(y[0], y[1]);
        double lag = (std::atan2(x[1], x[0]) - std::atan2(y[1], y[0])) * 180 / M_PI;
        lag -= 360 * std::round(lag / 360);
        return {{"gain", amp_x > 0 ? amp_y / amp_x : 0},
                {"phase_lag_deg", lag},
                {"rms_error", std::sqrt(err2_ / static_cast<double>(n_))},
                {"target_amplitude", amp_x}};
    }

private:
    std::size_t target_, response_;
    double omega_;
    core::tick from_, to_;
    Eigen::Matrix3d gram_ = Eigen::Matrix3d::Zero();
    Eigen::Vector3d xt_ = Eigen::Vector3d::Zero(), yt_ = Eigen::Vector3d::Zero();
    double err2_ = 0;
    std::size_t n_ = 0;
};

}  // namespace

std::unique_ptr<transfer_function> make_tracking(const tf_args& a) { return std::make_unique<tracking>(a); }

}  // namespace neuroloop::loop
