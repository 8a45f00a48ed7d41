// The filmed frames draw on EGL's own llvmpipe screen, the sensors' through OSMesa: on a machine
// set up by tools/setup.sh EGL starts, and every camera of the seed scenes, turned about, draws
// the same picture both ways, but for a few pixels (the first row at the top both ways: a frame
// upside down fails).
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "render/frame_buffers.hpp"
#include "seed_cameras.hpp"

namespace neuroloop::test {

TEST(FrameBuffers, egl_starts_where_the_set_up_installed_it) { EXPECT_NE(render::egl_buffers(), nullptr); }

TEST(FrameBuffers, a_filmed_frame_is_the_picture_osmesa_draws) {
    render::renderer sensors(0, 2, render::frames_for::sensors), film(1, 2, render::frames_for::film);
    for (const char* scene : {"vnr_dog", "snake_pole", "snake_pursuit"}) {
        const seed_cameras cameras(scene);
        for (std::size_t i = 0; i < cameras.views.size(); ++i)
            for (int heading = 0; heading < 4; ++heading) {
                render::camera_view view = cameras.views[i];
                view.pose = view.pose * Eigen::AngleAxisd(heading * M_PI / 2, Eigen::Vector3d::UnitZ());
                cv::Mat a, b;
                sensors.render(cameras.visuals, view, a);
                film.render(cameras.visuals, view, b);
                ASSERT_EQ(a.size(), b.size());
                cv::Mat differ;
                cv::compare(a.reshape(1), b.reshape(1), differ, cv::CMP_NE);
                // llvmpipe behind both, but two contexts of different versions: a few texels
                // sampled on the other side of a tie, one level of rounding (measured: at most
                // 63 values of 921600); a frame upside down or missing a part differs in far more
                EXPECT_LE(cv::countNonZero(differ), static_cast<int>(a.total() * 3 / 5000)) << scene << " camera " << cameras.names[i] << " heading " << heading << ": largest difference "
                                                       << cv::norm(a, b, cv::NORM_INF) << " pixels " << cv::countNonZero(differ) << " of " << a.total()*3;
            }
    }
}

}  // namespace neuroloop::test
