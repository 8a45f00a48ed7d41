// Every named list the loaders read has one rule: a second element of an earlier one's name is
// refused at it, naming the first, rather than silently ignored (a second camera) or accepted
// (a channel's second gate of one name).
#include <gtest/gtest.h>

#include "scenario_errors.hpp"

using neuroloop::test::error_of;
using neuroloop::test::temp_dir;

TEST(named_lists, a_second_camera_of_one_name_is_refused_at_it) {
    temp_dir d;
    const auto e = error_of(d, R"(cameras:
  - {name: eye, xyz_m: [1, 0, 1], look_at_m: [0, 0, 0]}
  - {name: eye, xyz_m: [2, 0, 1], look_at_m: [0, 0, 0]}
)");
    EXPECT_NE(e.find("scene.yaml:3:5: a second camera 'eye' (the first at " + d / "scene.yaml:2:5)"), std::string::npos) << e;
}

TEST(named_lists, a_channels_second_gate_of_one_name_is_refused_at_it) {
    temp_dir d;
    d.file("brain.yaml", R"yaml(dt_ms: 0.01
channels:
  - name: k
    e_rev_mV: -90
    gates:
      - {name: n, power: 4, inf: "1/(1+exp(-(v+50)/10))", tau_ms: "5"}
      - {name: n, inf: "1/(1+exp((v+60)/7))", tau_ms: "20"}
populations:
  - {name: a, size: 1, model: hh, channels: [{name: k, g_mS_cm2: 36}]}
)yaml");
    const auto e = error_of(d, "brain: brain.yaml\n");
    EXPECT_NE(e.find("brain.yaml:7:9: "), std::string::npos) << e;
    EXPECT_NE(e.find("a second gate 'n' (the first at " + d / "brain.yaml:6:9)"), std::string::npos) << e;
}

TEST(named_lists, a_second_population_of_one_name_is_refused_at_it) {
    temp_dir d;
    d.file("brain.yaml", "dt_ms: 0.1\npopulations:\n  - {name: a, size: 2, model: lif_cond}\n  - {name: a, size: 3, model: lif_cond}\n");
    const auto e = error_of(d, "brain: brain.yaml\n");
    EXPECT_NE(e.find("brain.yaml:4:5: "), std::string::npos) << e;
    EXPECT_NE(e.find("a second population 'a'"), std::string::npos) << e;
}
