// Where the brain advances is measured: each probe period tries a window of steps inline and one
// beside, keeps the cheaper until the next probe, and probes again, so a run whose conditions
// change (the filmed frames start, the cores fill) moves the brain with them.
#include <gtest/gtest.h>

#include "loop/brain_placement.hpp"

namespace neuroloop::loop {

namespace {
/// Runs steps [from, to) noting `inline_s` or `beside_s` for each as the placement chose; returns
/// the steps after the probe windows that ran beside.
std::uint64_t run(brain_placement& p, std::uint64_t from, std::uint64_t to, double inline_s, double beside_s) {
    std::uint64_t beside_after_probe = 0;
    for (std::uint64_t k = from; k < to; ++k) {
        const bool beside = p.beside(k);
        if (k % brain_placement::probe_period >= 2 * brain_placement::window) beside_after_probe += beside;
        p.note(k, beside ? beside_s : inline_s);
    }
    return beside_after_probe;
}
}  // namespace

TEST(BrainPlacement, each_probe_tries_both_and_keeps_the_cheaper_until_the_next) {
    constexpr auto period = brain_placement::probe_period, window = brain_placement::window;
    brain_placement p;
    for (std::uint64_t k = 0; k < window; ++k) EXPECT_FALSE(p.beside(k));
    for (std::uint64_t k = window; k < 2 * window; ++k) EXPECT_TRUE(p.beside(k));
    // a small brain: handing it over costs more than advancing it
    EXPECT_EQ(run(p, 0, period, 10e-6, 25e-6), 0u);
    // the brain grew costlier inline (or handing over cheaper): the next probe moves it beside
    EXPECT_EQ(run(p, period, 2 * period, 30e-6, 5e-6), period - 2 * window);
    // and back
    EXPECT_EQ(run(p, 2 * period, 3 * period, 10e-6, 25e-6), 0u);
}

}  // namespace neuroloop::loop
