# Seed 000's reward learning: the friend-or-foe dog of vnr_dog.yaml meets a bone it has not yet
# learnt to greet. Its brain (../brains/vnr_dog_learning.yaml) reaches the standing and wagging
# column only through weak plastic synapses from the horizontal Gabor column. The actor offers
# and waves the bone eight times and pets the dog after each offer (a reward of 1 through the
# `reward` transfer function, reward-modulated STDP). Over the trials the dog goes from lying and
# growling at the bone to standing and wagging. figure.png is the learning curve: the response
# to the bone per trial, and the mean weight of the learned synapses.
name: vnr_dog_learning
figure: learning   # tools/plot_run.py draws figure.png in the run directory
brain: ../brains/vnr_dog_learning.yaml
duration_s: 43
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
    - {name: street, kind: image, file: assets/suburban_street.png, width_m: 9.6, height_m: 5.4, xyz_m: [6, 0, 2.4], yaw_deg: 180}
    - name: actor
      kind: actor
      xyz_m: [4.5, 0.4, 0]
      script:
        - {at_s: 0.5, do: walk_to, x_m: 1.8, y_m: 0}
        - {at_s: 3, do: offer_bone}
        - {at_s: 3.6, do: wave_bone, duration_s: 2}
        - {at_s: 5.6, do: pet, what: back}
        - {at_s: 5.7, do: withdraw_bone}
        - {at_s: 8, do: offer_bone}
        - {at_s: 8.6, do: wave_bone, duration_s: 2}
        - {at_s: 10.6, do: pet, what: back}
        - {at_s: 10.7, do: withdraw_bone}
        - {at_s: 13, do: offer_bone}
        - {at_s: 13.6, do: wave_bone, duration_s: 2}
        - {at_s: 15.6, do: pet, what: back}
        - {at_s: 15.7, do: withdraw_bone}
        - {at_s: 18, do: offer_bone}
        - {at_s: 18.6, do: wave_bone, duration_s: 2}
        - {at_s: 20.6, do: pet, what: back}
        - {at_s: 20.7, do: withdraw_bone}
        - {at_s: 23, do: offer_bone}
        - {at_s: 23.6, do: wave_bone, duration_s: 2}
        - {at_s: 25.6, do: pet, what: back}
        - {at_s: 25.7, do: withdraw_bone}
        - {at_s: 28, do: offer_bone}
        - {at_s: 28.6, do: wave_bone, duration_s: 2}
        - {at_s: 30.6, do: pet, what: back}
        - {at_s: 30.7, do: withdraw_bone}
        - {at_s: 33, do: offer_bone}
        - {at_s: 33.6, do: wave_bone, duration_s: 2}
        - {at_s: 35.6, do: pet, what: back}
        - {at_s: 35.7, do: withdraw_bone}
        - {at_s: 38, do: offer_bone}
        - {at_s: 38.6, do: wave_bone, duration_s: 2}
        - {at_s: 40.6, do: pet, what: back}
        - {at_s: 40.7, do: withdraw_bone}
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
  - {name: petting, type: reward, rate_hz: 1000, signal: world.actor.reward, gain: 1}   # every step: the reward lasts one
  - name: brainstem
    type: dominance
    rate_hz: 1000
    program: behaviour
    populations: m_stand
    behaviours: stand_wag_breathe
    otherwise: lie_growl
    window_ms: 50
    hold_ms: 50
    idle_ms: 600
    min_spikes: 6
