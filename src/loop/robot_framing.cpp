#include "robot_framing.hpp"

#include <algorithm>
#include <cmath>

namespace neuroloop::loop {

namespace {
/// The shape's bounding box in its own frame.
Eigen::AlignedBox3d local_bounds(const world::shape& s) {
    Eigen::AlignedBox3d b;
    switch (s.kind) {
    case world::shape_kind::box: b.extend(-s.size / 2).extend(s.size / 2); break;
    case world::shape_kind::cylinder: b.extend(Eigen::Vector3d(-s.size[0], -s.size[0], -s.size[1] / 2)).extend(Eigen::Vector3d(s.size[0], s.size[0], s.size[1] / 2)); break;
    case world::shape_kind::sphere: b.extend(Eigen::Vector3d::Constant(-s.size[0])).extend(Eigen::Vector3d::Constant(s.size[0])); break;
    case world::shape_kind::mesh:
        if (s.mesh)
            for (const auto& p : s.mesh->positions) b.extend(p.cast<double>());
        break;
    }
    return b;
}
}  // namespace

robot_outline::robot_outline(const world::world& w, const std::string& robot) : robot_(robot) {
    const auto* m = w.robot_model_of(robot);
    if (!m) return;
    for (const auto& l : m->links) {
        std::vector<Eigen::Vector3d> corners;
        for (const auto& v : l.visuals) {
            const auto b = local_bounds(v);
            if (b.isEmpty()) continue;
            for (int c = 0; c < 8; ++c) corners.push_back(v.origin * b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
        }
        if (!corners.empty()) links_.emplace_back(l.name, std::move(corners));
    }
}

void robot_outline::corners(const world::world& w, std::vector<Eigen::Vector3d>& out) const {
    out.clear();
    for (const auto& [link, local] : links_) {
        const auto pose = w.link_pose(robot_, link);
        for (const auto& p : local) out.push_back(pose * p);
    }
}

std::optional<cv::Rect2d> projected_box(const render::camera_view& view, const std::vector<Eigen::Vector3d>& points) {
    const auto to_camera = view.pose.inverse();
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    for (const auto& p : points) {
        if ((to_camera * p).x() <= 1e-6) continue;
        const auto q = render::project(view, p);
        x0 = std::min(x0, q.x()), y0 = std::min(y0, q.y()), x1 = std::max(x1, q.x()), y1 = std::max(y1, q.y());
    }
    if (!(x1 >= x0)) return std::nullopt;
    return cv::Rect2d(x0, y0, x1 - x0, y1 - y0);
}

world::transform looking(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
    const Eigen::Vector3d x = (target - eye).normalized();
    Eigen::Vector3d y = Eigen::Vector3d::UnitZ().cross(x);
    if (y.norm() < 1e-9) y = Eigen::Vector3d::UnitY();  // looking straight up or down
    y.normalize();
    world::transform t = world::transform::Identity();
    t.linear().col(0) = x, t.linear().col(1) = y, t.linear().col(2) = x.cross(y);
    t.translation() = eye;
    return t;
}

render::camera_spec default_observer(const world::world& w) {
    render::camera_spec c;
    c.name = "observer";
    c.width = 640, c.height = 480, c.hfov_deg = 60, c.rate_hz = 25;
    const auto robots = w.robot_names();
    if (robots.empty()) return c;
    const auto& robot = robots.front();
    std::vector<Eigen::Vector3d> corners;
    robot_outline(w, robot).corners(w, corners);
    Eigen::AlignedBox3d box;
    for (const auto& p : corners) box.extend(p);
    if (box.isEmpty()) box.extend(w.link_pose(robot, w.robot_model_of(robot)->links.front().name).translation());
    const Eigen::Vector3d size = box.sizes(), centre = box.center();
    const auto* m = w.robot_model_of(robot);
    const Eigen::Vector3d forward = w.link_pose(robot, m->links[m->root].name).linear().col(0);
    const double heading = std::atan2(forward.y(), forward.x());
    const double flat = std::clamp(1 - size.z() / std::max({size.x(), size.y(), 1e-3}), 0.0, 1.0);
    const double elevation = (20 + 40 * flat) * M_PI / 180, azimuth = heading - (90 + 45 * flat) * M_PI / 180;
    const Eigen::Vector3d dir(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
    // the projected height falls about as 1/distance: a few corrections land it on the target
    constexpr double wanted = 0.4;
    render::camera_view view;
    view.width = c.width, view.height = c.height, view.hfov_rad = c.hfov_deg * M_PI / 180;
    double distance = 3 * std::max(size.norm(), 0.1);
    for (int i = 0; i < 4; ++i) {
        view.pose = looking(centre + distance * dir, centre);
        const auto b = projected_box(view, corners);
        if (!b || b->height <= 0) break;
        distance *= b->height / view.height / wanted;
    }
    const Eigen::Vector3d eye = centre + distance * dir;
    c.xyz_m = {eye.x(), eye.y(), eye.z()};
    c.look_at_m = {centre.x(), centre.y(), centre.z()};
    c.follow = robot;
    return c;
}

}  // namespace neuroloop::loop
