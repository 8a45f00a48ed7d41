# A depressing Tsodyks-Markram synapse driven at 20 Hz: each arrival adds w·u·R to g.
dt_ms: 0.1
populations:
  - {name: src, size: 1, model: lif_cond, integrator: euler, params: {t_ref_ms: 2}}
  - {name: dst, size: 1, model: lif_cond, params: {V_th_mV: 1000}, receptors: [{name: r, tau_ms: 1.0e9, e_rev_mV: 0}]}
projections:
  - {from: src, to: dst, receptor: r, rule: one_to_one, weight_nS: 1, delay_ms: 0.1, short_term: {U: 0.5, tau_rec_ms: 800}}
stimuli:
  - {target: src, kind: pulse_train, amplitude_nA: 40, width_ms: 0.1, period_ms: 50}
record:
  trace_interval_ms: 1
  traces: [{population: dst, neurons: [0], variable: g_r}]
