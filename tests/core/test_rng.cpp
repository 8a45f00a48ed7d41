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
