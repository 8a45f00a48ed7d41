// The DDS side of the ROS 2 bridge, on Eclipse Cyclone DDS, the DDS of ROS 2 Humble and Jazzy
// (rmw_cyclonedds). Topics and types are named as ROS 2 maps its own onto DDS: topic /x is the
// DDS topic rt/x, message pkg/msg/T the type pkg::msg::dds_::T_ (ros2/idl/), serialized as XCDR1;
// the QoS are the profiles ROS 2 nodes use for the same topics, so that `ros2 topic echo`, rviz2
// and `ros2 bag record` see them with their defaults.
#include <dds/dds.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "neuroloop/ros2/plugin_api.hpp"
#include "ros_qos.hpp"
#include "rosgraph_msgs.h"
#include "sensor_msgs.h"
#include "std_msgs.h"
#include "tf2_msgs.h"

namespace {

using neuroloop::ros2::ros_default_qos;

struct robot {
    std::string name;
    std::vector<std::string> joints, commanded, frames;
    std::vector<char*> joint_names;  ///< into `joints`, for the message's sequence
    dds_entity_t states = 0, tf = 0, commands = 0, imu = 0;
    std::vector<geometry_msgs_msg_dds__TransformStamped_> transforms;
};

struct camera {
    std::string frame;
    dds_entity_t image = 0, info = 0;
    sensor_msgs_msg_dds__CameraInfo_ calibration{};
    std::uint32_t width = 0, height = 0;
};

struct bridge {
    dds_entity_t participant = 0, clock = 0, tf = 0;
    std::string ns;
    std::vector<std::unique_ptr<robot>> robots;
    std::vector<std::unique_ptr<camera>> cameras;
    std::vector<dds_entity_t> image_inputs;
    struct external {
        std::vector<std::string> joints;
        dds_entity_t states = 0, commands = 0;
        std::vector<double> out, q, v;
    };
    std::vector<std::unique_ptr<external>> externals;
    std::vector<dds_entity_t> signals;
    neuroloop_ros2_counts counts;
    std::string world_frame = "world";
};

builtin_interfaces_msg_dds__Time_ ros_time(std::int64_t t_ns) {
    return {static_cast<int32_t>(t_ns / 1000000000), static_cast<uint32_t>(t_ns % 1000000000)};
}

dds_entity_t writer(dds_entity_t participant, const dds_topic_descriptor_t* type, const std::string& topic, int32_t depth) {
    const dds_entity_t t = dds_create_topic(participant, type, ("rt" + topic).c_str(), nullptr, nullptr);
    if (t < 0) return t;
    dds_qos_t* q = ros_default_qos(depth);
    const dds_entity_t w = dds_create_writer(participant, t, q, nullptr);
    dds_delete_qos(q);
    return w;
}

void* open(std::uint32_t domain_id, const char* ns, char* error, std::size_t error_size) {
    auto b = std::make_unique<bridge>();
    b->ns = ns ? ns : "";
    b->participant = dds_create_participant(domain_id, nullptr, nullptr);
    if (b->participant < 0) {
        std::snprintf(error, error_size, "cannot join DDS domain %u: %s", domain_id, dds_strretcode(b->participant));
        return nullptr;
    }
    // sim time for every node that sets use_sim_time; rclcpp reads it best effort, depth 1
    b->clock = writer(b->participant, &rosgraph_msgs_msg_dds__Clock__desc, "/clock", 1);
    // tf2_ros's dynamic broadcaster: reliable, volatile, depth 100
    b->tf = writer(b->participant, &tf2_msgs_msg_dds__TFMessage__desc, "/tf", 100);
    if (b->clock < 0 || b->tf < 0) {
        std::snprintf(error, error_size, "cannot create the /clock and /tf writers: %s", dds_strretcode(b->clock < 0 ? b->clock : b->tf));
        dds_delete(b->participant);
        return nullptr;
    }
    return b.release();
}

int add_robot(void* p, const char* name, const char* const* joints, std::size_t n_joints, const char* const* commanded, std::size_t n_commanded,
              const char* const* links, std::size_t n_links) {
    auto& b = *static_cast<bridge*>(p);
    auto r = std::make_unique<robot>();
    r->name = name;
    r->joints.assign(joints, joints + n_joints);
    r->commanded.assign(commanded, commanded + n_commanded);
    for (std::size_t i = 0; i < n_links; ++i) r->frames.push_back(r->name + "/" + links[i]);
    for (auto& j : r->joints) r->joint_names.push_back(j.data());
    const std::string base = b.ns + "/" + r->name;
    r->states = writer(b.participant, &sensor_msgs_msg_dds__JointState__desc, base + "/joint_states", 10);
    r->imu = writer(b.participant, &sensor_msgs_msg_dds__Imu__desc, base + "/imu", 10);
    if (!r->commanded.empty()) {
        // as ros2_control's forward command controllers take them: one value per joint, in order
        const dds_entity_t t = dds_create_topic(b.participant, &std_msgs_msg_dds__Float64MultiArray__desc, ("rt" + base + "/joint_commands").c_str(), nullptr, nullptr);
        dds_qos_t* q = ros_default_qos(10);
        r->commands = t < 0 ? t : dds_create_reader(b.participant, t, q, nullptr);
        dds_delete_qos(q);
    }
    if (r->states < 0 || r->commands < 0 || r->imu < 0) return -1;
    r->transforms.resize(r->frames.size());
    for (std::size_t i = 0; i < r->frames.size(); ++i) {
        auto& tf = r->transforms[i];
        tf = {};
        tf.header.frame_id = b.world_frame.data();
        tf.child_frame_id = r->frames[i].data();
    }
    b.robots.push_back(std::move(r));
    return static_cast<int>(b.robots.size() - 1);
}

int add_camera(void* p, const char* name, const char* frame, std::uint32_t width, std::uint32_t height, double f_px) {
    auto& b = *static_cast<bridge*>(p);
    auto c = std::make_unique<camera>();
    c->frame = frame, c->width = width, c->height = height;
    const std::string base = b.ns + "/" + name;
    // image_transport's raw topics, with rmw_qos_profile_default as image_transport publishes them
    c->image = writer(b.participant, &sensor_msgs_msg_dds__Image__desc, base + "/image_raw", 10);
    c->info = writer(b.participant, &sensor_msgs_msg_dds__CameraInfo__desc, base + "/camera_info", 10);
    if (c->image < 0 || c->info < 0) return -1;
    auto& k = c->calibration;
    k.header.frame_id = c->frame.data();
    k.width = width, k.height = height;
    k.distortion_model = const_cast<char*>("plumb_bob");
    k.d = {0, 0, nullptr, false};
    const double cx = (width - 1) / 2.0, cy = (height - 1) / 2.0;
    const double K[9] = {f_px, 0, cx, 0, f_px, cy, 0, 0, 1}, R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, P[12] = {f_px, 0, cx, 0, 0, f_px, cy, 0, 0, 0, 1, 0};
    std::copy(K, K + 9, k.k), std::copy(R, R + 9, k.r), std::copy(P, P + 12, k.p);
    b.cameras.push_back(std::move(c));
    return static_cast<int>(b.cameras.size() - 1);
}

void publish_image(void* p, int i, std::int64_t t_ns, const unsigned char* rgb) {
    auto& b = *static_cast<bridge*>(p);
    auto& c = *b.cameras[static_cast<std::size_t>(i)];
    sensor_msgs_msg_dds__Image_ m{};
    m.header.stamp = ros_time(t_ns);
    m.header.frame_id = c.frame.data();
    m.height = c.height, m.width = c.width;
    m.encoding = const_cast<char*>("rgb8");
    m.is_bigendian = 0;
    m.step = 3 * c.width;
    const uint32_t n = m.step * c.height;
    m.data = {n, n, const_cast<unsigned char*>(rgb), false};
    if (dds_write(c.image, &m) == DDS_RETCODE_OK) ++b.counts.published;
    c.calibration.header.stamp = m.header.stamp;
    if (dds_write(c.info, &c.calibration) == DDS_RETCODE_OK) ++b.counts.published;
}

void publish_clock(void* p, std::int64_t t_ns) {
    auto& b = *static_cast<bridge*>(p);
    rosgraph_msgs_msg_dds__Clock_ c{ros_time(t_ns)};
    if (dds_write(b.clock, &c) == DDS_RETCODE_OK) ++b.counts.published;
}

void publish_joint_state(void* p, int i, std::int64_t t_ns, const double* q, const double* v, const double* effort) {
    auto& b = *static_cast<bridge*>(p);
    auto& r = *b.robots[static_cast<std::size_t>(i)];
    const auto n = static_cast<uint32_t>(r.joints.size());
    sensor_msgs_msg_dds__JointState_ s{};
    s.header.stamp = ros_time(t_ns);
    s.header.frame_id = const_cast<char*>("");
    s.name = {n, n, r.joint_names.data(), false};
    s.position = {n, n, const_cast<double*>(q), false};
    s.velocity = {n, n, const_cast<double*>(v), false};
    // no effort where the run measures none: ROS 2 allows the empty array
    const uint32_t ne = effort ? n : 0;
    s.effort = {ne, ne, const_cast<double*>(effort), false};
    if (dds_write(r.states, &s) == DDS_RETCODE_OK) ++b.counts.published;
}

void publish_imu(void* p, int i, std::int64_t t_ns, const double* x) {
    auto& b = *static_cast<bridge*>(p);
    auto& r = *b.robots[static_cast<std::size_t>(i)];
    sensor_msgs_msg_dds__Imu_ m{};
    m.header.stamp = ros_time(t_ns);
    m.header.frame_id = r.frames.empty() ? const_cast<char*>("") : r.frames.front().data();
    m.orientation = {x[0], x[1], x[2], x[3]};
    m.angular_velocity = {x[4], x[5], x[6]};
    m.linear_acceleration = {x[7], x[8], x[9]};
    // all zeros: covariances not known, as sensor_msgs/Imu defines it
    if (dds_write(r.imu, &m) == DDS_RETCODE_OK) ++b.counts.published;
}

void publish_tf(void* p, int i, std::int64_t t_ns, const double* poses) {
    auto& b = *static_cast<bridge*>(p);
    auto& r = *b.robots[static_cast<std::size_t>(i)];
    for (std::size_t k = 0; k < r.transforms.size(); ++k) {
        auto& tf = r.transforms[k];
        const double* x = poses + 7 * k;
        tf.header.stamp = ros_time(t_ns);
        tf.transform.translation = {x[0], x[1], x[2]};
        tf.transform.rotation = {x[3], x[4], x[5], x[6]};
    }
    const auto n = static_cast<uint32_t>(r.transforms.size());
    tf2_msgs_msg_dds__TFMessage_ m{{n, n, r.transforms.data(), false}};
    if (dds_write(b.tf, &m) == DDS_RETCODE_OK) ++b.counts.published;
}

int add_image_input(void* p, const char* topic) {
    auto& b = *static_cast<bridge*>(p);
    const std::string name = topic[0] == '/' ? topic : b.ns + "/" + topic;
    const dds_entity_t t = dds_create_topic(b.participant, &sensor_msgs_msg_dds__Image__desc, ("rt" + name).c_str(), nullptr, nullptr);
    if (t < 0) return -1;
    // what image_transport's raw subscribers ask for; a best-effort camera driver is matched too only with a best-effort reader
    dds_qos_t* q = ros_default_qos(2);
    const dds_entity_t r = dds_create_reader(b.participant, t, q, nullptr);
    dds_delete_qos(q);
    if (r < 0) return -1;
    b.image_inputs.push_back(r);
    return static_cast<int>(b.image_inputs.size() - 1);
}

int take_image(void* p, int i, std::uint32_t width, std::uint32_t height, unsigned char* out, std::int64_t* stamp_ns) {
    auto& b = *static_cast<bridge*>(p);
    const dds_entity_t r = b.image_inputs[static_cast<std::size_t>(i)];
    constexpr int batch = 4;
    void* samples[batch] = {};
    dds_sample_info_t infos[batch];
    int got = 0;
    for (;;) {
        const dds_return_t n = dds_take(r, samples, infos, batch, batch);
        if (n <= 0) break;
        for (int k = n - 1; k >= 0 && !got; --k) {  // the newest valid one
            if (!infos[k].valid_data) continue;
            const auto& m = *static_cast<const sensor_msgs_msg_dds__Image_*>(samples[k]);
            const std::string enc = m.encoding ? m.encoding : "";
            const bool ok = m.width == width && m.height == height && (enc == "rgb8" || enc == "bgr8") && m.step >= 3 * width &&
                            static_cast<std::uint64_t>(m.data._length) >= static_cast<std::uint64_t>(m.step) * height;
            if (!ok) {
                ++b.counts.images_dropped;
                continue;
            }
            for (std::uint32_t y = 0; y < height; ++y) {
                const unsigned char* row = m.data._buffer + static_cast<std::size_t>(y) * m.step;
                unsigned char* dst = out + static_cast<std::size_t>(y) * 3 * width;
                if (enc == "rgb8") std::copy(row, row + 3 * width, dst);
                else
                    for (std::uint32_t x = 0; x < width; ++x) dst[3 * x] = row[3 * x + 2], dst[3 * x + 1] = row[3 * x + 1], dst[3 * x + 2] = row[3 * x];
            }
            *stamp_ns = static_cast<std::int64_t>(m.header.stamp.sec) * 1000000000 + m.header.stamp.nanosec;
            got = 1;
        }
        dds_return_loan(r, samples, n);
        if (n < batch) break;
    }
    b.counts.images_taken += static_cast<std::uint64_t>(got);
    return got;
}

int add_external_robot(void* p, const char* name, const char* const* joints, std::size_t n_joints) {
    auto& b = *static_cast<bridge*>(p);
    auto e = std::make_unique<bridge::external>();
    e->joints.assign(joints, joints + n_joints);
    e->out.resize(n_joints), e->q.resize(n_joints), e->v.resize(n_joints);
    const std::string base = b.ns + "/" + name;
    const dds_entity_t t = dds_create_topic(b.participant, &sensor_msgs_msg_dds__JointState__desc, ("rt" + base + "/joint_states").c_str(), nullptr, nullptr);
    dds_qos_t* q = ros_default_qos(10);
    e->states = t < 0 ? t : dds_create_reader(b.participant, t, q, nullptr);
    dds_delete_qos(q);
    e->commands = writer(b.participant, &std_msgs_msg_dds__Float64MultiArray__desc, base + "/joint_commands", 10);
    if (e->states < 0 || e->commands < 0) return -1;
    b.externals.push_back(std::move(e));
    return static_cast<int>(b.externals.size() - 1);
}

int take_external_state(void* p, int i, double* q, double* v) {
    auto& b = *static_cast<bridge*>(p);
    auto& e = *b.externals[static_cast<std::size_t>(i)];
    constexpr int batch = 16;
    void* samples[batch] = {};
    dds_sample_info_t infos[batch];
    int got = 0;
    for (;;) {
        const dds_return_t n = dds_take(e.states, samples, infos, batch, batch);
        if (n <= 0) break;
        for (int k = 0; k < n; ++k) {
            if (!infos[k].valid_data) continue;
            const auto& m = *static_cast<const sensor_msgs_msg_dds__JointState_*>(samples[k]);
            // by name, as joint_states come in any order; velocities are optional in ROS 2. Into
            // scratch first: a message missing a joint must not overwrite a good one's values
            bool ok = true;
            for (std::size_t j = 0; ok && j < e.joints.size(); ++j) {
                ok = false;
                for (uint32_t x = 0; x < m.name._length && x < m.position._length; ++x)
                    if (e.joints[j] == m.name._buffer[x] && std::isfinite(m.position._buffer[x])) {
                        e.q[j] = m.position._buffer[x];
                        e.v[j] = x < m.velocity._length && std::isfinite(m.velocity._buffer[x]) ? m.velocity._buffer[x] : 0;
                        ok = true;
                    }
            }
            if (!ok) {
                ++b.counts.states_dropped;
                continue;
            }
            std::copy(e.q.begin(), e.q.end(), q), std::copy(e.v.begin(), e.v.end(), v);
            got = 1;
        }
        dds_return_loan(e.states, samples, n);
        if (n < batch) break;
    }
    b.counts.states_taken += static_cast<std::uint64_t>(got);
    return got;
}

void publish_external_commands(void* p, int i, std::int64_t, const double* commands) {
    auto& b = *static_cast<bridge*>(p);
    auto& e = *b.externals[static_cast<std::size_t>(i)];
    std::copy(commands, commands + e.out.size(), e.out.begin());
    const auto n = static_cast<uint32_t>(e.out.size());
    std_msgs_msg_dds__Float64MultiArray_ m{};
    m.data = {n, n, e.out.data(), false};
    if (dds_write(e.commands, &m) == DDS_RETCODE_OK) ++b.counts.published;
}

int add_signal(void* p, const char* topic) {
    auto& b = *static_cast<bridge*>(p);
    const dds_entity_t w = writer(b.participant, &std_msgs_msg_dds__Float64__desc, b.ns + topic, 10);
    if (w < 0) return -1;
    b.signals.push_back(w);
    return static_cast<int>(b.signals.size() - 1);
}

void publish_signal(void* p, int i, double value) {
    auto& b = *static_cast<bridge*>(p);
    std_msgs_msg_dds__Float64_ m{value};
    if (dds_write(b.signals[static_cast<std::size_t>(i)], &m) == DDS_RETCODE_OK) ++b.counts.published;
}

int take_commands(void* p, int i, double* out) {
    auto& b = *static_cast<bridge*>(p);
    auto& r = *b.robots[static_cast<std::size_t>(i)];
    if (r.commanded.empty()) return 0;
    constexpr int batch = 16;
    void* samples[batch] = {};
    dds_sample_info_t infos[batch];
    int got = 0;
    // everything that came since the last step: the newest valid one counts, the others are replaced
    for (;;) {
        const dds_return_t n = dds_take(r.commands, samples, infos, batch, batch);
        if (n <= 0) break;
        for (int k = 0; k < n; ++k) {
            if (!infos[k].valid_data) continue;
            const auto& m = *static_cast<const std_msgs_msg_dds__Float64MultiArray_*>(samples[k]);
            bool ok = m.data._length == r.commanded.size();
            for (uint32_t j = 0; ok && j < m.data._length; ++j) ok = std::isfinite(m.data._buffer[j]);
            if (!ok) {
                ++b.counts.commands_dropped;
                continue;
            }
            if (got) ++b.counts.commands_replaced;
            for (uint32_t j = 0; j < m.data._length; ++j) out[j] = m.data._buffer[j];
            got = 1;
        }
        dds_return_loan(r.commands, samples, n);
        if (n < batch) break;
    }
    b.counts.commands_taken += static_cast<std::uint64_t>(got);
    return got;
}

void counts(void* p, neuroloop_ros2_counts* out) { *out = static_cast<bridge*>(p)->counts; }

void close(void* p) {
    auto* b = static_cast<bridge*>(p);
    dds_delete(b->participant);
    delete b;
}

const neuroloop_ros2_api api = {neuroloop_ros2_api_version, open, add_robot, publish_clock, publish_joint_state, publish_tf, publish_imu, add_camera, publish_image, add_image_input, take_image,
                                  add_external_robot, take_external_state, publish_external_commands, add_signal, publish_signal, take_commands, counts, close};

}  // namespace

extern "C" __attribute__((visibility("default"))) const neuroloop_ros2_api* neuroloop_ros2(void) { return &api; }
