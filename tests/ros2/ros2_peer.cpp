// A ROS 2 node's view of a running trial, written against Cyclone DDS alone (a separate process,
// as a ROS 2 node on rmw_cyclonedds would be), for tests/ros2:
//   ros2_peer listen DOMAIN SECONDS ROBOT OUT [CAMERA]
//                                                 what /clock, /ROBOT/joint_states and /tf carry,
//                                                 as rows of OUT, and the serialized bytes of the
//                                                 first sample of each; with CAMERA, its
//                                                 image_raw and camera_info too, and its last
//                                                 image as OUT.ppm
//   ros2_peer command DOMAIN SECONDS ROBOT J=V..  publishes /ROBOT/joint_commands at 50 Hz: the
//                                                 named joints at V, the others where the first
//                                                 joint_states put them
//   ros2_peer flood DOMAIN SECONDS ROBOT          commands as fast as it can, every third of the
//                                                 wrong length and every third with a NaN
//   ros2_peer images DOMAIN SECONDS TOPIC W H     publishes a fixed W x H rgb8 picture (pixel
//                                                 (x, y, c) = (7x + 13y + 50c) mod 256) on TOPIC at
//                                                 30 Hz, every fourth at the wrong size
//   ros2_peer snake DOMAIN SECONDS                the NeuroSnake's eyes outside the simulation,
//                                                 for snake_pursuit_external.yaml: it turns its
//                                                 eyes (eye_version) toward /snake/joint_commands
//                                                 with a 30 ms lag, publishes their joint state
//                                                 at 100 Hz, and draws its left eye's view, the
//                                                 green ball (at /world/ball/pos/y) before the
//                                                 blue screen, at 60 Hz
//   ros2_peer discover DOMAIN SECONDS OUT         the trial's DDS writers and readers: topic,
//                                                 type and QoS, as discovery announces them
#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "ros_qos.hpp"
#include "rosgraph_msgs.h"
#include "sensor_msgs.h"
#include "std_msgs.h"
#include "tf2_msgs.h"

namespace {
using clock_type = std::chrono::steady_clock;

using neuroloop::ros2::ros_default_qos;

dds_entity_t reader(dds_entity_t pp, const dds_topic_descriptor_t* d, const std::string& topic, int32_t depth) {
    const dds_entity_t t = dds_create_topic(pp, d, ("rt" + topic).c_str(), nullptr, nullptr);
    dds_qos_t* q = ros_default_qos(depth);
    const dds_entity_t r = dds_create_reader(pp, t, q, nullptr);
    dds_delete_qos(q);
    return r;
}

/// The first sample's serialized bytes (encapsulation header included), as hex; "" while none came.
std::string first_bytes(dds_entity_t raw) {
    ddsi_serdata* sd = nullptr;
    dds_sample_info_t info;
    if (dds_takecdr(raw, &sd, 1, &info, DDS_ANY_STATE) != 1) return "";
    const auto size = ddsi_serdata_size(sd);
    std::vector<unsigned char> bytes(size);
    ddsi_serdata_to_ser(sd, 0, size, bytes.data());
    ddsi_serdata_unref(sd);
    std::string hex;
    char b[3];
    for (auto x : bytes) std::snprintf(b, sizeof b, "%02x", x), hex += b;
    return hex;
}

std::int64_t ns(const builtin_interfaces_msg_dds__Time_& t) { return static_cast<std::int64_t>(t.sec) * 1000000000 + t.nanosec; }

int listen(dds_entity_t pp, double seconds, const std::string& robot, const char* out_path, const char* camera) {
    const auto clock = reader(pp, &rosgraph_msgs_msg_dds__Clock__desc, "/clock", 1000);
    const auto clock_raw = reader(pp, &rosgraph_msgs_msg_dds__Clock__desc, "/clock", 1);
    const auto states = reader(pp, &sensor_msgs_msg_dds__JointState__desc, "/" + robot + "/joint_states", 1000);
    const auto states_raw = reader(pp, &sensor_msgs_msg_dds__JointState__desc, "/" + robot + "/joint_states", 1);
    const auto tf = reader(pp, &tf2_msgs_msg_dds__TFMessage__desc, "/tf", 1000);
    const auto imu = reader(pp, &sensor_msgs_msg_dds__Imu__desc, "/" + robot + "/imu", 1000);
    const auto images = camera ? reader(pp, &sensor_msgs_msg_dds__Image__desc, std::string("/") + camera + "/image_raw", 100) : 0;
    const auto infos_r = camera ? reader(pp, &sensor_msgs_msg_dds__CameraInfo__desc, std::string("/") + camera + "/camera_info", 100) : 0;
    FILE* out = std::fopen(out_path, "w");
    if (!out) return 1;
    std::string clock_hex, states_hex;
    std::vector<unsigned char> last_image;
    std::uint32_t last_w = 0, last_h = 0;
    const auto end = clock_type::now() + std::chrono::duration<double>(seconds);
    void* samples[64] = {};
    dds_sample_info_t infos[64];
    while (clock_type::now() < end) {
        for (int n; (n = dds_take(clock, samples, infos, 64, 64)) > 0; dds_return_loan(clock, samples, n))
            for (int k = 0; k < n; ++k)
                if (infos[k].valid_data) std::fprintf(out, "clock,%lld\n", static_cast<long long>(ns(static_cast<rosgraph_msgs_msg_dds__Clock_*>(samples[k])->clock)));
        for (int n; (n = dds_take(states, samples, infos, 64, 64)) > 0; dds_return_loan(states, samples, n))
            for (int k = 0; k < n; ++k) {
                if (!infos[k].valid_data) continue;
                const auto& m = *static_cast<sensor_msgs_msg_dds__JointState_*>(samples[k]);
                std::fprintf(out, "joint_states,%lld", static_cast<long long>(ns(m.header.stamp)));
                for (uint32_t j = 0; j < m.name._length; ++j) std::fprintf(out, ",%s=%.17g=%.17g", m.name._buffer[j], m.position._buffer[j], m.velocity._buffer[j]);
                std::fprintf(out, "\n");
            }
        for (int n; (n = dds_take(tf, samples, infos, 64, 64)) > 0; dds_return_loan(tf, samples, n))
            for (int k = 0; k < n; ++k) {
                if (!infos[k].valid_data) continue;
                const auto& m = *static_cast<tf2_msgs_msg_dds__TFMessage_*>(samples[k]);
                if (!m.transforms._length) continue;
                const auto& t0 = m.transforms._buffer[0];
                std::fprintf(out, "tf,%lld,%u,%s,%s,%.17g,%.17g,%.17g\n", static_cast<long long>(ns(t0.header.stamp)), m.transforms._length, t0.header.frame_id,
                             t0.child_frame_id, t0.transform.translation.x, t0.transform.translation.y, t0.transform.translation.z);
            }
        for (int n; (n = dds_take(imu, samples, infos, 64, 64)) > 0; dds_return_loan(imu, samples, n))
            for (int k = 0; k < n; ++k) {
                if (!infos[k].valid_data) continue;
                const auto& m = *static_cast<sensor_msgs_msg_dds__Imu_*>(samples[k]);
                std::fprintf(out, "imu,%lld,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", static_cast<long long>(ns(m.header.stamp)), m.header.frame_id, m.orientation.x,
                             m.orientation.y, m.orientation.z, m.orientation.w, m.angular_velocity.z, m.linear_acceleration.z);
            }
        if (camera) {
            for (int n; (n = dds_take(images, samples, infos, 64, 64)) > 0; dds_return_loan(images, samples, n))
                for (int k = 0; k < n; ++k) {
                    if (!infos[k].valid_data) continue;
                    const auto& m = *static_cast<sensor_msgs_msg_dds__Image_*>(samples[k]);
                    std::fprintf(out, "image,%lld,%u,%u,%s,%u,%s\n", static_cast<long long>(ns(m.header.stamp)), m.width, m.height, m.encoding, m.step, m.header.frame_id);
                    last_image.assign(m.data._buffer, m.data._buffer + m.data._length), last_w = m.width, last_h = m.height;
                }
            for (int n; (n = dds_take(infos_r, samples, infos, 64, 64)) > 0; dds_return_loan(infos_r, samples, n))
                for (int k = 0; k < n; ++k) {
                    if (!infos[k].valid_data) continue;
                    const auto& m = *static_cast<sensor_msgs_msg_dds__CameraInfo_*>(samples[k]);
                    std::fprintf(out, "camera_info,%lld,%u,%u,%.17g,%.17g,%.17g\n", static_cast<long long>(ns(m.header.stamp)), m.width, m.height, m.k[0], m.k[2], m.k[5]);
                }
        }
        if (clock_hex.empty()) clock_hex = first_bytes(clock_raw);
        if (states_hex.empty()) states_hex = first_bytes(states_raw);
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    std::fprintf(out, "bytes,clock,%s\nbytes,joint_states,%s\n", clock_hex.c_str(), states_hex.c_str());
    std::fclose(out);
    if (!last_image.empty()) {
        FILE* ppm = std::fopen((std::string(out_path) + ".ppm").c_str(), "wb");
        std::fprintf(ppm, "P6\n%u %u\n255\n", last_w, last_h);
        std::fwrite(last_image.data(), 1, last_image.size(), ppm);
        std::fclose(ppm);
    }
    return 0;
}

/// The joint names and positions of the first joint_states message, waiting for it.
bool first_state(dds_entity_t pp, const std::string& robot, std::vector<std::string>& names, std::vector<double>& q) {
    const auto states = reader(pp, &sensor_msgs_msg_dds__JointState__desc, "/" + robot + "/joint_states", 10);
    const auto end = clock_type::now() + std::chrono::seconds(20);
    void* samples[1] = {};
    dds_sample_info_t info;
    while (clock_type::now() < end) {
        if (dds_take(states, samples, &info, 1, 1) == 1) {
            const auto& m = *static_cast<sensor_msgs_msg_dds__JointState_*>(samples[0]);
            for (uint32_t j = 0; j < m.name._length; ++j) names.emplace_back(m.name._buffer[j]), q.push_back(m.position._buffer[j]);
            dds_return_loan(states, samples, 1);
            return info.valid_data;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
}

int command(dds_entity_t pp, double seconds, const std::string& robot, int argc, char** argv, bool flood) {
    std::vector<std::string> names;
    std::vector<double> q;
    if (!first_state(pp, robot, names, q)) return std::fprintf(stderr, "no joint_states from %s\n", robot.c_str()), 1;
    for (int i = 0; i < argc; ++i) {
        const std::string a = argv[i];
        const auto eq = a.find('=');
        bool found = false;
        for (std::size_t j = 0; j < names.size(); ++j)
            if (names[j] == a.substr(0, eq)) q[j] = std::atof(a.c_str() + eq + 1), found = true;
        if (!found) return std::fprintf(stderr, "no joint %s\n", a.c_str()), 1;
    }
    const auto t = dds_create_topic(pp, &std_msgs_msg_dds__Float64MultiArray__desc, ("rt/" + robot + "/joint_commands").c_str(), nullptr, nullptr);
    dds_qos_t* qos = ros_default_qos(10);
    const auto w = dds_create_writer(pp, t, qos, nullptr);
    dds_delete_qos(qos);
    // wait for the trial's reader, as `ros2 topic pub` does before its first message
    for (uint32_t st = 0; !(st & DDS_PUBLICATION_MATCHED_STATUS);) dds_get_status_changes(w, &st), std::this_thread::sleep_for(std::chrono::milliseconds(5));
    const auto end = clock_type::now() + std::chrono::duration<double>(seconds);
    long sent = 0;
    std::vector<double> data = q;
    while (clock_type::now() < end) {
        data = q;
        if (flood && sent % 3 == 1) data.pop_back();
        if (flood && sent % 3 == 2) data[0] = std::nan("");
        std_msgs_msg_dds__Float64MultiArray_ m{};
        m.data = {static_cast<uint32_t>(data.size()), static_cast<uint32_t>(data.size()), data.data(), false};
        dds_write(w, &m);
        ++sent;
        if (!flood) std::this_thread::sleep_for(std::chrono::milliseconds(20));
        else if (sent % 10 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));  // about 10 kHz
    }
    std::printf("sent %ld\n", sent);
    return 0;
}
}  // namespace

/// The trial's writers and readers as DDS discovery announces them: topic, type and QoS.
int discover(dds_entity_t pp, double seconds, const char* out_path) {
    FILE* out = std::fopen(out_path, "w");
    if (!out) return 1;
    std::map<std::string, std::string> seen;
    const auto end = clock_type::now() + std::chrono::duration<double>(seconds);
    for (const dds_entity_t kind : {DDS_BUILTIN_TOPIC_DCPSPUBLICATION, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION}) {
        const auto r = dds_create_reader(pp, kind, nullptr, nullptr);
        while (clock_type::now() < end) {
            void* samples[16] = {};
            dds_sample_info_t infos[16];
            const int n = dds_take(r, samples, infos, 16, 16);
            for (int k = 0; k < n; ++k) {
                if (!infos[k].valid_data) continue;
                const auto& e = *static_cast<dds_builtintopic_endpoint_t*>(samples[k]);
                dds_reliability_kind_t rel;
                dds_durability_kind_t dur;
                dds_history_kind_t hist;
                int32_t depth = 0;
                dds_duration_t blocking;
                dds_qget_reliability(e.qos, &rel, &blocking);
                dds_qget_durability(e.qos, &dur);
                dds_qget_history(e.qos, &hist, &depth);
                const std::string row = std::string(kind == DDS_BUILTIN_TOPIC_DCPSPUBLICATION ? "writer" : "reader") + "," + e.topic_name + "," + e.type_name + "," +
                                        (rel == DDS_RELIABILITY_RELIABLE ? "reliable" : "best_effort") + "," + (dur == DDS_DURABILITY_VOLATILE ? "volatile" : "other") + "," +
                                        (hist == DDS_HISTORY_KEEP_LAST ? "keep_last" : "keep_all") + "," + std::to_string(depth);
                if (!seen.count(row)) seen[row] = row, std::fprintf(out, "%s\n", row.c_str());
            }
            if (n > 0) dds_return_loan(r, samples, n);
            if (kind == DDS_BUILTIN_TOPIC_DCPSPUBLICATION && clock_type::now() > end - std::chrono::duration<double>(seconds / 2)) break;
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
    }
    std::fclose(out);
    return 0;
}

int images(dds_entity_t pp, double seconds, const std::string& topic, std::uint32_t w, std::uint32_t h) {
    const auto t = dds_create_topic(pp, &sensor_msgs_msg_dds__Image__desc, ("rt" + topic).c_str(), nullptr, nullptr);
    dds_qos_t* qos = ros_default_qos(10);
    const auto wr = dds_create_writer(pp, t, qos, nullptr);
    dds_delete_qos(qos);
    for (uint32_t st = 0; !(st & DDS_PUBLICATION_MATCHED_STATUS);) dds_get_status_changes(wr, &st), std::this_thread::sleep_for(std::chrono::milliseconds(5));
    std::vector<unsigned char> good(3 * w * h), bad(3 * (w + 1) * h, 255);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x)
            for (uint32_t c = 0; c < 3; ++c) good[3 * (y * w + x) + c] = static_cast<unsigned char>((7 * x + 13 * y + 50 * c) % 256);
    const auto end = clock_type::now() + std::chrono::duration<double>(seconds);
    long sent = 0;
    while (clock_type::now() < end) {
        const bool wrong = sent % 4 == 3;
        sensor_msgs_msg_dds__Image_ m{};
        m.header.frame_id = const_cast<char*>("peer_camera");
        m.width = wrong ? w + 1 : w, m.height = h;
        m.encoding = const_cast<char*>("rgb8");
        m.step = 3 * m.width;
        auto& data = wrong ? bad : good;
        m.data = {static_cast<uint32_t>(data.size()), static_cast<uint32_t>(data.size()), data.data(), false};
        dds_write(wr, &m);
        ++sent;
        std::this_thread::sleep_for(std::chrono::milliseconds(33));
    }
    std::printf("sent %ld\n", sent);
    return 0;
}

int snake(dds_entity_t pp, double seconds) {
    const auto commands = reader(pp, &std_msgs_msg_dds__Float64MultiArray__desc, "/snake/joint_commands", 10);
    const auto ball = reader(pp, &std_msgs_msg_dds__Float64__desc, "/world/ball/pos/y", 10);
    const auto st = dds_create_topic(pp, &sensor_msgs_msg_dds__JointState__desc, "rt/snake/joint_states", nullptr, nullptr);
    const auto it = dds_create_topic(pp, &sensor_msgs_msg_dds__Image__desc, "rt/snake/eye_left/image_raw", nullptr, nullptr);
    dds_qos_t* qos = ros_default_qos(10);
    const auto states = dds_create_writer(pp, st, qos, nullptr), images = dds_create_writer(pp, it, qos, nullptr);
    dds_delete_qos(qos);
    constexpr std::uint32_t w = 320, h = 240;
    const double f = 160 / std::tan(M_PI / 6), radius = f * 0.06 / 1.963;
    std::vector<unsigned char> img(3 * w * h);
    double q = 0, v = 0, target = 0, ball_y = 0.015;
    const auto t0 = clock_type::now();
    auto next_state = t0, next_image = t0;
    auto last = t0;
    char name[] = "eye_version";
    char* names[] = {name};
    while (clock_type::now() - t0 < std::chrono::duration<double>(seconds)) {
        void* samples[8] = {};
        dds_sample_info_t infos[8];
        for (int n; (n = dds_take(commands, samples, infos, 8, 8)) > 0; dds_return_loan(commands, samples, n))
            for (int k = 0; k < n; ++k)
                if (infos[k].valid_data && static_cast<std_msgs_msg_dds__Float64MultiArray_*>(samples[k])->data._length == 1)
                    target = static_cast<std_msgs_msg_dds__Float64MultiArray_*>(samples[k])->data._buffer[0];
        for (int n; (n = dds_take(ball, samples, infos, 8, 8)) > 0; dds_return_loan(ball, samples, n))
            for (int k = 0; k < n; ++k)
                if (infos[k].valid_data) ball_y = static_cast<std_msgs_msg_dds__Float64_*>(samples[k])->data;
        const auto now = clock_type::now();
        const double dt = std::chrono::duration<double>(now - last).count();
        last = now;
        const double q0 = q;
        q += (target - q) * (1 - std::exp(-dt / 0.03));
        v = dt > 0 ? (q - q0) / dt : 0;
        if (now >= next_state) {
            next_state += std::chrono::milliseconds(10);
            sensor_msgs_msg_dds__JointState_ m{};
            m.header.frame_id = const_cast<char*>("");
            m.name = {1, 1, names, false};
            m.position = {1, 1, &q, false};
            m.velocity = {1, 1, &v, false};
            dds_write(states, &m);
        }
        if (now >= next_image) {
            next_image += std::chrono::microseconds(16667);
            // the ball left of the eye's axis (y > 0) is left in the picture
            const double rel = std::atan((ball_y - 0.015) / 1.963) - q, cx = (w - 1) / 2.0 - f * std::tan(rel), cy = (h - 1) / 2.0;
            for (std::uint32_t y = 0; y < h; ++y)
                for (std::uint32_t x = 0; x < w; ++x) {
                    const bool in = (x - cx) * (x - cx) + (y - cy) * (y - cy) <= radius * radius;
                    unsigned char* px = &img[3 * (y * w + x)];
                    px[0] = in ? 26 : 25, px[1] = in ? 204 : 51, px[2] = in ? 26 : 230;
                }
            sensor_msgs_msg_dds__Image_ m{};
            m.header.frame_id = const_cast<char*>("snake/camera_left");
            m.width = w, m.height = h, m.step = 3 * w;
            m.encoding = const_cast<char*>("rgb8");
            m.data = {static_cast<uint32_t>(img.size()), static_cast<uint32_t>(img.size()), img.data(), false};
            dds_write(images, &m);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return 0;
}

int main(int argc, char** argv) {
    if (argc < 4) return std::fprintf(stderr, "usage: ros2_peer listen|command|flood|images|snake|discover DOMAIN SECONDS ...\n"), 2;
    const std::string mode = argv[1];
    const dds_entity_t pp = dds_create_participant(static_cast<dds_domainid_t>(std::atoi(argv[2])), nullptr, nullptr);
    if (pp < 0) return std::fprintf(stderr, "no participant: %s\n", dds_strretcode(pp)), 1;
    const double seconds = std::atof(argv[3]);
    int r = 2;
    if (mode == "listen" && (argc == 6 || argc == 7)) r = listen(pp, seconds, argv[4], argv[5], argc == 7 ? argv[6] : nullptr);
    else if (mode == "command") r = command(pp, seconds, argv[4], argc - 5, argv + 5, false);
    else if (mode == "flood") r = command(pp, seconds, argv[4], 0, nullptr, true);
    else if (mode == "discover") r = discover(pp, seconds, argv[4]);
    else if (mode == "snake") r = snake(pp, seconds);
    else if (mode == "images" && argc == 7) r = images(pp, seconds, argv[4], static_cast<std::uint32_t>(std::atoi(argv[5])), static_cast<std::uint32_t>(std::atoi(argv[6])));
    dds_delete(pp);
    return r;
}
