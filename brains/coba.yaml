# COBA network of Brette et al. (2007), benchmark 1, after Vogels & Abbott (2005).
# Sources and parameters: brains/README.md.
dt_ms: 0.1

populations:
  - name: exc
    size: 3200
    model: lif_cond
    integrator: euler
    params: {C_pF: 200, g_L_nS: 10, E_L_mV: -60, V_th_mV: -50, V_reset_mV: -60, t_ref_ms: 5}
    receptors:
      - {name: exc, tau_ms: 5, e_rev_mV: 0}
      - {name: inh, tau_ms: 10, e_rev_mV: -80}
    init:
      v: {normal: [-65, 5]}
      g_exc: {normal: [40, 15]}
      g_inh: {normal: [200, 120]}
  - name: inh
    size: 800
    model: lif_cond
    integrator: euler
    params: {C_pF: 200, g_L_nS: 10, E_L_mV: -60, V_th_mV: -50, V_reset_mV: -60, t_ref_ms: 5}
    receptors:
      - {name: exc, tau_ms: 5, e_rev_mV: 0}
      - {name: inh, tau_ms: 10, e_rev_mV: -80}
    init:
      v: {normal: [-65, 5]}
      g_exc: {normal: [40, 15]}
      g_inh: {normal: [200, 120]}

projections:
  - {name: ee, from: exc, to: exc, receptor: exc, rule: fixed_probability, p: 0.02, weight_nS: 6, delay_ms: 0.1}
  - {name: ei, from: exc, to: inh, receptor: exc, rule: fixed_probability, p: 0.02, weight_nS: 6, delay_ms: 0.1}
  - {name: ie, from: inh, to: exc, receptor: inh, rule: fixed_probability, p: 0.02, weight_nS: 67, delay_ms: 0.1}
  - {name: ii, from: inh, to: inh, receptor: inh, rule: fixed_probability, p: 0.02, weight_nS: 67, delay_ms: 0.1}

record:
  spikes: all
  trace_interval_ms: 1
  traces:
    - {population: exc, neurons: [0, 1], variable: v}
    - {population: exc, neurons: [0], variable: g_exc}
    - {population: exc, neurons: [0], variable: g_inh}
