// OSMesa (Mesa 22's gallium one) keeps one framebuffer per pixel format, not per size: binding
// a context to another size reallocates it, 4.5 ms a switch between 128x128 and 640x480
// (measured), which made a 1 kHz eye beside a 25 Hz observer pay 9 ms every 40 ms. Each size
// therefore gets a context whose formats differ (stencil and accumulation buffers, then the
// colour channel order), sharing the first one's lists and textures; switching between them
// costs nothing measurable. The depth buffer is 24 bits in all, so every size draws alike.
#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <vector>

#include <GL/osmesa.h>
#include <opencv2/imgproc.hpp>

#include "frame_buffers.hpp"

namespace neuroloop::render {

namespace {
struct context_format {
    GLenum colour;
    GLint stencil_bits, accum_bits;
};
constexpr context_format formats[] = {{OSMESA_BGRA, 0, 0}, {OSMESA_BGRA, 8, 0}, {OSMESA_BGRA, 0, 16}, {OSMESA_BGRA, 8, 16},
                                      {OSMESA_RGBA, 0, 0}, {OSMESA_RGBA, 8, 0}, {OSMESA_RGBA, 0, 16}, {OSMESA_RGBA, 8, 16}};

class osmesa_frame_buffers final : public frame_buffers {
public:
    osmesa_frame_buffers(std::size_t share, std::size_t shares)
        : max_targets_(std::size(formats) / std::max<std::size_t>(shares, 1)), first_format_(std::min(share, shares - 1) * max_targets_) {
        targets_.reserve(max_targets_);
    }
    ~osmesa_frame_buffers() override {
        for (auto& t : targets_) OSMesaDestroyContext(t.ctx);
    }

    bool stand_in() override {
        const bool fresh = bind(16, 16);
        placeholder_ = true;
        return fresh;
    }

    bool bind(int width, int height) override {
        if (current_ && current_->width == width && current_->height == height) return false;
        current_ = nullptr;
        for (auto& t : targets_)
            if (t.width == width && t.height == height) current_ = &t, placeholder_ = false;
        bool fresh_context = false;
        if (!current_ && placeholder_) {
            current_ = &targets_.front();  // the stand-in's size, never drawn into
            placeholder_ = false;
        } else if (!current_ && targets_.size() < max_targets_) {
            const auto& f = formats[first_format_ + targets_.size()];
            OSMesaContext ctx = OSMesaCreateContextExt(f.colour, 24, f.stencil_bits, f.accum_bits, targets_.empty() ? nullptr : targets_.front().ctx);
            if (!ctx) throw std::runtime_error("OSMesa could not create an OpenGL context");
            current_ = &targets_.emplace_back(target{0, 0, ctx, f.colour, {}});
            fresh_context = true;
        } else if (!current_) {
            current_ = &targets_.back();  // more sizes than formats: the last one is resized each time, slowly
        }
        auto& t = *current_;
        if (t.width != width || t.height != height) {
            t.width = width, t.height = height;
            t.bgra.assign(static_cast<std::size_t>(width) * height * 4, 0);
        }
        if (!OSMesaMakeCurrent(t.ctx, t.bgra.data(), GL_UNSIGNED_BYTE, width, height)) throw std::runtime_error("OSMesa could not bind the frame buffer");
        if (fresh_context) OSMesaPixelStore(OSMESA_Y_UP, 0);  // first row at the top, as images are stored
        glViewport(0, 0, width, height);
        return fresh_context;
    }

    void read(cv::Mat& out) override {
        const auto& t = *current_;
        const cv::Mat pixels(t.height, t.width, CV_8UC4, const_cast<unsigned char*>(t.bgra.data()));
        cv::cvtColor(pixels, out, t.colour == OSMESA_BGRA ? cv::COLOR_BGRA2BGR : cv::COLOR_RGBA2BGR);
    }

private:
    /// One image size: its own context and colour buffer (OSMesa draws into our memory).
    struct target {
        int width = 0, height = 0;
        OSMesaContext ctx = nullptr;
        GLenum colour = OSMESA_BGRA;
        std::vector<unsigned char> bgra;
    };
    std::size_t max_targets_, first_format_;
    std::vector<target> targets_;
    target* current_ = nullptr;
    bool placeholder_ = false;  ///< the first target's size is stand_in()'s
};
}  // namespace

std::unique_ptr<frame_buffers> osmesa_buffers(std::size_t share, std::size_t shares) { return std::make_unique<osmesa_frame_buffers>(share, shares); }

}  // namespace neuroloop::render
