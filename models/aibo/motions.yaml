# angles in degrees, times in seconds from the sequence start
# Key-framed motor sequences of the AIBO-like dog (aibo.urdf); conventions and numbers in README.md.
# Joint signs: neck_tilt/head_tilt + = nose up; head_pan + = left; mouth + = open (3 = shut, the
# 3-degree margin from the limit); tail_pan + = tip to the right; tail_tilt + = up; <leg>_j1 + = foot
# forward on the front legs, backward on the hind legs; <leg>_j2 + = leg spread outward;
# <leg>_j3 + = knee bent (front knees point backward, hind knees forward).
# tools/check_aibo_poses.py checks every pose and sequence against the URDF.
robot: aibo
sounds: sounds/sounds.yaml   # what the keyframes' `sound:` events sound like
poses:                 # named joint configurations; joints not listed keep their current target
  # standing: every foot 0.1 mm from straight under its hip, body level, body origin 0.145 m above the ground
  stand: {neck_tilt: -10, head_pan: 0, head_tilt: 10, mouth: 3, tail_pan: 0, tail_tilt: 30, fl_j1: -15, fl_j2: 0, fl_j3: 30.5, fr_j1: -15, fr_j2: 0, fr_j3: 30.5, hl_j1: -15, hl_j2: 0, hl_j3: 30.5, hr_j1: -15, hr_j2: 0, hr_j3: 30.5}
  # sitting: hind legs folded, rump 5.8 mm above the ground, front legs straight, body pitched up 39.6 deg
  sit: {neck_tilt: -35, head_pan: 0, head_tilt: 0, mouth: 3, tail_pan: 0, tail_tilt: 50, fl_j1: -25, fl_j2: 0, fl_j3: 0, fr_j1: -25, fr_j2: 0, fr_j3: 0, hl_j1: -60, hl_j2: 0, hl_j3: 123, hr_j1: -60, hr_j2: 0, hr_j3: 123}
  # lying: front legs forward with the forearms flat, hind knees forward beside the belly, body box 5.1 mm above the ground
  lie: {neck_tilt: -20, head_pan: 0, head_tilt: 15, mouth: 3, tail_pan: 0, tail_tilt: 20, fl_j1: 57, fl_j2: 0, fl_j3: 33, fr_j1: 57, fr_j2: 0, fr_j3: 33, hl_j1: -115, hl_j2: 5, hl_j3: 121, hr_j1: -115, hr_j2: 5, hr_j3: 121}
sequences:
  stand:
    keyframes:
      - {at_s: 1.5, pose: stand}
  sit:
    keyframes:
      - {at_s: 2.0, pose: sit}
  sit_bark:            # sit, then bark about every 1.3 s: the head lifts a little as the mouth opens
    keyframes:
      - {at_s: 2.0, pose: sit}
      - {at_s: 2.4, joints: {mouth: 35, head_tilt: 8}, sound: bark}
      - {at_s: 2.8, joints: {mouth: 3, head_tilt: 0}}
      - {at_s: 3.3, joints: {mouth: 3, head_tilt: 0}}
    loop_s: [2.0, 3.3]
  lie:
    keyframes:
      - {at_s: 2.0, pose: lie}
  lie_growl:           # lie, then growl about every 2.8 s: head lowered, mouth half open, held
    keyframes:
      - {at_s: 2.0, pose: lie}
      - {at_s: 2.5, joints: {neck_tilt: -26, head_tilt: 21, mouth: 14}, sound: growl}
      - {at_s: 3.3, joints: {neck_tilt: -26, head_tilt: 21, mouth: 10}}
      - {at_s: 3.8, joints: {neck_tilt: -20, head_tilt: 15, mouth: 3}}
      - {at_s: 4.8, joints: {neck_tilt: -20, head_tilt: 15, mouth: 3}}
    loop_s: [2.0, 4.8]
  stand_wag_breathe:   # stand, then wag the tail +-30 deg at 2 Hz while breathing once every 2 s:
                       # the legs crouch and rise 1.2 mm (J1 -15 +-2, knees kept so the feet stay
                       # under the hips) and the head nods 2 deg with them; sound `breathe` as each breath begins
    keyframes:
      - {at_s: 1.5, pose: stand}
      - {at_s: 1.75, joints: {tail_pan: 30, neck_tilt: -10, fl_j1: -15, fl_j3: 30.5, fr_j1: -15, fr_j3: 30.5, hl_j1: -15, hl_j3: 30.5, hr_j1: -15, hr_j3: 30.5}, sound: breathe}
      - {at_s: 2.00, joints: {tail_pan: -30, neck_tilt: -8.6, fl_j1: -13.6, fl_j3: 27.6, fr_j1: -13.6, fr_j3: 27.6, hl_j1: -13.6, hl_j3: 27.6, hr_j1: -13.6, hr_j3: 27.6}}
      - {at_s: 2.25, joints: {tail_pan: 30, neck_tilt: -8, fl_j1: -13, fl_j3: 26.4, fr_j1: -13, fr_j3: 26.4, hl_j1: -13, hl_j3: 26.4, hr_j1: -13, hr_j3: 26.4}}
      - {at_s: 2.50, joints: {tail_pan: -30, neck_tilt: -8.6, fl_j1: -13.6, fl_j3: 27.6, fr_j1: -13.6, fr_j3: 27.6, hl_j1: -13.6, hl_j3: 27.6, hr_j1: -13.6, hr_j3: 27.6}}
      - {at_s: 2.75, joints: {tail_pan: 30, neck_tilt: -10, fl_j1: -15, fl_j3: 30.5, fr_j1: -15, fr_j3: 30.5, hl_j1: -15, hl_j3: 30.5, hr_j1: -15, hr_j3: 30.5}}
      - {at_s: 3.00, joints: {tail_pan: -30, neck_tilt: -11.4, fl_j1: -16.4, fl_j3: 33.3, fr_j1: -16.4, fr_j3: 33.3, hl_j1: -16.4, hl_j3: 33.3, hr_j1: -16.4, hr_j3: 33.3}}
      - {at_s: 3.25, joints: {tail_pan: 30, neck_tilt: -12, fl_j1: -17, fl_j3: 34.5, fr_j1: -17, fr_j3: 34.5, hl_j1: -17, hl_j3: 34.5, hr_j1: -17, hr_j3: 34.5}}
      - {at_s: 3.50, joints: {tail_pan: -30, neck_tilt: -11.4, fl_j1: -16.4, fl_j3: 33.3, fr_j1: -16.4, fr_j3: 33.3, hl_j1: -16.4, hl_j3: 33.3, hr_j1: -16.4, hr_j3: 33.3}}
      - {at_s: 3.75, joints: {tail_pan: 30, neck_tilt: -10, fl_j1: -15, fl_j3: 30.5, fr_j1: -15, fr_j3: 30.5, hl_j1: -15, hl_j3: 30.5, hr_j1: -15, hr_j3: 30.5}}
    loop_s: [1.75, 3.75]
