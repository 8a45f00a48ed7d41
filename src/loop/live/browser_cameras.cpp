#include "browser_cameras.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "../camera_rig.hpp"

namespace neuroloop::loop {

browser_cameras::browser_cameras(const camera_rig& rig) {
    for (std::size_t i = 0; i < rig.size(); ++i)
        if (auto* inbox = rig.inbox(i); inbox && rig.spec(i).source == render::camera_spec::browser_source) cams_.push_back({rig.spec(i).name, inbox, rig.spec(i).rate_hz});
}

browser_cameras::result browser_cameras::post(std::string_view name, const std::string& client, std::string_view jpeg, double media_time_s,
                                              double captured_unix_ms) {
    auto it = std::find_if(cams_.begin(), cams_.end(), [&](const camera& c) { return c.name == name; });
    if (it == cams_.end()) return result::unknown;
    {
        const auto now = std::chrono::steady_clock::now();
        std::lock_guard lk(m_);
        if (client != it->driver && !it->driver.empty() && std::chrono::duration<double>(now - it->driver_seen).count() < driver_timeout_s) {
            ++it->refused_busy;
            return result::busy;
        }
        it->driver = client, it->driver_seen = now;
    }
    return it->inbox->post(jpeg, media_time_s, captured_unix_ms) == sense::frame_inbox::verdict::accepted ? result::accepted : result::dropped;
}

void browser_cameras::note_too_large(std::string_view name) {
    for (auto& c : cams_)
        if (c.name == name) c.inbox->note_too_large();
}

nlohmann::json browser_cameras::describe() const {
    auto list = nlohmann::json::array();
    for (const auto& c : cams_) list.push_back({{"name", c.name}, {"width", c.inbox->size().width}, {"height", c.inbox->size().height}, {"rate_hz", c.rate_hz}});
    return list;
}

std::string browser_cameras::first_read_detail(const camera& c) {
    // the sender's stamp ties the page's own timing (a video it plays, a gesture it saw) to the trial's
    const double age = c.inbox->age_at_read_ms();
    return fmt::format("first frame from the browser read; the page stamped it {:.3f} s{}", c.inbox->media_time_read(),
                       std::isnan(age) ? "" : fmt::format(", and its camera took it {:.1f} ms before", age));
}

std::vector<browser_camera_stats> browser_cameras::stats() const {
    std::vector<browser_camera_stats> out;
    std::lock_guard lk(m_);
    for (const auto& c : cams_) out.push_back({c.name, c.inbox->totals(), c.refused_busy});
    return out;
}

}  // namespace neuroloop::loop
