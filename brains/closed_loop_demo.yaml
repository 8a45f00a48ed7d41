# A small closed loop: a Poisson drive whose rate follows a moving target, an excitatory-
# inhibitory network it drives, and the network's rate read back out as a signal.
dt_ms: 0.1
populations:
  - name: drive
    size: 100
    model: poisson
    params: {rate_hz: 20}
  - name: exc
    size: 400
    model: lif_cond
    integrator: exponential_euler
    receptors:
      - {name: exc, tau_ms: 5, e_rev_mV: 0}
      - {name: inh, tau_ms: 10, e_rev_mV: -80}
    init:
      v: {uniform: [-60, -50]}
  - name: inh
    size: 100
    model: lif_cond
    receptors:
      - {name: exc, tau_ms: 5, e_rev_mV: 0}
      - {name: inh, tau_ms: 10, e_rev_mV: -80}
    init:
      v: {uniform: [-60, -50]}
projections:
  - {from: drive, to: exc, receptor: exc, rule: fixed_probability, p: 0.1, weight_nS: 4, delay_ms: 1}
  - {from: exc, to: exc, receptor: exc, rule: fixed_probability, p: 0.02, weight_nS: 2, delay_ms: {uniform: [0.5, 2]}}
  - {from: exc, to: inh, receptor: exc, rule: fixed_probability, p: 0.05, weight_nS: 3, delay_ms: 1}
  - {from: inh, to: exc, receptor: inh, rule: fixed_probability, p: 0.1, weight_nS: 10, delay_ms: 1}
stimuli:
  - {name: kick, target: exc, kind: pulse_train, first: 0, count: 20, amplitude_nA: 3, width_ms: 1, period_ms: 250}
record:
  spikes: all
  trace_interval_ms: 5
  traces:
    - {population: exc, neurons: [0], variable: v}
    - {population: drive, neurons: [0], variable: rate_hz}
