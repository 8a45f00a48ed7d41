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

gl_scene::gl_scene(std::unique_ptr<frame_buffers> buffers) : buffers_(std::move(buffers)) {
    if (buffers_->stand_in()) set_fixed_state();  // the lists and textures below need a current context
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
}

gl_scene::~gl_scene() = default;

void gl_scene::set_fixed_state() {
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

unsigned gl_scene::mesh_list(const std::shared_ptr<const world::triangle_mesh>& mesh) {
    if (const auto known = meshes_.find(mesh); known != meshes_.end()) return known->second;
    const auto& m = *mesh;
    const unsigned list = meshes_[mesh] = glGenLists(1);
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
                // the picture on the +x face, just in front of it, upright; pulled nearer in
                // depth too, or at a few metres, where 24 depth bits resolve ~0.1 mm, it fights
                // the face it lies on in stripes
                glEnable(GL_POLYGON_OFFSET_FILL);
                glPolygonOffset(-1, -4);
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
                glDisable(GL_POLYGON_OFFSET_FILL);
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
            glCallList(mesh_list(s.mesh));
            break;
    }
    if (v.emissive) glEnable(GL_LIGHTING);
    glPopMatrix();
}

void gl_scene::draw_gl(const std::vector<world::visual>& scene, const camera_view& view) {
    if (buffers_->bind(view.width, view.height)) set_fixed_state();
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
    buffers_->read(out);
}

}  // namespace neuroloop::render
