# AdEx (Brette & Gerstner 2005) with 1 nA for 400 ms: adapting, then tonic firing.
# Reference: tests/reference/adex_izh_spikes.csv, variants vcut20 / vcut0 / vcutVT5DT (V_cut_mV).
dt_ms: 0.01
populations:
  - {name: n, size: 1, model: adex, integrator: rk2, params: {V_cut_mV: 20}}
stimuli:
  - {target: n, kind: step, amplitude_nA: 1, start_ms: 0, stop_ms: 400}
record:
  trace_interval_ms: 0.1
  traces: [{population: n, neurons: [0], variable: v}, {population: n, neurons: [0], variable: w}]
