#include "view_frustum.hpp"

#include <algorithm>
#include <cmath>

namespace neuroloop::render {

bounding_sphere visual_bounds::of(const world::shape& s) {
    switch (s.kind) {
        // the box's picture sits just off its +x face, 0.501 of its depth out
        case world::shape_kind::box: return {Eigen::Vector3d::Zero(), 0.502 * s.size.norm()};
        case world::shape_kind::cylinder: return {Eigen::Vector3d::Zero(), std::hypot(s.size.x(), s.size.y() / 2)};
        case world::shape_kind::sphere: return {Eigen::Vector3d::Zero(), s.size.x()};
        case world::shape_kind::mesh: break;
    }
    auto [it, fresh] = meshes_.try_emplace(s.mesh);
    if (fresh && !s.mesh->positions.empty()) {
        Eigen::Vector3f lo = s.mesh->positions.front(), hi = lo;
        for (const auto& p : s.mesh->positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
        const Eigen::Vector3f centre = (lo + hi) / 2;
        float r = 0;
        for (const auto& p : s.mesh->positions) r = std::max(r, (p - centre).norm());
        it->second = {centre.cast<double>(), 1.0001 * static_cast<double>(r)};
    }
    return it->second;
}

view_frustum::view_frustum(const world::transform& eye_from_world, double right, double top, double near, double far)
    : eye_from_world_(eye_from_world), near_(near), far_(far), x_side_(Eigen::Vector2d(near, right).normalized()),
      y_side_(Eigen::Vector2d(near, top).normalized()) {}

bool view_frustum::misses(const Eigen::Vector3d& centre, double radius) const {
    const Eigen::Vector3d e = eye_from_world_ * centre;
    // a side plane through the eye holds the points with n·(|x|, z) = 0; the frustum is where it is negative
    return e.z() - radius > -near_ || -e.z() - radius > far_ || x_side_.dot(Eigen::Vector2d(std::abs(e.x()), e.z())) > radius ||
           y_side_.dot(Eigen::Vector2d(std::abs(e.y()), e.z())) > radius;
}

}  // namespace neuroloop::render
