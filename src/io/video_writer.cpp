#include "neuroloop/io/video_writer.hpp"

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "neuroloop/core/thread_roles.hpp"
#include "sound_track.hpp"
#include "video_file.hpp"

namespace neuroloop::io {

namespace {
// frames the file really holds, decoded: after a failure the encoder's count may include
// packets that never reached the disk
std::size_t decodable_frames(const std::string& file) {
    cv::VideoCapture in(file, cv::CAP_FFMPEG);
    std::size_t n = 0;
    while (in.isOpened() && in.grab()) ++n;
    return n;
}
}  // namespace

std::optional<std::string> video_writer::size_problem(int width, int height) {
    if (width < 2 || height < 2 || width > max_side_px || height > max_side_px)
        return fmt::format("a video of {} x {} pixels has a side outside 2 .. {}", width, height, max_side_px);
    if (static_cast<long>(width) * height > max_area_px)
        return fmt::format("a video of {} x {} pixels is larger than the {} pixels an H.264 frame may hold", width, height, max_area_px);
    return std::nullopt;
}

struct video_writer::impl {
    /// Replaces the finished part file by one with the sound track beside its frames.
    bool add_sound(const pcm& sound);

    std::string part, final_path, codec, error;
    std::unique_ptr<video_file> file;
    video_options options;
    cv::Size size;
    double fps = 0;
    std::vector<cv::Mat> slots;        // each with its own pixels
    std::size_t head = 0, count = 0;  // queue of filled slots: [head, head + count)
    std::size_t queued = 0, frames = 0, dropped = 0, lost = 0;
    double encode_s = 0, sound_s = 0;
    bool closing = false, closed = false;
    mutable std::mutex m;
    std::condition_variable cv;
    std::thread encoder;

    /// Encodes the frame at the queue's head, with m unlocked: the slot stays the encoder's until popped.
    double encode(const cv::Mat& frame) {
        if (options.encode_delay_ms > 0) std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(options.encode_delay_ms));
        const auto t0 = std::chrono::steady_clock::now();
        file->write(frame);
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }

    void pop(double spent) {
        encode_s += spent;
        frames = file->frames();
        head = (head + 1) % slots.size();
        --count;
        cv.notify_all();
    }

    void run() {
        core::name_this_thread("nl-encode");
        core::run_this_thread_in_background();  // the queue absorbs its delays; the step's threads cannot
        std::unique_lock lock(m);
        for (;;) {
            cv.wait(lock, [this] { return count > 0 || closing; });
            if (count == 0) return;
            const cv::Mat& frame = slots[head];
            lock.unlock();
            const double spent = encode(frame);
            lock.lock();
            pop(spent);
        }
    }
};

bool video_writer::impl::add_sound(const pcm& sound) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::string with_sound = final_path.substr(0, final_path.size() - 4) + ".part.sound.mp4";
    error = add_sound_track(part, with_sound, sound, static_cast<double>(frames) / fps);
    sound_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!error.empty()) {
        error = "adding the sound: " + error;
        std::filesystem::remove(with_sound);
        return false;
    }
    std::filesystem::rename(with_sound, part);
    return true;
}

video_writer::video_writer(const std::string& stem, int width, int height, double fps, video_options options) : impl_(std::make_unique<impl>()) {
    auto& w = *impl_;
    if (const auto problem = size_problem(width, height)) throw std::runtime_error(*problem);
    w.options = options;
    w.fps = fps;
    // H.264 and its 4:2:0 chroma want even sides: an odd last row or column is left out
    w.size = {width & ~1, height & ~1};
    std::string why;
    for (const auto& c : video_file::codecs) {
        w.part = stem + ".part" + c.ext;
        auto f = std::make_unique<video_file>(w.part, c, w.size.width, w.size.height, fps);
        if (f->is_open()) {
            w.file = std::move(f);
            w.final_path = stem + c.ext;
            w.codec = c.name;
            break;
        }
        why += fmt::format("{}{}: {}", why.empty() ? "" : "; ", c.name, f->error());
        f.reset();
        std::filesystem::remove(w.part);
    }
    if (!w.file) throw std::runtime_error(fmt::format("no video encoder could be opened for {} ({})", stem, why));
    w.slots.resize(std::max<std::size_t>(1, options.queue_frames));
    for (auto& slot : w.slots) slot.create(w.size, CV_8UC3);
    if (options.encoder_thread) w.encoder = std::thread([&w] { w.run(); });
}

video_writer::~video_writer() { close(); }

bool video_writer::push(const cv::Mat& frame, double budget_ms) {
    auto& w = *impl_;
    std::unique_lock lock(w.m);
    const auto has_room = [&w] { return w.count < w.slots.size(); };
    if (budget_ms < 0)
        w.cv.wait(lock, has_room);
    else if (!w.cv.wait_for(lock, std::chrono::duration<double, std::milli>(budget_ms), has_room)) {
        ++w.dropped;
        return false;
    }
    cv::Mat& slot = w.slots[(w.head + w.count) % w.slots.size()];
    lock.unlock();  // the encoder never touches a slot beyond the queue
    if (frame.size() == w.size)
        frame.copyTo(slot);
    else if (frame.cols / 2 * 2 == w.size.width && frame.rows / 2 * 2 == w.size.height)
        frame(cv::Rect({0, 0}, w.size)).copyTo(slot);
    else
        cv::resize(frame, slot, w.size);
    lock.lock();
    ++w.count;
    ++w.queued;
    if (!w.options.encoder_thread) {
        const cv::Mat& head = w.slots[w.head];
        lock.unlock();
        const double spent = w.encode(head);
        lock.lock();
        w.pop(spent);
        return true;
    }
    w.cv.notify_all();
    return true;
}

void video_writer::close(const pcm* sound) {
    auto& w = *impl_;
    {
        std::lock_guard lock(w.m);
        if (w.closed) return;
        w.closing = w.closed = true;
    }
    w.cv.notify_all();
    if (w.encoder.joinable()) w.encoder.join();
    bool ok = w.file->finish();
    w.error = w.file->error();
    w.frames = ok ? w.file->frames() : decodable_frames(w.part);
    w.lost = w.queued - std::min(w.queued, w.frames);
    w.file.reset();
    if (ok && sound && w.codec == video_file::codecs[0].name) ok = w.add_sound(*sound);
    // a video that failed keeps its part name, as every output of a failed run does
    if (ok) std::filesystem::rename(w.part, w.final_path);
    else w.final_path = w.part;
}

const std::string& video_writer::path() const { return impl_->final_path; }
const std::string& video_writer::codec() const { return impl_->codec; }
std::size_t video_writer::frames() const {
    std::lock_guard lock(impl_->m);
    return impl_->frames;
}
std::size_t video_writer::dropped() const {
    std::lock_guard lock(impl_->m);
    return impl_->dropped;
}
std::size_t video_writer::lost() const {
    std::lock_guard lock(impl_->m);
    return impl_->lost;
}
const std::string& video_writer::error() const { return impl_->error; }
double video_writer::sound_seconds() const { return impl_->sound_s; }
double video_writer::encode_seconds() const {
    std::lock_guard lock(impl_->m);
    return impl_->encode_s;
}

}  // namespace neuroloop::io
