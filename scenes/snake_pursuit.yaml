# Seed 001's visual pursuit (Fig. 7): the NeuroSnake lies before a blue screen on which a green
# ball swings sideways through ±18° seen from the eyes, two whole cycles at each of 0.1, 0.2 and
# 0.3 Hz. Robot→neuron: the colour filter gives the ball's angle α in the left eye's image, and
# r = 1/(1 + e^−α) (α in degrees) sets the two Poisson generators to 1000·r and 1000·(1 − r) Hz.
# Neuron→robot: the eye version command is the current version plus a gain times the difference
# of the two leaky integrators' membrane potentials. summary.json reports gain, phase lag and
# RMS error per frequency; its figure (tools/plot_run.py, below) is Fig. 7c.
name: snake_pursuit
figure: pursuit   # tools/plot_run.py draws figure.png in the run directory
brain: ../brains/snake_pursuit.yaml
duration_s: 36.6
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
      fixed_base: true   # the head stays put, as on the NRP's stand: only the eyes move, and the round modules cannot roll
      virtual_joints:
        eye_version: {eye_pan_left: 1, eye_pan_right: 1}
        eye_vergence: {eye_pan_left: 0.5, eye_pan_right: -0.5}
  objects:
    - {name: floor, kind: ground}
    - {name: screen, kind: box, size_m: [0.02, 3, 1.2], xyz_m: [2.06, 0, 0.6], colour: [0.1, 0.2, 0.9]}
    # 1.963 m before the left eye, ±0.638 m is ±18°
    - {name: ball, kind: oscillator, axis: y, amplitude_m: 0.638, offset_m: 0.015, frequencies_hz: [0.1, 0.2, 0.3], cycles_each: 2, xyz_m: [2.0, 0, 0.031], radius_m: 0.06}
cameras:
  # behind the snake's tail and above it, so the snake (a third of the frame's height) and the
  # ball it pursues before the screen are both in view
  - {name: observer, xyz_m: [-1.5, -0.5, 0.8], look_at_m: [0.5, 0, 0], width: 640, height: 480, fov_deg: 60, rate_hz: 25}
  - {name: eye_left, robot: snake, link: camera_left, width: 320, height: 240, fov_deg: 60, rate_hz: 60}
sensors:
  - {name: target, kind: colour_blob, camera: eye_left}
video: {camera: observer, inset: eye_left}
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
