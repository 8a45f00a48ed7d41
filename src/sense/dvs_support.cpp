#include "dvs_support.hpp"

#include <algorithm>
#include <cmath>

namespace neuroloop::sense::detail {

std::uint64_t poisson(core::rng_stream& rng, double lambda) {
    std::uint64_t k = 0;
    while (lambda > 0) {
        const double piece = std::min(lambda, 16.0);
        lambda -= piece;
        const double limit = std::exp(-piece);
        double p = rng.uniform();
        while (p > limit) {
            ++k;
            p *= rng.uniform();
        }
    }
    return k;
}

void event_sorter::sort(std::span<dvs_event> events, core::tick t0, core::tick span) {
    if (events.size() < 2) return;
    constexpr std::uint64_t max_buckets = 1u << 16;
    const std::uint64_t width = static_cast<std::uint64_t>(std::max<core::tick>(span, 0)) + 1;
    const std::uint64_t buckets = std::min(width, max_buckets);
    const auto bucket = [&](const dvs_event& e) {
        const auto dt = static_cast<std::uint64_t>(std::clamp<core::tick>(e.t_us - t0, 0, span));
        return static_cast<std::size_t>(dt * buckets / width);
    };
    if (start_.size() < buckets + 1) start_.resize(buckets + 1);
    std::fill_n(start_.begin(), buckets + 1, 0u);
    for (const auto& e : events) ++start_[bucket(e) + 1];
    for (std::size_t b = 1; b <= buckets; ++b) start_[b] += start_[b - 1];
    if (tmp_.size() < events.size()) tmp_.resize(events.size());
    for (const auto& e : events) tmp_[start_[bucket(e)]++] = e;
    // within a bucket wider than 1 µs times may be out of order; insertion keeps it stable
    for (std::size_t i = 1; i < events.size(); ++i) {
        const dvs_event e = tmp_[i];
        std::size_t j = i;
        for (; j > 0 && tmp_[j - 1].t_us > e.t_us; --j) tmp_[j] = tmp_[j - 1];
        tmp_[j] = e;
    }
    std::copy_n(tmp_.begin(), events.size(), events.begin());
}

ratio_window::ratio_window(core::tick window_us, int capacity, int width)
    : window_us_(window_us), width_(width), ring_(static_cast<std::size_t>(std::max(capacity, 1))) {}

void ratio_window::drop_oldest() {
    const frame& f = ring_[head_];
    n_left_ -= f.n_left;
    n_right_ -= f.n_right;
    sum_x_ -= f.sum_x;
    sum_x2_ -= f.sum_x2;
    head_ = (head_ + 1) % ring_.size();
    --size_;
}

void ratio_window::add(core::tick t, std::uint64_t n_left, std::uint64_t n_right, std::uint64_t sum_x, std::uint64_t sum_x2) {
    if (size_ == ring_.size()) drop_oldest();
    ring_[(head_ + size_) % ring_.size()] = {t, n_left, n_right, sum_x, sum_x2};
    ++size_;
    n_left_ += n_left;
    n_right_ += n_right;
    sum_x_ += sum_x;
    sum_x2_ += sum_x2;
    if (window_us_ <= 0) {
        while (size_ > 1) drop_oldest();
        return;
    }
    while (size_ > 1 && ring_[head_].t <= t - window_us_) drop_oldest();
}

dvs_ratios ratio_window::ratios() const {
    dvs_ratios r{n_left_, n_right_, 0, 0, 0, 0};
    if (const std::uint64_t n = n_left_ + n_right_; n > 0) {
        r.alpha_left = static_cast<double>(n_left_) / static_cast<double>(n);
        r.alpha_right = static_cast<double>(n_right_) / static_cast<double>(n);
        // pixel column c spans [c, c + 1): its centre is c + 1/2
        const double mean = static_cast<double>(sum_x_) / static_cast<double>(n);
        r.centroid_x = 2 * (mean + 0.5) / width_ - 1;
        // integer sums: the variance is exact however many events the window holds
        const double variance = std::max(0.0, static_cast<double>(sum_x2_) / static_cast<double>(n) - mean * mean);
        r.spread_x = 2 * std::sqrt(variance) / width_;
    }
    return r;
}

void ratio_window::clear() {
    head_ = size_ = 0;
    n_left_ = n_right_ = sum_x_ = sum_x2_ = 0;
}

}  // namespace neuroloop::sense::detail
