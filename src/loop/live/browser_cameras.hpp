#pragma once
// The cameras of a served run whose frames a browser sends (`--camera NAME=browser`, or
// `source: browser` in the scene): the person at the page is what the robot sees. One page at a
// time drives a camera: another page's frames are refused while the driver has sent one within
// the last driver_timeout_s. The frames themselves go to each camera's inbox (frame_inbox.hpp),
// which checks and decodes them on the server's thread.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "neuroloop/loop/live_view.hpp"
#include "neuroloop/sense/frame_inbox.hpp"

namespace neuroloop::loop {

class camera_rig;

class browser_cameras {
public:
    static constexpr double driver_timeout_s = 2;
    explicit browser_cameras(const camera_rig& rig);

    enum class result { accepted, dropped, busy, unknown };
    /// From the server's threads: a JPEG frame for camera `name` from page `client`, with the
    /// page's time stamp of it and when its camera took it (frame_inbox::post).
    result post(std::string_view name, const std::string& client, std::string_view jpeg, double media_time_s, double captured_unix_ms);
    /// A frame for camera `name` refused before it reached post(), for its size.
    void note_too_large(std::string_view name);
    /// What a page needs to send frames: each camera's name, size and rate.
    nlohmann::json describe() const;
    /// The loop thread, after a step: for each camera whose first frame was read during it, an
    /// events.csv row through `log` (t_ms, source, what, detail).
    template <class Log>
    void note_reads(double t_ms, Log&& log) {
        for (auto& c : cams_)
            if (!c.first_read_logged && c.inbox->media_time_read() >= 0) {
                c.first_read_logged = true;
                log(t_ms, "camera " + c.name, "browser_frames", first_read_detail(c));
            }
    }
    std::vector<browser_camera_stats> stats() const;
    bool empty() const { return cams_.empty(); }

private:
    struct camera {
        std::string name;
        sense::frame_inbox* inbox;
        double rate_hz;
        bool first_read_logged = false;
        std::uint64_t refused_busy = 0;  ///< under m_, as are the two below
        std::string driver;              ///< the page that drives it
        std::chrono::steady_clock::time_point driver_seen{};
    };
    static std::string first_read_detail(const camera& c);
    std::vector<camera> cams_;
    mutable std::mutex m_;
};

}  // namespace neuroloop::loop
