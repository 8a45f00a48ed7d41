#pragma once
// The scene's cameras: each renders (or reads its live source) when its rate is due, from the
// world as it is at the end of the step. The robots' eyes feed the sensors; the observer films.
// take() copies what the due cameras will draw, so the frames can be rendered on the renderer's
// thread while the world already advances: take, begin_render, (physics), finish_render.
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "neuroloop/render/camera.hpp"
#include "neuroloop/render/renderer.hpp"
#include "neuroloop/sense/video_input.hpp"
#include "neuroloop/world/world.hpp"

namespace neuroloop::loop {

class camera_rig {
public:
    /// Throws input_error for a camera on a missing robot or link, a rate above one frame per
    /// loop step, or a live source that cannot be opened.
    camera_rig(std::vector<render::camera_spec> cameras, const world::world& w, core::tick step);
    ~camera_rig();

    /// Renders every camera due at t; fresh(i) tells which did: take(), begin_render(), finish_render().
    void capture(core::tick t, const world::world& w);
    /// Notes which cameras are due at t and copies what they will draw: the world's visuals and
    /// each due camera's pose (cheap copies; allocation-free after the first call). Live sources
    /// (video files, devices) are read here. True when any camera is due.
    bool take(core::tick t, const world::world& w);
    /// Starts rendering what take() copied, into the cameras' images, on the renderer's thread;
    /// returns at once. Until finish_render() the rig must not be touched; the world may be.
    void begin_render();
    /// Waits for begin_render()'s frames (rethrowing a render error); afterwards fresh(i) and
    /// image(i) describe them.
    void finish_render();
    /// Renders every camera once and throws the images away, so that the renderer's one-time
    /// costs (uploading meshes and textures, compiling shaders) are paid before a paced run starts.
    void warm_up(const world::world& w);
    std::optional<std::size_t> find(const std::string& name) const;
    const render::camera_spec& spec(std::size_t i) const { return cams_[i].spec; }
    const cv::Mat& image(std::size_t i) const { return cams_[i].image; }
    /// Camera i's pose, size and field of view at its latest take().
    const render::camera_view& view(std::size_t i) const { return cams_[i].view; }
    /// Whether camera i reads a video file or device instead of rendering.
    bool live(std::size_t i) const { return cams_[i].live != nullptr; }
    bool fresh(std::size_t i) const { return cams_[i].fresh; }
    std::size_t size() const { return cams_.size(); }
    std::size_t frames_rendered() const { return rendered_; }
    double render_seconds() const { return render_s_; }

private:
    struct camera {
        render::camera_spec spec;
        core::tick step;  ///< the loop's
        render::camera_view view;
        cv::Mat image;
        bool fresh = false;
        std::unique_ptr<sense::video_input> live;  ///< reads frames instead of rendering
        world::transform mount;                    ///< the camera in its link's frame
    };
    std::vector<camera> cams_;
    std::unique_ptr<render::renderer> renderer_;
    // what take() copied for the renderer: the scene, and the due cameras' views and images
    std::vector<world::visual> visuals_;
    std::vector<render::camera_view> views_;
    std::vector<cv::Mat*> outs_;
    bool rendering_ = false;
    std::chrono::steady_clock::time_point render_start_;
    std::size_t rendered_ = 0;
    double render_s_ = 0;
};

/// The default observer for a scene with robots but no camera to film: it looks at the first
/// robot from its side, with the space in front of it, as seed 000's Fig. 4 does.
render::camera_spec default_observer(const world::world& w);

}  // namespace neuroloop::loop
