// Rendering that can fail: a box lands on the pixel its projection predicts, nearer objects
// hide farther ones, and a lit LED is brighter than an unlit one.
#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <memory>

#include "neuroloop/render/renderer.hpp"

namespace neuroloop::render {
namespace {

world::transform at(double x, double y, double z) {
    world::transform t = world::transform::Identity();
    t.translation() = Eigen::Vector3d(x, y, z);
    return t;
}

world::shape box(double size) {
    world::shape s;
    s.size = Eigen::Vector3d::Constant(size);
    return s;
}

/// Centroid (column, row) of the pixels close to `bgr`.
cv::Point2d centroid(const cv::Mat& img, cv::Vec3b bgr, int* count = nullptr) {
    double sx = 0, sy = 0;
    int n = 0;
    for (int r = 0; r < img.rows; ++r)
        for (int c = 0; c < img.cols; ++c) {
            const auto p = img.at<cv::Vec3b>(r, c);
            if (std::abs(p[0] - bgr[0]) + std::abs(p[1] - bgr[1]) + std::abs(p[2] - bgr[2]) < 60) sx += c, sy += r, ++n;
        }
    if (count) *count = n;
    return n ? cv::Point2d(sx / n + 0.5, sy / n + 0.5) : cv::Point2d(-1, -1);
}

}  // namespace

TEST(Renderer, a_box_appears_where_its_projection_says) {
    renderer r;
    camera_view view;
    view.width = 320, view.height = 240, view.hfov_rad = 60 * M_PI / 180, view.floor = false;
    view.pose = at(0, 0, 1);
    const world::shape cube = box(0.1);
    for (const Eigen::Vector3d p : {Eigen::Vector3d(2, 0, 1), Eigen::Vector3d(2, 0.4, 1.2), Eigen::Vector3d(3, -0.7, 0.6)}) {
        const std::vector<world::visual> scene{{&cube, at(p.x(), p.y(), p.z()), {1, 0, 0, 1}, true, nullptr}};
        cv::Mat img;
        r.render(scene, view, img);
        ASSERT_EQ(img.cols, 320);
        ASSERT_EQ(img.rows, 240);
        int n = 0;
        const cv::Point2d c = centroid(img, {0, 0, 255}, &n);
        const Eigen::Vector2d expected = project(view, p);
        EXPECT_GT(n, 20);
        EXPECT_NEAR(c.x, expected.x(), 2.0) << p.transpose();
        EXPECT_NEAR(c.y, expected.y(), 2.0) << p.transpose();
    }
}

// a renderer outlives the meshes it drew (a trial's, then the next one's): a new mesh that takes
// a freed one's address must be drawn as itself, not with the list made for the old one
TEST(Renderer, a_mesh_made_after_another_was_freed_is_drawn_as_itself) {
    const auto mesh_box = [](float half) {
        auto m = std::make_shared<world::triangle_mesh>();
        for (int k = 0; k < 8; ++k) m->positions.emplace_back(k & 1 ? half : -half, k & 2 ? half : -half, k & 4 ? half : -half), m->normals.emplace_back(-1, 0, 0);
        // the face toward the camera (−x), two triangles
        m->triangles = {{0, 2, 6}, {0, 6, 4}};
        return m;
    };
    camera_view view;
    view.width = 160, view.height = 120, view.floor = false;
    view.pose = at(0, 0, 1);
    const auto pixels = [&](renderer& r, float half) {
        world::shape s;
        s.kind = world::shape_kind::mesh, s.mesh = mesh_box(half);
        const std::vector<world::visual> scene{{&s, at(2, 0, 1), {1, 0, 0, 1}, true, nullptr}};
        cv::Mat img;
        r.render(scene, view, img);
        int n = 0;
        centroid(img, {0, 0, 255}, &n);
        return n;
    };
    renderer kept;
    const int small = pixels(kept, 0.05f), large = pixels(kept, 0.3f);  // the first mesh is freed before the second is made
    renderer fresh;
    EXPECT_GT(small, 20);
    EXPECT_EQ(large, pixels(fresh, 0.3f));
    EXPECT_GT(large, 10 * small);
}

TEST(Renderer, nearer_objects_hide_farther_ones) {
    renderer r;
    camera_view view;
    view.width = 160, view.height = 160, view.floor = false;
    const world::shape big = box(0.5), small = box(0.2);
    // the red box is behind the green one but drawn last: only depth testing can hide it
    const std::vector<world::visual> scene{{&small, at(1.5, 0, 0), {0, 1, 0, 1}, true, nullptr}, {&big, at(3, 0, 0), {1, 0, 0, 1}, true, nullptr}};
    cv::Mat img;
    r.render(scene, view, img);
    const auto centre = img.at<cv::Vec3b>(80, 80);
    EXPECT_GT(centre[1], 200);  // green
    EXPECT_LT(centre[2], 50);
    int red = 0;
    centroid(img, {0, 0, 255}, &red);
    EXPECT_GT(red, 100);  // the far box still shows around the near one
}

TEST(Renderer, lighting_shades_faces_and_leds_glow) {
    renderer r;
    camera_view view;
    view.width = 128, view.height = 128, view.floor = true;
    view.pose = at(-1, 0, 0.5);
    const world::shape ball = [] {
        world::shape s;
        s.kind = world::shape_kind::sphere;
        s.size.x() = 0.1;
        return s;
    }();
    cv::Mat lit, unlit;
    r.render({{&ball, at(0.5, 0, 0.5), {1, 0.2f, 0.1f, 1}, true, nullptr}}, view, lit);
    r.render({{&ball, at(0.5, 0, 0.5), {0.15f, 0.03f, 0.015f, 1}, false, nullptr}}, view, unlit);
    EXPECT_GT(lit.at<cv::Vec3b>(64, 64)[2], 240);
    EXPECT_LT(unlit.at<cv::Vec3b>(64, 64)[2], 80);
    // the floor is drawn below the horizon and the sky above it
    EXPECT_NE(lit.at<cv::Vec3b>(120, 64), lit.at<cv::Vec3b>(5, 64));
}

}  // namespace neuroloop::render

#include <opencv2/imgcodecs.hpp>

#include "../test_util.hpp"

namespace neuroloop::render {

TEST(Renderer, a_backdrop_shows_its_picture_the_right_way_round) {
    // left half red, right half green, top row of the left half blue: seen from in front
    test::temp_dir d;
    cv::Mat pic(64, 64, CV_8UC3, cv::Scalar(0, 0, 255));
    pic(cv::Rect(32, 0, 32, 64)).setTo(cv::Scalar(0, 255, 0));
    pic(cv::Rect(0, 0, 32, 8)).setTo(cv::Scalar(255, 0, 0));
    const std::string file = d / "pic.png";
    cv::imwrite(file, pic);
    world::shape board;
    board.size = {0.01, 1, 1};
    world::transform facing_camera = at(2, 0, 0);
    facing_camera.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();  // its +x toward the camera
    renderer r;
    camera_view view;
    view.width = 160, view.height = 160, view.hfov_rad = 45 * M_PI / 180, view.floor = false;
    cv::Mat img;
    r.render({{&board, facing_camera, {1, 1, 1, 1}, false, &file}}, view, img);
    const auto left = img.at<cv::Vec3b>(80, 60), right = img.at<cv::Vec3b>(80, 100), top_left = img.at<cv::Vec3b>(37, 60), bottom_left = img.at<cv::Vec3b>(123, 60);
    EXPECT_GT(left[2], 200);
    EXPECT_LT(left[1], 60);
    EXPECT_GT(right[1], 200);
    EXPECT_LT(right[2], 60);
    EXPECT_GT(top_left[0], 200);
    EXPECT_LT(bottom_left[0], 60);
}

}  // namespace neuroloop::render
