# Izhikevich regular spiking with I = 10 for 400 ms. Reference: tests/reference/adex_izh_spikes.csv (izh,rs).
dt_ms: 0.01
populations:
  - {name: n, size: 1, model: izhikevich, integrator: rk2}
stimuli:
  - {target: n, kind: step, amplitude_nA: 10, start_ms: 0, stop_ms: 400}
record:
  trace_interval_ms: 0.1
  traces: [{population: n, neurons: [0], variable: v}]
