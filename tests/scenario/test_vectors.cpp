// A vector is written the same way everywhere: a YAML list [x, y, z] for robots, cameras and
// objects alike, with the text "x y z" read the same; a wrong one is located.
#include <gtest/gtest.h>

#include "scenario_errors.hpp"

using namespace neuroloop;
using neuroloop::test::error_of;
using neuroloop::test::temp_dir;

namespace {

std::string scene(const std::string& actor_xyz, const std::string& camera_xyz) {
    return "duration_s: 0.01\nworld:\n  objects:\n    - {name: floor, kind: ground}\n"
           "    - {name: actor, kind: actor, xyz_m: " + actor_xyz + ", look_at_m: [0, 0, 0]}\n"
           "cameras:\n  - {name: c, xyz_m: " + camera_xyz + ", look_at_m: [2, 0, 0.5], width: 32, height: 32, rate_hz: 10}\n";
}

std::pair<double, double> actor_position(const temp_dir& d, const std::string& text) {
    const auto spec = scenario::read_scenario(d.file("scene.yaml", text));
    const loop::trial t(spec, {});
    const auto& bus = t.signals();
    return {bus.read(*bus.find("world.actor.pos.x")), bus.read(*bus.find("world.actor.pos.y"))};
}

}  // namespace

TEST(vectors, a_list_and_its_text_place_an_object_alike) {
    temp_dir d;
    const auto listed = actor_position(d, scene("[2.5, -0.75, 0]", "[0, 0, 0.5]"));
    const auto written = actor_position(d, scene("\"2.5 -0.75 0\"", "\"0 0 0.5\""));
    EXPECT_DOUBLE_EQ(listed.first, 2.5);
    EXPECT_DOUBLE_EQ(listed.second, -0.75);
    EXPECT_EQ(listed, written);
}

TEST(vectors, a_short_list_on_an_object_is_located) {
    temp_dir d;
    const auto e = error_of(d, scene("[2.5, -0.75]", "[0, 0, 0.5]"));
    EXPECT_NE(e.find("scene.yaml:5:41:"), std::string::npos) << e;
    EXPECT_NE(e.find("a list of three numbers"), std::string::npos) << e;
}

TEST(vectors, a_list_item_with_spaces_is_refused) {
    temp_dir d;
    const auto e = error_of(d, scene("[2.5, \"-0.75 1\", 0]", "[0, 0, 0.5]"));
    EXPECT_NE(e.find("scene.yaml:5:47:"), std::string::npos) << e;
    EXPECT_NE(e.find("holds spaces"), std::string::npos) << e;
}

TEST(vectors, a_camera_position_as_text_needs_three_numbers) {
    temp_dir d;
    const auto e = error_of(d, scene("[2.5, -0.75, 0]", "\"0 0\""));
    EXPECT_NE(e.find("scene.yaml:7:22:"), std::string::npos) << e;
    EXPECT_NE(e.find("a list of three numbers"), std::string::npos) << e;
}
