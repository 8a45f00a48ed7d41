#pragma once
// The engine's side of watching a trial live (`neuroloop run --serve`): between steps the loop
// thread hands the latest state to this view, and readers on other threads (the web server of
// live_server.hpp) take it from here. The loop never waits for a reader: it publishes at most
// publish_hz times a wall second, only while someone watches, by filling a buffer of its own
// and swapping it in under a short lock; readers copy out under that lock and do their slow work
// (JSON, JPEG) outside it. Snapshots a reader never takes are simply replaced.
//
// It also holds the controls a watcher has: pause (the loop blocks between steps), single
// step, stop (the run ends as if its duration were up early, outputs complete) and real-time
// pacing on or off. None of this changes what the trial computes: it reads the state only.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "neuroloop/loop/trial_state.hpp"
#include "neuroloop/sense/frame_inbox.hpp"

namespace neuroloop::loop {

struct sound_library;
class browser_cameras;
class realtime_lag;

/// A camera a browser drives: what became of the frames it sent.
struct browser_camera_stats {
    std::string name;
    sense::frame_inbox::counts frames;
    std::uint64_t refused_busy = 0;  ///< frames from a second page while another drove the camera
};

/// What summary.json says about a served run.
struct live_stats {
    std::uint64_t published = 0;  ///< snapshots swapped in for readers
    std::uint64_t dropped = 0;    ///< snapshots a watching client never took (it polled too slowly)
    std::size_t max_clients = 0;  ///< most clients at once
    double paused_s = 0;          ///< wall seconds the loop was held
    bool stopped = false;         ///< ended from the page
    std::uint64_t forbidden = 0;  ///< requests refused for their Host, Origin or missing token
    std::uint64_t connections_evicted = 0, connections_refused = 0;  ///< to make room for others; when all were busy
    std::vector<browser_camera_stats> cameras;
};

class live_view {
public:
    static constexpr double publish_hz = 10;
    static constexpr double raster_window_s = 2;       ///< simulated seconds of spikes kept for the raster
    static constexpr std::size_t max_spikes = 40000;   ///< at most this many of them
    static constexpr std::size_t max_events = 400;     ///< events.csv rows kept for a page that opens late

    /// Before the trial starts: keeps the events of each dvs sensor, to be drawn by polarity.
    live_view(trial_state& s, bool realtime, const std::atomic<bool>* interrupt);
    ~live_view();

    // ---- the loop thread
    enum class verdict { go, held, stop };
    /// Called once after each step: publishes if due, then holds the loop while paused.
    /// `held`: the loop waited (real-time pacing starts afresh); `stop`: end the run. `lag`:
    /// the paced steps' lag so far, for the page.
    verdict between_steps(trial_state& s, const realtime_lag& lag);
    /// An events.csv row as it is written.
    void event(double t_ms, std::string_view source, std::string_view what, std::string_view detail);
    /// The run is over: readers see it, and a held loop is released for good.
    void finish();
    bool realtime() const { return realtime_.load(); }

    // ---- controls, from any thread
    void pause();
    void resume();
    /// While paused, lets the loop take one more step.
    void step_once();
    void stop();
    void set_realtime(bool on);

    // ---- readers, from any thread
    /// A client asked for something now: the loop publishes while one did within the last 2 s.
    void note_client();
    void note_dropped(std::uint64_t n) { dropped_ += n; }
    void note_clients(std::size_t n);
    /// The scene's fixed facts: panes, populations, signal names. JSON.
    std::string info_json() const;
    /// The latest snapshot with the spikes after spikes_after_ms and events after event id
    /// events_after. JSON. `seq` is the snapshot's number, for counting those a client missed.
    std::string state_json(double spikes_after_ms, std::int64_t events_after, std::uint64_t& seq) const;
    /// Pane i's latest image as JPEG, or nothing for a pane that does not exist.
    std::optional<std::string> pane_jpeg(std::size_t i) const;
    /// The scene's sound clip i (those video.mp4's track is mixed from) as a WAV file, or
    /// nothing: the page plays it when an event that sounds arrives.
    std::optional<std::string> sound_wav(std::size_t i) const;
    std::size_t panes() const { return panes_.size(); }
    /// The cameras a browser's frames feed (live_server's camera route).
    browser_cameras& cameras() { return *cameras_; }
    /// A request the server refused for who sent it; connections it closed or refused for lack of room.
    void note_forbidden() { ++forbidden_; }
    void note_shed(bool evicted) { ++(evicted ? evicted_ : refused_); }
    live_stats stats() const;

private:
    struct pane {
        std::string name, kind;  ///< kind: "camera" or "dvs"
        std::size_t source;      ///< camera index, or kept-events index
        int width, height;
    };
    struct event_row {
        std::int64_t id;
        double t_ms;
        std::string source, what, detail;
        int sound;  ///< the clip it plays, or -1
    };
    void collect(trial_state::parts& p);
    void publish(trial_state::parts& p, double wall_s, const realtime_lag* lag);
    void hold(trial_state::parts& p, const realtime_lag& lag);
    bool watched(double wall_s) const;

    const std::atomic<bool>* interrupt_;
    std::vector<pane> panes_;
    std::string info_;
    std::shared_ptr<const sound_library> sounds_;
    std::vector<std::string> wavs_;  ///< each clip of sounds_, as a WAV file
    std::unique_ptr<browser_cameras> cameras_;

    // loop thread only
    std::vector<cv::Mat> fresh_;     ///< per pane, the latest frame since the last publish
    std::vector<bool> fresh_new_;
    std::vector<std::pair<float, std::uint32_t>> new_spikes_;
    std::vector<std::uint64_t> last_counts_;
    double last_publish_wall_ = -1, last_publish_sim_ = 0, next_publish_ = 0;

    // the published snapshot, under m_
    mutable std::mutex m_;
    std::uint64_t seq_ = 0;
    double t_s_ = 0, rtf_ = 0;
    double lag_median_ms_ = 0, lag_p99_ms_ = 0, lag_p99_9_ms_ = 0, lag_max_ms_ = 0;
    std::uint64_t steps_ = 0;
    std::vector<cv::Mat> frames_;
    std::vector<std::uint64_t> frame_seq_;
    std::deque<std::pair<float, std::uint32_t>> spikes_;
    std::vector<double> rates_hz_, signals_;
    std::deque<event_row> events_;
    std::int64_t next_event_id_ = 0;
    bool over_ = false;
    // encoded panes, so that clients share one encoding per frame
    mutable std::mutex jpeg_m_;
    mutable std::vector<std::pair<std::uint64_t, std::string>> jpeg_;

    // controls, under ctl_m_
    mutable std::mutex ctl_m_;
    std::condition_variable ctl_cv_;
    bool paused_ = false, stop_ = false;
    std::uint64_t steps_allowed_ = 0;
    std::atomic<bool> realtime_;
    std::atomic<bool> stopped_{false};
    std::atomic<bool> held_{false};  ///< the loop waits, and the snapshot is of the step it waits at

    std::atomic<std::int64_t> last_client_ns_{-1};
    std::atomic<std::uint64_t> dropped_{0}, published_{0}, forbidden_{0}, evicted_{0}, refused_{0};
    std::atomic<std::size_t> max_clients_{0}, clients_{0};
    double paused_s_ = 0;  ///< loop thread
};

}  // namespace neuroloop::loop
