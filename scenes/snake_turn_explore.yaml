# One exploration episode of seed 001's automatic turning (section V-B1): the NeuroSnake slithers
# with a fixed turning bias while its DVS watches an LED, and the episode measures how long the
# turn takes to bring the LED to the centre of the view (centred.reached_s; −1: never within
# the episode). tools/learn_turning.py moves the LED, draws the bias at random, runs an episode
# for each and keeps the (LED position, bias) pairs that turned faster than before; an NEF
# connection fitted from them is the learned rule (../brains/snake_turning.yaml).
name: snake_turn_explore
duration_s: 10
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
    - {name: led, kind: blinker, frequency_hz: 50, xyz_m: [1.0, 0.3, 0.05], radius_m: 0.05}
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
    script:
      - {at_s: 0, set: {bias_deg: -10}}   # the explored motor value
transfer_functions:
  # off centre, or too few events to know where the LED is (it has left the view)
  - {name: off_centre, type: expression, rate_hz: 100, output: turn.off_centre,
     expression: "sense.dvs.window_events < 20 ? 1 : abs(sense.dvs.centroid_x)"}
  - {name: centred, type: goal, rate_hz: 100, signal: turn.off_centre, within: 0.1, from_s: 0.5}
