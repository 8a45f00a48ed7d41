// A robot read from its files is drawn where its description puts it: the silhouette of an SDF
// robot with Collada meshes (Z-up in metres, Y-up in centimetres, scaled, turned, on a joint
// that sits off its link's origin) fills the box that its meshes' vertices project to.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "../test_util.hpp"
#include "../world/collada_box.hpp"
#include "neuroloop/core/signal_bus.hpp"
#include "neuroloop/render/renderer.hpp"
#include "neuroloop/world/world.hpp"

namespace neuroloop::render {

TEST(RobotSilhouette, a_robot_from_sdf_and_collada_files_is_drawn_inside_the_projection_of_its_meshes) {
    test::temp_dir d;
    d.file("meshes/z_up.dae", test::collada_box("Z_UP", 1, {-0.05, -0.1, 0}, {0.05, 0.1, 0.3}));
    d.file("meshes/y_up.dae", test::collada_box("Y_UP", 0.01, {0, -2, -2}, {25, 2, 2}));
    const char* inertial = "<inertial><mass>1</mass><inertia><ixx>0.01</ixx><iyy>0.01</iyy><izz>0.01</izz></inertia></inertial>";
    const std::string sdf = d.file("robot.sdf", fmt::format(R"(<?xml version="1.0"?>
<sdf version="1.8">
  <model name="r">
    <link name="base">{0}<visual name="v"><geometry><mesh><uri>meshes/z_up.dae</uri></mesh></geometry></visual></link>
    <link name="arm"><pose>0 0 0.2 0 -0.6 0.4</pose>{0}
      <visual name="v"><pose>0.02 0 0 0.3 0 0</pose><geometry><mesh><uri>meshes/y_up.dae</uri><scale>1.5 1 1</scale></mesh></geometry></visual></link>
    <joint name="shoulder" type="revolute"><pose>0 0 0.1 0 0 0</pose><parent>base</parent><child>arm</child><axis><xyz>0 1 0</xyz></axis></joint>
  </model>
</sdf>
)",
                                                            inertial));
    world::world_spec spec;
    world::robot_spec r;
    r.name = "r", r.urdf = sdf, r.fixed_base = true, r.xyz_m = {1.6, 0.1, 0.3}, r.rpy_rad = {0, 0, 0.5};
    spec.robots.push_back(r);
    core::signal_bus bus;
    world::world w(spec, 1000, 1, bus);
    std::vector<world::visual> visuals;
    w.visuals(visuals);
    ASSERT_EQ(visuals.size(), 2u);

    camera_view view;
    view.width = 320, view.height = 240, view.hfov_rad = 60 * M_PI / 180, view.floor = false;
    view.pose.translation() = Eigen::Vector3d(0, 0, 0.5);
    renderer rr;
    cv::Mat img;
    rr.render(visuals, view, img);
    const cv::Vec3b background = img.at<cv::Vec3b>(0, 0);
    int left = img.cols, right = -1, top = img.rows, bottom = -1;
    for (int y = 0; y < img.rows; ++y)
        for (int x = 0; x < img.cols; ++x) {
            const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
            if (std::abs(p[0] - background[0]) + std::abs(p[1] - background[1]) + std::abs(p[2] - background[2]) > 30)
                left = std::min(left, x), right = std::max(right, x), top = std::min(top, y), bottom = std::max(bottom, y);
        }
    ASSERT_GE(right, 0) << "nothing drawn";
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = Eigen::Vector2d::Constant(-1e9);
    for (const auto& v : visuals)
        for (const auto& p : v.geometry->mesh->positions) {
            const Eigen::Vector2d px = project(view, v.pose * p.cast<double>());
            lo = lo.cwiseMin(px), hi = hi.cwiseMax(px);
        }
    // the bounds of pixels covered against the projected bounds, within a pixel and a half
    EXPECT_NEAR(left, lo.x(), 1.5);
    EXPECT_NEAR(right + 1, hi.x(), 1.5);
    EXPECT_NEAR(top, lo.y(), 1.5);
    EXPECT_NEAR(bottom + 1, hi.y(), 1.5);
}

}  // namespace neuroloop::render
