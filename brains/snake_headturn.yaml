# Seed 001's head-turning model (Fig. 3b), built with the NEF: two input ensembles encode the
# DVS event ratios α_L and α_R, a 200-neuron ensemble represents both, and a 100-neuron motor
# ensemble computes eq. (1): M = 1 if α_L − α_R > Δ1, −1 if α_R − α_L > Δ1, else 0.
dt_ms: 1
ensembles:
  - {name: input_left, neurons: 100}
  - {name: input_right, neurons: 100}
  - {name: ratio, neurons: 200, dimensions: 2}
  - {name: motor, neurons: 100}
connections:
  - {from: input_left, to: ratio, to_dims: [0]}
  - {from: input_right, to: ratio, to_dims: [1]}
  - {from: ratio, to: motor, function: 'x0 - x1 > 0.3 ? 1 : (x1 - x0 > 0.3 ? -1 : 0)'}   # eq. (1), Δ1 = 0.3
stimuli:
  - {name: alpha_left, target: input_left, kind: value}
  - {name: alpha_right, target: input_right, kind: value}
record:
  trace_interval_ms: 10
  decoded:
    - {name: alpha_left, ensemble: input_left}
    - {name: alpha_right, ensemble: input_right}
    - {name: ratio, ensemble: ratio}
    - {name: command, ensemble: motor}
