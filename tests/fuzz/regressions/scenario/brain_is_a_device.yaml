name: zero_brain
brain: /dev/zero
duration_s: 1
