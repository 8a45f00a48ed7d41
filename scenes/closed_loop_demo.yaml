# Robot→neuron and neuron→robot in one loop: a scripted target swings along x; its position
# sets the drive rate; the excitatory population's rate is published back as a signal.
name: closed_loop_demo
brain: ../brains/closed_loop_demo.yaml
duration_s: 2
seed: 7
step_ms: 1
video: false
world:
  objects:
    - {name: target, kind: oscillator, axis: x, amplitude_m: 0.5, frequency_hz: 1, offset_m: 0.5}
transfer_functions:
  - {name: eye, type: poisson_rate, rate_hz: 100, population: drive, signal: world.target.pos.x, gain_hz: 60, offset_hz: 5}
  - {name: motor, type: population_rate, rate_hz: 50, population: exc, output: motor.exc_rate_hz}
