#include "neuroloop/io/video_writer.hpp"

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace neuroloop::io {

struct video_writer::impl {
    std::string part, final_path, codec;
    cv::VideoWriter writer;
    cv::Size size;
    std::vector<cv::Mat> slots;
    std::size_t head = 0, count = 0;  // queue of filled slots: [head, head + count)
    std::size_t frames = 0, dropped = 0;
    bool closing = false, closed = false;
    mutable std::mutex m;
    std::condition_variable cv;
    std::thread encoder;

    void run() {
        std::unique_lock lock(m);
        for (;;) {
            cv.wait(lock, [this] { return count > 0 || closing; });
            if (count == 0) return;
            cv::Mat& frame = slots[head];
            lock.unlock();
            writer.write(frame);  // the slot stays owned by the encoder until popped below
            lock.lock();
            head = (head + 1) % slots.size();
            --count;
            ++frames;
            cv.notify_all();
        }
    }
};

video_writer::video_writer(const std::string& stem, int width, int height, double fps, std::size_t queue_frames) : impl_(std::make_unique<impl>()) {
    auto& w = *impl_;
    w.size = {width, height};
    // H.264 first; OpenCV picks the container from the extension, so the part file keeps it
    const struct {
        const char *ext, *name;
        int fourcc;
    } choices[] = {{".mp4", "H.264", cv::VideoWriter::fourcc('a', 'v', 'c', '1')}, {".avi", "MJPG", cv::VideoWriter::fourcc('M', 'J', 'P', 'G')}};
    for (const auto& c : choices) {
        w.part = stem + ".part" + c.ext;
        if (w.writer.open(w.part, cv::CAP_FFMPEG, c.fourcc, fps, w.size, true) || w.writer.open(w.part, c.fourcc, fps, w.size, true)) {
            w.final_path = stem + c.ext;
            w.codec = c.name;
            break;
        }
        std::filesystem::remove(w.part);
    }
    if (!w.writer.isOpened()) throw std::runtime_error("no video encoder could be opened for " + stem + " (neither H.264 nor MJPG)");
    w.slots.assign(std::max<std::size_t>(1, queue_frames), cv::Mat(w.size, CV_8UC3));
    w.encoder = std::thread([&w] { w.run(); });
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
    else
        cv::resize(frame, slot, w.size);
    lock.lock();
    ++w.count;
    w.cv.notify_all();
    return true;
}

void video_writer::close() {
    auto& w = *impl_;
    {
        std::lock_guard lock(w.m);
        if (w.closed) return;
        w.closing = w.closed = true;
    }
    w.cv.notify_all();
    w.encoder.join();
    w.writer.release();
    std::filesystem::rename(w.part, w.final_path);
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

}  // namespace neuroloop::io
