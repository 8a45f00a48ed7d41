#pragma once
// Frames another thread hands in as JPEG files (a browser's camera, sent to the live page's
// server), for a camera to read as it would a device: each read takes the newest frame that has
// arrived, stamped, as a device's is, with the time it is read (the camera rig reads at the
// first loop step after one arrives). The bytes come from the network,
// so they are decoded defensively: a frame over the size limit, one that is not a JPEG, one whose
// header declares another size than the camera's (found before a pixel is allocated), or one
// with any corrupt data (libjpeg would warn and fill in grey) is dropped and counted; none is an
// error, and nothing is printed.
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string_view>

#include <opencv2/core/mat.hpp>

#include "neuroloop/sense/frame_source.hpp"

namespace neuroloop::sense {

class frame_inbox final : public frame_source {
public:
    static constexpr std::size_t max_bytes = 1 << 20;

    enum class verdict { accepted, too_large, not_jpeg, wrong_size, undecodable };
    struct counts {
        std::uint64_t accepted = 0, too_large = 0, not_jpeg = 0, wrong_size = 0, undecodable = 0;
        std::uint64_t read = 0;      ///< accepted frames a camera took
        std::uint64_t replaced = 0;  ///< accepted frames a newer one replaced before any camera took them
        std::uint64_t dropped() const { return too_large + not_jpeg + wrong_size + undecodable; }
    };

    explicit frame_inbox(cv::Size size) : size_(size) {}

    /// From any thread: decodes `jpeg` (at most max_bytes) into the newest frame. `media_time_s`
    /// is the sender's own time stamp of the frame, and `captured_unix_ms` when its camera took
    /// it on the wall clock (0: unknown), kept for the run's record of when its frames began.
    verdict post(std::string_view jpeg, double media_time_s, double captured_unix_ms = 0);
    /// From any thread: a frame already decoded, RGB rows of the inbox's size (a ROS 2 image).
    void post_rgb(const unsigned char* rgb, double media_time_s);
    bool read_at(double t_s, cv::Mat& frame) override;
    /// A frame has arrived that read_at() has not taken yet.
    bool waiting() const { return waiting_.load(std::memory_order_acquire); }
    /// A frame refused before its bytes reached post() (a request body over the limit).
    void note_too_large();
    counts totals() const;
    cv::Size size() const { return size_; }
    /// The sender's time stamp of the last frame read, or a negative number before the first.
    double media_time_read() const { return media_time_read_.load(); }
    /// How long before it was read its camera took the last frame read (NaN when not said).
    double age_at_read_ms() const { return age_at_read_ms_.load(); }

private:
    cv::Size size_;
    mutable std::mutex m_;
    cv::Mat newest_;
    bool fresh_ = false;
    double newest_media_s_ = -1, newest_captured_ms_ = 0;
    counts counts_;
    std::atomic<double> media_time_read_{-1}, age_at_read_ms_{0};
    std::atomic<bool> waiting_{false};
};

}  // namespace neuroloop::sense
