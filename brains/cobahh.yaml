# COBAHH network of Brette et al. (2007), benchmark 3: the COBA network with Traub-Miles
# Hodgkin-Huxley neurons. Sources and parameters: brains/README.md.
dt_ms: 0.1

populations:
  - name: exc
    size: 3200
    model: traub_miles
    integrator: exponential_euler
    receptors:
      - {name: exc, tau_ms: 5, e_rev_mV: 0}
      - {name: inh, tau_ms: 10, e_rev_mV: -80}
    init:
      v: {normal: [-65, 5]}
      m: 0
      h: 0
      n: 0
      g_exc: {normal: [40, 15]}
      g_inh: {normal: [200, 120]}
  - name: inh
    size: 800
    model: traub_miles
    integrator: exponential_euler
    receptors:
      - {name: exc, tau_ms: 5, e_rev_mV: 0}
      - {name: inh, tau_ms: 10, e_rev_mV: -80}
    init:
      v: {normal: [-65, 5]}
      m: 0
      h: 0
      n: 0
      g_exc: {normal: [40, 15]}
      g_inh: {normal: [200, 120]}

projections:
  - {name: ee, from: exc, to: exc, receptor: exc, rule: fixed_probability, p: 0.02, weight_nS: 6}
  - {name: ei, from: exc, to: inh, receptor: exc, rule: fixed_probability, p: 0.02, weight_nS: 6}
  - {name: ie, from: inh, to: exc, receptor: inh, rule: fixed_probability, p: 0.02, weight_nS: 67}
  - {name: ii, from: inh, to: inh, receptor: inh, rule: fixed_probability, p: 0.02, weight_nS: 67}

record:
  spikes: all
  trace_interval_ms: 1
  traces:
    - {population: exc, neurons: [0], variable: v}
