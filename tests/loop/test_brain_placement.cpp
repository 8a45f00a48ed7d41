// Where the brain advances is measured: each probe period tries a window of steps inline and one
// beside, keeps the cheaper until the next probe, and probes again, so a run whose conditions
// change (the filmed frames start, the cores fill) moves the brain with them; steps that start
// while the sensors' renderer draws are placed on their own.
#include <gtest/gtest.h>

#include "loop/brain_placement.hpp"

namespace neuroloop::loop {

namespace {
/// Runs `steps` steps of one kind (`drawing`), noting `inline_s` or `beside_s` for each as the
/// placement chose; returns how many after the probe windows ran beside.
std::uint64_t run(brain_placement& p, bool drawing, std::uint64_t steps, double inline_s, double beside_s) {
    std::uint64_t beside_after_probe = 0;
    for (std::uint64_t k = 0; k < steps; ++k) {
        const bool beside = p.beside(drawing);
        if (k % brain_placement::probe_period >= 2 * brain_placement::window) beside_after_probe += beside;
        p.note(drawing, beside ? beside_s : inline_s);
    }
    return beside_after_probe;
}
}  // namespace

TEST(BrainPlacement, each_probe_tries_both_and_keeps_the_cheaper_until_the_next) {
    constexpr auto period = brain_placement::probe_period, window = brain_placement::window;
    brain_placement p;
    for (std::uint64_t k = 0; k < 2 * window; ++k) {
        EXPECT_EQ(p.beside(false), k >= window) << k;
        p.note(false, 1e-6);
    }
    p = brain_placement();
    // a small brain: handing it over costs more than advancing it
    EXPECT_EQ(run(p, false, period, 10e-6, 25e-6), 0u);
    // the brain grew costlier inline (or handing over cheaper): the next probe moves it beside
    EXPECT_EQ(run(p, false, period, 30e-6, 5e-6), period - 2 * window);
    // and back
    EXPECT_EQ(run(p, false, period, 10e-6, 25e-6), 0u);
}

TEST(BrainPlacement, steps_while_the_sensors_renderer_draws_are_placed_apart) {
    constexpr auto period = brain_placement::probe_period, window = brain_placement::window;
    brain_placement p;
    // interleaved, as in a run: one step in ten starts while a frame is drawn; then the brain
    // beside waits for the renderer's core, on the others it has that core to itself
    std::uint64_t beside_drawing = 0, beside_idle = 0, drawing_steps = 0, idle_steps = 0;
    for (std::uint64_t k = 0; k < 10 * period; ++k) {
        const bool drawing = k % 10 == 0;
        const bool beside = p.beside(drawing);
        auto& n = drawing ? drawing_steps : idle_steps;
        if (n++ % period >= 2 * window) (drawing ? beside_drawing : beside_idle) += beside;
        p.note(drawing, beside ? (drawing ? 60e-6 : 5e-6) : 15e-6);
    }
    EXPECT_EQ(beside_drawing, 0u);
    EXPECT_EQ(beside_idle, idle_steps - (idle_steps / period) * 2 * window - std::min<std::uint64_t>(idle_steps % period, 2 * window));
}

}  // namespace neuroloop::loop
