# The dog with no motor program, its joints held where they start, on ROS 2: a peer process reads
# its clock and joint states and sends it joint commands (tests/ros2/test_ros2_bridge.py).
name: dog_ros2
duration_s: 6
trace_interval_ms: 10
world:
  physics: {step_ms: 0.5}
  robots:
    - name: dog
      urdf: ../../models/aibo/aibo.urdf
      xyz_m: [0, 0, 0.175]
      sensor_rate_hz: 100
      control: {type: position, kp: 50}
      touch: [body]
  objects:
    - {name: floor, kind: ground}
ros2: {domain_id: 0, rate_hz: 100}
cameras:
  - {name: nose, robot: dog, link: nose_camera, width: 64, height: 48, fov_deg: 60, rate_hz: 10}
