// The paced loop's lag distribution, kept in fixed bins: its quantiles against the exact ones of
// the same lags, to a bin's width.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "loop/realtime_lag.hpp"

namespace neuroloop::loop {

TEST(realtime_lag, quantiles_agree_with_the_sorted_lags_to_a_bin) {
    std::mt19937 rng(7);
    std::exponential_distribution<double> lag(1.0 / 0.8);  // mean 0.8 ms, a long tail
    realtime_lag h;
    std::vector<double> all;
    for (int i = 0; i < 20000; ++i) {
        const double x = i % 997 == 0 ? 30 + i % 7 : lag(rng);  // a few steps far behind
        all.push_back(x);
        h.add(x);
    }
    h.add(-0.3);  // a step that ended early counts as on time
    all.push_back(0);
    std::sort(all.begin(), all.end());
    for (const double q : {0.5, 0.9, 0.99, 0.999}) {
        const double exact = all[static_cast<std::size_t>(std::ceil(q * static_cast<double>(all.size()))) - 1];
        EXPECT_NEAR(h.quantile_ms(q), exact, realtime_lag::bin_ms + 1e-12) << q;
        EXPECT_GE(h.quantile_ms(q), exact - 1e-12) << "a bin's upper edge bounds its lags";
    }
    EXPECT_DOUBLE_EQ(h.max_ms(), all.back());
    EXPECT_EQ(h.steps(), all.size());
    EXPECT_EQ(h.over(20), static_cast<std::uint64_t>(std::count_if(all.begin(), all.end(), [](double x) { return x >= 20; })));
}

TEST(realtime_lag, lags_beyond_the_last_bin_keep_the_maximum) {
    realtime_lag h;
    h.add(250);
    h.add(1);
    EXPECT_DOUBLE_EQ(h.quantile_ms(1.0), 250);
    EXPECT_NEAR(h.quantile_ms(0.5), 1.05, 1e-9);
    EXPECT_EQ(h.over(100), 1u);
}

}  // namespace neuroloop::loop
