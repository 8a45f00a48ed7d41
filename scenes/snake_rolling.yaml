# The NeuroSnake rolls sideways on flat ground. Table II's 40 degrees curl the 13-module body
# into a coil that cannot roll on a plane (that amplitude is for wrapping a pole); 8 degrees
# bend it into a shallow arc that rolls.
name: snake_rolling
figure: gait   # tools/plot_run.py draws figure.png in the run directory (seed 001 Fig. 6)
duration_s: 10
trace_interval_ms: 10             # joint angles, IMU and poses into traces.csv
world:
  physics: {step_ms: 0.5, friction: 0.6}
  robots:
    - name: snake
      urdf: ../models/neurosnake/neurosnake.urdf
      xyz_m: [0, 0, 0.031]
      sensor_rate_hz: 100
      control: {type: position, kp: 30}
      axial_friction: 0.1
  objects:
    - {name: floor, kind: ground}
motor:
  - {name: gait, kind: cpg, robot: snake, gait: rolling, gait_settings: {amplitude_odd_deg: 8, amplitude_even_deg: 8}}
