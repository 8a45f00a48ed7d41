// Skipping the visuals that lie wholly outside a camera's frustum changes no pixel: every camera
// of the dog's and the snakes' scenes, turned to eight headings and tilted up and down, drawn
// with and without the skipping, byte for byte; and the cameras as placed do skip something (the
// robot behind its own camera), or the test would show nothing.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "render/gl_scene.hpp"
#include "seed_cameras.hpp"

namespace neuroloop::test {

TEST(Culling, skipping_what_a_camera_cannot_see_changes_no_pixel) {
    render::gl_scene gl(render::osmesa_buffers(0, 1));
    for (const char* scene : {"vnr_dog", "snake_headturn", "snake_pole"}) {
        const seed_cameras cameras(scene);
        std::size_t culled_as_placed = 0;
        for (std::size_t i = 0; i < cameras.views.size(); ++i) {
            for (int heading = 0; heading < 8; ++heading)
                for (const double tilt : {-0.6, 0.0, 0.6}) {
                    render::camera_view view = cameras.views[i];
                    // about the camera link's own z (up) and y (across) axes
                    view.pose = view.pose * Eigen::AngleAxisd(heading * M_PI / 4, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY());
                    cv::Mat all, skipped;
                    gl.set_culling(false);
                    gl.draw(cameras.visuals, view, all);
                    gl.set_culling(true);
                    const std::size_t before = gl.culled();
                    gl.draw(cameras.visuals, view, skipped);
                    ASSERT_EQ(cv::norm(all, skipped, cv::NORM_INF), 0) << scene << " camera " << cameras.names[i] << " heading " << heading << " tilt " << tilt;
                    if (heading == 0 && tilt == 0) culled_as_placed += gl.culled() - before;
                }
        }
        EXPECT_GT(culled_as_placed, 0u) << scene << ": its cameras skipped nothing";
    }
}

}  // namespace neuroloop::test
