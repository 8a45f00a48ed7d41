"""`neuroloop run --export nwb,sonata` read back with h5py: run.nwb's Units, TimeSeries and
events table, and spikes.h5's populations, each compared with the run directory's CSVs.

pynwb is not packaged for Debian, so `nwb_layout_problems` below stands in for its validator: it
checks the parts of the NWB 2.7 core schema that run.nwb uses (README.md, "NWB and SONATA files")."""
import csv
import json
import os
import pathlib
import subprocess
from collections import defaultdict

import h5py
import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
BINARY = os.environ.get("NEUROLOOP_BINARY", str(REPO / "build" / "neuroloop"))


@pytest.fixture(scope="module", params=[("vnr_dog", "2"), ("coba", "0.3")], ids=["vnr_dog", "coba"])
def run_dir(request, tmp_path_factory):
    scene, duration = request.param
    out = tmp_path_factory.mktemp(scene) / "run"
    r = subprocess.run([BINARY, "run", str(REPO / "scenes" / f"{scene}.yaml"), "--duration-s", duration, "--threads", "1",
                        "--no-video", "--export", "nwb,sonata", "--out", str(out)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    assert f"nwb → {out}/run.nwb" in r.stdout and f"sonata → {out}/spikes.h5" in r.stdout, r.stdout
    assert not list(out.glob("*.part")), list(out.iterdir())
    return out


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def spikes_by_neuron(run_dir):
    """(population, neuron) -> spike times [ms] from spikes.csv, in file order."""
    out = defaultdict(list)
    for r in rows(run_dir / "spikes.csv"):
        out[r["population"], int(r["neuron"])].append(float(r["t_ms"]))
    return out


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


TYPED = {"namespace", "neurodata_type", "object_id"}


def nwb_layout_problems(f):
    """What run.nwb lacks of the NWB 2.7 core schema's required parts, as readable lines (none:
    valid as far as these go): the NWBFile root, its required datasets and groups, the Units
    and TimeIntervals DynamicTables (colnames, id, VectorData columns, VectorIndex with its
    target), and each TimeSeries's data attributes and timestamps."""
    problems = []

    def need_attrs(obj, names):
        problems.extend(f"{obj.name}: no attribute {a}" for a in sorted(set(names) - set(obj.attrs)))

    need_attrs(f, TYPED | {"nwb_version"})
    if text(f.attrs.get("neurodata_type", "")) != "NWBFile" or text(f.attrs.get("namespace", "")) != "core":
        problems.append("/: not an NWBFile of namespace core")
    if not text(f.attrs.get("nwb_version", "")).startswith("2."):
        problems.append("/: nwb_version is not 2.x")
    for d in ["identifier", "session_description", "session_start_time", "timestamps_reference_time", "file_create_date"]:
        if not isinstance(f.get(d), h5py.Dataset):
            problems.append(f"/{d}: missing")
    for g in ["acquisition", "analysis", "processing", "stimulus/presentation", "stimulus/templates", "general"]:
        if not isinstance(f.get(g), h5py.Group):
            problems.append(f"/{g}: missing")
    for d in ["session_start_time", "timestamps_reference_time"]:
        if d in f:
            np.datetime64(text(f[d][()])[:26])  # ISO 8601, or this raises

    def dynamic_table(t, kind):
        need_attrs(t, TYPED | {"colnames", "description"})
        if text(t.attrs.get("neurodata_type", "")) != kind:
            problems.append(f"{t.name}: neurodata_type is not {kind}")
        if "id" not in t or text(t["id"].attrs.get("neurodata_type", "")) != "ElementIdentifiers":
            problems.append(f"{t.name}/id: no ElementIdentifiers")
            return
        n = len(t["id"])
        for c in t.attrs.get("colnames", []):
            c = text(c)
            if c not in t:
                problems.append(f"{t.name}: column {c} in colnames is missing")
                continue
            need_attrs(t[c], TYPED | {"description"})
            index = t.get(c + "_index")
            length = len(t[c]) if index is None else len(index)
            if index is not None:
                need_attrs(index, TYPED | {"target"})
                if "target" in index.attrs and f[index.attrs["target"]] != t[c]:
                    problems.append(f"{index.name}: target is not {t[c].name}")
                if len(index) and index[-1] != len(t[c]):
                    problems.append(f"{index.name}: last index is not the length of {c}")
            if length != n:
                problems.append(f"{t.name}/{c}: {length} rows, id has {n}")

    if "units" in f:
        dynamic_table(f["units"], "Units")
    for t in f.get("intervals", {}).values():
        dynamic_table(t, "TimeIntervals")
    for ts in f["acquisition"].values():
        need_attrs(ts, TYPED | {"description", "comments"})
        if "data" not in ts:
            problems.append(f"{ts.name}: no data")
            continue
        need_attrs(ts["data"], {"unit", "conversion", "resolution", "offset"})
        if "timestamps" in ts:
            if len(ts["timestamps"]) != len(ts["data"]):
                problems.append(f"{ts.name}: timestamps and data differ in length")
            need_attrs(ts["timestamps"], {"interval", "unit"})
        elif "starting_time" not in ts:
            problems.append(f"{ts.name}: neither timestamps nor starting_time")
    return problems


def test_nwb_file_has_the_required_layout(run_dir):
    with h5py.File(run_dir / "run.nwb", "r") as f:
        assert nwb_layout_problems(f) == []
        assert "vnr_dog" in text(f["identifier"][()]) or "coba" in text(f["identifier"][()])


def test_the_validator_finds_what_is_missing(run_dir, tmp_path):
    """The validator can fail: a copy with a column's index target, a unit and a group removed."""
    broken = tmp_path / "broken.nwb"
    broken.write_bytes((run_dir / "run.nwb").read_bytes())
    with h5py.File(broken, "r+") as f:
        del f["units/spike_times_index"].attrs["target"]
        first = next(iter(f["acquisition"].values())).name
        del f[first]["data"].attrs["unit"]
        del f["stimulus/templates"]
        problems = nwb_layout_problems(f)
    assert "/units/spike_times_index: no attribute target" in problems
    assert f"{first}/data: no attribute unit" in problems
    assert "/stimulus/templates: missing" in problems


def test_nwb_units_hold_the_spikes_of_spikes_csv(run_dir):
    expected = spikes_by_neuron(run_dir)
    assert sum(map(len, expected.values())) > 0
    with h5py.File(run_dir / "run.nwb", "r") as f:
        u = f["units"]
        times, index = u["spike_times"][:], u["spike_times_index"][:]
        pops, neurons = u["population"].asstr()[:], u["neuron"][:]
        got, start = {}, 0
        for pop, n, end in zip(pops, neurons, index):
            got[pop, int(n)] = list(times[start:end] * 1000)
            start = end
    assert len(times) == sum(map(len, expected.values()))
    for key, t_ms in expected.items():
        np.testing.assert_allclose(got[key], t_ms, rtol=0, atol=1e-9, err_msg=str(key))
    # every other neuron is in the table, silent
    assert all(not t for k, t in got.items() if k not in expected)
    summary_spikes = defaultdict(int)
    for (pop, _), t in got.items():
        summary_spikes[pop] += len(t)
    assert dict(summary_spikes) == json.loads((run_dir / "summary.json").read_text())["spikes"]


def test_every_time_series_has_a_unit_and_the_probe_s_values(run_dir):
    probes = defaultdict(lambda: ([], []))
    for r in rows(run_dir / "traces.csv"):
        probes[r["probe"]][0].append(float(r["t_ms"]))
        probes[r["probe"]][1].append(float(r["value"]))
    assert probes
    with h5py.File(run_dir / "run.nwb", "r") as f:
        acq = f["acquisition"]
        assert sorted(acq) == sorted(probes)
        for name, (t_ms, values) in probes.items():
            data = acq[name]["data"]
            assert text(data.attrs["unit"]), name
            np.testing.assert_array_equal(data[:], values, err_msg=name)
            np.testing.assert_allclose(acq[name]["timestamps"][:] * 1000, t_ms, rtol=0, atol=1e-9, err_msg=name)
        v = next(n for n in probes if n.startswith("brain.") and n.endswith("].v"))
        assert text(acq[v]["data"].attrs["unit"]) == "volts" and acq[v]["data"].attrs["conversion"] == pytest.approx(1e-3)
        if "world.dog.head_pan.angle" in acq:
            assert text(acq["world.dog.head_pan.angle"]["data"].attrs["unit"]) == "radians"
            assert text(acq["world.dog.pos.x"]["data"].attrs["unit"]) == "meters"


def test_nwb_events_table_equals_events_csv(run_dir):
    expected = rows(run_dir / "events.csv")
    with h5py.File(run_dir / "run.nwb", "r") as f:
        e = f["intervals/events"]
        got = list(zip(e["start_time"][:] * 1000, e["source"].asstr()[:], e["event"].asstr()[:], e["detail"].asstr()[:]))
        np.testing.assert_array_equal(e["start_time"][:], e["stop_time"][:])
    assert len(got) == len(expected) > 0
    for (t, source, event, detail), r in zip(got, expected):
        assert (source, event, detail) == (r["source"], r["event"], r["detail"])
        assert t == pytest.approx(float(r["t_ms"]), abs=1e-9)


def test_nwb_general_holds_the_scene_and_its_provenance(run_dir):
    with h5py.File(run_dir / "run.nwb", "r") as f:
        g = f["general"]
        inputs = json.loads((run_dir / "summary.json").read_text())["inputs"]
        scene = next(i for i in inputs if i["role"] == "scene")
        assert g["source_script"][()].decode() == (run_dir / scene["copy"]).read_text()
        assert text(g["source_script"].attrs["file_name"]) == scene["path"]
        assert "--export nwb,sonata" in g["notes"][()].decode()
        collection = g["data_collection"][()].decode()
        assert all(f"{i['role']} {i['path']} sha256:{i['sha256']}" in collection for i in inputs)


def test_sonata_spikes_equal_spikes_csv(run_dir):
    by_pop = defaultdict(lambda: ([], []))
    for r in rows(run_dir / "spikes.csv"):
        by_pop[r["population"]][0].append(float(r["t_ms"]))
        by_pop[r["population"]][1].append(int(r["neuron"]))
    with h5py.File(run_dir / "spikes.h5", "r") as f:
        assert f.attrs["magic"][0] == 0x0A7A
        pops = f["spikes"]
        for pop, (t_ms, ids) in by_pop.items():
            g = pops[pop]
            assert text(g.attrs["sorting"]) == "by_time"
            assert text(g["timestamps"].attrs["units"]) == "ms"
            np.testing.assert_array_equal(g["timestamps"][:], t_ms, err_msg=pop)
            np.testing.assert_array_equal(g["node_ids"][:], ids, err_msg=pop)
            assert np.all(np.diff(g["timestamps"][:]) >= 0)
        assert all(len(pops[p]["timestamps"]) == 0 for p in pops if p not in by_pop)
