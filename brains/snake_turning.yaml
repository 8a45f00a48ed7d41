# The NeuroSnake's learnt turning rule (seed 001, section V-B1), written by
# tools/learn_turning.py from 60 exploration episodes of scenes/snake_turn_explore.yaml.
# `led` represents where the LED's events fall in the DVS field (−1 left … +1 right);
# `turn` represents the turning bias / 20°. The connection between them is fitted
# from the best (LED position, bias) pair recorded for each placement:
#   LED at -0.831 → bias -18.8°
#   LED at -0.701 → bias -16.2°
#   LED at -0.530 → bias -11.1°
#   LED at -0.387 → bias -18.8°
#   LED at -0.232 → bias -19.1°
#   LED at +0.195 → bias +8.9°
#   LED at +0.346 → bias +13.8°
#   LED at +0.518 → bias +17.6°
#   LED at +0.678 → bias +14.4°
#   LED at +0.862 → bias +19.7°
# Every recorded pair, in order (bearing, centroid, bias, seconds to centre the LED):
#   -23°  +0.679   +13.9°  3.88 s
#   -18°  +0.507   +10.6°  3.64 s
#    -8°  +0.225    -0.2°  1.62 s
#    +8°  -0.238    -2.0°  0.94 s
#   +23°  -0.701   -16.2°  2.39 s
#   +27°  -0.833   -18.9°  2.59 s
#   -27°  +0.828   +13.4°  4.04 s
#   -18°  +0.504   +10.5°  3.60 s
#   +13°  -0.359   -10.8°  0.68 s
#   +27°  -0.831   -18.8°  2.55 s
#   -18°  +0.518   +17.6°  2.26 s
#    +8°  -0.219    -3.1°  0.71 s
#   +13°  -0.387   -18.8°  0.62 s
#   +18°  -0.530   -11.1°  2.55 s
#    +8°  -0.232   -19.1°  0.55 s
#   -27°  +0.862   +19.7°  3.77 s
#   -23°  +0.678   +14.4°  3.63 s
#    -8°  +0.195    +8.9°  1.58 s
#   -13°  +0.346   +13.8°  1.72 s
dt_ms: 1
ensembles:
  - {name: led, neurons: 100}
  - {name: turn, neurons: 100}
connections:
  - name: rule
    from: led
    to: turn
    samples: {x: [-0.831, -0.701, -0.530, -0.387, -0.232, 0.195, 0.346, 0.518, 0.678, 0.862], y: [-0.939, -0.812, -0.557, -0.942, -0.957, 0.443, 0.692, 0.878, 0.720, 0.985]}
stimuli:
  - {name: led_position, target: led, kind: value}
record:
  trace_interval_ms: 10
  decoded:
    - {name: led, ensemble: led}
    - {name: bias, ensemble: turn}
