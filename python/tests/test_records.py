"""Stepping from Python runs the trial the command line runs: the same seed gives the same
spikes.csv and events.csv byte for byte, and the arrays are what the run directory's files hold."""
import csv

import numpy as np
import pytest

import neuroloop
from conftest import run_cli


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


@pytest.mark.parametrize("name,seconds,seed,threads", [("coba", 0.2, 3, 1), ("snake_slither", 1.0, 2, 2), ("vnr_dog", 1.0, 5, 1)])
def test_stepping_equals_the_command_line(scene, tmp_path, name, seconds, seed, threads):
    cli = tmp_path / "cli"
    r = run_cli("run", scene(name), "--out", cli, "--duration-s", seconds, "--seed", seed, "--threads", 1, "--no-video")
    assert r.returncode == 0, r.stderr
    py = tmp_path / "py"
    t = neuroloop.load(scene(name), overrides={"duration_s": seconds, "seed": seed}, out=py, threads=threads, video=False)
    # in uneven pieces, reading signals between them, as a script would
    while not t.done:
        t.step(7)
        t[t.signals[0]] if t.signals else None
    assert t.close()["status"] == "completed"
    for f in ("spikes.csv", "events.csv"):
        assert (py / f).read_bytes() == (cli / f).read_bytes(), f


def test_arrays_are_the_run_directory_files(scene, tmp_path):
    t = neuroloop.load(scene("vnr_dog"), overrides={"duration_s": 1.5, "seed": 4}, out=tmp_path / "r", video=False)
    t.run()
    t.close()  # the records stay in memory
    spikes, events, traces = t.spikes(), t.events(), t.traces()

    header, rows = read_csv(tmp_path / "r" / "spikes.csv")
    assert header == ["t_ms", "population", "neuron"] and len(rows) > 100
    assert len(rows) == len(spikes.t_ms)
    np.testing.assert_allclose(spikes.t_ms, [float(r[0]) for r in rows], atol=1e-9)
    assert [t.populations[p] for p in spikes.population] == [r[1] for r in rows]
    assert list(spikes.neuron) == [int(r[2]) for r in rows]
    # one population's spikes are that population's rows
    pop = rows[len(rows) // 2][1]
    assert len(t.spikes(pop).t_ms) == sum(r[1] == pop for r in rows)

    header, rows = read_csv(tmp_path / "r" / "events.csv")
    assert [list(x) for x in zip(*rows)][1:] == [events.source, events.event, events.detail]
    np.testing.assert_allclose(events.t_ms, [float(r[0]) for r in rows], atol=5e-4)

    header, rows = read_csv(tmp_path / "r" / "traces.csv")
    by_name = {}
    for r in rows:
        by_name.setdefault(r[1], []).append((float(r[0]), float(r[2])))
    assert set(by_name) == set(traces) and len(by_name) > 10
    for name, samples in by_name.items():
        tt, vv = traces[name]
        np.testing.assert_allclose(tt, [s[0] for s in samples], atol=5e-4)
        np.testing.assert_allclose(vv, [s[1] for s in samples], rtol=1e-8, atol=1e-300)


def test_spike_counts_agree_with_the_spikes(scene):
    t = neuroloop.load(scene("coba"), overrides={"duration_s": 0.1})
    t.run()
    counts, s = t.spike_counts(), t.spikes()
    for i, name in enumerate(t.populations):
        assert counts[name] == int(np.sum(s.population == i))
    assert sum(counts.values()) > 0


def test_dvs_events_are_the_recorded_file(scene, tmp_path):
    t = neuroloop.load(scene("snake_slither"), overrides={"duration_s": 0.5, "sensors": [
        {"name": "dvs", "kind": "dvs", "camera": "dvs", "window_ms": 100, "record": True}]}, out=tmp_path / "r", video=False)
    t.keep_events("dvs")
    seen = []

    @t.transfer(rate_hz=50, reads=["events.dvs"])
    def look(time, events):
        seen.append(events)

    t.run()
    t.close()
    ev = t.dvs_events("dvs")
    rows = np.loadtxt(tmp_path / "r" / "dvs_events.csv", delimiter=",", skiprows=1, dtype=np.int64)
    assert len(ev) > 100 and len(ev) == len(rows)
    assert (ev["x"] == rows[:, 0]).all() and (ev["y"] == rows[:, 1]).all() and (ev["t_us"] == rows[:, 2]).all() and (ev["p"] == rows[:, 3]).all()
    # the transfer function saw each event once, in order, up to its last call
    together = np.concatenate(seen)
    assert (together == ev[:len(together)]).all() and len(together) > len(ev) // 2
