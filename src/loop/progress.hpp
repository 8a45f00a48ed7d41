#pragma once
// The progress line on a terminal: simulated time, real-time factor, ETA; at most 5 updates/s.
#include <chrono>
#include <cstdio>

#include <fmt/format.h>

namespace neuroloop::loop {

class progress_line {
public:
    explicit progress_line(bool enabled) : enabled_(enabled) {}

    void update(double sim_s, double total_s, double wall_s) {
        if (!enabled_) return;
        const auto now = std::chrono::steady_clock::now();
        if (now - last_ < std::chrono::milliseconds(200)) return;
        last_ = now;
        const double frac = total_s > 0 ? sim_s / total_s : 1;
        const int filled = static_cast<int>(frac * 30);
        const double rtf = wall_s > 0 ? sim_s / wall_s : 0;
        const double eta = rtf > 0 ? (total_s - sim_s) / rtf : 0;
        fmt::print(stderr, "\r[{:=<{}}{: <{}}] {:.2f}/{:.2f} s  {:.2f}x real time  ETA {:.0f} s ", "", filled, "",
                   30 - filled, sim_s, total_s, rtf, eta);
        std::fflush(stderr);
        shown_ = true;
    }
    void done() {
        if (shown_) fmt::print(stderr, "\r{: <80}\r", "");
    }

private:
    bool enabled_, shown_ = false;
    std::chrono::steady_clock::time_point last_{};
};

}  // namespace neuroloop::loop
