// The readers' half of the live view: what the scene offers to watch (its panes, populations and
// signals, fixed when it is built) and the latest snapshot as JSON and JPEG, copied out under
// the snapshot's lock and encoded outside it, so that a reader holds the loop up for a copy at most.
#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "../trial_parts.hpp"
#include "../trial_sound.hpp"
#include "browser_cameras.hpp"
#include "neuroloop/loop/live_view.hpp"

namespace neuroloop::loop {

namespace {
// signals a page plots before anyone picks: what the transfer functions and motor programs
// decide, then what the world's objects do, before the robots' joints; the joint commands and
// the sensors' many raw channels last
std::vector<std::string> default_signals(const core::signal_bus& bus) {
    const auto rank = [&](std::size_t i) {
        const auto& n = bus.names()[i];
        if (n.starts_with("cmd.") || n.starts_with("sense.")) return 3;
        const auto w = bus.writer(i);
        const std::string who = w ? bus.component_of(*w).who : "";
        if (who.starts_with("transfer function") || who.starts_with("motor program")) return 0;
        return who.starts_with("object") ? 1 : 2;
    };
    std::vector<std::size_t> order(bus.names().size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return rank(a) < rank(b); });
    std::vector<std::string> picked;
    for (std::size_t k = 0; k < std::min<std::size_t>(3, order.size()); ++k) picked.push_back(bus.names()[order[k]]);
    return picked;
}

// a RIFF WAVE file of mono 16-bit PCM, what every browser plays
std::string wav_file(const io::pcm& pcm) {
    const auto u32 = [](std::string& s, std::uint32_t v) { for (int i = 0; i < 4; ++i) s += static_cast<char>((v >> (8 * i)) & 0xff); };
    const auto u16 = [](std::string& s, std::uint16_t v) { s += static_cast<char>(v & 0xff), s += static_cast<char>(v >> 8); };
    const auto data_bytes = static_cast<std::uint32_t>(pcm.samples.size() * 2);
    const auto rate = static_cast<std::uint32_t>(pcm.rate_hz);
    std::string s = "RIFF";
    u32(s, 36 + data_bytes);
    s += "WAVEfmt ";
    u32(s, 16), u16(s, 1), u16(s, 1), u32(s, rate), u32(s, rate * 2), u16(s, 2), u16(s, 16);
    s += "data";
    u32(s, data_bytes);
    for (const auto x : pcm.samples) u16(s, static_cast<std::uint16_t>(x));
    return s;
}

// a number JSON can carry: NaN and infinities (a diverging signal) become null
nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }
}  // namespace

live_view::live_view(trial_state& s, bool realtime, const std::atomic<bool>* interrupt) : interrupt_(interrupt), realtime_(realtime) {
    auto& p = s.engine();
    cameras_ = std::make_unique<browser_cameras>(*p.rig);
    const auto& m = *p.model;
    // the observer first, then the cameras something reads: the others are never rendered
    std::vector<std::size_t> cams;
    if (p.observer) cams.push_back(*p.observer);
    if (p.observer && p.inset) cams.push_back(*p.inset);
    for (const auto& [cam, sensor] : p.sensors) cams.push_back(cam);
    for (auto cam : cams)
        if (std::none_of(panes_.begin(), panes_.end(), [cam](const pane& x) { return x.source == cam; }))
            panes_.push_back({p.rig->spec(cam).name, "camera", cam, p.rig->spec(cam).width, p.rig->spec(cam).height});
    for (const auto& x : m.spec.sensors)
        if (x.kind == "dvs") {
            const auto& cam = p.rig->spec(*p.rig->find(x.camera));
            panes_.push_back({x.name, "dvs", s.keep_events(x.name), cam.width, cam.height});
        }
    for (const auto& pn : panes_) {
        frames_.emplace_back(pn.height, pn.width, CV_8UC3, cv::Scalar(0, 0, 0));
        fresh_.push_back(frames_.back().clone());
    }
    fresh_new_.assign(panes_.size(), false);
    frame_seq_.assign(panes_.size(), 0);
    jpeg_.assign(panes_.size(), {~0ULL, {}});
    last_counts_.assign(m.brain.populations.size(), 0);
    rates_hz_.assign(m.brain.populations.size(), 0);
    signals_.assign(p.bus.names().size(), 0);
    sounds_ = m.sounds;
    nlohmann::json sounds = nlohmann::json::array();
    if (sounds_)
        for (const auto& c : sounds_->clips) {
            wavs_.push_back(wav_file(c.pcm));
            sounds.push_back({{"key", c.key}, {"source", c.source}, {"seconds", c.pcm.seconds()}});
        }

    nlohmann::json pops = nlohmann::json::array(), panes = nlohmann::json::array();
    for (const auto& pop : m.brain.populations) pops.push_back({{"name", pop.name}, {"first", pop.first}, {"size", pop.size}});
    for (const auto& pn : panes_) panes.push_back({{"name", pn.name}, {"kind", pn.kind}, {"width", pn.width}, {"height", pn.height}});
    info_ = nlohmann::json{{"name", m.spec.name},
                           {"step_ms", core::to_ms(m.step)},
                           {"duration_s", m.duration_ms() / 1000},
                           {"n_neurons", m.brain.n_neurons},
                           {"raster_window_s", raster_window_s},
                           {"populations", pops},
                           {"panes", panes},
                           {"signals", p.bus.names()},
                           {"default_signals", default_signals(p.bus)},
                           {"sounds", sounds},
                           {"browser_cameras", cameras_->describe()}}
                .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

live_view::~live_view() = default;

std::string live_view::info_json() const { return info_; }

std::string live_view::state_json(double spikes_after_ms, std::int64_t events_after, std::uint64_t& seq) const {
    nlohmann::json j;
    nlohmann::json spikes = nlohmann::json::array(), events = nlohmann::json::array(), signals = nlohmann::json::array();
    {
        std::lock_guard lk(m_);
        seq = seq_;
        j = {{"seq", seq_}, {"t_s", t_s_}, {"steps", steps_}, {"rtf", rtf_}, {"over", over_}, {"frame_seq", frame_seq_}};
        for (const auto& [t, n] : spikes_)
            if (t > spikes_after_ms) spikes.push_back({t, n});
        for (const auto& e : events_)
            if (e.id > events_after) events.push_back({e.id, e.t_ms, e.source, e.what, e.detail, e.sound});
        for (double v : signals_) signals.push_back(number(v));
        j["rates_hz"] = rates_hz_;
        j["lag_ms"] = {{"median", lag_median_ms_}, {"p99", lag_p99_ms_}, {"p99_9", lag_p99_9_ms_}, {"max", lag_max_ms_}};
    }
    j["spikes"] = std::move(spikes);
    j["events"] = std::move(events);
    j["signals"] = std::move(signals);
    j["paused"] = held_.load();
    j["stopped"] = stopped_.load();
    j["realtime"] = realtime_.load();
    j["dropped"] = dropped_.load();
    j["published"] = published_.load();
    j["clients"] = clients_.load();
    return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::optional<std::string> live_view::sound_wav(std::size_t i) const {
    if (i >= wavs_.size()) return std::nullopt;
    return wavs_[i];
}

std::optional<std::string> live_view::pane_jpeg(std::size_t i) const {
    if (i >= panes_.size()) return std::nullopt;
    cv::Mat copy;
    std::uint64_t seq = 0;
    {
        std::lock_guard lk(m_);
        seq = frame_seq_[i];
        std::lock_guard jk(jpeg_m_);
        if (jpeg_[i].first == seq) return jpeg_[i].second;
        frames_[i].copyTo(copy);
    }
    std::vector<uchar> buf;
    cv::imencode(".jpg", copy, buf, {cv::IMWRITE_JPEG_QUALITY, 80});
    std::string out(buf.begin(), buf.end());
    std::lock_guard jk(jpeg_m_);
    jpeg_[i] = {seq, out};
    return out;
}

}  // namespace neuroloop::loop
