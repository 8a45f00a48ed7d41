// dvs: events from a camera rendered as often as the sensor's events need, stamped in
// simulated time, or replayed from a recording; counts per half field and their ratios as
// signals; optionally every event, with a sidecar JSON that says how to read them.
#include <filesystem>
#include <fstream>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "neuroloop/io/output_file.hpp"
#include "neuroloop/sense/dvs_emulator.hpp"
#include "neuroloop/sense/dvs_event_file.hpp"
#include "sensors.hpp"

namespace neuroloop::loop {

namespace {

class dvs final : public sensor {
public:
    explicit dvs(const sensor_args& a) : name_(a.spec.name), camera_(a.camera.name), emulator_(spec_of(a, options_)) {
        if (!options_.replay.path.empty()) replay_.emplace(options_.replay);
        events_ = sensor_output(a, "events");
        left_ = sensor_output(a, "alpha_left");
        right_ = sensor_output(a, "alpha_right");
        centroid_ = sensor_output(a, "centroid_x");
        spread_ = sensor_output(a, "spread_x");
        window_events_ = sensor_output(a, "window_events");
        buffer_.reserve(1 << 16);
    }
    void start(const std::string& out_dir) override {
        if (!options_.record) return;
        // a sensor named dvs writes dvs_events.csv; others add their name, so several never interleave
        const std::string stem = name_ == "dvs" ? "dvs_events" : fmt::format("dvs_events_{}", name_);
        out_ = std::make_unique<io::output_file>((std::filesystem::path(out_dir) / (stem + ".csv")).string());
        out_->write("x,y,t_us,p\n");
        io::output_file sidecar((std::filesystem::path(out_dir) / (stem + ".json")).string());
        sidecar.write(convention().dump(2) + "\n");
        sidecar.close();
    }
    bool reads_pixels() const override { return !replay_; }
    void read(core::tick t, const cv::Mat& frame) override {
        buffer_.clear();
        if (replay_) {
            replay_->read_until(t, buffer_);
            emulator_.count(buffer_, t);
        } else {
            emulator_.process(frame, t, buffer_);
        }
    }
    void deliver(core::tick, const cv::Mat&, core::signal_bus& bus) override {
        const auto r = emulator_.ratios();
        bus.write(events_, static_cast<double>(buffer_.size()));
        bus.write(left_, r.alpha_left);
        bus.write(right_, r.alpha_right);
        bus.write(centroid_, r.centroid_x);
        bus.write(spread_, r.spread_x);
        bus.write(window_events_, static_cast<double>(r.n_left + r.n_right));
        for (auto* log : logs_) log->insert(log->end(), buffer_.begin(), buffer_.end());
        if (!out_) return;
        for (const auto& e : buffer_) {
            out_->put_uint(e.x), out_->put(','), out_->put_uint(e.y), out_->put(','), out_->put_uint(static_cast<std::uint64_t>(e.t_us));
            out_->put(e.p > 0 ? ",1" : options_.binary_polarity ? ",0" : ",-1");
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
    struct options {
        bool record = false, binary_polarity = false;
        sense::dvs_event_file_spec replay;  ///< path empty: emulated from the camera's frames
    };
    // what a reader of dvs_events.csv needs and the CSV cannot say
    nlohmann::json convention() const {
        const auto& d = emulator_.spec();
        nlohmann::json j = {
            {"sensor", name_},
            {"camera", camera_},
            {"width", d.width},
            {"height", d.height},
            {"columns", {"x", "y", "t_us", "p"}},
            {"x", "pixel column, 0 at the left of the camera image"},
            {"y", "pixel row, 0 at the top"},
            {"t_us", "simulated time in microseconds from the start of the trial"},
            {"polarity", {{"on", 1}, {"off", options_.binary_polarity ? 0 : -1}}},
        };
        if (replay_) {
            j["source"] = {{"replayed", options_.replay.path}, {"start_us", options_.replay.start_us}};
        } else {
            j["source"] = {{"emulated", {{"threshold_on", d.threshold_on}, {"threshold_off", d.threshold_off}, {"threshold_sigma", d.threshold_sigma},
                                         {"refractory_us", d.refractory_us}, {"leak_hz", d.leak_rate_hz}, {"shot_noise_hz", d.shot_noise_rate_hz}}}};
        }
        return j;
    }
    static sense::dvs_spec spec_of(const sensor_args& a, options& o) {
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
        o.record = r.choice("record", {"false", "true"}) == "true";
        o.binary_polarity = r.choice("polarity", {"signed", "binary"}) == "binary";
        if (const std::string file = r.text("replay_file", ""); !file.empty()) {
            o.replay = {file, d.width, d.height, static_cast<core::tick>(std::llround(1e6 * r.number("replay_start_s", 0, 0, 1e10))), r.loc("replay_file")};
            check_recorded_size(o.replay, a.camera.name);
        }
        r.finish();
        d.seed = a.seed;
        d.name = "sense." + a.spec.name;
        d.loc = a.spec.loc;
        return d;
    }
    // a recording that says its size (a run's sidecar) must be replayed through a camera of that size
    static void check_recorded_size(const sense::dvs_event_file_spec& f, const std::string& camera) {
        std::filesystem::path sidecar(f.path);
        sidecar.replace_extension(".json");
        std::ifstream in(sidecar);
        if (!in) return;
        const auto j = nlohmann::json::parse(in, nullptr, false);
        if (j.is_discarded() || !j.contains("width") || !j.contains("height")) return;
        const int w = j["width"].get<int>(), h = j["height"].get<int>();
        if (w != f.width || h != f.height)
            throw core::input_error(f.loc, fmt::format("{} was recorded by a {}×{} sensor (its {}), camera '{}' is {}×{}", f.path, w, h, sidecar.filename().string(), camera, f.width, f.height),
                                    fmt::format("camera '{}' at width {} and height {}", camera, w, h));
    }
    std::string name_, camera_;
    options options_;
    std::optional<sense::dvs_event_file> replay_;
    std::vector<std::vector<sense::dvs_event>*> logs_;  ///< the readers' (the video's, a test's, the live view's)
    sense::dvs_emulator emulator_;
    std::vector<sense::dvs_event> buffer_;  ///< the events of the frame read last
    std::unique_ptr<io::output_file> out_;
    std::size_t events_, left_, right_, centroid_, spread_, window_events_;
};

}  // namespace

std::unique_ptr<sensor> make_dvs(const sensor_args& a) { return std::make_unique<dvs>(a); }

}  // namespace neuroloop::loop
