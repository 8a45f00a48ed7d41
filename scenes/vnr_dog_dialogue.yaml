# Seed 000's friend-or-foe dog as a dialogue: vnr_dog's dog, brain and threat, but an actor who
# answers the dog. It walks in and threatens with a bat (the dog sits and barks), drops it and
# squats; when the dog, left in peace, lies down and growls, the actor steps back at once (one
# loop step later); 2.5 s on it comes back slowly, offers and waves a bone, and praises the dog
# once it stands and wags. Only the script and the duration differ from vnr_dog.yaml; `when`,
# `after_s`, `timeout_s` and `within_s` are in scenes/README.md (the actor).
name: vnr_dog_dialogue
figure: vnr_dog   # tools/plot_run.py draws figure.png in the run directory
brain: ../brains/vnr_dog.yaml
duration_s: 20
seed: 3
step_ms: 1
trace_interval_ms: 10
world:
  physics: {step_ms: 0.5}
  robots:
    - name: dog
      urdf: ../models/aibo/aibo.urdf
      xyz_m: [0, 0, 0.175]
      sensor_rate_hz: 100
      control: {type: position, kp: 50}
      joint_control: {tail_pan: {kp: 150}}
      touch: [body, head]
  objects:
    - {name: floor, kind: ground}
    - {name: street, kind: image, file: assets/suburban_street.png, width_m: 9.6, height_m: 5.4, xyz_m: "6 0 2.4", yaw_deg: 180}
    - name: actor
      kind: actor
      xyz_m: "4.5 0.4 0"
      script:
        - {at_s: 0.5, do: walk_to, x_m: 1.8, y_m: 0}
        - {at_s: 3.8, do: raise_bat}
        - {at_s: 4.5, do: swing_bat, duration_s: 2.5}
        - {at_s: 7.2, do: lower_bat}
        - {at_s: 7.8, do: drop_bat}
        - {at_s: 8.0, do: squat}
        # the dog growls at the stillness: back off (or, if it never does, after 5 s anyway)
        - {when: "motor.behaviour.playing.lie_growl > 0.5", do: step_back, distance_m: 0.8, timeout_s: 5}
        - {after_s: 2.5, do: walk_to, x_m: 1.8, y_m: 0, speed_mps: 0.5}
        - {after_s: 2.0, do: offer_bone}
        - {after_s: 0.6, do: wave_bone, duration_s: 3}
        # praise it once it wags, if it does while the bone is waved
        - {when: "motor.behaviour.playing.stand_wag_breathe > 0.5", do: say, text: good dog, within_s: 3}
cameras:
  # seed 000's camera stood fixed beside the robot, at its eye height; on the dog's own nose
  # (robot: dog, link: nose_camera) the dog's movements move the whole view, which the frame
  # differences then read as motion of the scene
  - {name: nose, xyz_m: [0.25, 0, 0.3], look_at_m: [2, 0, 0.9], width: 160, height: 160, fov_deg: 60, rate_hz: 10}
sensors:
  - {name: v1, kind: gabor, camera: nose}
video: {inset: nose}
motor:
  - {name: behaviour, kind: motion, robot: dog, file: ../models/aibo/motions.yaml, initial: lie}
transfer_functions:
  - {name: eye_vertical, type: pulse_probability, rate_hz: 1000, stimulus: eye_vertical, signal_prefix: sense.v1.p, first: 0}
  - {name: eye_horizontal, type: pulse_probability, rate_hz: 1000, stimulus: eye_horizontal, signal_prefix: sense.v1.p, first: 16}
  - {name: eye_diagonal_45, type: pulse_probability, rate_hz: 1000, stimulus: eye_diagonal_45, signal_prefix: sense.v1.p, first: 32}
  - {name: eye_diagonal_135, type: pulse_probability, rate_hz: 1000, stimulus: eye_diagonal_135, signal_prefix: sense.v1.p, first: 48}
  - name: brainstem
    type: dominance
    rate_hz: 1000
    program: behaviour
    populations: col_vertical col_horizontal col_diagonal_45 col_diagonal_135
    behaviours: sit_bark stand_wag_breathe lie_growl lie_growl
    otherwise: lie_growl
    window_ms: 50
    hold_ms: 50
    idle_ms: 600
