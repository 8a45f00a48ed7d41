// The renderer's thread: it owns the OpenGL context and runs one job at a time, handed over
// through a single slot, so a frame costs no allocation and no thread start.
#include "neuroloop/render/renderer.hpp"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

#include "gl_scene.hpp"

namespace neuroloop::render {

Eigen::Vector2d project(const camera_view& view, const Eigen::Vector3d& point) {
    const Eigen::Vector3d p = view.pose.inverse() * point;  // x forward, y left, z up
    const double f = (view.width / 2.0) / std::tan(view.hfov_rad / 2);
    return {view.width / 2.0 - f * p.y() / p.x(), view.height / 2.0 - f * p.z() / p.x()};
}

struct renderer::gl_thread {
    std::mutex m;
    std::condition_variable cv;
    const std::function<void(gl_scene&)>* job = nullptr;
    bool done = false, stop = false;
    std::exception_ptr error;
    std::thread worker;

    gl_thread() {
        worker = std::thread([this] {
            std::unique_ptr<gl_scene> scene;
            std::unique_lock lock(m);
            try {
                scene = std::make_unique<gl_scene>();
            } catch (...) {
                error = std::current_exception();
            }
            for (;;) {
                cv.wait(lock, [this] { return job || stop; });
                if (stop) break;
                try {
                    if (!scene) std::rethrow_exception(error);
                    (*job)(*scene);
                } catch (...) {
                    error = std::current_exception();
                }
                job = nullptr;
                done = true;
                cv.notify_all();
            }
        });
    }
    ~gl_thread() {
        {
            std::lock_guard lock(m);
            stop = true;
        }
        cv.notify_all();
        worker.join();
    }
    void run(const std::function<void(gl_scene&)>& f) {
        std::unique_lock lock(m);
        job = &f;
        done = false;
        error = nullptr;
        cv.notify_all();
        cv.wait(lock, [this] { return done; });
        if (error) std::rethrow_exception(error);
    }
};

renderer::renderer() : thread_(std::make_unique<gl_thread>()) {}
renderer::~renderer() = default;

void renderer::render(const std::vector<world::visual>& scene, const camera_view& view, cv::Mat& out) {
    const std::function<void(gl_scene&)> job = [&](gl_scene& s) { s.draw(scene, view, out); };
    thread_->run(job);
}

double renderer::bare_fps(const std::vector<world::visual>& scene, const camera_view& view, int frames) {
    double seconds = 0;
    const std::function<void(gl_scene&)> job = [&](gl_scene& s) {
        s.draw_gl(scene, view);  // warm: lists compiled, buffer bound
        const auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < frames; ++i) s.draw_gl(scene, view);
        seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    thread_->run(job);
    return frames / seconds;
}

}  // namespace neuroloop::render
