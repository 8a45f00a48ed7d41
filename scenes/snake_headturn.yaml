# Seed 001's head turning (Fig. 3): two LEDs blinking at 300 Hz, one in each half of the DVS
# field, each switched on or off at random every second. The DVS event ratios α_L, α_R feed the
# NEF model of brains/snake_headturn.yaml; its decoded motor command turns the head left (M = 1),
# right (M = −1) or keeps it centred (M = 0) through the first lateral joint.
name: snake_headturn
figure: headturn   # tools/plot_run.py draws figure.png in the run directory
brain: ../brains/snake_headturn.yaml
duration_s: 12
seed: 5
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
  objects:
    - {name: floor, kind: ground}
    # at 1 m and ±22°, each LED stays in its half of the 90° field while the head turns 0.2 rad (11°)
    - {name: led_left, kind: blinker, frequency_hz: 300, switch_every_s: 1, xyz_m: [1, 0.4, 0.05], radius_m: 0.03}
    - {name: led_right, kind: blinker, frequency_hz: 300, switch_every_s: 1, xyz_m: [1, -0.4, 0.05], radius_m: 0.03}
cameras:
  - {name: dvs, robot: snake, link: dvs, width: 128, height: 128, fov_deg: 90, rate_hz: 1000, floor: false}
sensors:
  - {name: dvs, kind: dvs, camera: dvs, window_ms: 20}
video: {inset: dvs}
transfer_functions:
  - {name: retina_left, type: ensemble_input, rate_hz: 1000, stimulus: alpha_left, signal: sense.dvs.alpha_left}
  - {name: retina_right, type: ensemble_input, rate_hz: 1000, stimulus: alpha_right, signal: sense.dvs.alpha_right}
  # joint_1 > 0 turns the head right (toward −y): M = 1 (left) is −0.2 rad
  - {name: head, type: decoded_readout, rate_hz: 1000, decoded: command, gain: -0.2, output: cmd.snake.joint_1}
