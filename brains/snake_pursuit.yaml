# Seed 001's pursuit brain (Fig. 7a), a Braitenberg vehicle for the eyes: two Poisson generators
# code the target's side; 8 AdEx neurons, of which 0-3 hear the left generator and 4 the right
# one (sensory), and 6 and 7 sum them (motor; 5 is unused, as in the paper); the motor neurons
# charge two leaky integrators whose membrane potentials the eye command reads.
dt_ms: 0.1
populations:
  - {name: poisson_left, size: 1, model: poisson}
  - {name: poisson_right, size: 1, model: poisson}
  - name: neurons
    size: 8
    model: adex
    receptors: [{name: exc, tau_ms: 5, e_rev_mV: 0}]
  - name: integrator_left
    size: 1
    model: leaky_integrator
    receptors: [{name: in, tau_ms: 5}]
  - name: integrator_right
    size: 1
    model: leaky_integrator
    receptors: [{name: in, tau_ms: 5}]
projections:
  - {from: poisson_left, to: neurons, receptor: exc, rule: explicit, pairs: [[0, 0], [0, 1], [0, 2], [0, 3]], weight_nS: 6}
  - {from: poisson_right, to: neurons, receptor: exc, rule: explicit, pairs: [[0, 4]], weight_nS: 6}
  # four sensory neurons drive the left motor neuron, one (four times as strongly) the right
  - {name: sensory_left, from: neurons, to: neurons, receptor: exc, rule: explicit, pairs: [[0, 6], [1, 6], [2, 6], [3, 6]], weight_nS: 10}
  - {name: sensory_right, from: neurons, to: neurons, receptor: exc, rule: explicit, pairs: [[4, 7]], weight_nS: 40}
  - {from: neurons, to: integrator_left, receptor: in, rule: explicit, pairs: [[6, 0]], weight_pA: 100}
  - {from: neurons, to: integrator_right, receptor: in, rule: explicit, pairs: [[7, 0]], weight_pA: 100}
