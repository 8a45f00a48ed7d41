#include "ros2_bridge.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "neuroloop/core/suggest.hpp"
#include "trial_parts.hpp"

namespace neuroloop::loop {

ros2_bridge::ros2_bridge(const scenario::ros2_spec& spec, trial_state& state) : rate_hz_(spec.rate_hz) {
    lib_ = ::dlopen(NEUROLOOP_ROS2_PLUGIN, RTLD_NOW | RTLD_LOCAL);
    if (!lib_) throw core::input_error(spec.loc, fmt::format("ROS 2 needs the bridge plugin, which did not load: {}", ::dlerror()), "a build with Cyclone DDS (tools/setup.sh installs cyclonedds-dev)");
    const auto entry = reinterpret_cast<const neuroloop_ros2_api* (*)()>(::dlsym(lib_, "neuroloop_ros2"));
    api_ = entry ? entry() : nullptr;
    if (!api_ || api_->version != neuroloop_ros2_api_version) {
        ::dlclose(lib_);
        throw core::input_error(spec.loc, "the ROS 2 bridge plugin is of another version", "the plugin built with this neuroloop");
    }
    char error[256] = {};
    bridge_ = api_->open(spec.domain_id, spec.ns.c_str(), error, sizeof error);
    if (!bridge_) {
        ::dlclose(lib_);
        throw core::input_error(spec.loc, fmt::format("ROS 2: {}", error), "a machine where DDS can open its sockets");
    }
    // a scene refused below must not leave a participant announcing its topics
    try {
        connect(spec, state);
    } catch (...) {
        api_->close(bridge_);
        ::dlclose(lib_);
        throw;
    }
}

void ros2_bridge::connect(const scenario::ros2_spec& spec, trial_state& state) {
    auto& p = state.engine();
    const auto who = p.bus.declare_component("ros2 bridge", spec.loc, spec.rate_hz);
    for (const auto& name : p.world.robot_names()) {
        const auto* m = p.world.robot_model_of(name);
        robot r;
        r.name = name;
        std::vector<std::string> joints, commanded;
        for (const auto& j : m->joints) {
            const auto angle = p.bus.find(fmt::format("world.{}.{}.angle", name, j.name));
            if (!j.actuated() || !angle) continue;
            joints.push_back(j.name);
            r.angle.push_back(*angle);
            r.velocity.push_back(*p.bus.find(fmt::format("world.{}.{}.velocity", name, j.name)));
            // a joint a motor program or transfer function drives keeps its driver: ROS 2 commands the others
            if (const auto cmd = p.bus.find(fmt::format("cmd.{}.{}", name, j.name)); cmd && !p.bus.writer(*cmd)) {
                commanded.push_back(j.name);
                r.command.push_back(p.bus.declare_output(fmt::format("cmd.{}.{}", name, j.name), who, p.bus.read(*cmd), spec.loc));
            }
        }
        for (const auto& l : m->links) r.links.push_back(l.name);
        for (const char* q : {"roll", "pitch", "yaw", "wx", "wy", "wz", "ax", "ay", "az"})
            if (const auto i = p.bus.find(fmt::format("world.{}.imu.{}", name, q))) r.imu.push_back(*i);
        if (r.imu.size() != 9) r.imu.clear();
        // touch sensors go out as signals: world.dog.head.touch on /world/dog/head/touch
        for (const auto& l : m->links)
            if (const auto touch = p.bus.find(fmt::format("world.{}.{}.touch", name, l.name))) {
                const int k = api_->add_signal(bridge_, fmt::format("/world/{}/{}/touch", name, l.name).c_str());
                if (k >= 0) signals_.emplace_back(*touch, k);
            }
        const auto cstrs = [](const std::vector<std::string>& v) {
            std::vector<const char*> out;
            for (const auto& s : v) out.push_back(s.c_str());
            return out;
        };
        const auto j = cstrs(joints), c = cstrs(commanded), l = cstrs(r.links);
        r.index = api_->add_robot(bridge_, name.c_str(), j.data(), j.size(), c.data(), c.size(), l.data(), l.size());
        if (r.index < 0) throw core::input_error(spec.loc, fmt::format("ROS 2: cannot create the topics of robot '{}'", name), "robot names that are ROS 2 names");
        r.q.resize(joints.size()), r.v.resize(joints.size()), r.poses.resize(7 * r.links.size()), r.received.resize(commanded.size());
        robots_.push_back(std::move(r));
    }
    for (const auto& [name, loc] : spec.signals) {
        const auto i = p.bus.find(name);
        if (!i) throw core::input_error(loc, fmt::format("no signal '{}' to publish{}", name, core::did_you_mean(name, p.bus.names())), "a signal of the scene (check --wiring lists them)");
        std::string topic = "/" + name;
        std::replace(topic.begin(), topic.end(), '.', '/');
        const int k = api_->add_signal(bridge_, topic.c_str());
        if (k < 0) throw core::input_error(loc, fmt::format("ROS 2: cannot publish '{}' as {}", name, topic), "a signal name of letters, digits, _ and .");
        p.bus.declare_input(name, who, 0, loc);
        signals_.emplace_back(*i, k);
    }
    for (const auto& e : p.world.external_robots()) {
        external_robot x;
        std::vector<const char*> names;
        for (const auto& j : e.joints) {
            names.push_back(j.c_str());
            x.angle.push_back(*p.bus.find(fmt::format("world.{}.{}.angle", e.name, j)));
            x.velocity.push_back(*p.bus.find(fmt::format("world.{}.{}.velocity", e.name, j)));
            x.command.push_back(*p.bus.find(fmt::format("cmd.{}.{}", e.name, j)));
        }
        x.index = api_->add_external_robot(bridge_, e.name.c_str(), names.data(), names.size());
        if (x.index < 0) throw core::input_error(e.loc, fmt::format("ROS 2: cannot create the topics of robot '{}'", e.name), "robot names that are ROS 2 names");
        x.q.resize(e.joints.size()), x.v.resize(e.joints.size()), x.cmd.resize(e.joints.size());
        externals_.push_back(std::move(x));
    }
    for (std::size_t i = 0; i < p.rig->size(); ++i) {
        const auto& c = p.rig->spec(i);
        if (c.source.starts_with(render::camera_spec::ros2_source_prefix)) {
            const std::string topic = c.source.substr(std::strlen(render::camera_spec::ros2_source_prefix));
            const int k = api_->add_image_input(bridge_, topic.c_str());
            if (k < 0) throw core::input_error(c.source_loc, fmt::format("ROS 2: cannot subscribe to '{}'", topic), "a ROS 2 topic name, such as /camera/image_raw");
            inputs_.push_back({p.rig->inbox(i), k, std::vector<unsigned char>(static_cast<std::size_t>(3 * c.width * c.height))});
        }
        // the robots' eyes and what sensors read (seed 000's eye stands beside the dog); not what is only filmed
        const bool sensed = std::any_of(p.sensors.begin(), p.sensors.end(), [&](const auto& s) { return s.first == i; });
        if (c.robot.empty() && !sensed) continue;
        p.rig->deliver_to_sensors(i);  // drawn, and delivered after its latency, even where no sensor reads it
        const double f_px = c.width / 2.0 / std::tan(c.hfov_deg * M_PI / 360);
        const std::string frame = c.robot.empty() ? c.name : fmt::format("{}/{}", c.robot, c.link);
        const int k = api_->add_camera(bridge_, c.name.c_str(), frame.c_str(), static_cast<std::uint32_t>(c.width),
                                       static_cast<std::uint32_t>(c.height), f_px);
        if (k < 0) throw core::input_error(spec.loc, fmt::format("ROS 2: cannot create the topics of camera '{}'", c.name), "camera names that are ROS 2 names");
        cameras_.push_back({i, k, cv::Mat(c.height, c.width, CV_8UC3)});
    }
}

ros2_bridge::~ros2_bridge() {
    if (bridge_) api_->close(bridge_);
    if (lib_) ::dlclose(lib_);
}

void ros2_bridge::between_steps(trial_state& state) {
    auto& p = state.engine();
    const core::tick t = p.world_until, step = p.model->step;
    // images and commands first: what came during the step reaches the next one
    for (auto& in : inputs_) {
        std::int64_t stamp_ns = 0;
        const auto size = in.inbox->size();
        if (api_->take_image(bridge_, in.index, static_cast<std::uint32_t>(size.width), static_cast<std::uint32_t>(size.height), in.rgb.data(), &stamp_ns))
            in.inbox->post_rgb(in.rgb.data(), static_cast<double>(stamp_ns) * 1e-9);
    }
    for (auto& x : externals_)
        if (api_->take_external_state(bridge_, x.index, x.q.data(), x.v.data()))
            for (std::size_t k = 0; k < x.angle.size(); ++k) p.bus.set(x.angle[k], x.q[k]), p.bus.set(x.velocity[k], x.v[k]);
    for (auto& r : robots_)
        if (!r.command.empty() && api_->take_commands(bridge_, r.index, r.received.data()))
            for (std::size_t k = 0; k < r.command.size(); ++k) p.bus.set(r.command[k], r.received[k]);
    // a frame as the sensors get it, stamped with when it was taken
    for (auto& c : cameras_)
        if (p.rig->delivered(c.rig_index)) {
            cv::cvtColor(p.rig->image(c.rig_index), c.rgb, cv::COLOR_BGR2RGB);
            api_->publish_image(bridge_, c.index, static_cast<std::int64_t>(p.rig->delivered_at(c.rig_index)) * 1000, c.rgb.data);
        }
    const auto frame_at = [&](core::tick u) { return std::floor(core::to_s(u) * rate_hz_ + 1e-9); };
    if (t != step && frame_at(t) == frame_at(t - step)) return;
    const std::int64_t t_ns = static_cast<std::int64_t>(t) * 1000;  // ticks are µs
    api_->publish_clock(bridge_, t_ns);
    for (const auto& [channel, k] : signals_) api_->publish_signal(bridge_, k, p.bus.read(channel));
    for (auto& x : externals_) {
        for (std::size_t k = 0; k < x.command.size(); ++k) x.cmd[k] = p.bus.read(x.command[k]);
        api_->publish_external_commands(bridge_, x.index, t_ns, x.cmd.data());
    }
    for (auto& r : robots_) {
        // what the world published at the end of this step: traces.csv's values for it
        for (std::size_t k = 0; k < r.angle.size(); ++k) r.q[k] = p.bus.read(r.angle[k]), r.v[k] = p.bus.read(r.velocity[k]);
        api_->publish_joint_state(bridge_, r.index, t_ns, r.q.data(), r.v.data(), nullptr);
        for (std::size_t k = 0; k < r.links.size(); ++k) {
            const auto pose = p.world.link_pose(r.name, r.links[k]);
            const Eigen::Quaterniond q(pose.rotation());
            const double x[7] = {pose.translation().x(), pose.translation().y(), pose.translation().z(), q.x(), q.y(), q.z(), q.w()};
            std::copy(x, x + 7, r.poses.begin() + static_cast<std::ptrdiff_t>(7 * k));
        }
        api_->publish_tf(bridge_, r.index, t_ns, r.poses.data());
        if (!r.imu.empty()) {
            // roll, pitch, yaw (ZYX), body rates and accelerations, in the root link's frame
            double x[9];
            for (std::size_t k = 0; k < 9; ++k) x[k] = p.bus.read(r.imu[k]);
            const Eigen::Quaterniond q = Eigen::AngleAxisd(x[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(x[1], Eigen::Vector3d::UnitY()) *
                                         Eigen::AngleAxisd(x[0], Eigen::Vector3d::UnitX());
            const double imu[10] = {q.x(), q.y(), q.z(), q.w(), x[3], x[4], x[5], x[6], x[7], x[8]};
            api_->publish_imu(bridge_, r.index, t_ns, imu);
        }
    }
}

neuroloop_ros2_counts ros2_bridge::counts() const {
    neuroloop_ros2_counts c;
    api_->counts(bridge_, &c);
    return c;
}

}  // namespace neuroloop::loop
