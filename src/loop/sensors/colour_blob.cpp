// colour_blob: the target of seed 001's visual pursuit, as camera angles of an HSV range.
#include <cmath>
#include <optional>

#include "neuroloop/sense/colour_blob.hpp"
#include "sensors.hpp"

namespace neuroloop::loop {

namespace {

class colour_blob final : public sensor {
public:
    explicit colour_blob(const sensor_args& a) : blob_(spec_of(a)) {
        found_ = sensor_output(a, "found");
        x_ = sensor_output(a, "angle_x_deg");
        y_ = sensor_output(a, "angle_y_deg");
        pixels_ = sensor_output(a, "pixels");
    }
    void read(core::tick, const cv::Mat& frame) override { found_blob_ = blob_.detect(frame); }
    void deliver(core::tick, const cv::Mat&, core::signal_bus& bus) override {
        const auto& b = found_blob_;
        bus.write(found_, b ? 1 : 0);
        bus.write(pixels_, b ? static_cast<double>(b->pixels) : 0);
        if (!b) return;  // the angles keep their last values
        bus.write(x_, -b->horizontal_rad * 180 / M_PI);  // the image's right is the world's −y
        bus.write(y_, b->vertical_rad * 180 / M_PI);
    }

private:
    static sense::colour_blob_spec spec_of(const sensor_args& a) {
        core::settings_reader r(a.spec.settings, a.spec.name);
        sense::colour_blob_spec c;
        c.hue_lo_deg = r.number("hue_lo_deg", c.hue_lo_deg, 0, 360);
        c.hue_hi_deg = r.number("hue_hi_deg", c.hue_hi_deg, 0, 360);
        c.saturation_lo = r.number("saturation_min", c.saturation_lo, 0, 1);
        c.value_lo = r.number("value_min", c.value_lo, 0, 1);
        c.largest_blob = r.choice("largest_blob", {"false", "true"}) == "true";
        c.min_pixels = static_cast<int>(r.number("min_pixels", c.min_pixels, 1, 1e8));
        r.finish();
        c.horizontal_fov_deg = a.camera.hfov_deg;
        c.loc = a.spec.loc;
        return c;
    }
    sense::colour_blob blob_;
    std::optional<sense::blob_position> found_blob_;  ///< in the frame read last
    std::size_t found_, x_, y_, pixels_;
};

}  // namespace

std::unique_ptr<sensor> make_colour_blob(const sensor_args& a) { return std::make_unique<colour_blob>(a); }

}  // namespace neuroloop::loop
