// A URDF whose masses, inertias, origins, sizes, limits or mesh scales are not finite is refused at
// load, naming the scene's line, the URDF and the link or joint, rather than handed to ODE.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../scenario/scenario_errors.hpp"

using neuroloop::test::error_of;
using neuroloop::test::source;
using neuroloop::test::temp_dir;

namespace {

// a base and an arm on a hinge; each argument replaces one number of the file
struct numbers {
    std::string mass = "1", ixx = "0.01", box = "0.1", scale = "1", origin_z = "0.1", effort = "1";
};

std::string arm_urdf(const numbers& n) {
    return fmt::format(R"(<robot name="arm">
  <link name="base">
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="{} 0.1 0.1"/></geometry></collision>
    <visual><geometry><mesh filename="{}" scale="{} 1 1"/></geometry></visual>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="base"/><child link="forearm"/>
    <origin xyz="0 0 {}"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="{}" velocity="1"/>
  </joint>
  <link name="forearm">
    <inertial><mass value="{}"/><inertia ixx="{}" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
</robot>)",
                       n.box, source("models/neurosnake/meshes/module.obj"), n.scale, n.origin_z, n.effort, n.mass, n.ixx);
}

std::string error_for(const numbers& n) {
    temp_dir d;
    const std::string urdf = d.file("arm.urdf", arm_urdf(n));
    return error_of(d, "world:\n  robots:\n    - {name: a, urdf: " + urdf + "}\n");
}

void expect_refused(const numbers& n, const std::string& what) {
    const auto e = error_for(n);
    EXPECT_NE(e.find("scene.yaml:3:23: "), std::string::npos) << e;
    EXPECT_NE(e.find("arm.urdf: " + what), std::string::npos) << e;
    EXPECT_NE(e.find("(expected finite numbers"), std::string::npos) << e;
    EXPECT_EQ(e.find("ODE"), std::string::npos) << e;
}

}  // namespace

TEST(urdf_validation, the_arm_as_written_loads) { EXPECT_EQ(error_for({}), "no error"); }

// urdfdom only logged these and dropped the element: the forearm became a massless link
TEST(urdf_validation, a_nan_or_infinite_mass_is_refused_with_its_line) {
    expect_refused({.mass = "nan"}, "line 13: link 'forearm': <mass value=\"nan\"> is not finite");
    expect_refused({.mass = "1e999"}, "line 13: link 'forearm': <mass value=\"1e999\"> is not finite");
}

TEST(urdf_validation, a_nan_inertia_is_refused) { expect_refused({.ixx = "-inf"}, "line 13: link 'forearm': <inertia ixx=\"-inf\"> is not finite"); }

TEST(urdf_validation, a_nan_size_or_mesh_scale_is_refused) {
    expect_refused({.box = "nan"}, "line 4: link 'base': <box size=\"nan\"> is not finite");
    expect_refused({.scale = "inf"}, "line 5: link 'base': <mesh scale=\"inf\"> is not finite");
    // finite, but its vertices overflow once scaled
    expect_refused({.scale = "1e300"}, "link 'base': a <visual> or <collision> origin, size or mesh scale is not finite");
}

TEST(urdf_validation, a_nan_origin_or_joint_limit_is_refused) {
    expect_refused({.origin_z = "nan"}, "line 9: joint 'hinge': <origin xyz=\"nan\"> is not finite");
    expect_refused({.effort = "nan"}, "line 10: joint 'hinge': <limit effort=\"nan\"> is not finite");
}
