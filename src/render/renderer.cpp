// The renderer's thread: it owns the OpenGL contexts and runs one job at a time, handed over
// through a slot per lane (a plain struct, a counter to post it and one to say it is done), so a
// batch of frames costs no allocation and no thread start. Both sides spin briefly, then block:
// the cores are shared with the physics thread and the video encoder.
#include "neuroloop/render/renderer.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <thread>

#include "gl_scene.hpp"
#include "neuroloop/core/assert.hpp"
#include "neuroloop/core/wait.hpp"

namespace neuroloop::render {

Eigen::Vector2d project(const camera_view& view, const Eigen::Vector3d& point) {
    const Eigen::Vector3d p = view.pose.inverse() * point;  // x forward, y left, z up
    const double f = (view.width / 2.0) / std::tan(view.hfov_rad / 2);
    return {view.width / 2.0 - f * p.y() / p.x(), view.height / 2.0 - f * p.z() / p.x()};
}

namespace {

struct job {
    enum class kind { frames, bare } what = kind::frames;
    const std::vector<world::visual>* scene = nullptr;
    std::span<const camera_view> views;
    std::span<cv::Mat* const> outs;  ///< frames: one per view
    int passes = 1;                  ///< bare: timed passes over the views
    double seconds = 0;              ///< the job's wall time on the renderer's thread
    std::exception_ptr error;
};

void run(gl_scene& s, job& j) {
    if (j.what == job::kind::frames) {
        const auto t0 = std::chrono::steady_clock::now();
        for (std::size_t i = 0; i < j.views.size(); ++i) s.draw(*j.scene, j.views[i], *j.outs[i]);
        j.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return;
    }
    for (const auto& v : j.views) s.draw_gl(*j.scene, v);  // warm: lists compiled, buffers bound
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < j.passes; ++k)
        for (const auto& v : j.views) s.draw_gl(*j.scene, v);
    j.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

struct renderer::gl_thread {
    struct lane_slot {
        job slot;
        std::atomic<std::uint32_t> posted{0}, done{0};  ///< jobs handed over, jobs finished
        bool pending = false;                           ///< the caller's: a job not yet waited for
    };
    lane_slot lanes[lane_count];
    std::atomic<std::uint32_t> work{0};  ///< jobs posted on any lane: what the thread waits on
    std::atomic<bool> stopping{false};
    double drawing_s = 0;                ///< the caller's: frames jobs' time, summed
    std::thread worker;

    gl_thread() : worker([this] { serve(); }) {}
    ~gl_thread() {
        for (std::size_t l = 0; l < lane_count; ++l)
            if (lanes[l].pending) {
                try {
                    wait(l);
                } catch (...) {  // nobody is left to tell: the frames are being thrown away
                }
            }
        stopping.store(true, std::memory_order_release);
        work.fetch_add(1, std::memory_order_release);
        work.notify_one();
        worker.join();
    }
    void serve() {
        std::unique_ptr<gl_scene> scene;
        std::exception_ptr failed;
        try {
            scene = std::make_unique<gl_scene>();
        } catch (...) {
            failed = std::current_exception();
        }
        for (std::uint32_t served = 0;;) {
            core::wait_while_equal(work, served, 0);
            if (stopping.load(std::memory_order_acquire)) return;
            // the first lane first: its frames are wanted at the end of this very step
            for (auto& l : lanes) {
                const std::uint32_t posted = l.posted.load(std::memory_order_acquire);
                if (posted == l.done.load(std::memory_order_relaxed)) continue;
                try {
                    if (!scene) std::rethrow_exception(failed);
                    run(*scene, l.slot);
                } catch (...) {
                    l.slot.error = std::current_exception();
                }
                l.done.store(posted, std::memory_order_release);
                l.done.notify_one();
                ++served;
                break;
            }
        }
    }
    void post(std::size_t lane) {
        auto& l = lanes[lane];
        NEUROLOOP_ASSERT(!l.pending);
        l.slot.error = nullptr;
        l.pending = true;
        l.posted.fetch_add(1, std::memory_order_release);
        work.fetch_add(1, std::memory_order_release);
        work.notify_one();
    }
    void wait(std::size_t lane) {
        auto& l = lanes[lane];
        if (!l.pending) return;
        const std::uint32_t target = l.posted.load(std::memory_order_relaxed);
        for (std::uint32_t d = l.done.load(std::memory_order_acquire); d != target;) d = core::wait_while_equal(l.done, d);
        l.pending = false;
        if (l.slot.what == job::kind::frames) drawing_s += l.slot.seconds;
        if (l.slot.error) std::rethrow_exception(l.slot.error);
    }
};

renderer::renderer() : thread_(std::make_unique<gl_thread>()) {}
renderer::~renderer() = default;

void renderer::begin(std::size_t lane, const std::vector<world::visual>& scene, std::span<const camera_view> views, std::span<cv::Mat* const> outs) {
    NEUROLOOP_ASSERT(views.size() == outs.size() && lane < lane_count);
    job& j = thread_->lanes[lane].slot;
    j.what = job::kind::frames, j.scene = &scene, j.views = views, j.outs = outs;
    thread_->post(lane);
}

void renderer::finish(std::size_t lane) { thread_->wait(lane); }

double renderer::drawing_seconds() const { return thread_->drawing_s; }

void renderer::render(const std::vector<world::visual>& scene, const camera_view& view, cv::Mat& out) {
    cv::Mat* const target = &out;
    begin(0, scene, {&view, 1}, {&target, 1});
    finish(0);
}

double renderer::bare_seconds(const std::vector<world::visual>& scene, std::span<const camera_view> views) {
    job& j = thread_->lanes[0].slot;
    j.what = job::kind::bare, j.scene = &scene, j.views = views, j.outs = {}, j.passes = 1;
    thread_->post(0);
    thread_->wait(0);
    return j.seconds;
}

double renderer::bare_fps(const std::vector<world::visual>& scene, const camera_view& view, int frames) {
    job& j = thread_->lanes[0].slot;
    j.what = job::kind::bare, j.scene = &scene, j.views = {&view, 1}, j.outs = {}, j.passes = frames;
    thread_->post(0);
    thread_->wait(0);
    return frames / j.seconds;
}

}  // namespace neuroloop::render
