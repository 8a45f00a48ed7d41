#pragma once
// Sensors turn a camera's frames into signals (and, for a DVS, events): each frame reaches its
// sensors after its camera's latency (it renders while the world moves on; scenes/README.md),
// before that step's transfer functions. A sensor reads a frame as soon as it is drawn, on the
// renderer's thread, so that its filtering overlaps physics as the drawing does; what it found
// reaches the signals when the frame is delivered. A new kind is one file in src/loop/sensors/
// plus a line in its registry.cpp.
//   gabor        sense.<name>.p<i>  spike probability per orientation and grid position (i =
//                orientation · rows · cols + row · cols + col; orientations vertical,
//                horizontal, diagonal_45, diagonal_135), sense.<name>.energy.<orientation>
//   dvs          sense.<name>.events, .alpha_left, .alpha_right, .centroid_x, .spread_x,
//                .window_events; dvs_events.csv and its .json with record: true; replay_file: a recording
//   colour_blob  sense.<name>.found (0/1), .angle_x_deg (left +), .angle_y_deg (up +), .pixels
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "neuroloop/core/signal_bus.hpp"
#include "neuroloop/core/ticks.hpp"
#include "neuroloop/loop/sensor_spec.hpp"
#include "neuroloop/render/camera.hpp"
#include "neuroloop/sense/dvs_emulator.hpp"

namespace neuroloop::loop {

class sensor {
public:
    virtual ~sensor() = default;
    /// The costly part of the camera's frame taken at t (filtering, detecting, emulating events).
    /// It runs where the frame was drawn, on the renderer's thread while the loop steps on (a
    /// live or clock camera's: on the loop's), so it may touch only the sensor's own state; the
    /// frame is next read by deliver(), and the next read() comes after that.
    virtual void read(core::tick /*t*/, const cv::Mat& /*frame*/) {}
    /// The frame taken at t reaches the brain, its camera's latency after it was taken: writes
    /// the sensor's signals from what read() found, and its events, logs and files. On the loop's thread.
    virtual void deliver(core::tick t, const cv::Mat& frame, core::signal_bus& bus) = 0;
    /// Opens what the sensor writes into the run directory.
    virtual void start(const std::string& /*out_dir*/) {}
    /// Writes out the whole rows recorded so far (every simulated second, so a killed run keeps them).
    virtual void flush() {}
    /// Flushes and closes it (called once, also after an interruption).
    virtual void finish() {}
    /// Appends every event it emits to `log` from now on, as to every log given before, for
    /// readers outside the run directory; false for sensors that emit none (all but dvs).
    virtual bool keep_events(std::vector<sense::dvs_event>* /*log*/) { return false; }
    /// False for a sensor that uses its camera only as a clock (a replayed DVS): nothing is drawn for it.
    virtual bool reads_pixels() const { return true; }
};

struct sensor_args {
    const sensor_spec& spec;
    const render::camera_spec& camera;
    core::signal_bus& bus;
    std::uint64_t seed;
    /// the writer of the sensor's signals, registered by make_sensor
    core::signal_bus::component who = 0;
};

std::vector<std::string> sensor_kinds();
std::unique_ptr<sensor> make_sensor(const sensor_args& args);

}  // namespace neuroloop::loop
