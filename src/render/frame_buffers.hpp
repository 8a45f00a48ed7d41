#pragma once
// Where a gl_scene draws: an OpenGL context current on the renderer's thread and one off-screen
// frame buffer per image size, kept, so that switching sizes costs nothing. Two kinds, both
// Mesa's llvmpipe: OSMesa's, and EGL's surfaceless display with a frame buffer object per size.
// llvmpipe rasterises a whole frame under one lock per screen, and every OSMesa context shares
// one screen; an EGL display is a screen of its own. So the filmed frames (640x480, 2-4 ms
// each) draw through EGL, and the sensors' frames, due a few loop steps after they are taken,
// never wait for them.
#include <cstddef>
#include <memory>

#include <opencv2/core/mat.hpp>

namespace neuroloop::render {

class frame_buffers {
public:
    virtual ~frame_buffers() = default;
    /// Makes a context current before any size is bound, for uploading lists and textures; the
    /// first size bound takes over what it made. True as bind() is.
    virtual bool stand_in() = 0;
    /// Makes the buffer of this size current, creating it the first time, with the viewport set.
    /// True when that needed a context of its own, whose fixed state the caller then sets.
    virtual bool bind(int width, int height) = 0;
    /// The current buffer's finished frame as BGR, first row at the top (`out` reused when it
    /// has the size).
    virtual void read(cv::Mat& out) = 0;
};

/// OSMesa keeps one framebuffer per pixel format for the whole process, so buffers that draw at
/// the same time each take a share of its formats: share `share` of `shares` equal ones.
std::unique_ptr<frame_buffers> osmesa_buffers(std::size_t share, std::size_t shares);
/// Nothing where EGL's surfaceless display cannot start (no libEGL_mesa): the caller falls back.
std::unique_ptr<frame_buffers> egl_buffers();

}  // namespace neuroloop::render
