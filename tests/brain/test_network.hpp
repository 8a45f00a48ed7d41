#pragma once
namespace neuroloop::test {
// a small COBA-like network with a Poisson drive, a pulse train, mixed delays, short-term plasticity and STDP
inline const char* network = R"(
dt_ms: 0.1
populations:
  - name: drive
    size: 50
    model: poisson
    params: {rate_hz: 40}
  - name: exc
    size: 400
    model: lif_cond
    integrator: euler
    receptors: [{name: e, tau_ms: 5, e_rev_mV: 0}, {name: i, tau_ms: 10, e_rev_mV: -80}]
    init: {v: {uniform: [-60, -50]}}
  - name: inh
    size: 100
    model: lif_cond
    receptors: [{name: e, tau_ms: 5, e_rev_mV: 0}, {name: i, tau_ms: 10, e_rev_mV: -80}]
    init: {v: {normal: [-55, 3]}}
projections:
  - {from: drive, to: exc, receptor: e, rule: fixed_probability, p: 0.2, weight_nS: 3}
  - {from: exc, to: exc, receptor: e, rule: fixed_probability, p: 0.05, weight_nS: {normal: [2, 0.5]}, delay_ms: {uniform: [0.1, 3]},
     stdp: {a_plus: 0.02, a_minus: 0.021, w_max_nS: 4}}
  - {from: exc, to: inh, receptor: e, rule: fixed_probability, p: 0.05, weight_nS: 3, short_term: {U: 0.3, tau_rec_ms: 200, tau_facil_ms: 50}}
  - {from: inh, to: exc, receptor: i, rule: fixed_probability, p: 0.1, weight_nS: 20, delay_ms: 0.5}
stimuli:
  - {target: exc, kind: pulse_train, first: 0, count: 40, amplitude_nA: 3, width_ms: 1, period_ms: 20}
)";
}  // namespace neuroloop::test
