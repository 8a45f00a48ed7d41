#pragma once
// Everything that touches OpenGL, used only on the renderer's thread: the OSMesa context and its
// colour buffer, display lists for the unit primitives and each mesh, textures, lights.
#include <map>
#include <string>
#include <vector>

#include <GL/osmesa.h>

#include "neuroloop/render/renderer.hpp"

namespace neuroloop::render {

class gl_scene {
public:
    gl_scene();
    ~gl_scene();
    void draw(const std::vector<world::visual>& scene, const camera_view& view, cv::Mat& out);
    /// The OpenGL part of draw(), finished but not read back.
    void draw_gl(const std::vector<world::visual>& scene, const camera_view& view);

private:
    void bind(int width, int height);
    void set_camera(const camera_view& view);
    void draw_visual(const world::visual& v);
    void draw_floor();
    unsigned mesh_list(const world::triangle_mesh& m);
    unsigned texture(const std::string& file);

    OSMesaContext ctx_ = nullptr;
    std::vector<unsigned char> rgba_;
    int width_ = 0, height_ = 0;
    unsigned box_ = 0, cylinder_ = 0, sphere_ = 0, floor_ = 0, floor_texture_ = 0;
    std::map<const world::triangle_mesh*, unsigned> meshes_;
    std::map<std::string, unsigned> textures_;
};

}  // namespace neuroloop::render
