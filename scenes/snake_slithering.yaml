# The NeuroSnake slithers on flat ground with the gait of seed 001 (eq. 7, Table II), generated
# by the chain CPG (eqs. 2-5). Its skin slides along the body more easily than across it.
name: snake_slithering
figure: gait   # tools/plot_run.py draws figure.png in the run directory (seed 001 Fig. 6)
duration_s: 25.2                   # four cycles of the lateral wave (ω = 1 rad/s)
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
  - {name: gait, kind: cpg, robot: snake, gait: slithering}
