// Scenes that once crashed or were silently changed are located errors now: an `until` on the
// last stage, traces finer than the loop step, a missing setting with no other to give a place;
// and a brain-only scene with a fine step is no longer held to a physics step it does not use.
#include <gtest/gtest.h>

#include "scenario_errors.hpp"

using neuroloop::test::error_of;
using neuroloop::test::temp_dir;

TEST(bad_inputs, an_until_on_the_last_stage_is_refused) {
    temp_dir d;
    const auto e = error_of(d, R"(duration_s: 1
transfer_functions:
  - name: plan
    type: stages
    rate_hz: 100
    stages:
      - {stage: first, until: "stage_s > 0.1", out.x: 1}
      - {stage: last, until: "stage_s > 0.1", out.x: 2}
)");
    EXPECT_NE(e.find("scene.yaml:8:30: plan.last: the last stage 'last' has an until, but no stage follows it"), std::string::npos) << e;
}

TEST(bad_inputs, traces_finer_than_the_loop_step_are_refused) {
    temp_dir d;
    auto e = error_of(d, "duration_s: 1\nstep_ms: 1\ntrace_interval_ms: 0.01\n");
    EXPECT_NE(e.find("scene.yaml:3:20: trace interval 0.01 ms is finer than the loop step 1 ms (expected a multiple of step_ms)"), std::string::npos) << e;
    e = error_of(d, "duration_s: 1\nstep_ms: 1\ntrace_interval_ms: 2.5\n");
    EXPECT_NE(e.find("scene.yaml:3:20: trace interval 2.5 ms is not a multiple of the loop step 1 ms"), std::string::npos) << e;
    d.file("brain.yaml", "dt_ms: 0.1\npopulations:\n  - {name: a, size: 2, model: lif_cond}\nrecord:\n  trace_interval_ms: 0.5\n");
    e = error_of(d, "brain: brain.yaml\nstep_ms: 1\n");
    EXPECT_NE(e.find("brain.yaml:5:22: trace interval 0.5 ms is finer than the loop step 1 ms"), std::string::npos) << e;
    EXPECT_EQ(error_of(d, "brain: brain.yaml\nstep_ms: 1\ntrace_interval_ms: 10\n"), "no error");
}

TEST(bad_inputs, a_brain_only_scene_has_no_physics_step_to_divide) {
    temp_dir d;
    d.file("brain.yaml", "dt_ms: 0.01\npopulations:\n  - {name: a, size: 2, model: lif_cond}\n");
    EXPECT_EQ(error_of(d, "brain: brain.yaml\nstep_ms: 0.01\ntrace_interval_ms: 0.01\n"), "no error");
    EXPECT_EQ(error_of(d, "brain: brain.yaml\nstep_ms: 0.01\ntrace_interval_ms: 0.01\nworld:\n  objects:\n    - {name: led, kind: blinker, frequency_hz: 2}\n"), "no error");
}

TEST(bad_inputs, a_missing_setting_is_located_even_alone) {
    temp_dir d;
    const auto e = error_of(d, "world:\n  objects:\n    - {name: board, kind: image}\n");
    EXPECT_EQ(e.find("<input>"), std::string::npos) << e;
    EXPECT_NE(e.find("scene.yaml:3:7: board: missing key 'file'"), std::string::npos) << e;
}

namespace {
const char* urdf_head = R"(<?xml version="1.0"?>
<robot name="r">
  <link name="base">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
)";
}  // namespace

TEST(bad_inputs, a_urdf_that_urdfdom_rejects_is_placed_in_the_urdf) {
    temp_dir d;
    d.file("r.urdf", std::string(urdf_head) + R"(  </link>
  <joint name="j" type="revolute">
    <parent link="base"/><child link="nowhere"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
)");
    const auto e = error_of(d, "world:\n  robots:\n    - {name: r, urdf: r.urdf}\n");
    EXPECT_NE(e.find(d / "r.urdf:6:"), std::string::npos) << e;
    EXPECT_NE(e.find("not a valid URDF: "), std::string::npos) << e;
    EXPECT_EQ(e.find(".cpp"), std::string::npos) << "urdfdom's own source file: " << e;
}

TEST(bad_inputs, a_urdf_that_is_not_well_formed_xml_gives_its_line) {
    temp_dir d;
    d.file("r.urdf", std::string(urdf_head) + "  </lnk>\n</robot>\n");
    const auto e = error_of(d, "world:\n  robots:\n    - {name: r, urdf: r.urdf}\n");
    EXPECT_NE(e.find(d / "r.urdf:5:"), std::string::npos) << e;
    EXPECT_NE(e.find("not well-formed XML"), std::string::npos) << e;
}

TEST(bad_inputs, a_missing_mesh_names_its_line_in_the_urdf) {
    temp_dir d;
    d.file("r.urdf", std::string(urdf_head) + R"(    <visual><geometry><mesh filename="meshes/gone.stl"/></geometry></visual>
  </link>
</robot>
)");
    const auto e = error_of(d, "world:\n  robots:\n    - {name: r, urdf: r.urdf}\n");
    EXPECT_NE(e.find(d / "r.urdf:5:39: mesh '" + d / "meshes/gone.stl' not found"), std::string::npos) << e;
}
