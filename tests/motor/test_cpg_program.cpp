// A cpg program with two gaits: switched from slithering to rolling by its script, the chain CPG
// settles on Table II's rolling shape and no command jumps on the way. The phase lags settle at
// the rate of the chain's slowest mode, μ·2(1 − cos(π/N)): 1.2/s for μ = 20 and N = 13.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "neuroloop/core/error.hpp"
#include "neuroloop/motor/program.hpp"

using namespace neuroloop;

namespace {

constexpr int modules = 13;

motor::program_spec two_gaits(double switch_at_s, double gait) {
    motor::program_spec s;
    s.name = "gait";
    s.kind = "cpg";
    s.robot = "snake";
    motor::gait_choice slither, roll;
    slither.settings = {{"omega_odd_rad_s", 3}, {"omega_even_rad_s", 6}};
    roll.preset = "rolling";
    s.gaits = {slither, roll};
    s.script.push_back({switch_at_s, "", {{"gait", gait}}, {}});
    s.mu_per_s = 20;
    return s;
}

std::vector<std::string> joints() {
    std::vector<std::string> j;
    for (int n = 1; n <= modules; ++n) j.push_back("joint_" + std::to_string(n));
    return j;
}

/// A bus on which the snake's joints read their commands, as its robot declares them.
core::signal_bus snake_bus() {
    core::signal_bus bus;
    for (const auto& j : joints()) bus.declare("cmd.snake." + j);
    return bus;
}

}  // namespace

TEST(CpgProgram, switches_from_slithering_to_rolling_smoothly) {
    auto bus = snake_bus();
    std::vector<std::string> events;
    auto program = motor::make_program(two_gaits(3, 1), joints(), bus);
    std::vector<std::size_t> cmd;
    for (int n = 1; n <= modules; ++n) cmd.push_back(*bus.find("cmd.snake.joint_" + std::to_string(n)));
    const auto log = [&](std::string_view what, std::string_view detail) { events.push_back(std::string(what) + " " + std::string(detail)); };
    std::vector<double> last(modules, 0);
    double max_step = 0, worst_shape = 0;
    for (int k = 1; k <= 8000; ++k) {
        const double t = k * 1e-3;
        program->run(t, bus, log);
        bus.publish();
        for (int i = 0; i < modules; ++i) {
            const double x = bus.read(cmd[static_cast<std::size_t>(i)]);
            if (k > 1) max_step = std::max(max_step, std::abs(x - last[static_cast<std::size_t>(i)]));
            last[static_cast<std::size_t>(i)] = x;
        }
        if (t < 6.5) continue;  // 3.5 s after the switch: e^(−1.2·3.5) of a lag error of about 1 rad
        // rolling: every lateral (odd) joint alike, every dorsal (even) joint alike, a quarter period
        // apart, so their squares add up to A² with A = 40°
        const double a = 40 * M_PI / 180;
        for (int i = 2; i < modules; ++i) worst_shape = std::max(worst_shape, std::abs(last[static_cast<std::size_t>(i)] - last[static_cast<std::size_t>(i % 2)]));
        worst_shape = std::max(worst_shape, std::abs(std::hypot(last[0], last[1]) - a));
    }
    EXPECT_LT(worst_shape, 1.5 * M_PI / 180);
    // continuous: a command moves at most A·(ω + 2μ·|lag error|) ≈ 1 · (6 + 2 · 20 · 1.1) rad/s,
    // 0.05 rad a step, where a jump to the new gait's shape would be about 1 rad
    EXPECT_LT(max_step, 0.06);
    ASSERT_FALSE(events.empty());
    EXPECT_EQ(events.front(), "gait rolling (1)");
}

TEST(CpgProgram, a_script_names_only_gaits_it_has) {
    auto bus = snake_bus();
    try {
        motor::make_program(two_gaits(1, 2), joints(), bus);
        FAIL() << "no error for gait 2 of 2";
    } catch (const core::input_error& e) {
        EXPECT_NE(std::string(e.what()).find("no gait 2"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("0 … 1"), std::string::npos) << e.what();
    }
}
