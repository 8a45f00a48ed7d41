"""pyNN.neuroloop against closed forms: a model, connector, source or recording that is wrong
fails here. Times in ms, PyNN's units throughout."""

import json
import math
import subprocess
import sys

import numpy as np
import pytest

import pynn_path  # noqa: F401 — this checkout's backend as pyNN.neuroloop

pyNN = pytest.importorskip("pyNN")
import pyNN.neuroloop as sim  # noqa: E402
from pyNN import errors  # noqa: E402

from conftest import ROOT, run_cli  # noqa: E402


def spikes_of(population):
    return [np.asarray(st.magnitude) for st in population.get_data("spikes").segments[-1].spiketrains]


def signal_of(population, name):
    return next(s for s in population.get_data(name).segments[-1].analogsignals if s.name == name)


def test_IF_cond_exp_with_offset_fires_at_the_closed_form_time_and_its_v_follows_it():
    sim.setup(timestep=0.1)
    cell = sim.Population(1, sim.IF_cond_exp(i_offset=1.0, tau_refrac=2.0), label="cell")
    cell.record(["spikes", "v"])
    sim.run(100.0)
    # v = v_rest + I R (1 − e^{−t/τ}) with R = τ/C = 20 MΩ, so 20 mV; threshold 15 mV above rest
    first = 20.0 * math.log(4.0)
    times = spikes_of(cell)[0]
    assert times[0] == pytest.approx(first, abs=0.1)
    assert np.diff(times) == pytest.approx(first + 2.0, abs=0.2)
    v = signal_of(cell, "v")
    assert v.shape == (1001, 1)  # t = 0 … 100 ms inclusive, as every backend gives
    t = v.times.magnitude
    before = t < 27.0
    assert v.magnitude[before, 0] == pytest.approx(-65 + 20 * (1 - np.exp(-t[before] / 20.0)), abs=1e-3)


def test_cells_that_differ_in_a_model_parameter_each_follow_their_own():
    sim.setup(timestep=0.1)
    tau = np.array([20.0, 30.0, 20.0, 30.0, 40.0])
    cells = sim.Population(5, sim.IF_cond_exp(i_offset=1.0, tau_m=tau, tau_refrac=50.0), label="mixed")
    source = sim.Population(1, sim.SpikeSourceArray(spike_times=[1.0]), label="source")
    prj = sim.Projection(source, cells, sim.AllToAllConnector(), sim.StaticSynapse(weight=0.0, delay=1.0))
    cells.record("spikes")
    sim.run(60.0)
    # I R = τ mV above rest, threshold 15 mV up: t = τ ln(τ / (τ − 15))
    expected = tau * np.log(tau / (tau - 15.0))
    first = np.array([times[0] for times in spikes_of(cells)])
    assert first == pytest.approx(expected, abs=0.1)
    assert len(prj) == 5 and sorted(int(j) for _i, j, _w in prj.get("weight", format="list")) == list(range(5))


def test_IF_curr_exp_integrates_exactly_and_takes_initial_values():
    sim.setup(timestep=0.1)
    cell = sim.Population(2, sim.IF_curr_exp(i_offset=0.5, v_thresh=0.0), label="cell")
    cell.initialize(v=np.array([-70.0, -60.0]))
    cell.record("v")
    sim.run(50.0)
    v = signal_of(cell, "v").magnitude
    t = np.arange(v.shape[0]) * 0.1
    for k, v0 in enumerate([-70.0, -60.0]):  # R = 20 MΩ: v∞ = −65 + 10 mV
        assert v[:, k] == pytest.approx(-55 + (v0 + 55) * np.exp(-t / 20.0), abs=1e-6)


def test_a_spike_moves_the_conductance_by_its_weight_after_its_delay():
    sim.setup(timestep=0.1)
    source = sim.Population(1, sim.SpikeSourceArray(spike_times=[10.0]), label="source")
    cell = sim.Population(1, sim.IF_cond_exp(tau_syn_E=5.0), label="cell")
    sim.Projection(source, cell, sim.OneToOneConnector(), sim.StaticSynapse(weight=0.004, delay=1.5),
                   receptor_type="excitatory")
    cell.record("gsyn_exc")
    sim.run(40.0)
    g = signal_of(cell, "gsyn_exc")
    assert str(g.units.dimensionality) == "uS"
    t, g = g.times.magnitude, g.magnitude[:, 0]
    assert np.all(g[t < 11.4] == 0)
    after = t >= 11.55
    arrival = t[after][0]
    assert arrival == pytest.approx(11.5, abs=0.1 + 1e-9)
    assert g[after] == pytest.approx(0.004 * np.exp(-(t[after] - arrival) / 5.0), rel=1e-6)


def test_a_dc_source_acts_only_between_start_and_stop():
    sim.setup(timestep=0.1)
    cell = sim.Population(1, sim.IF_curr_exp(v_thresh=100.0), label="cell")
    sim.DCSource(amplitude=0.5, start=20.0, stop=60.0).inject_into(cell)
    cell.record("v")
    sim.run(100.0)
    v = signal_of(cell, "v").magnitude[:, 0]
    t = np.arange(v.size) * 0.1
    assert np.all(np.abs(v[t < 20.0] + 65.0) < 1e-9)
    assert v[np.argmin(np.abs(t - 60.0))] == pytest.approx(-65 + 10 * (1 - math.exp(-40 / 20.0)), abs=0.05)
    assert v[-1] < v[np.argmin(np.abs(t - 60.0))] - 5  # decays back after the stop


@pytest.mark.parametrize("n_pre,n_post", [(30, 40), (50, 50)])
def test_connectors_make_what_they_promise(n_pre, n_post):
    sim.setup(timestep=0.1, rng_seed=3)
    a = sim.Population(n_pre, sim.IF_cond_exp(), label="a")
    b = sim.Population(n_post, sim.IF_cond_exp(), label="b")
    syn = sim.StaticSynapse(weight=0.002, delay=0.5)
    all_to_all = sim.Projection(a, b, sim.AllToAllConnector(), syn)
    assert len(all_to_all) == n_pre * n_post
    w, d = all_to_all.get(["weight", "delay"], format="array")
    assert np.allclose(w, 0.002) and np.allclose(d, 0.5)
    no_self = sim.Projection(b, b, sim.AllToAllConnector(allow_self_connections=False), syn)
    pairs = np.array(no_self.get("weight", format="list"))[:, :2]
    assert len(pairs) == n_post * (n_post - 1) and not np.any(pairs[:, 0] == pairs[:, 1])
    fixed = sim.Projection(a, b, sim.FixedProbabilityConnector(0.2), syn)
    expected = 0.2 * n_pre * n_post
    assert abs(len(fixed) - expected) < 4 * math.sqrt(expected * 0.8)
    indegree = sim.Projection(a, b, sim.FixedNumberPreConnector(7), syn)
    pairs = np.array(indegree.get("weight", format="list"))[:, :2].astype(int)
    for j in range(n_post):
        pres = pairs[pairs[:, 1] == j, 0]
        assert len(pres) == 7 and len(set(pres)) == 7
    if n_pre == n_post:
        one = np.array(sim.Projection(a, b, sim.OneToOneConnector(), syn).get("weight", format="list"))
        assert np.array_equal(one[:, 0], one[:, 1]) and len(one) == n_pre


def test_a_list_connector_keeps_each_weight_and_delay_in_pynn_units():
    sim.setup(timestep=0.1)
    a = sim.Population(3, sim.IF_curr_exp(), label="a")
    b = sim.Population(2, sim.IF_curr_exp(), label="b")
    given = [(0, 1, 0.25, 1.2), (2, 0, -0.5, 3.4), (1, 1, 0.125, 0.1)]
    prj = sim.Projection(a, b, sim.FromListConnector(given, column_names=["weight", "delay"]))
    got = sorted(prj.get(["weight", "delay"], format="list"))
    assert got == pytest.approx(sorted(given))


def test_a_poisson_source_fires_at_its_rate_and_only_in_its_window():
    sim.setup(timestep=0.1, rng_seed=5)
    source = sim.Population(500, sim.SpikeSourcePoisson(rate=40.0, start=200.0, duration=300.0), label="drive")
    source.record("spikes")
    sim.run(700.0)
    times = np.concatenate(spikes_of(source))
    assert times.min() >= 200.0 and times.max() < 500.0
    expected = 500 * 40.0 * 0.3
    assert abs(times.size - expected) < 4 * math.sqrt(expected)


def test_reset_runs_the_same_network_again():
    sim.setup(timestep=0.1, rng_seed=2)
    drive = sim.Population(50, sim.SpikeSourcePoisson(rate=50.0), label="drive")
    cells = sim.Population(20, sim.IF_cond_exp(), label="cells")
    sim.Projection(drive, cells, sim.FixedProbabilityConnector(0.3), sim.StaticSynapse(weight=0.01))
    cells.record("spikes")
    sim.run(200.0)
    sim.reset()
    sim.run(200.0)
    segments = cells.get_data("spikes").segments
    assert len(segments) == 2
    first, second = ([np.asarray(st.magnitude) for st in s.spiketrains] for s in segments)
    assert sum(len(s) for s in first) > 0
    assert all(np.array_equal(x, y) for x, y in zip(first, second))


def test_bad_input_fails_as_pynn_says():
    sim.setup(timestep=0.1)
    with pytest.raises(errors.NonExistentParameterError):
        sim.IF_cond_exp(tau_mem=10.0)
    cells = sim.Population(2, sim.IF_cond_exp(), label="cells")
    with pytest.raises(errors.RecordingError):
        cells.record("w")
    with pytest.raises(errors.ConnectionError):
        sim.Projection(cells, cells, sim.AllToAllConnector(), receptor_type="nmda")
    with pytest.raises(errors.InvalidParameterValueError):
        sim.Population(1, sim.SpikeSourceArray(spike_times=[5.0, 2.0]))
    with pytest.raises(ValueError):
        sim.StepCurrentSource(times=[0.4, 0.2], amplitudes=[0.5, 0.5])
    with pytest.raises(errors.NoModelAvailableError):
        sim.GIF_cond_exp()


def test_get_simulator_finds_the_backend():
    from pyNN.utility import get_simulator
    saved = sys.argv
    sys.argv = ["script.py", "neuroloop"]
    try:
        module, _ = get_simulator()
    finally:
        sys.argv = saved
    assert module is sim


BRAITENBERG = """
import pyNN.neuroloop as sim
sim.setup(timestep=0.1)
left = sim.Population(3, sim.IF_cond_exp(i_offset=0.8), label="left eye")
motor = sim.Population(2, sim.IF_cond_exp(), label="motor")
drive = sim.Population(5, sim.SpikeSourcePoisson(rate=200.0), label="drive")
sim.Projection(left, motor, sim.AllToAllConnector(), sim.StaticSynapse(weight=0.05, delay=1.0))
sim.run(1000.0)
raise RuntimeError("not reached: export stops at run()")
"""


def test_a_scene_brain_may_be_a_pynn_script(tmp_path):
    script = tmp_path / "brain.py"
    script.write_text(BRAITENBERG)
    scene = tmp_path / "scene.yaml"
    scene.write_text(json.dumps({"name": "pynn_scene", "brain": {"pynn": "brain.py"}, "duration_s": 0.2, "step_ms": 1,
                                 "video": False}))
    done = run_cli("run", scene, "--out", tmp_path / "run")
    assert done.returncode == 0, done.stderr
    spikes = (tmp_path / "run" / "spikes.csv").read_text().splitlines()
    populations = {line.split(",")[1] for line in spikes[1:]}
    assert "left_eye" in populations and "motor" in populations  # labels as the brain's names
    assert "drive" in populations  # the source's rate is the brain's, with no Python to set it


def test_a_failing_pynn_script_is_refused_at_its_line(tmp_path):
    script = tmp_path / "brain.py"
    script.write_text("import pyNN.neuroloop as sim\nsim.setup()\nsim.IF_cond_exp(tau_mem=3)\n")
    scene = tmp_path / "scene.yaml"
    scene.write_text(json.dumps({"name": "bad", "brain": {"pynn": "brain.py"}, "video": False}))
    done = run_cli("check", scene)
    assert done.returncode == 2
    assert f"{script}:3:1:" in done.stderr and "NonExistentParameterError" in done.stderr


def test_tsodyks_markram_depresses_the_second_spike_by_the_closed_form():
    sim.setup(timestep=0.1)
    source = sim.Population(1, sim.SpikeSourceArray(spike_times=[10.0, 20.0]), label="source")
    cell = sim.Population(1, sim.IF_cond_exp(tau_syn_E=2.0, v_thresh=100.0), label="cell")
    synapse = sim.TsodyksMarkramSynapse(U=0.5, tau_rec=800.0, tau_facil=0.0, weight=0.01, delay=1.0)
    sim.Projection(source, cell, sim.OneToOneConnector(), synapse, receptor_type="excitatory")
    cell.record("gsyn_exc")
    sim.run(30.0)
    g = signal_of(cell, "gsyn_exc").magnitude[:, 0]
    jumps = np.flatnonzero(np.diff(g) > 1e-9)
    assert len(jumps) == 2
    first = g[jumps[0] + 1]
    second = g[jumps[1] + 1] - g[jumps[1]] * math.exp(-0.1 / 2.0)
    assert first == pytest.approx(0.5 * 0.01, rel=1e-6)  # u = U on the first spike
    recovered = 1 - 0.5 * math.exp(-10.0 / 800.0)         # R after one spike and 10 ms
    assert second == pytest.approx(0.5 * recovered * 0.01, rel=1e-4)


def test_a_change_between_runs_goes_on_from_the_state_reached():
    sim.setup(timestep=0.1)
    cell = sim.Population(1, sim.IF_curr_exp(v_thresh=100.0), label="cell")
    source = sim.DCSource(amplitude=0.5, start=0.0)
    source.inject_into(cell)
    cell.record("v")
    sim.run(40.0)
    source.amplitude = 1.0
    sim.run(40.0)
    v = signal_of(cell, "v").magnitude[:, 0]
    t = np.arange(v.size) * 0.1
    assert v.size == 801
    v40 = -65 + 10 * (1 - math.exp(-40 / 20.0))
    after = t > 40.05
    # from v(40) toward −65 + 20 mV, as one continuous membrane (no restart at the change)
    assert v[after] == pytest.approx(-45 + (v40 + 45) * np.exp(-(t[after] - 40.0) / 20.0), abs=0.03)


def test_an_ac_source_is_its_sine_from_its_start_and_reads_back():
    sim.setup(timestep=0.1)
    cell = sim.Population(1, sim.IF_curr_exp(v_thresh=100.0), label="cell")
    source = sim.ACSource(amplitude=0.4, offset=0.1, frequency=25.0, phase=0.0, start=10.0, stop=90.0)
    source.inject_into(cell)
    source.record()
    sim.run(100.0)
    current = source.get_data()
    t, i = current.times.magnitude, current.magnitude.reshape(-1)
    on = (t >= 10.0 - 1e-9) & (t < 90.0 - 1e-9)
    assert np.all(i[~on] == 0)
    assert i[on] == pytest.approx(0.1 + 0.4 * np.sin(2 * np.pi * 25.0 * (t[on] - 10.0) / 1000.0), abs=1e-9)


def test_without_engine_connectors_the_network_is_the_one_pynn_draws():
    import pyNN.mock as mock
    drawn = []
    for backend, extra in ((mock, {}), (sim, {"engine_connectors": False})):
        backend.setup(timestep=0.1, **extra)
        a = backend.Population(40, backend.IF_cond_exp(), label="a")
        b = backend.Population(30, backend.IF_cond_exp(), label="b")
        rng = pyNN.random.NumpyRNG(seed=77)
        prj = backend.Projection(a, b, backend.FixedProbabilityConnector(0.3, rng=rng),
                                 backend.StaticSynapse(weight=pyNN.random.RandomDistribution("uniform", (0.001, 0.002), rng=rng)))
        drawn.append(sorted((int(i), int(j), round(w, 12)) for i, j, w in prj.get("weight", format="list")))
    assert len(drawn[0]) > 200 and drawn[0] == drawn[1]


def test_a_native_cell_type_is_the_engine_model_with_its_parameters():
    sim.setup(timestep=0.1)
    Native = sim.native_cell_type("lif_cond")
    assert {"C_pF", "g_L_nS", "V_th_mV", "tau_syn_E"} <= set(Native.default_parameters)
    cell = sim.Population(1, Native(C_pF=100.0, g_L_nS=10.0, E_L_mV=-60.0, V_th_mV=-50.0, V_reset_mV=-60.0, t_ref_ms=0.0), label="n")
    cell.initialize(v=-60.0)
    sim.DCSource(amplitude=0.2).inject_into(cell)
    cell.record("spikes")
    sim.run(100.0)
    # I / g_L = 20 mV above rest, threshold 10 mV up: t = τ ln 2 with τ = C / g_L = 10 ms
    assert spikes_of(cell)[0][0] == pytest.approx(10 * math.log(2), abs=0.1 + 1e-9)
    with pytest.raises(errors.NoModelAvailableError):
        sim.native_cell_type("no_such_model")
