"""The brain on MPI ranks, end to end through the CLI: a run under `mpirun -np N` writes the same
spikes.csv, events.csv and traces.csv, byte for byte, as the run on one rank, for several seeds,
rank counts and threads per rank; bad input and numerical failure end every rank with rank 0's
status. Loopback only (the self and shared-memory transports); as root, OpenMPI must be told."""
import json
import os
import subprocess

import pytest

BINARY = os.environ["NEUROLOOP_BINARY"]
MPIRUN = os.environ.get("NEUROLOOP_MPIRUN", "mpirun")
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_btl="self,vader", OMPI_MCA_rmaps_base_oversubscribe="1")
COMPARED = ("spikes.csv", "events.csv", "traces.csv")


def run(out, scene, ranks=1, threads=1, duration_s=0.2, seed=None, extra=()):
    cmd = [BINARY, "run", scene, "--out", str(out), "--duration-s", str(duration_s), "--threads", str(threads), "--no-video"]
    if seed is not None:
        cmd += ["--seed", str(seed)]
    cmd += list(extra)
    if ranks > 1:
        cmd = [MPIRUN, "-np", str(ranks), "--oversubscribe"] + cmd
    return subprocess.run(cmd, env=ENV, capture_output=True, text=True, timeout=300)


def files(out):
    return {name: (out / name).read_bytes() for name in COMPARED if (out / name).exists()}


def expect_same(one, many):
    a, b = files(one), files(many)
    assert set(a) == set(b)
    for name in a:
        assert a[name] == b[name], f"{name} differs between {one.name} and {many.name}"


# each seed against half of the rank × thread counts, so that both seeds and all counts are seen
@pytest.mark.parametrize("seed,layouts", [(1, [(2, 1), (4, 2)]), (7, [(2, 2), (4, 1)])])
def test_coba_same_spikes_on_ranks_and_threads(tmp_path, seed, layouts):
    one = tmp_path / "one"
    assert run(one, "scenes/coba.yaml", seed=seed).returncode == 0
    spikes = (one / "spikes.csv").read_text().count("\n") - 1
    assert spikes > 1000  # an active network, so equality says something
    summary = json.loads((one / "summary.json").read_text())
    for ranks, threads in layouts:
        many = tmp_path / f"r{ranks}t{threads}"
        r = run(many, "scenes/coba.yaml", ranks, threads, seed=seed)
        assert r.returncode == 0, r.stderr
        expect_same(one, many)
        s = json.loads((many / "summary.json").read_text())
        # every rank's synapses and events are counted on rank 0
        assert s["synapses"] == summary["synapses"]
        assert s["synaptic_events"] == summary["synaptic_events"]
        assert s["brain"]["ranks"] == ranks
        assert 0 < s["brain"]["bytes_per_synapse"] <= 12
        assert sorted(p.name for p in many.iterdir()) == sorted(p.name for p in one.iterdir())


def test_closed_loop_same_events_on_two_ranks(tmp_path):
    # the snake's eyes follow the ball: Poisson rates set from the camera on rank 0 reach the
    # other rank, whose integrator neurons' state comes back to steer the eyes (traces.csv)
    one, two = tmp_path / "one", tmp_path / "two"
    assert run(one, "scenes/snake_pursuit.yaml", duration_s=0.3).returncode == 0
    r = run(two, "scenes/snake_pursuit.yaml", 2, duration_s=0.3)
    assert r.returncode == 0, r.stderr
    assert (one / "spikes.csv").read_text().count("\n") > 100
    assert "cmd.snake.eye_version" in (one / "traces.csv").read_text()
    expect_same(one, two)


def test_bad_input_ends_every_rank_with_status_2(tmp_path):
    scene = tmp_path / "bad.yaml"
    brain = os.path.abspath("brains/coba.yaml")
    scene.write_text(f"name: bad\nbrain: {brain}\nduration_s: 1\nstep_ms: 1\nvideo: false\nbogus_key: 3\n")
    r = run(tmp_path / "out", str(scene), 2)
    assert r.returncode == 2
    assert r.stderr.count("bogus_key") == 1  # said once, by rank 0
    assert not (tmp_path / "out").exists()


def test_a_blow_up_on_another_rank_exits_3_naming_the_neuron_and_time(tmp_path):
    # 7 neurons over 2 ranks: the runaway population (a negative conductance larger than the leak)
    # is rank 1's, so rank 0 can only name it from what rank 1 reported
    brain = tmp_path / "brain.yaml"
    brain.write_text("dt_ms: 0.1\npopulations:\n"
                     "  - {name: calm, size: 4, model: lif_cond}\n"
                     "  - name: runaway\n    size: 3\n    model: lif_cond\n    integrator: euler\n"
                     "    receptors: [{name: e, tau_ms: 1000, e_rev_mV: 0}]\n    init: {g_e: -1000}\n")
    scene = tmp_path / "scene.yaml"
    scene.write_text(f"name: blow_up\nbrain: {brain}\nduration_s: 2\nvideo: false\n")
    one, two = tmp_path / "one", tmp_path / "two"
    r1 = run(one, str(scene), duration_s=2)
    r2 = run(two, str(scene), 2, duration_s=2)
    assert r1.returncode == 3 and r2.returncode == 3, r2.stderr
    failure = json.loads((one / "summary.json").read_text())["failure"]
    assert "runaway[0]" in failure and " at t = " in failure
    assert json.loads((two / "summary.json").read_text())["failure"] == failure
    assert failure in r2.stderr and r2.stderr.count(failure) == 1  # said once, by rank 0
    assert f"numerical_failure,{failure}" in (two / "events.csv").read_text()
    expect_same(one, two)


def test_a_rank_bound_to_one_core_runs_one_thread(tmp_path):
    # without --threads a rank takes the cores it may run on: under --bind-to core, one
    cmd = [MPIRUN, "-np", "2", "--oversubscribe", "--bind-to", "core", BINARY, "run", "scenes/coba.yaml",
           "--out", str(tmp_path / "bound"), "--duration-s", "0.05", "--no-video"]
    r = subprocess.run(cmd, env=ENV, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert json.loads((tmp_path / "bound" / "summary.json").read_text())["threads"] == 1


def test_plasticity_is_refused_on_ranks(tmp_path):
    r = run(tmp_path / "out", "scenes/vnr_dog_learning.yaml", 2)
    assert r.returncode == 2
    assert "does not run on several ranks yet" in r.stderr and ".yaml:" in r.stderr


def test_scaled_microcircuit_same_spikes_on_two_ranks(tmp_path):
    # Potjans & Diesmann at 2 % (1,543 neurons, 64 projections of multapses, Poisson background
    # drawn per neuron and step): the streams by (seed, name, neuron) give every rank the same draws
    scene = tmp_path / "microcircuit.yaml"
    brain = os.path.abspath("brains/potjans_diesmann.yaml")
    scene.write_text(f"name: microcircuit\nbrain: {brain}\nbrain_scale: 0.02\nduration_s: 0.3\nseed: 3\nstep_ms: 1\nvideo: false\n")
    one, two = tmp_path / "one", tmp_path / "two"
    assert run(one, str(scene), duration_s=0.3).returncode == 0
    r = run(two, str(scene), 2, 2, duration_s=0.3)
    assert r.returncode == 0, r.stderr
    assert (one / "spikes.csv").read_text().count("\n") > 200
    expect_same(one, two)


def test_a_step_where_many_fire_at_once(tmp_path):
    # 400 identical neurons driven alike fire in the same steps, more than the block of ids a
    # rank sends with its count: the rest follows in a second exchange, in the same order
    brain = tmp_path / "synchronous.yaml"
    brain.write_text("""dt_ms: 0.1
populations:
  - {name: a, size: 400, model: lif_cond, receptors: [{name: exc, tau_ms: 5, e_rev_mV: 0}]}
  - name: b
    size: 100
    model: lif_cond
    receptors: [{name: exc, tau_ms: 5, e_rev_mV: 0}]
    init: {v: {uniform: [-70, -55]}}
projections:
  - {name: ab, from: a, to: b, receptor: exc, rule: fixed_probability, p: 0.1, weight_nS: 2, delay_ms: 0.1}
stimuli:
  - {name: drive, target: a, kind: step, amplitude_nA: 1}
""")
    scene = tmp_path / "synchronous_scene.yaml"
    scene.write_text(f"name: synchronous\nbrain: {brain}\nduration_s: 0.2\nseed: 1\nstep_ms: 1\nvideo: false\n")
    one, two = tmp_path / "one", tmp_path / "two"
    assert run(one, str(scene)).returncode == 0
    r = run(two, str(scene), 2)
    assert r.returncode == 0, r.stderr
    rows = (one / "spikes.csv").read_text().splitlines()[1:]
    per_step = {}
    for row in rows:
        t, population, _ = row.split(",")
        per_step[(t, population)] = per_step.get((t, population), 0) + 1
    assert max(per_step.values()) == 400  # all of a at once: 200 on each rank
    assert any(p == "b" for _, p in per_step)
    expect_same(one, two)


def test_sigterm_to_another_rank_stops_the_run_as_it_does_on_rank_0(tmp_path):
    # the second rank's own process gets SIGTERM: every rank ends, rank 0 flushes and writes
    # summary.json ("interrupted") and the run exits 143, as when rank 0 gets it
    import signal
    import time
    scene = str(__import__("pathlib").Path(__file__).resolve().parents[2] / "scenes" / "coba.yaml")
    out = tmp_path / "run"
    cmd = [MPIRUN, "-np", "2", "--oversubscribe", BINARY, "run", scene, "--out", str(out), "--duration-s", "300", "--threads", "1", "--no-video"]
    p = subprocess.Popen(cmd, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        pid = None
        for _ in range(600):  # the rank that is not rank 0: a neuroloop child whose OMPI rank is 1
            time.sleep(0.1)
            for d in os.listdir("/proc"):
                if not d.isdigit():
                    continue
                try:
                    env = open(f"/proc/{d}/environ", "rb").read().split(b"\0")
                    exe = os.readlink(f"/proc/{d}/exe")
                except OSError:
                    continue
                if exe.endswith("neuroloop") and b"OMPI_COMM_WORLD_RANK=1" in env:
                    pid = int(d)
            if pid and (out / "traces.csv.part").exists() and (out / "traces.csv.part").stat().st_size > 0:
                break
        assert pid, "rank 1 was not found"
        os.kill(pid, signal.SIGTERM)
        stdout, stderr = p.communicate(timeout=60)
    finally:
        if p.poll() is None:
            p.kill()
    assert p.returncode == 143, stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "interrupted", summary["status"]
    assert "stopped by signal" in (out / "events.csv").read_text()
