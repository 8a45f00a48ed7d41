// package:// mesh paths found through the scene's world.package_path and ROS_PACKAGE_PATH, and
// a package found nowhere (or a bad SDF) refused at its place with what was searched.
#include <cstdlib>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../test_util.hpp"
#include "neuroloop/world/robot_model.hpp"

namespace neuroloop::test {
namespace {

const char* tetrahedron_stl = R"(solid x
facet normal 0 0 -1
 outer loop
  vertex 0 0 0
  vertex 0 0.1 0
  vertex 0.1 0 0
 endloop
endfacet
facet normal 0 0 1
 outer loop
  vertex 0 0 0
  vertex 0.1 0 0
  vertex 0 0 0.2
 endloop
endfacet
endsolid x
)";

// a one-link robot whose visual is package://mymodels/meshes/x.stl (line 4, column 39)
std::string robot_urdf(const temp_dir& d) {
    return d.file("robot/r.urdf", R"(<robot name="r">
  <link name="base">
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="package://mymodels/meshes/x.stl"/></geometry></visual>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
</robot>
)");
}

struct ros_package_path : scoped_env {
    explicit ros_package_path(const std::string& value) : scoped_env("ROS_PACKAGE_PATH", value) {}
};

std::string scene(const temp_dir& d, const std::string& world_lines, const std::string& model) {
    return d.file("scene.yaml", fmt::format("duration_s: 0.01\nworld:\n{}  robots:\n    - {{name: r, model: {}, xyz_m: [0, 0, 0.2]}}\n", world_lines, model));
}

}  // namespace

TEST(PackagePaths, a_package_mesh_is_found_in_the_scenes_package_path_first) {
    temp_dir d;
    d.file("elsewhere/mymodels/meshes/x.stl", tetrahedron_stl);
    const std::string mesh = d.file("pkgs/mymodels/meshes/x.stl", tetrahedron_stl);
    const ros_package_path ros(d / "elsewhere");
    const auto r = world::load_urdf(robot_urdf(d), {}, {d / "pkgs"});
    ASSERT_EQ(r.links.at(0).visuals.size(), 1u);
    ASSERT_TRUE(r.links[0].visuals[0].mesh);
    EXPECT_EQ(r.links[0].visuals[0].mesh->file, mesh);
    EXPECT_NEAR(r.links[0].visuals[0].size.z(), 0.2, 1e-6);  // the tetrahedron's height, so its triangles were read
}

TEST(PackagePaths, ros_package_path_is_searched_entry_by_entry_and_may_name_the_package_itself) {
    temp_dir d;
    const std::string mesh = d.file("ws/src/mymodels/meshes/x.stl", tetrahedron_stl);
    {
        const ros_package_path ros(d / "nothing" + ":" + d / "ws/src");
        EXPECT_EQ(world::load_urdf(robot_urdf(d), {}).links[0].visuals.at(0).mesh->file, mesh);
    }
    const ros_package_path ros(d / "ws/src/mymodels/");
    EXPECT_EQ(world::load_urdf(robot_urdf(d), {}).links[0].visuals.at(0).mesh->file, mesh);
}

TEST(PackagePaths, the_cli_resolves_package_path_against_the_scene_and_records_the_mesh) {
    temp_dir d;
    d.file("pkgs/mymodels/meshes/x.stl", tetrahedron_stl);
    const auto s = scene(d, "  package_path: [pkgs]\n", robot_urdf(d));
    const auto r = run_neuroloop("run " + s + " --out " + d / "run");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(read_file(d / "run/summary.json").find(d / "pkgs/mymodels/meshes/x.stl"), std::string::npos) << read_file(d / "run/summary.json");
}

TEST(PackagePaths, a_missing_package_is_an_error_at_the_mesh_naming_what_was_searched) {
    temp_dir d;
    const ros_package_path ros(d / "ros_ws");
    const auto r = run_neuroloop("run " + scene(d, "  package_path: [pkgs, more]\n", robot_urdf(d)) + " --out " + d / "run");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(d / "robot/r.urdf:4:39: 'package://mymodels/meshes/x.stl': package 'mymodels' not found; searched " + d / "pkgs" + ", " +
                            d / "more" + ", " + d / "ros_ws"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("(expected a package whose package.xml is named 'mymodels' in a folder of the scene's world.package_path, ROS_PACKAGE_PATH, AMENT_PREFIX_PATH)"),
              std::string::npos)
        << r.output;
}

TEST(PackagePaths, a_bad_sdf_is_an_error_at_its_line) {
    temp_dir d;
    const std::string broken = d.file("broken.sdf", "<?xml version=\"1.0\"?>\n<sdf version=\"1.8\">\n  <model name=\"m\">\n    <link name=\"a\">\n  </model>\n</sdf>\n");
    auto r = run_neuroloop("run " + scene(d, "", broken) + " --out " + d / "run1");
    EXPECT_EQ(r.status, 2) << r.output;
    // libsdformat says only "Unable to read file": the XML's own error is placed
    EXPECT_NE(r.output.find(broken + ":5:3: not well-formed XML"), std::string::npos) << r.output;

    // an element SDF does not have would be dropped with a warning: it is refused at its line
    const std::string unknown = d.file("unknown.sdf", R"(<?xml version="1.0"?>
<sdf version="1.8">
  <model name="m">
    <link name="a">
      <inertial><mass>1</mass></inertial>
      <massive>3</massive>
    </link>
  </model>
</sdf>
)");
    r = run_neuroloop("run " + scene(d, "", unknown) + " --out " + d / "run2");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(unknown + ":6:7: not a valid SDF model: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("massive"), std::string::npos) << r.output;

    // libsdformat's own check of the inertia names the link but not its line; Gazebo loads an
    // inertia that only breaks the triangle inequality, but not a negative mass
    const std::string massless = d.file("massless.sdf", R"(<?xml version="1.0"?>
<sdf version="1.8">
  <model name="m">
    <link name="a"><inertial><mass>-1</mass></inertial></link>
  </model>
</sdf>
)");
    r = run_neuroloop("run " + scene(d, "", massless) + " --out " + d / "run4");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(massless + ":4:5: link 'a': negative mass -1"), std::string::npos) << r.output;

    // ODE has no screw joint: refused at the joint's line in the SDF, not at the scene's
    const std::string screw = d.file("screw.sdf", R"(<?xml version="1.0"?>
<sdf version="1.8">
  <model name="m">
    <link name="a"><inertial><mass>1</mass></inertial></link>
    <link name="b"><inertial><mass>1</mass></inertial></link>
    <joint name="j" type="screw">
      <parent>a</parent><child>b</child>
      <axis><xyz>0 1 0</xyz></axis>
    </joint>
  </model>
</sdf>
)");
    r = run_neuroloop("run " + scene(d, "", screw) + " --out " + d / "run3");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(screw + ":6:5: joint 'j': ODE has no screw joint"), std::string::npos) << r.output;
}

}  // namespace neuroloop::test
