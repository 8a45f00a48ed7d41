// dvs: events from a camera rendered as often as the sensor's events need, stamped in
// simulated time; counts per half field and their ratios as signals; optionally every event.
#include <filesystem>

#include <fmt/format.h>

#include "neuroloop/io/output_file.hpp"
#include "neuroloop/sense/dvs_emulator.hpp"
#include "sensors.hpp"

namespace neuroloop::loop {

namespace {

class dvs final : public sensor {
public:
    explicit dvs(const sensor_args& a) : name_(a.spec.name), emulator_(spec_of(a, record_)) {
        events_ = sensor_output(a, "events");
        left_ = sensor_output(a, "alpha_left");
        right_ = sensor_output(a, "alpha_right");
        centroid_ = sensor_output(a, "centroid_x");
        spread_ = sensor_output(a, "spread_x");
        window_events_ = sensor_output(a, "window_events");
        buffer_.reserve(1 << 16);
    }
    void start(const std::string& out_dir) override {
        if (!record_) return;
        // a sensor named dvs writes dvs_events.csv; others add their name, so several never interleave
        const std::string file = name_ == "dvs" ? "dvs_events.csv" : fmt::format("dvs_events_{}.csv", name_);
        out_ = std::make_unique<io::output_file>((std::filesystem::path(out_dir) / file).string());
        out_->write("x,y,t_us,p\n");
    }
    void process(core::tick t, const cv::Mat& frame, core::signal_bus& bus) override {
        buffer_.clear();
        const std::size_t n = emulator_.process(frame, t, buffer_);
        const auto r = emulator_.ratios();
        bus.write(events_, static_cast<double>(n));
        bus.write(left_, r.alpha_left);
        bus.write(right_, r.alpha_right);
        bus.write(centroid_, r.centroid_x);
        bus.write(spread_, r.spread_x);
        bus.write(window_events_, static_cast<double>(r.n_left + r.n_right));
        for (auto* log : logs_) log->insert(log->end(), buffer_.begin(), buffer_.end());
        if (!out_) return;
        for (const auto& e : buffer_) {
            out_->put_uint(e.x), out_->put(','), out_->put_uint(e.y), out_->put(','), out_->put_uint(static_cast<std::uint64_t>(e.t_us));
            out_->put(e.p > 0 ? ",1" : ",-1");
            out_->end_row();
        }
    }
    void flush() override {
        if (out_) out_->flush();
    }
    void finish() override {
        if (out_) out_->close();
    }
    bool keep_events(std::vector<sense::dvs_event>* log) override {
        logs_.push_back(log);
        return true;
    }

private:
    static sense::dvs_spec spec_of(const sensor_args& a, bool& record) {
        core::settings_reader r(a.spec.settings, a.spec.name);
        sense::dvs_spec d;
        d.width = a.camera.width, d.height = a.camera.height;
        d.threshold_on = d.threshold_off = r.number("threshold", 0.2, 0.001, 10);
        d.threshold_on = r.number("threshold_on", d.threshold_on, 0.001, 10);
        d.threshold_off = r.number("threshold_off", d.threshold_off, 0.001, 10);
        d.threshold_sigma = r.number("threshold_sigma", d.threshold_sigma, 0, 10);
        d.refractory_us = static_cast<core::tick>(std::llround(1000 * r.number("refractory_ms", 0.5, 0, 1e6)));
        d.leak_rate_hz = r.number("leak_hz", d.leak_rate_hz, 0, 1e6);
        d.shot_noise_rate_hz = r.number("shot_noise_hz", d.shot_noise_rate_hz, 0, 1e6);
        d.window_us = static_cast<core::tick>(std::llround(1000 * r.number("window_ms", 0, 0, 1e6)));
        d.blink_hz = r.number("blink_hz", 0, 0, 1e6);
        record = r.text("record", "false") == "true";
        r.finish();
        d.seed = a.seed;
        d.name = "sense." + a.spec.name;
        d.loc = a.spec.loc;
        return d;
    }
    std::string name_;
    bool record_ = false;
    std::vector<std::vector<sense::dvs_event>*> logs_;  ///< the readers' (the video's, a test's, the live view's)
    sense::dvs_emulator emulator_;
    std::vector<sense::dvs_event> buffer_;
    std::unique_ptr<io::output_file> out_;
    std::size_t events_, left_, right_, centroid_, spread_, window_events_;
};

}  // namespace

std::unique_ptr<sensor> make_dvs(const sensor_args& a) { return std::make_unique<dvs>(a); }

}  // namespace neuroloop::loop
