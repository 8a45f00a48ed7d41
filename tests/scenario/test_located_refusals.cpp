// Refusals that once named only the file (an empty or truncated file, XML libsdformat cannot read,
// a value urdfdom cannot parse) now carry a line and column, as fuzzing found them.
#include <gtest/gtest.h>

#include "neuroloop/scenario/motion_file.hpp"
#include "neuroloop/world/robot_model.hpp"
#include "scenario_errors.hpp"

using namespace neuroloop;
using test::error_of;
using test::temp_dir;

namespace {
template <typename F>
std::string refusal(F&& load) {
    try {
        load();
    } catch (const core::input_error& e) {
        return e.what();
    }
    return "no error";
}
}  // namespace

TEST(located_refusals, an_empty_scene_or_motion_file_is_refused_at_its_start) {
    temp_dir d;
    EXPECT_EQ(error_of(d, "").find(d / "scene.yaml:1:1: "), 0u) << error_of(d, "");
    const auto motion = d.file("motions.yaml", "# nothing but a comment\n");
    const auto e = refusal([&] { scenario::read_motion_file(motion); });
    EXPECT_EQ(e.find(motion + ":1:1: "), 0u) << e;
}

TEST(located_refusals, a_urdf_without_robot_or_with_a_bad_number_is_refused_at_the_element_or_value) {
    temp_dir d;
    const auto no_robot = d.file("a.urdf", "<?xml version=\"1.0\"?>\n\n  <robt name=\"r\"/>\n");
    auto e = refusal([&] { world::load_urdf(no_robot, {}); });
    EXPECT_EQ(e.find(no_robot + ":3:3: not a valid URDF: "), 0u) << e;
    const auto bad_number = d.file("b.urdf", R"(<robot name="r"><link name="a"/><link name="b"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/>
    <limit lower="-1.396," upper="1" effort="1" velocity="1"/></joint>
</robot>
)");
    e = refusal([&] { world::load_urdf(bad_number, {}); });
    EXPECT_EQ(e.find(bad_number + ":3:"), 0u) << e;
    const auto empty = d.file("c.urdf", "");
    e = refusal([&] { world::load_urdf(empty, {}); });
    EXPECT_EQ(e.find(empty + ":1:1: "), 0u) << e;
}

TEST(located_refusals, an_sdf_that_is_not_well_formed_xml_is_refused_at_the_xml_error) {
    temp_dir d;
    const auto cut = d.file("cut.sdf", "<?xml version=\"1.0\"?>\n<sdf version=\"1.8\">\n  <model name=\"m\">\n    <link name=\"a\"><inertial><mass>1</ma");
    const auto e = refusal([&] { world::load_sdf(cut, {}); });
    EXPECT_EQ(e.find(cut + ":4:"), 0u) << e;
}
