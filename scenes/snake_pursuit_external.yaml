# Seed 001's visual pursuit (snake_pursuit.yaml) with the NeuroSnake outside the simulation: the
# same brain and transfer functions drive a robot that publishes its eyes' joint state
# (/snake/joint_states, the joint eye_version) and its left eye's image
# (/snake/eye_left/image_raw) and takes /snake/joint_commands, as the real robot's ROS interface
# does. The ball still swings in the simulation, and goes out as /world/ball/pos/y for the robot's
# side to show it. Run it with --realtime beside the robot, or beside the peer that plays one:
#   build/tests/ros2_peer snake 0 40 & build/neuroloop run scenes/snake_pursuit_external.yaml --realtime
name: snake_pursuit_external
brain: ../brains/snake_pursuit.yaml
duration_s: 36.6
seed: 1
step_ms: 1
trace_interval_ms: 10
world:
  robots:
    - {name: snake, external: {joints: [eye_version]}}
  objects:
    - {name: ball, kind: oscillator, axis: y, amplitude_m: 0.638, offset_m: 0.015, frequencies_hz: [0.1, 0.2, 0.3], cycles_each: 2, xyz_m: [2.0, 0, 0.031], radius_m: 0.06}
cameras:
  # the robot's left eye, 320 x 240 at 60 Hz as in snake_pursuit.yaml, from its image topic
  - {name: eye_left, xyz_m: [0, 0, 0.031], look_at_m: [1, 0, 0.031], width: 320, height: 240, fov_deg: 60, rate_hz: 60, source: "ros2:/snake/eye_left/image_raw"}
sensors:
  - {name: target, kind: colour_blob, camera: eye_left}
video: false
ros2: {rate_hz: 100, signals: [world.ball.pos.y]}
transfer_functions:
  - {name: sigmoid, type: expression, rate_hz: 1000, expression: "1 / (1 + exp(-sense.target.angle_x_deg))", output: pursuit.r}
  - {name: eye_to_left, type: poisson_rate, rate_hz: 1000, population: poisson_left, signal: pursuit.r, gain_hz: 1000}
  - {name: eye_to_right, type: poisson_rate, rate_hz: 1000, population: poisson_right, signal: pursuit.r, gain_hz: -1000, offset_hz: 1000}
  - {name: motor_left, type: state_readout, rate_hz: 1000, population: integrator_left}
  - {name: motor_right, type: state_readout, rate_hz: 1000, population: integrator_right}
  - name: eye_command
    type: expression
    rate_hz: 1000
    expression: "world.snake.eye_version.angle + 0.02 * (brain.integrator_left.v - brain.integrator_right.v)"
    output: cmd.snake.eye_version
  # the measured quantities, in degrees: target as seen from the left eye, and the gaze
  - {name: target_angle, type: expression, rate_hz: 100, expression: "atan((world.ball.pos.y - 0.015) / 1.963) * 57.29578", output: pursuit.target_deg}
  - {name: eye_angle, type: expression, rate_hz: 100, expression: "world.snake.eye_version.angle * 57.29578", output: pursuit.eye_deg}
  # the second cycle of each frequency, after the first has settled the gaze
  - {name: pursuit_0.1hz, type: tracking, rate_hz: 100, target: pursuit.target_deg, response: pursuit.eye_deg, frequency_hz: 0.1, from_s: 10, to_s: 20}
  - {name: pursuit_0.2hz, type: tracking, rate_hz: 100, target: pursuit.target_deg, response: pursuit.eye_deg, frequency_hz: 0.2, from_s: 25, to_s: 30}
  - {name: pursuit_0.3hz, type: tracking, rate_hz: 100, target: pursuit.target_deg, response: pursuit.eye_deg, frequency_hz: 0.3, from_s: 33.333, to_s: 36.6}
