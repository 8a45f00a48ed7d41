// A surfaceless EGL display (EGL_MESA_platform_surfaceless: no window system, no GPU needed; Mesa
// picks llvmpipe) with one desktop OpenGL context and a frame buffer object per image size. The
// GL calls go through the same entry points as OSMesa's (one glapi dispatches to whichever
// context is current on the thread), so gl_scene draws alike on both.
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <stdexcept>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "frame_buffers.hpp"

namespace neuroloop::render {

namespace {
class egl_frame_buffers final : public frame_buffers {
public:
    explicit egl_frame_buffers(EGLDisplay display) : display_(display) {
        if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error("EGL has no desktop OpenGL");
        context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, nullptr);
        if (context_ == EGL_NO_CONTEXT) throw std::runtime_error("EGL could not create an OpenGL context");
        if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
            eglDestroyContext(display_, context_);
            throw std::runtime_error("EGL could not make its context current without a surface");
        }
        // Mesa reads back rows top first when asked, as images are stored: no flip afterwards
        const auto* extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
        invert_ = extensions && std::strstr(extensions, "GL_MESA_pack_invert");
        if (invert_) glPixelStorei(GL_PACK_INVERT_MESA, GL_TRUE);
    }
    ~egl_frame_buffers() override {
        for (auto& t : targets_) {
            glDeleteRenderbuffers(2, t.renderbuffers);
            glDeleteFramebuffers(1, &t.fbo);
        }
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
    }

    bool stand_in() override { return true; }  // the one context is current already

    bool bind(int width, int height) override {
        if (current_ && current_->width == width && current_->height == height) return false;
        current_ = nullptr;
        for (auto& t : targets_)
            if (t.width == width && t.height == height) current_ = &t;
        if (!current_) current_ = &add(width, height);
        glBindFramebuffer(GL_FRAMEBUFFER, current_->fbo);
        glViewport(0, 0, width, height);
        return false;
    }

    void read(cv::Mat& out) override {
        auto& t = *current_;
        glReadPixels(0, 0, t.width, t.height, GL_BGRA, GL_UNSIGNED_BYTE, t.bgra.data());
        const cv::Mat pixels(t.height, t.width, CV_8UC4, t.bgra.data());
        cv::cvtColor(pixels, out, cv::COLOR_BGRA2BGR);
        if (!invert_) cv::flip(out, out, 0);  // rows came bottom first, as OpenGL counts them
    }

private:
    struct target {
        int width = 0, height = 0;
        GLuint fbo = 0, renderbuffers[2] = {0, 0};  ///< colour, depth
        std::vector<unsigned char> bgra;
    };
    target& add(int width, int height) {
        auto& t = targets_.emplace_back();
        t.width = width, t.height = height;
        t.bgra.assign(static_cast<std::size_t>(width) * height * 4, 0);
        glGenFramebuffers(1, &t.fbo);
        glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
        glGenRenderbuffers(2, t.renderbuffers);
        const GLenum formats[2] = {GL_RGBA8, GL_DEPTH_COMPONENT24}, attachments[2] = {GL_COLOR_ATTACHMENT0, GL_DEPTH_ATTACHMENT};
        for (int k = 0; k < 2; ++k) {
            glBindRenderbuffer(GL_RENDERBUFFER, t.renderbuffers[k]);
            glRenderbufferStorage(GL_RENDERBUFFER, formats[k], width, height);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachments[k], GL_RENDERBUFFER, t.renderbuffers[k]);
        }
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) throw std::runtime_error("EGL: a frame buffer object is incomplete");
        return t;
    }

    EGLDisplay display_;
    EGLContext context_ = EGL_NO_CONTEXT;
    bool invert_ = false;  ///< GL_MESA_pack_invert: rows read back top first
    std::vector<target> targets_;
    target* current_ = nullptr;
};

EGLDisplay surfaceless_display() {
    const char* extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!extensions || !std::strstr(extensions, "EGL_MESA_platform_surfaceless")) return EGL_NO_DISPLAY;
    const auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_display) return EGL_NO_DISPLAY;
    EGLDisplay d = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (d == EGL_NO_DISPLAY || !eglInitialize(d, &major, &minor)) return EGL_NO_DISPLAY;
    return d;
}
}  // namespace

std::unique_ptr<frame_buffers> egl_buffers() {
    const EGLDisplay d = surfaceless_display();
    if (d == EGL_NO_DISPLAY) return nullptr;
    try {
        return std::make_unique<egl_frame_buffers>(d);
    } catch (const std::runtime_error&) {
        return nullptr;
    }
}

}  // namespace neuroloop::render
