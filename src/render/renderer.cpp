// The renderer's thread: it owns the OpenGL contexts and runs one job at a time, handed over
// through a single slot (a plain struct, a counter to post it and one to say it is done), so a
// batch of frames costs no allocation and no thread start. Both sides spin briefly, then block:
// the cores are shared with the physics thread and the video encoder.
#include "neuroloop/render/renderer.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <thread>

#include "gl_scene.hpp"
#include "neuroloop/core/assert.hpp"
#include "neuroloop/core/thread_roles.hpp"
#include "neuroloop/core/wait.hpp"

namespace neuroloop::render {

Eigen::Vector2d project(const camera_view& view, const Eigen::Vector3d& point) {
    const Eigen::Vector3d p = view.pose.inverse() * point;  // x forward, y left, z up
    const double f = (view.width / 2.0) / std::tan(view.hfov_rad / 2);
    return {view.width / 2.0 - f * p.y() / p.x(), view.height / 2.0 - f * p.z() / p.x()};
}

namespace {

struct job {
    enum class kind { frames, bare, stop } what = kind::frames;
    const std::vector<world::visual>* scene = nullptr;
    std::span<const camera_view> views;
    std::span<cv::Mat* const> outs;  ///< frames: one per view
    frames_drawn* then = nullptr;    ///< frames: run once they are drawn
    int passes = 1;                  ///< bare: timed passes over the views
    double seconds = 0;              ///< the job's wall time on the renderer's thread
    std::exception_ptr error;
};

std::unique_ptr<frame_buffers> make_buffers(std::size_t share, std::size_t shares, frames_for use) {
    // llvmpipe rasterises on its own threads by default; on this machine's two cores the
    // renderer's one thread is faster, even for the 640x480 observer, and leaves the other core
    // to physics and the brain (measured, bare OSMesa, LP_NUM_THREADS 0 vs 2: 128x128 4500 vs
    // 1700-2600 frames/s; dog_motions' 50 observer frames 111 vs 138-152 ms; snake_headturn's
    // 2 s of cameras 523 vs 954 ms). Read when a screen starts; a value set by the user wins.
    ::setenv("LP_NUM_THREADS", "0", 0);
    if (use == frames_for::film)
        if (auto egl = egl_buffers()) return egl;
    return osmesa_buffers(share, shares);
}

void run(gl_scene& s, job& j) {
    if (j.what == job::kind::frames) {
        const auto t0 = std::chrono::steady_clock::now();
        for (std::size_t i = 0; i < j.views.size(); ++i) s.draw(*j.scene, j.views[i], *j.outs[i]);
        j.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (j.then) j.then->drawn();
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
    job slot;
    std::atomic<std::uint32_t> posted{0}, done{0};  ///< jobs handed over, jobs finished
    bool pending = false;                           ///< the caller's: a job not yet waited for
    double drawing_s = 0;                           ///< the caller's: frames jobs' time, summed
    std::thread worker;

    gl_thread(std::size_t share, std::size_t shares, frames_for use)
        : worker([this, share, shares, use] {
              const bool film = use == frames_for::film;
              core::name_this_thread(film ? "nl-render-film" : "nl-render");
              if (film) core::run_this_thread_in_background();
              else core::run_this_thread_promptly();
              serve(share, shares, use);
          }) {}
    ~gl_thread() {
        if (pending) {
            try {
                wait();
            } catch (...) {  // nobody is left to tell: the frames are being thrown away
            }
        }
        slot.what = job::kind::stop;
        post();
        worker.join();
    }
    void serve(std::size_t share, std::size_t shares, frames_for use) {
        std::unique_ptr<gl_scene> scene;
        std::exception_ptr failed;
        try {
            scene = std::make_unique<gl_scene>(make_buffers(share, shares, use));
        } catch (...) {
            failed = std::current_exception();
        }
        for (std::uint32_t seen = 0;;) {
            seen = core::wait_while_equal(posted, seen, 0);  // idle until the next frames: no spinning
            if (slot.what == job::kind::stop) return;
            try {
                if (!scene) std::rethrow_exception(failed);
                run(*scene, slot);
            } catch (...) {
                slot.error = std::current_exception();
            }
            done.store(seen, std::memory_order_release);
            done.notify_one();
        }
    }
    void post() {
        NEUROLOOP_ASSERT(!pending);
        slot.error = nullptr;
        pending = true;
        posted.fetch_add(1, std::memory_order_release);
        posted.notify_one();
    }
    void wait() {
        NEUROLOOP_ASSERT(pending);
        const std::uint32_t target = posted.load(std::memory_order_relaxed);
        for (std::uint32_t d = done.load(std::memory_order_acquire); d != target;) d = core::wait_while_equal(done, d);
        pending = false;
        if (slot.what == job::kind::frames) drawing_s += slot.seconds;
        if (slot.error) std::rethrow_exception(slot.error);
    }
};

renderer::renderer(std::size_t share, std::size_t shares, frames_for use) : thread_(std::make_unique<gl_thread>(share, shares, use)) {}
renderer::~renderer() = default;

void renderer::begin(const std::vector<world::visual>& scene, std::span<const camera_view> views, std::span<cv::Mat* const> outs, frames_drawn* then) {
    NEUROLOOP_ASSERT(views.size() == outs.size());
    job& j = thread_->slot;
    j.what = job::kind::frames, j.scene = &scene, j.views = views, j.outs = outs, j.then = then;
    thread_->post();
}

void renderer::finish() { thread_->wait(); }

bool renderer::busy() const { return thread_->pending && thread_->done.load(std::memory_order_acquire) != thread_->posted.load(std::memory_order_relaxed); }

double renderer::drawing_seconds() const { return thread_->drawing_s; }

void renderer::render(const std::vector<world::visual>& scene, const camera_view& view, cv::Mat& out) {
    cv::Mat* const target = &out;
    begin(scene, {&view, 1}, {&target, 1});
    finish();
}

double renderer::bare_seconds(const std::vector<world::visual>& scene, std::span<const camera_view> views) {
    job& j = thread_->slot;
    j.what = job::kind::bare, j.scene = &scene, j.views = views, j.outs = {}, j.passes = 1;
    thread_->post();
    thread_->wait();
    return j.seconds;
}

double renderer::bare_fps(const std::vector<world::visual>& scene, const camera_view& view, int frames) {
    job& j = thread_->slot;
    j.what = job::kind::bare, j.scene = &scene, j.views = {&view, 1}, j.outs = {}, j.passes = frames;
    thread_->post();
    thread_->wait();
    return frames / j.seconds;
}

}  // namespace neuroloop::render
