# Seed 001's learnt turning rule at work (section V-B1): the NeuroSnake slithers toward an LED
# placed where no exploration episode put it (20° left at 1.1 m; they used ±8 … ±27° at 1 m).
# Where the LED's events fall in the DVS field feeds the NEF ensemble `led`; the connection
# fitted by tools/learn_turning.py from the recorded (LED position, bias) pairs computes the
# turning bias in `turn`, whose decoded value sets the CPG's bias. reach.reached_s in
# summary.json says when the head came within 15 cm of the LED.
name: snake_turning
figure: path   # tools/plot_run.py draws figure.png in the run directory
brain: ../brains/snake_turning.yaml
duration_s: 35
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
    - {name: led, kind: blinker, frequency_hz: 50, xyz_m: [1.034, 0.376, 0.05], radius_m: 0.05}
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
  - {name: retina, type: ensemble_input, rate_hz: 100, stimulus: led_position, signal: sense.dvs.centroid_x}
  - {name: steer, type: decoded_readout, rate_hz: 100, decoded: bias, gain: 20, output: motor.gait.bias_deg}
  - {name: distance, type: expression, rate_hz: 100, output: goal.distance_m,
     expression: "sqrt((world.snake.pos.x - world.led.pos.x)^2 + (world.snake.pos.y - world.led.pos.y)^2)"}
  - {name: reach, type: goal, rate_hz: 100, signal: goal.distance_m, within: 0.15, from_s: 0.1}
