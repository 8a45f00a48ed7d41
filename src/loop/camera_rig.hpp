#pragma once
// The scene's cameras: each renders (or reads its live source) when its rate is due, from the
// world as it is at the end of the step. The robots' eyes feed the sensors; the observer films.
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

    /// Renders every camera due at t; fresh(i) tells which did.
    void capture(core::tick t, const world::world& w);
    /// Renders every camera once and throws the images away, so that the renderer's one-time
    /// costs (uploading meshes and textures, compiling shaders) are paid before a paced run starts.
    void warm_up(const world::world& w);
    std::optional<std::size_t> find(const std::string& name) const;
    const render::camera_spec& spec(std::size_t i) const { return cams_[i].spec; }
    const cv::Mat& image(std::size_t i) const { return cams_[i].image; }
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
    std::vector<world::visual> visuals_;
    std::size_t rendered_ = 0;
    double render_s_ = 0;
};

/// The default observer for a scene with robots but no camera to film: it looks at the first
/// robot from its side, with the space in front of it, as seed 000's Fig. 4 does.
render::camera_spec default_observer(const world::world& w);

}  // namespace neuroloop::loop
