# A Braitenberg vehicle with a PyNN brain, as NRP experiments have theirs: the NeuroSnake
# slithers toward a red screen it first sees off to its left. Robot→neuron: the red blob's angle
# in the head camera sets the rates of the two eyes' Poisson cells (40 ± 2 Hz per degree, left
# positive). The brain (brains/snake_braitenberg.py, a PyNN script run by pyNN.neuroloop) excites
# each side's motor pool from its own eye, the pools inhibiting each other. Neuron→robot: the
# difference of the pools' rates is the gait's lateral bias, which turns the snake. summary.json
# reports when the heading first came within 10° of the screen (aim.reached_s), how far off it
# ended (aim.final), and how close the snake came (approach.min, m).
name: snake_braitenberg
brain: {pynn: ../brains/snake_braitenberg.py}
duration_s: 20
seed: 1
step_ms: 1
trace_interval_ms: 10
world:
  physics: {step_ms: 0.5, friction: 0.6}
  robots:
    - name: snake
      urdf: ../models/neurosnake/neurosnake.urdf
      xyz_m: [0, 0, 0.031]
      sensor_rate_hz: 100
      control: {type: position, kp: 30}
      axial_friction: 0.05
  objects:
    - {name: floor, kind: ground}
    # 2.5 m ahead and 1.4 m to the left: 29° off the snake's heading
    - {name: screen, kind: box, size_m: [0.05, 1.2, 0.9], xyz_m: [2.5, 1.4, 0.45], yaw_deg: -30, colour: [0.9, 0.08, 0.08]}
cameras:
  - {name: observer, xyz_m: [-1.6, 0.2, 2.6], look_at_m: [1.4, 0.5, 0], width: 640, height: 480, fov_deg: 60, rate_hz: 25}
  - {name: eye, robot: snake, link: camera_left, width: 160, height: 120, fov_deg: 90, rate_hz: 50}
sensors:
  - {name: red, kind: colour_blob, camera: eye, hue_lo_deg: 340, hue_hi_deg: 20, saturation_min: 0.5}
video: {camera: observer, inset: eye}
motor:
  - name: gait
    kind: cpg
    robot: snake
    gait: slithering
    gait_settings: {omega_odd_rad_s: 3, omega_even_rad_s: 6}
    head_scan: {amplitude_deg: 0}
transfer_functions:
  - {name: eye_left, type: poisson_rate, rate_hz: 100, population: eye_left, signal: sense.red.angle_x_deg, gain_hz: 2, offset_hz: 40}
  - {name: eye_right, type: poisson_rate, rate_hz: 100, population: eye_right, signal: sense.red.angle_x_deg, gain_hz: -2, offset_hz: 40}
  - {name: pool_left, type: population_rate, rate_hz: 20, population: motor_left}
  - {name: pool_right, type: population_rate, rate_hz: 20, population: motor_right}
  - {name: steer, type: expression, rate_hz: 20, expression: "0.1 * (brain.motor_right.rate_hz - brain.motor_left.rate_hz)", output: motor.gait.bias_deg}
  # the screen's bearing from the snake's heading (degrees, left positive), and its distance
  - name: bearing
    type: expression
    rate_hz: 100
    expression: "(atan2(1.4 - world.snake.pos.y, 2.5 - world.snake.pos.x) - world.snake.imu.yaw) * 57.29578"
    output: braitenberg.bearing_deg
  - {name: off_heading, type: expression, rate_hz: 100, expression: "abs(braitenberg.bearing_deg)", output: braitenberg.off_heading_deg}
  - {name: aim, type: goal, rate_hz: 100, signal: braitenberg.off_heading_deg, within: 10, from_s: 0.1}
  - {name: distance, type: expression, rate_hz: 100, expression: "sqrt((2.5 - world.snake.pos.x)^2 + (1.4 - world.snake.pos.y)^2)", output: braitenberg.distance_m}
  - {name: approach, type: goal, rate_hz: 100, signal: braitenberg.distance_m, within: 2.5, from_s: 0.1}
