#pragma once
// Off-screen OpenGL rendering through OSMesa or EGL's surfaceless display (Mesa's software
// rasteriser, llvmpipe, either way: no display, no GPU).
// The context lives on the renderer's own thread, as an OpenGL context must stay on one thread.
// begin() hands a batch of frames over and returns at once, finish() waits for them, so the
// caller's thread can step physics meanwhile; render() does both. Meshes and textures are
// uploaded once and reused. What reads the frames first (the sensors) can run on the renderer's
// thread too, right after they are drawn (frames_drawn), so that it also overlaps physics.
#include <memory>
#include <span>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "neuroloop/world/visual.hpp"

namespace neuroloop::render {

/// A pinhole camera. The pose's +x is the viewing direction and +z is up (the URDF camera-mount
/// convention); the horizontal field of view spans the image width.
struct camera_view {
    world::transform pose = world::transform::Identity();
    int width = 160, height = 160;
    double hfov_rad = 1.0;
    bool floor = true;  ///< draw the checkered ground plane z = 0
};

/// The pixel (column, row from the top) where a world point projects, for checking renders.
Eigen::Vector2d project(const camera_view& view, const Eigen::Vector3d& point);

/// What a renderer's frames are for.
enum class frames_for {
    /// A step waits for them: the thread runs promptly (core::run_this_thread_promptly) and draws
    /// through OSMesa.
    sensors,
    /// Only filmed: the thread runs in the background (core::run_this_thread_in_background) and
    /// draws on a rasteriser of its own, EGL's, so that the sensors' frames never wait for its
    /// large ones (render/frame_buffers.hpp); through OSMesa where EGL cannot start.
    film,
};

/// Work a batch's frames are drawn for, run on the renderer's thread as soon as they are, before
/// finish() returns. It may touch only what nothing else touches until then.
class frames_drawn {
public:
    virtual void drawn() = 0;

protected:
    ~frames_drawn() = default;
};

class renderer {
public:
    /// OSMesa keeps one framebuffer per pixel format for the whole process, so renderers that
    /// draw through it at the same time each take a share of the formats: share `share` of
    /// `shares` equal ones (a renderer keeps as many image sizes as it has formats without
    /// reallocating).
    explicit renderer(std::size_t share = 0, std::size_t shares = 1, frames_for use = frames_for::sensors);
    ~renderer();
    renderer(const renderer&) = delete;
    renderer& operator=(const renderer&) = delete;

    /// Starts drawing `scene` as each of `views` sees it into the matching `outs` (BGR, 8 bits a
    /// channel; an image already of the view's size is written in place, without allocating) and
    /// returns at once; `then`, if given, runs once they are drawn. Everything passed must stay
    /// alive and untouched until finish().
    void begin(const std::vector<world::visual>& scene, std::span<const camera_view> views, std::span<cv::Mat* const> outs, frames_drawn* then = nullptr);
    /// Waits for begin()'s frames and its `then`; rethrows an error either raised.
    void finish();
    /// Whether begin()'s job is still running: finish() would wait. Costs one atomic load.
    bool busy() const;
    /// Wall seconds the renderer's thread spent drawing frames (begin/finish and render), summed.
    double drawing_seconds() const;

    /// Draws `scene` as `view` sees it into `out` and waits for it: begin() and finish().
    void render(const std::vector<world::visual>& scene, const camera_view& view, cv::Mat& out);

    /// Frames per second of the bare OpenGL work of render() — the same calls, `frames` times in
    /// a row on the context's thread, without the hand-over or the conversion to BGR: the
    /// reference against which render()'s own cost is measured.
    double bare_fps(const std::vector<world::visual>& scene, const camera_view& view, int frames);
    /// Seconds the bare OpenGL work takes to draw `views` once, one after another, as bare_fps()
    /// does for one view (after an untimed pass that compiles and binds what the views need).
    double bare_seconds(const std::vector<world::visual>& scene, std::span<const camera_view> views);

private:
    struct gl_thread;
    std::unique_ptr<gl_thread> thread_;
};

}  // namespace neuroloop::render
