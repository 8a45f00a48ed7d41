"""A Braitenberg vehicle's brain, written in PyNN: two eyes of Poisson cells, each exciting the
motor pool on its own side, the pools inhibiting each other. scenes/snake_braitenberg.yaml runs
it as the snake's brain (brain: {pynn: …}): the redness each eye sees sets its rate, and the
difference of the pools' rates steers the gait toward the red screen.

Run alone with any PyNN backend it is a network without input:
    python3 brains/snake_braitenberg.py neuroloop     (or nest, neuron, brian2)
"""

from pyNN.utility import get_simulator

sim, _options = get_simulator()
sim.setup(timestep=0.1)

eye = {side: sim.Population(20, sim.SpikeSourcePoisson(rate=0.0), label=f"eye_{side}") for side in ("left", "right")}
motor = {side: sim.Population(5, sim.IF_cond_exp(tau_m=10.0, tau_refrac=2.0, v_thresh=-52.0), label=f"motor_{side}")
         for side in ("left", "right")}

drive = sim.StaticSynapse(weight=0.008, delay=1.0)
contrast = sim.StaticSynapse(weight=0.01, delay=1.0)
for side, other in (("left", "right"), ("right", "left")):
    sim.Projection(eye[side], motor[side], sim.AllToAllConnector(), drive, receptor_type="excitatory")
    sim.Projection(motor[side], motor[other], sim.AllToAllConnector(), contrast, receptor_type="inhibitory")

for population in motor.values():
    population.record("spikes")
sim.run(1000.0)
print({side: population.mean_spike_count() for side, population in motor.items()})
sim.end()
