# The COBAHH benchmark network on its own.
name: cobahh
brain: ../brains/cobahh.yaml
duration_s: 1
seed: 1
step_ms: 1
video: false
