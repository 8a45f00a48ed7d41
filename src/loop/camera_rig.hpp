#pragma once
// The scene's cameras: each renders (or reads its live source) when its rate is due, from the
// world as it is at the end of the step. The robots' eyes feed the sensors; the observer films.
// take() copies what the due cameras will draw, so the frames can be rendered on the renderer's
// thread while the world already advances: take, begin_render, (physics), finish_render; the
// sensors read each frame there too, as soon as it is drawn (read_by). Frames a sensor reads
// are delivered after their camera's latency; frames only filmed (the observer's) render over
// as many steps as their camera's frame period and are delivered when its next frame is taken.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "neuroloop/loop/sensor.hpp"
#include "neuroloop/render/camera.hpp"
#include "neuroloop/render/renderer.hpp"
#include "neuroloop/sense/frame_inbox.hpp"
#include "neuroloop/sense/video_input.hpp"
#include "neuroloop/world/world.hpp"
#include "robot_framing.hpp"

namespace neuroloop::loop {

class camera_rig {
public:
    /// Throws input_error for a camera on a missing robot or link, a rate above one frame per
    /// loop step, or a live source that cannot be opened.
    camera_rig(std::vector<render::camera_spec> cameras, const world::world& w, core::tick step);
    ~camera_rig();

    /// Renders every camera due at t and waits for the frames: take(), begin_render(), finish_all().
    void capture(core::tick t, const world::world& w);
    /// A frame a sensor reads reaches it this long after it was taken, at most: a 60 Hz eye's
    /// frame renders while the world takes five steps instead of holding up one.
    static constexpr core::tick max_latency = 5000;
    /// Camera i's frames are wanted soon after they are taken (a sensor reads them, or they are
    /// the video's inset): they are delivered after the camera's latency, its frame period or
    /// max_latency, whichever is shorter, but at least one loop step. The others' are delivered
    /// when their next frame is taken, so a large observer frame renders over many steps.
    /// Before the first take().
    void deliver_to_sensors(std::size_t i);
    /// Camera i's frames are read by `s` (sensor::read) as soon as they are drawn, on the
    /// renderer's thread (a live camera's when it is read, a clock camera's when it would have
    /// been drawn, on the loop's), and delivered to sensors. Before the first take().
    void read_by(std::size_t i, sensor& s);
    /// Notes where robot `robot`'s bounds fall in camera i's frames (robot_box(i)); a camera that
    /// follows a robot tracks it already. Before the first take().
    void track(std::size_t i, const std::string& robot, const world::world& w);
    /// Camera i is never rendered: nothing reads it (no sensor, and not filmed). Before the first take().
    void ignore(std::size_t i);
    /// Camera i keeps its schedule but draws nothing: its sensors only need to know when its
    /// frames are due (a replayed DVS). Before the first take().
    void clock_only(std::size_t i);
    /// Notes which cameras are due at t (fresh(i)) and copies what they will draw: the world's
    /// visuals and each due camera's pose (allocation-free after the first calls). The frames
    /// this replaces are delivered first (waiting for them if need be). Live sources (video
    /// files, devices) are read here. True when any camera is due.
    bool take(core::tick t, const world::world& w);
    /// Starts rendering what take() copied, on the renderer's thread, and returns at once; the
    /// world may move on meanwhile. Clears delivered(i), except for live frames read at take().
    void begin_render();
    /// Waits until begin_render()'s frames are drawn, delivering none (one thread: the work
    /// happens here, the deliveries when they would have happened with more).
    void wait_for_drawing();
    /// Whether the sensors' renderer is still drawing (or reading) frames begun: it holds a core.
    bool sensors_drawing() const { return lanes_[0].state == batch::posted && lanes_[0].renderer->busy(); }
    /// Delivers the sensors' frames whose latency is up at t (the end of the step), waiting for them.
    void finish_render(core::tick t);
    /// Waits for every frame begun and delivers it: the end of a trial.
    void finish_all();
    /// Renders every camera once and throws the images away, so that the renderers' one-time
    /// costs (starting a context, uploading meshes and textures, compiling shaders; tens of ms)
    /// are paid while the trial is set up, not by the first steps, which would wait for them.
    /// Not counted in render_seconds().
    void warm_up(const world::world& w);
    /// While held, cameras only filmed take no frames (a paced run that has fallen behind the
    /// wall clock films less, so that its sensors' frames stay on time).
    void hold_filming(bool held) { filming_held_ = held; }
    /// When set, a filmed-only camera skips a frame rather than wait for its last one to be
    /// drawn (a paced run, whose loop must keep to the wall clock).
    void film_without_waiting(bool on) { film_unwaited_ = on; }
    /// Frames of filmed-only cameras not taken while filming was held or its renderer busy.
    std::size_t filmed_skipped() const { return filmed_skipped_; }
    std::optional<std::size_t> find(const std::string& name) const;
    const render::camera_spec& spec(std::size_t i) const { return cams_[i].spec; }
    const cv::Mat& image(std::size_t i) const { return cams_[i].image; }
    /// Camera i's pose, size and field of view at its latest take().
    const render::camera_view& view(std::size_t i) const { return cams_[i].view; }
    /// Where the tracked robot's bounds fell in camera i's delivered image (clipped to it), as
    /// the world stood when the frame was taken; nothing when it is out of view or not tracked.
    const std::optional<cv::Rect2d>& robot_box(std::size_t i) const { return cams_[i].box; }
    /// Whether camera i reads a video file or device instead of rendering.
    bool live(std::size_t i) const { return cams_[i].live != nullptr; }
    /// Where camera i takes a browser's frames from, or nothing for another camera.
    sense::frame_inbox* inbox(std::size_t i) const { return cams_[i].inbox; }
    /// Due at the last take().
    bool fresh(std::size_t i) const { return cams_[i].fresh; }
    /// Camera i's image became ready since the last begin_render(); delivered_at(i) is when it was taken.
    bool delivered(std::size_t i) const { return cams_[i].delivered; }
    core::tick delivered_at(std::size_t i) const { return cams_[i].delivered_t; }
    std::size_t size() const { return cams_.size(); }
    std::size_t frames_rendered() const { return rendered_; }
    /// The renderer thread's own drawing time: what rendering costs, whatever overlaps it.
    double render_seconds() const { return render_seconds(0) + render_seconds(1); }
    /// The same, for the frames sensors read (0) or only filmed (1).
    double render_seconds(std::size_t lane) const { return lanes_[lane].renderer ? lanes_[lane].renderer->drawing_seconds() - lanes_[lane].warm_up_s : 0; }
    /// What the sensors' read() took, on whichever thread; once every frame is delivered (finish_all).
    double reading_seconds() const { return lanes_[0].reading_s + lanes_[1].reading_s + live_reading_s_; }

private:
    struct camera {
        render::camera_spec spec;
        core::tick step = 0;  ///< the loop's
        render::camera_view view;
        cv::Mat image;
        bool fresh = false, delivered = false;
        bool ready = false;  ///< delivered at the next begin_render(): a live frame, or a frame delivered early
        bool clock = false;  ///< never drawn: its frames are due, blank
        std::size_t lane = 1;  ///< 0: delivered after its latency, 1: when replaced, lane_count: ignored
        core::tick taken_t = 0, delivered_t = 0;
        std::unique_ptr<sense::frame_source> live;  ///< reads frames instead of rendering
        sense::frame_inbox* inbox = nullptr;         ///< live, when a browser sends its frames
        core::tick min_gap = 0;                      ///< an inbox's frames are taken at most this often
        bool taken_any = false;
        world::transform mount = world::transform::Identity();  ///< the camera in its link's frame
        std::optional<robot_outline> outline;  ///< the robot tracked
        std::vector<Eigen::Vector3d> corners;  ///< its bounds at the last take
        std::optional<cv::Rect2d> taken_box, box;  ///< in the image taken last, and in the one delivered
        Eigen::Vector3d followed = Eigen::Vector3d::Zero();  ///< where a following camera looks
        std::optional<core::tick> followed_t;
        std::vector<sensor*> readers;  ///< read_by
    };
    std::vector<camera> cams_;
    /// What take() copied for one lane, and where its frames are.
    static constexpr std::size_t lane_count = 2;
    /// A lane's sensors reading its frames, run by its renderer once they are drawn.
    struct frame_reading final : render::frames_drawn {
        camera_rig* rig = nullptr;
        std::size_t lane = 0;
        void drawn() override { rig->read_frames(lane); }
    };
    struct batch {
        enum { idle, taken, posted, drawn } state = idle;
        std::vector<world::visual> visuals;
        std::vector<render::camera_view> views;
        std::vector<cv::Mat*> outs;
        std::vector<std::size_t> members;  ///< the cameras drawn
        core::tick taken_t = 0, due_t = 0;  ///< due_t: when its frames are delivered (the sensors' lane)
        frame_reading reading;
        double reading_s = 0;  ///< written by whichever thread reads its frames, read once they are delivered
        double warm_up_s = 0;  ///< the renderer's drawing time in warm_up(), which is not the run's
        /// last, so it is destroyed first: it waits for a job in flight, which reads the above
        std::unique_ptr<render::renderer> renderer;
    };
    batch lanes_[lane_count];
    void deliver(std::size_t lane, bool next_step = false);
    void read_frames(std::size_t lane);
    /// Camera c's readers read its frame taken at t, adding their time to `seconds`.
    static void read_frame(const camera& c, core::tick t, double& seconds);
    render::renderer& renderer_of(std::size_t lane);
    /// Moves a following camera after its robot and notes where the robot falls in its frame.
    static void frame_robot(camera& c, core::tick t, const world::world& w);
    bool idle() const { return lanes_[0].state == batch::idle && lanes_[1].state == batch::idle; }
    std::size_t rendered_ = 0, filmed_skipped_ = 0;
    double live_reading_s_ = 0;
    bool filming_held_ = false, film_unwaited_ = false;
};

}  // namespace neuroloop::loop
