# Hodgkin-Huxley squid axon, 10 µA/cm² from 10 to 60 ms (at 10⁴ µm², 1 nA), 100 ms.
# Reference: tests/reference/hh_squid_step10_*.csv.
dt_ms: 0.01
populations:
  - {name: n, size: 1, model: hh, integrator: crank_nicolson}
stimuli:
  - {target: n, kind: step, amplitude_nA: 1, start_ms: 10, stop_ms: 60}
record:
  trace_interval_ms: 0.1
  traces: [{population: n, neurons: [0], variable: v}]
