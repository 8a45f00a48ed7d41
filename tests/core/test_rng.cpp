#include <gtest/gtest.h>

#include <cmath>

#include "neuroloop/core/rng.hpp"

using namespace neuroloop::core;

TEST(rng, same_seed_and_name_give_the_same_stream) {
    rng_stream a(7, "projection.ee"), b(7, "projection.ee"), c(7, "projection.ei"), d(8, "projection.ee");
    bool differs_c = false, differs_d = false;
    for (int i = 0; i < 100; ++i) {
        const auto x = a.next();
        EXPECT_EQ(x, b.next());
        differs_c |= x != c.next();
        differs_d |= x != d.next();
    }
    EXPECT_TRUE(differs_c);
    EXPECT_TRUE(differs_d);
}

TEST(rng, uniform_and_normal_moments) {
    rng_stream r(1, "moments");
    const int n = 200000;
    double su = 0, sn = 0, sn2 = 0;
    for (int i = 0; i < n; ++i) {
        const double u = r.uniform();
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        su += u;
        const double z = r.normal();
        sn += z;
        sn2 += z * z;
    }
    // standard errors: 1/sqrt(12 n) ≈ 6.5e-4, 1/sqrt(n) ≈ 2.2e-3, sqrt(2/n) ≈ 3.2e-3; allow 5 of them
    EXPECT_NEAR(su / n, 0.5, 5 * 6.5e-4);
    EXPECT_NEAR(sn / n, 0.0, 5 * 2.2e-3);
    EXPECT_NEAR(sn2 / n, 1.0, 5 * 3.2e-3);
}

TEST(rng, counter_uniform_is_a_pure_function_with_uniform_output) {
    const auto key = stream_key(3, "population.p");
    EXPECT_EQ(counter_uniform(key, 5, 9), counter_uniform(key, 5, 9));
    EXPECT_NE(counter_uniform(key, 5, 9), counter_uniform(key, 5, 10));
    EXPECT_NE(counter_uniform(key, 5, 9), counter_uniform(key, 6, 9));
    int below = 0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) below += counter_uniform(key, static_cast<std::uint64_t>(i % 100), static_cast<std::uint64_t>(i / 100)) < 0.1;
    EXPECT_NEAR(below / static_cast<double>(n), 0.1, 5 * std::sqrt(0.09 / n));
}

TEST(rng, counter_normal_is_a_pure_function_with_normal_moments) {
    const auto key = stream_key(3, "projection.p.weight");
    EXPECT_EQ(counter_normal(key, 17), counter_normal(key, 17));
    EXPECT_NE(counter_normal(key, 17), counter_normal(key, 18));
    const int n = 200000;
    double s = 0, s2 = 0, s4 = 0;
    int beyond_2 = 0;
    for (int i = 0; i < n; ++i) {
        const double z = counter_normal(key, static_cast<std::uint64_t>(i));
        s += z, s2 += z * z, s4 += z * z * z * z;
        beyond_2 += std::abs(z) > 2;
    }
    // the standard errors of the mean, the variance and the fourth moment (3 for a normal): 2.2e-3,
    // 3.2e-3 and sqrt(96 / n) ≈ 0.022; P(|z| > 2) = 0.0455; allow 5 of each
    EXPECT_NEAR(s / n, 0.0, 5 * 2.2e-3);
    EXPECT_NEAR(s2 / n, 1.0, 5 * 3.2e-3);
    EXPECT_NEAR(s4 / n, 3.0, 5 * 0.022);
    EXPECT_NEAR(beyond_2 / static_cast<double>(n), 0.0455, 5 * std::sqrt(0.0455 * 0.9545 / n));
}
