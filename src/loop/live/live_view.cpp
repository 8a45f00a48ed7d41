// The loop thread's half of the live view: what it gathers each step while watched, the swap
// into the readers' snapshot, and holding the loop while paused. The readers' half (JSON and
// JPEG out of the snapshot) is live_read.cpp.
#include "neuroloop/loop/live_view.hpp"

#include <algorithm>
#include <chrono>

#include <opencv2/core.hpp>

#include "../trial_parts.hpp"
#include "../realtime_lag.hpp"
#include "../trial_sound.hpp"
#include "browser_cameras.hpp"

namespace neuroloop::loop {

namespace {
using clock_type = std::chrono::steady_clock;
double wall_now_s() { return std::chrono::duration<double>(clock_type::now().time_since_epoch()).count(); }
std::int64_t wall_now_ns() { return std::chrono::duration_cast<std::chrono::nanoseconds>(clock_type::now().time_since_epoch()).count(); }
constexpr double watch_timeout_s = 2;
// a DVS pane shows its events of one publish interval on dark grey: ON green, OFF red (BGR)
const cv::Vec3b dvs_background(32, 32, 32), dvs_on(60, 230, 60), dvs_off(60, 60, 240);
}  // namespace

void live_view::collect(trial_state::parts& p) {
    const auto& m = *p.model;
    const double dt_ms = m.brain.dt_ms;
    for (const auto& part : p.brain.partitions)
        for (std::size_t k = 0; k < part.n_log; ++k)
            new_spikes_.emplace_back(static_cast<float>(static_cast<double>(part.log[k].step) * dt_ms), part.log[k].neuron);
    // a publish far behind (a huge brain, a slow step) keeps only the newest spikes
    if (new_spikes_.size() > 2 * max_spikes) new_spikes_.erase(new_spikes_.begin(), new_spikes_.end() - max_spikes);
    for (std::size_t i = 0; i < panes_.size(); ++i) {
        const auto& pn = panes_[i];
        if (pn.kind == "camera") {
            // a delivered image is complete and stays so until the camera's next frame is begun
            if (!p.rig->delivered(pn.source)) continue;
            p.rig->image(pn.source).copyTo(fresh_[i]);
        } else {
            if (!fresh_new_[i]) fresh_[i].setTo(dvs_background);
            for (const auto& e : *p.kept_events[pn.source].second)
                if (e.x < pn.width && e.y < pn.height) fresh_[i].at<cv::Vec3b>(e.y, e.x) = e.p > 0 ? dvs_on : dvs_off;
        }
        fresh_new_[i] = true;
    }
}

bool live_view::watched(double wall_s) const {
    const auto last = last_client_ns_.load(std::memory_order_relaxed);
    return last >= 0 && wall_s - static_cast<double>(last) * 1e-9 < watch_timeout_s;
}

void live_view::publish(trial_state::parts& p, double wall_s, const realtime_lag* lag) {
    const auto& m = *p.model;
    const double t_s = core::to_s(static_cast<core::tick>(p.steps_done) * m.step);
    std::vector<double> rates(m.brain.populations.size(), 0.0);
    const double dt_sim = t_s - last_publish_sim_;
    for (std::size_t i = 0; i < rates.size(); ++i) {
        if (dt_sim > 0) rates[i] = static_cast<double>(p.spike_counts[i] - last_counts_[i]) / static_cast<double>(m.brain.populations[i].size) / dt_sim;
        last_counts_[i] = p.spike_counts[i];
    }
    std::vector<double> signals(p.bus.names().size());
    for (std::size_t i = 0; i < signals.size(); ++i) signals[i] = p.bus.read(i);
    {
        std::lock_guard lk(m_);
        ++seq_;
        if (last_publish_wall_ >= 0 && wall_s > last_publish_wall_) rtf_ = dt_sim / (wall_s - last_publish_wall_);
        t_s_ = t_s;
        steps_ = p.steps_done;
        for (std::size_t i = 0; i < panes_.size(); ++i)
            if (fresh_new_[i]) {
                std::swap(frames_[i], fresh_[i]);
                frame_seq_[i] = seq_;
            }
        for (const auto& s : new_spikes_) spikes_.push_back(s);
        const float oldest = static_cast<float>(t_s * 1000 - raster_window_s * 1000);
        while (!spikes_.empty() && (spikes_.size() > max_spikes || spikes_.front().first < oldest)) spikes_.pop_front();
        rates_hz_ = std::move(rates);
        signals_ = std::move(signals);
        if (lag && lag->steps()) lag_median_ms_ = lag->quantile_ms(0.5), lag_p99_ms_ = lag->quantile_ms(0.99), lag_p99_9_ms_ = lag->quantile_ms(0.999), lag_max_ms_ = lag->max_ms();
    }
    // the swapped-out buffers hold older frames: each pane's next frame overwrites its buffer whole
    std::fill(fresh_new_.begin(), fresh_new_.end(), false);
    new_spikes_.clear();
    ++published_;
    last_publish_wall_ = wall_s;
    last_publish_sim_ = t_s;
    next_publish_ = wall_s + 1 / publish_hz;
}

live_view::verdict live_view::between_steps(trial_state& s, const realtime_lag& lag) {
    auto& p = s.engine();
    cameras_->note_reads(core::to_ms(p.world_until), [&](double t_ms, const std::string& source, const char* what, const std::string& detail) { p.log(t_ms, source, what, detail); });
    const double wall_s = wall_now_s();
    const bool watching = watched(wall_s);
    if (watching) collect(p);
    // the kept DVS events are the live view's alone: read or not, they go
    for (auto& [sensor, events] : p.kept_events) events->clear();
    if (watching && wall_s >= next_publish_) publish(p, wall_s, &lag);
    else if (!watching) new_spikes_.clear(), last_publish_wall_ = -1;
    {
        std::lock_guard lk(ctl_m_);
        if (stop_) return verdict::stop;
        if (!paused_) return verdict::go;
    }
    hold(p, lag);
    std::lock_guard lk(ctl_m_);
    return stop_ ? verdict::stop : verdict::held;
}

void live_view::hold(trial_state::parts& p, const realtime_lag& lag) {
    const double t0 = wall_now_s();
    // the page shows the very step the loop holds at
    if (watched(t0)) {
        collect(p);
        publish(p, t0, &lag);
    }
    held_ = true;
    {
        std::unique_lock lk(ctl_m_);
        // woken by the controls; the timeout only looks at Ctrl-C, which cannot notify
        while (paused_ && steps_allowed_ == 0 && !stop_ && !(interrupt_ && interrupt_->load())) ctl_cv_.wait_for(lk, std::chrono::milliseconds(100));
        if (steps_allowed_ > 0) --steps_allowed_;
    }
    held_ = false;
    paused_s_ += wall_now_s() - t0;
    {
        std::lock_guard lk(m_);
        rtf_ = 0;
    }
    last_publish_wall_ = -1;
}

void live_view::event(double t_ms, std::string_view source, std::string_view what, std::string_view detail) {
    int sound = -1;
    if (sounds_ && (what == "sound" || what == "say"))
        if (const auto* clip = sounds_->find(source, what, detail)) sound = static_cast<int>(clip - sounds_->clips.data());
    std::lock_guard lk(m_);
    events_.push_back({next_event_id_++, t_ms, std::string(source), std::string(what), std::string(detail), sound});
    if (events_.size() > max_events) events_.pop_front();
}

void live_view::finish() {
    {
        std::lock_guard lk(m_);
        over_ = true;
        rtf_ = 0;
    }
    std::lock_guard lk(ctl_m_);
    paused_ = false;
    ctl_cv_.notify_all();
}

void live_view::pause() {
    std::lock_guard lk(ctl_m_);
    paused_ = true;
}

void live_view::resume() {
    std::lock_guard lk(ctl_m_);
    paused_ = false;
    steps_allowed_ = 0;
    ctl_cv_.notify_all();
}

void live_view::step_once() {
    std::lock_guard lk(ctl_m_);
    if (!paused_) return;
    ++steps_allowed_;
    ctl_cv_.notify_all();
}

void live_view::stop() {
    std::lock_guard lk(ctl_m_);
    stop_ = true;
    stopped_ = true;
    ctl_cv_.notify_all();
}

void live_view::set_realtime(bool on) { realtime_ = on; }

void live_view::note_client() { last_client_ns_.store(wall_now_ns(), std::memory_order_relaxed); }

void live_view::note_clients(std::size_t n) {
    clients_ = n;
    std::size_t seen = max_clients_.load();
    while (n > seen && !max_clients_.compare_exchange_weak(seen, n)) {
    }
}

live_stats live_view::stats() const {
    return {published_.load(), dropped_.load(), max_clients_.load(), paused_s_, stopped_.load(), forbidden_.load(), evicted_.load(), refused_.load(), cameras_->stats()};
}

}  // namespace neuroloop::loop
