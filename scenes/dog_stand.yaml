# The dog stands up, then holds its standing pose with no further command for a minute.
name: dog_stand
duration_s: 60
trace_interval_ms: 10             # joint angles, IMU and poses into traces.csv
world:
  physics: {step_ms: 0.5}
  robots:
    - name: dog
      urdf: ../models/aibo/aibo.urdf
      xyz_m: [0, 0, 0.175]
      sensor_rate_hz: 100
      control: {type: position, kp: 50}
      joint_control: {tail_pan: {kp: 150}}   # the wag is fast: 2 Hz, ±30°
  objects:
    - {name: floor, kind: ground}
motor:
  - {name: behaviour, kind: motion, robot: dog, file: ../models/aibo/motions.yaml, initial: stand}
