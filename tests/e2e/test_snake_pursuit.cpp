// Seed 001's visual pursuit end to end: rendered green ball → colour filter → Poisson → AdEx →
// leaky integrators → eye version. At 0.3 Hz the eye follows with a gain within 0.7–1.3 and an
// RMS error below a quarter of the 18° amplitude; every frequency is reported in summary.json.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "../test_util.hpp"

namespace neuroloop::test {

TEST(snake_pursuit, eye_follows_the_ball_at_0_3_hz) {
    temp_dir d;
    const auto r = run_neuroloop("run " + source("scenes/snake_pursuit.yaml") + " --no-video --out " + d / "r");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(std::filesystem::exists(d / "r/figure.png")) << r.output;  // the scene's Fig. 7c
    const auto metrics = nlohmann::json::parse(read_file(d / "r/summary.json"))["metrics"];
    for (const char* f : {"0.1hz", "0.2hz", "0.3hz"}) {
        const std::string k = std::string("pursuit_") + f + ".";
        ASSERT_TRUE(metrics.contains(k + "gain")) << metrics.dump(2);
        // the fitted target is the scene's ±18°, so the fit itself can be trusted
        EXPECT_NEAR(metrics[k + "target_amplitude"].get<double>(), 18, 0.5) << f;
        EXPECT_GT(metrics[k + "gain"].get<double>(), 0.7) << f;
        EXPECT_LT(metrics[k + "gain"].get<double>(), 1.3) << f;
        EXPECT_LT(metrics[k + "rms_error"].get<double>(), 18.0 / 4) << f;
        EXPECT_LT(std::abs(metrics[k + "phase_lag_deg"].get<double>()), 45) << f;
    }
}

}  // namespace neuroloop::test
