# The channel library: standard channels declared as gating particles, for hh, traub_miles and
# compartmental membranes. A brain file loads it with `channel_files: [channels.yaml]` (relative
# to itself) and places a channel with `channels: [{name: km, g_mS_cm2: 2}]`. v in mV, ca in µM,
# rates in 1/ms, times in ms.
channels:
  # M-current: slow non-inactivating K (Yamada, Koch & Adams 1989, as in Destexhe's models)
  - name: km
    e_rev_mV: -90
    gates:
      - {name: w, inf: "1/(1+exp(-(v+35)/10))", tau_ms: "400/(3.3*exp((v+35)/20)+exp(-(v+35)/20))"}
  # A-current: transient K, a³b (Connor & Stevens 1971, in Dayan & Abbott's form)
  - name: ka
    e_rev_mV: -75
    gates:
      - {name: a, power: 3, inf: "(0.0761*exp((v+94.22)/31.84)/(1+exp((v+1.17)/28.93)))^(1/3)", tau_ms: "0.3632+1.158/(1+exp((v+55.96)/20.12))"}
      - {name: b, inf: "1/(1+exp((v+53.3)/14.54))^4", tau_ms: "1.24+2.678/(1+exp((v+50)/16.027))"}
  # high-threshold calcium current, m² (Traub et al. 1991); it fills the membrane's calcium pool
  - name: cal
    e_rev_mV: 120
    calcium: true
    gates:
      - {name: m, power: 2, alpha: "1.6/(1+exp(-0.072*(v-5)))", beta: "0.02*(v+8.9)/(exp((v+8.9)/5)-1)"}
  # calcium-activated K, the slow afterhyperpolarisation: opens with [Ca] (half at 0.5 µM, Hill 2)
  - name: kahp
    e_rev_mV: -90
    gates:
      - {name: q, of: ca, inf: "ca^2/(ca^2+0.25)", tau_ms: "100"}
