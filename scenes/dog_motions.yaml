# The AIBO-like dog plays each of its motor sequences in turn on flat ground: it stands up from
# straight legs, sits and barks, lies and growls, stands wagging and breathing, sits, lies and
# stands again. No brain: the motor program's script chooses the behaviours.
name: dog_motions
duration_s: 35
trace_interval_ms: 10             # joint angles, IMU and poses into traces.csv
world:
  physics: {step_ms: 0.5}
  robots:
    - name: dog
      urdf: ../models/aibo/aibo.urdf
      xyz_m: [0, 0, 0.175]         # legs straight, feet just above the ground
      sensor_rate_hz: 100
      control: {type: position, kp: 50}
      joint_control: {tail_pan: {kp: 150}}   # the wag is fast: 2 Hz, ±30°
      touch: [body, head]
  objects:
    - {name: floor, kind: ground}
motor:
  - name: behaviour
    kind: motion
    robot: dog
    file: ../models/aibo/motions.yaml
    initial: stand
    script:
      - {at_s: 3, play: sit_bark}
      - {at_s: 8, play: lie_growl}
      - {at_s: 14, play: stand_wag_breathe}
      - {at_s: 20, play: sit}
      - {at_s: 25, play: lie}
      - {at_s: 30, play: stand}
