#pragma once
// The ROS 2 bridge's plugin (libneuroloop_ros2.so, ros2/plugin/): the DDS side of a scene's
// `ros2:` section, loaded with dlopen only by a trial that has one, so that no other run loads
// DDS. Its interface is C and plain data, so the plugin links nothing of the engine's: the loop
// gives it names and numbers, it gives back the joint commands it received.
#include <cstddef>
#include <cstdint>

extern "C" {

struct neuroloop_ros2_counts {
    std::uint64_t published = 0;         ///< samples written, all topics
    std::uint64_t commands_taken = 0;    ///< joint command messages applied
    std::uint64_t commands_dropped = 0;  ///< of the wrong length, or with a value that is not finite
    std::uint64_t commands_replaced = 0; ///< arrived within one loop step of a newer one
    std::uint64_t images_taken = 0, images_dropped = 0;  ///< from image topics cameras read
    std::uint64_t states_taken = 0, states_dropped = 0;  ///< an external robot's joint states (dropped: a joint missing or not finite)
};

struct neuroloop_ros2_api {
    int version;  ///< neuroloop_ros2_api_version
    /// A DDS participant on `domain_id`; topics are put under `ns` ("" or "/name"). Null, with
    /// `error` filled, when DDS cannot start.
    void* (*open)(std::uint32_t domain_id, const char* ns, char* error, std::size_t error_size);
    /// A robot: its joint states (`joints`), the joints it takes commands for (`commanded`, in the
    /// order a command's values come) and its links, whose poses /tf carries. Returns its index.
    int (*add_robot)(void* bridge, const char* robot, const char* const* joints, std::size_t n_joints, const char* const* commanded,
                     std::size_t n_commanded, const char* const* links, std::size_t n_links);
    void (*publish_clock)(void* bridge, std::int64_t t_ns);
    /// q, v, effort: one value per joint of add_robot's `joints`.
    void (*publish_joint_state)(void* bridge, int robot, std::int64_t t_ns, const double* q, const double* v, const double* effort);
    /// poses: x y z qx qy qz qw of each link, in the world frame.
    void (*publish_tf)(void* bridge, int robot, std::int64_t t_ns, const double* poses);
    /// imu: the robot's root link orientation (qx qy qz qw), angular velocity (x y z) and linear
    /// acceleration (x y z) in its own frame, as sensor_msgs/Imu on /<robot>/imu.
    void (*publish_imu)(void* bridge, int robot, std::int64_t t_ns, const double* imu);
    /// A camera: /<camera>/image_raw (sensor_msgs/Image, rgb8) and /<camera>/camera_info, whose
    /// pinhole model has focal length `f_px` and its centre in the middle; frame `frame`.
    int (*add_camera)(void* bridge, const char* camera, const char* frame, std::uint32_t width, std::uint32_t height, double f_px);
    /// rgb: height rows of width x 3 bytes.
    void (*publish_image)(void* bridge, int camera, std::int64_t t_ns, const unsigned char* rgb);
    /// A subscription to a sensor_msgs/Image topic, for a camera that reads it. Returns its index.
    int (*add_image_input)(void* bridge, const char* topic);
    /// The newest image since the last call, into the caller's `out` (width x height x 3 bytes,
    /// RGB); 0 when none came. An image of another size or encoding than rgb8 and bgr8, or whose
    /// data is shorter than its rows, is dropped and counted.
    int (*take_image)(void* bridge, int input, std::uint32_t width, std::uint32_t height, unsigned char* out, std::int64_t* stamp_ns);
    /// A robot outside the simulation: /<robot>/joint_states is read and /<robot>/joint_commands
    /// written, for `joints` in that order. Returns its index.
    int (*add_external_robot)(void* bridge, const char* robot, const char* const* joints, std::size_t n_joints);
    /// The newest joint states since the last call that name every joint, into q and v; 0 when none came.
    int (*take_external_state)(void* bridge, int robot, double* q, double* v);
    void (*publish_external_commands)(void* bridge, int robot, std::int64_t t_ns, const double* commands);
    /// A signal published as std_msgs/Float64 on `topic`. Returns its index.
    int (*add_signal)(void* bridge, const char* topic);
    void (*publish_signal)(void* bridge, int signal, double value);
    /// The newest valid command since the last call, one value per commanded joint, into `out`;
    /// 0 when none came.
    int (*take_commands)(void* bridge, int robot, double* out);
    void (*counts)(void* bridge, neuroloop_ros2_counts* out);
    void (*close)(void* bridge);
};

inline constexpr int neuroloop_ros2_api_version = 6;
/// The plugin's one exported symbol.
const neuroloop_ros2_api* neuroloop_ros2(void);
}
