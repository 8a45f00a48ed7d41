# The COBA benchmark network on its own: no body, no transfer functions.
name: coba
brain: ../brains/coba.yaml
duration_s: 1
seed: 1
step_ms: 1
video: false
