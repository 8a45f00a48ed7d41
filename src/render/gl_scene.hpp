#pragma once
// Everything that touches OpenGL, used only on the renderer's thread: display lists for the unit
// primitives and each mesh, textures, lights, drawn into frame buffers of OSMesa's or EGL's.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "frame_buffers.hpp"
#include "neuroloop/render/renderer.hpp"
#include "view_frustum.hpp"

namespace neuroloop::render {

class gl_scene {
public:
    explicit gl_scene(std::unique_ptr<frame_buffers> buffers);
    ~gl_scene();
    gl_scene(const gl_scene&) = delete;
    gl_scene& operator=(const gl_scene&) = delete;
    /// Draws and converts into `out` (BGR), written in place when it has the view's size.
    void draw(const std::vector<world::visual>& scene, const camera_view& view, cv::Mat& out);
    /// The OpenGL part of draw(), finished but not read back.
    void draw_gl(const std::vector<world::visual>& scene, const camera_view& view);
    /// Whether visuals wholly outside a view are skipped (on unless turned off: tests compare)
    void set_culling(bool on) { culling_ = on; }
    /// Visuals skipped so far for lying outside their view.
    std::size_t culled() const { return culled_; }

private:
    /// Sets the state that is the same for every frame, once per context.
    static void set_fixed_state();
    /// Sets the projection, the view and the light; returns the frustum it set.
    view_frustum set_camera(const camera_view& view);
    void draw_visual(const world::visual& v, const view_frustum& frustum);
    unsigned mesh_list(const std::shared_ptr<const world::triangle_mesh>& m);
    unsigned texture(const std::string& file);

    std::unique_ptr<frame_buffers> buffers_;
    unsigned box_ = 0, cylinder_ = 0, sphere_ = 0, floor_ = 0, floor_texture_ = 0;
    /// keyed by the meshes themselves, kept alive: a mesh freed with its trial could leave its
    /// address to another one, which would be drawn with the old one's list
    std::map<std::shared_ptr<const world::triangle_mesh>, unsigned> meshes_;
    std::map<std::string, unsigned> textures_;
    visual_bounds bounds_;
    bool culling_ = true;
    std::size_t culled_ = 0;
};

}  // namespace neuroloop::render
