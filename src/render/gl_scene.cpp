// Fixed-function OpenGL is enough here: a few thousand triangles a frame, one light, flat colours
// and the odd texture; llvmpipe renders such scenes at thousands of frames a second.
#include "gl_scene.hpp"

#include <cmath>
#include <cstdlib>
#include <iterator>
#include <stdexcept>

#include <GL/gl.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace neuroloop::render {

namespace {

constexpr double near_m = 0.01, far_m = 200;

void unit_box() {
    // ±0.5 on each axis; each face spanned by u, v with u × v its outward normal, so it winds
    // counter-clockwise seen from outside
    static const float faces[6][3][3] = {
        {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}}, {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},
        {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}, {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}},
    };
    glBegin(GL_QUADS);
    for (const auto& [n, u, v] : faces) {
        glNormal3fv(n);
        for (const auto& [a, b] : {std::pair{-1.0f, -1.0f}, std::pair{1.0f, -1.0f}, std::pair{1.0f, 1.0f}, std::pair{-1.0f, 1.0f}})
            glVertex3f(0.5f * (n[0] + a * u[0] + b * v[0]), 0.5f * (n[1] + a * u[1] + b * v[1]), 0.5f * (n[2] + a * u[2] + b * v[2]));
    }
    glEnd();
}

void unit_cylinder(int segments = 32) {
    // radius 1, from z = −0.5 to 0.5, capped
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= segments; ++i) {
        const double a = 2 * M_PI * i / segments;
        glNormal3d(std::cos(a), std::sin(a), 0);
        glVertex3d(std::cos(a), std::sin(a), 0.5);
        glVertex3d(std::cos(a), std::sin(a), -0.5);
    }
    glEnd();
    for (const double z : {0.5, -0.5}) {
        glBegin(GL_TRIANGLE_FAN);
        glNormal3d(0, 0, z * 2);
        glVertex3d(0, 0, z);
        for (int i = 0; i <= segments; ++i) {
            const double a = 2 * M_PI * (z > 0 ? i : segments - i) / segments;
            glVertex3d(std::cos(a), std::sin(a), z);
        }
        glEnd();
    }
}

void unit_sphere(int slices = 24, int stacks = 16) {
    for (int j = 0; j < stacks; ++j) {
        const double p0 = M_PI * (-0.5 + static_cast<double>(j) / stacks), p1 = M_PI * (-0.5 + static_cast<double>(j + 1) / stacks);
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; ++i) {
            const double a = 2 * M_PI * i / slices;
            for (const double p : {p1, p0}) {
                glNormal3d(std::cos(p) * std::cos(a), std::cos(p) * std::sin(a), std::sin(p));
                glVertex3d(std::cos(p) * std::cos(a), std::cos(p) * std::sin(a), std::sin(p));
            }
        }
        glEnd();
    }
}

unsigned compile(void (*draw)()) {
    const unsigned list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    draw();
    glEndList();
    return list;
}

void multiply(const world::transform& t) {
    GLdouble m[16];
    const Eigen::Matrix4d& a = t.matrix();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) m[c * 4 + r] = a(r, c);
    glMultMatrixd(m);
}

}  // namespace

// OSMesa (Mesa 22's gallium one) keeps one framebuffer per pixel format, not per size: binding
// a context to another size reallocates it, 4.5 ms a switch between 128x128 and 640x480
// (measured), which made a 1 kHz eye beside a 25 Hz observer pay 9 ms every 40 ms. Each size
// therefore gets a context whose formats differ (stencil and accumulation buffers, then the
// colour channel order), sharing the first one's lists and textures; switching between them
// costs nothing measurable. The depth buffer is 24 bits in all, so every size draws alike.
namespace {
struct context_format {
    GLenum colour;
    GLint stencil_bits, accum_bits;
};
constexpr context_format formats[] = {{OSMESA_BGRA, 0, 0}, {OSMESA_BGRA, 8, 0}, {OSMESA_BGRA, 0, 16}, {OSMESA_BGRA, 8, 16},
                                      {OSMESA_RGBA, 0, 0}, {OSMESA_RGBA, 8, 0}, {OSMESA_RGBA, 0, 16}, {OSMESA_RGBA, 8, 16}};
}  // namespace

gl_scene::gl_scene(std::size_t share, std::size_t shares) {
    max_targets_ = std::size(formats) / std::max<std::size_t>(shares, 1);
    first_format_ = std::min(share, shares - 1) * max_targets_;
    // llvmpipe rasterises on its own threads by default; on this machine's two cores the
    // renderer's one thread is faster, even for the 640x480 observer, and leaves the other core
    // to physics and the brain (measured, bare OSMesa, LP_NUM_THREADS 0 vs 2: 128x128 4500 vs
    // 1700-2600 frames/s; dog_motions' 50 observer frames 111 vs 138-152 ms; snake_headturn's
    // 2 s of cameras 523 vs 954 ms). A value set by the user wins.
    ::setenv("LP_NUM_THREADS", "0", 0);
    targets_.reserve(max_targets_);
    bind(16, 16);  // the lists and textures below need a current context; its size is claimed later
    box_ = compile([] { unit_box(); });
    cylinder_ = compile([] { unit_cylinder(); });
    sphere_ = compile([] { unit_sphere(); });
    // the floor: one 40 m quad with a repeating 2×2 checker texture of 0.5 m tiles, so scale
    // and motion are visible on camera at the cost of a single quad
    const unsigned char checker[] = {184, 184, 175, 158, 158, 150, 158, 158, 150, 184, 184, 175};
    glGenTextures(1, &floor_texture_);
    glBindTexture(GL_TEXTURE_2D, floor_texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
    floor_ = compile([] {
        glBegin(GL_QUADS);
        glNormal3f(0, 0, 1);
        glColor3f(1, 1, 1);
        const float half = 20, repeats = 40;  // texture repeats: one 2×2 checker per metre
        glTexCoord2f(0, 0), glVertex3f(-half, -half, 0);
        glTexCoord2f(repeats, 0), glVertex3f(half, -half, 0);
        glTexCoord2f(repeats, repeats), glVertex3f(half, half, 0);
        glTexCoord2f(0, repeats), glVertex3f(-half, half, 0);
        glEnd();
    });
    placeholder_ = true;
}

gl_scene::~gl_scene() {
    for (auto& t : targets_) OSMesaDestroyContext(t.ctx);
}

void gl_scene::bind(int width, int height) {
    if (current_ && current_->width == width && current_->height == height) return;
    current_ = nullptr;
    for (auto& t : targets_)
        if (t.width == width && t.height == height) current_ = &t, placeholder_ = false;
    bool fresh_context = false;
    if (!current_ && placeholder_) {
        current_ = &targets_.front();  // the constructor's stand-in size, never drawn into
        placeholder_ = false;
    } else if (!current_ && targets_.size() < max_targets_) {
        const auto& f = formats[first_format_ + targets_.size()];
        OSMesaContext ctx = OSMesaCreateContextExt(f.colour, 24, f.stencil_bits, f.accum_bits, targets_.empty() ? nullptr : targets_.front().ctx);
        if (!ctx) throw std::runtime_error("OSMesa could not create an OpenGL context");
        current_ = &targets_.emplace_back(target{0, 0, ctx, {}});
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
    glViewport(0, 0, width, height);
    if (!fresh_context) return;
    // state that is the same for every frame, once per context
    OSMesaPixelStore(OSMESA_Y_UP, 0);  // first row at the top, as images are stored
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);  // primitives are scaled unit shapes
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    const GLfloat ambient[] = {0.35f, 0.35f, 0.35f, 1}, diffuse[] = {0.75f, 0.75f, 0.72f, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.78f, 0.85f, 0.95f, 1);  // a pale sky
}

view_frustum gl_scene::set_camera(const camera_view& view) {
    const double right = near_m * std::tan(view.hfov_rad / 2), top = right * view.height / view.width;
    // OpenGL's eye looks down −z with +y up; the camera link looks along +x with +z up
    world::transform eye_from_world = world::transform::Identity();
    eye_from_world.linear() << 0, -1, 0, 0, 0, 1, -1, 0, 0;
    eye_from_world = eye_from_world * view.pose.inverse();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-right, right, -top, top, near_m, far_m);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    multiply(eye_from_world);
    const GLfloat sun[] = {0.3f, 0.5f, 1.0f, 0};  // directional, from above and to the side, fixed in the world
    glLightfv(GL_LIGHT0, GL_POSITION, sun);
    return {eye_from_world, right, top, near_m, far_m};
}

unsigned gl_scene::mesh_list(const world::triangle_mesh& m) {
    auto& list = meshes_[&m];
    if (list) return list;
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    for (const auto& t : m.triangles)
        for (const auto i : t) {
            glNormal3fv(m.normals[i].data());
            glVertex3fv(m.positions[i].data());
        }
    glEnd();
    glEndList();
    return list;
}

unsigned gl_scene::texture(const std::string& file) {
    auto& tex = textures_[file];
    if (tex) return tex;
    cv::Mat img = cv::imread(file, cv::IMREAD_COLOR);
    if (img.empty()) throw std::runtime_error("could not read image " + file);
    cv::cvtColor(img, img, cv::COLOR_BGR2RGB);
    cv::flip(img, img, 0);  // OpenGL's first row is the bottom
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, img.cols, img.rows, 0, GL_RGB, GL_UNSIGNED_BYTE, img.data);
    return tex;
}

void gl_scene::draw_visual(const world::visual& v, const view_frustum& frustum) {
    const auto& s = *v.geometry;
    if (culling_) {
        const bounding_sphere b = bounds_.of(s);
        if (frustum.misses(v.pose * b.centre, b.radius)) {
            ++culled_;
            return;
        }
    }
    glPushMatrix();
    multiply(v.pose);
    glColor4fv(v.rgba.data());
    if (v.emissive) glDisable(GL_LIGHTING);
    switch (s.kind) {
        case world::shape_kind::box:
            glScaled(s.size.x(), s.size.y(), s.size.z());
            glCallList(box_);
            if (v.texture) {
                // the picture on the +x face, just in front of it, upright
                glEnable(GL_TEXTURE_2D);
                glBindTexture(GL_TEXTURE_2D, texture(*v.texture));
                glDisable(GL_LIGHTING);
                glColor3f(1, 1, 1);
                glBegin(GL_QUADS);
                // seen from +x, +y is to the right
                glTexCoord2f(0, 0), glVertex3f(0.501f, -0.5f, -0.5f);
                glTexCoord2f(1, 0), glVertex3f(0.501f, 0.5f, -0.5f);
                glTexCoord2f(1, 1), glVertex3f(0.501f, 0.5f, 0.5f);
                glTexCoord2f(0, 1), glVertex3f(0.501f, -0.5f, 0.5f);
                glEnd();
                glDisable(GL_TEXTURE_2D);
                glEnable(GL_LIGHTING);
            }
            break;
        case world::shape_kind::cylinder:
            glScaled(s.size.x(), s.size.x(), s.size.y());
            glCallList(cylinder_);
            break;
        case world::shape_kind::sphere:
            glScaled(s.size.x(), s.size.x(), s.size.x());
            glCallList(sphere_);
            break;
        case world::shape_kind::mesh:
            glCallList(mesh_list(*s.mesh));
            break;
    }
    if (v.emissive) glEnable(GL_LIGHTING);
    glPopMatrix();
}

void gl_scene::draw_gl(const std::vector<world::visual>& scene, const camera_view& view) {
    bind(view.width, view.height);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const view_frustum frustum = set_camera(view);
    if (view.floor) {
        glEnable(GL_TEXTURE_2D);
        glBindTexture(GL_TEXTURE_2D, floor_texture_);
        glCallList(floor_);
        glDisable(GL_TEXTURE_2D);
    }
    for (const auto& v : scene) draw_visual(v, frustum);
    glFinish();
}

void gl_scene::draw(const std::vector<world::visual>& scene, const camera_view& view, cv::Mat& out) {
    draw_gl(scene, view);
    const cv::Mat pixels(view.height, view.width, CV_8UC4, current_->bgra.data());
    cv::cvtColor(pixels, out, formats[first_format_ + static_cast<std::size_t>(current_ - targets_.data())].colour == OSMESA_BGRA ? cv::COLOR_BGRA2BGR : cv::COLOR_RGBA2BGR);
}

}  // namespace neuroloop::render
