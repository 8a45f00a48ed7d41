# Seed 001's autonomous locomotion: the NeuroSnake slithers toward a blinking LED. The chain CPG
# plays the slithering gait of Table II, and the head-scanning gait turns the head module against
# the body's wave, so the DVS on the head keeps looking the way the snake travels. Where the
# LED's events fall steers it: bias = 30° · the events' mean column (−1 left … +1 right).
# Table II's ω = 1 rad/s is tripled: on this floor it slithers 4 cm/s instead of 1.
name: snake_slither
figure: path   # tools/plot_run.py draws figure.png in the run directory
duration_s: 30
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
    - {name: led, kind: blinker, frequency_hz: 50, xyz_m: [1.0, 0.35, 0.05], radius_m: 0.05}
cameras:
  - {name: dvs, robot: snake, link: dvs, width: 64, height: 64, fov_deg: 60, rate_hz: 200, floor: false}
sensors:
  - {name: dvs, kind: dvs, camera: dvs, window_ms: 100}
video: {inset: dvs}
motor:
  - name: gait
    kind: cpg
    robot: snake
    gait: slithering
    gait_settings: {omega_odd_rad_s: 3, omega_even_rad_s: 6}
    head_scan: {amplitude_deg: 0}
transfer_functions:
  - {name: steer, type: expression, rate_hz: 100, expression: "30 * sense.dvs.centroid_x", output: motor.gait.bias_deg}
  - {name: goal, type: expression, rate_hz: 100, expression: "sqrt((world.snake.pos.x - world.led.pos.x)^2 + (world.snake.pos.y - world.led.pos.y)^2)", output: goal.distance_m}
  - {name: reach, type: goal, rate_hz: 100, signal: goal.distance_m, within: 0.15, from_s: 0.1}
