# One pre spike at 10 ms, one post spike at 15 ms onto a plastic synapse: additive potentiation
# by A+ · w_max · e^{−5/20}.
dt_ms: 0.1
populations:
  - {name: src, size: 1, model: lif_cond, integrator: euler, params: {t_ref_ms: 1}}
  - {name: dst, size: 1, model: lif_cond, integrator: euler, params: {t_ref_ms: 1}, receptors: [{name: r, tau_ms: 2}]}
projections:
  - {from: src, to: dst, receptor: r, rule: one_to_one, weight_pA: 2,
     stdp: {rule: additive, a_plus: 0.1, a_minus: 0.12, tau_plus_ms: 20, tau_minus_ms: 30, w_min_pA: 0, w_max_pA: 10}}
stimuli:
  - {target: src, kind: step, amplitude_nA: 40, start_ms: 10, stop_ms: 10.1}
  - {target: dst, kind: step, amplitude_nA: 40, start_ms: 15, stop_ms: 15.1}
