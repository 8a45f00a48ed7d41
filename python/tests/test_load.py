"""Loading scenes from files and dicts, overrides, and errors with the command line's locations."""
import textwrap

import pytest

import neuroloop
from conftest import ROOT, run_cli


def test_load_steps_and_reports_time(scene):
    t = neuroloop.load(scene("coba"), overrides={"duration_s": 0.05, "seed": 2})
    assert t.seed == 2 and t.duration == pytest.approx(0.05)
    assert t.time == 0 and not t.done
    assert t.step() == 1 and t.time == pytest.approx(t._core.step_s)
    t.run(0.01)
    assert t.time == pytest.approx(0.01 + t._core.step_s)
    t.run()
    assert t.done and t.time == pytest.approx(0.05)
    assert t.step(10) == 0  # past the end: nothing more
    summary = t.close()
    assert summary["seed"] == 2 and summary["status"] == "completed"


def test_a_dict_scene_reads_like_its_file(scene, tmp_path):
    import yaml

    spec = yaml.safe_load(open(scene("coba")))
    spec["duration_s"] = 0.02
    a = neuroloop.load(spec, relative_to=scene("coba")).run()
    b = neuroloop.load(scene("coba"), overrides={"duration_s": 0.02}).run()
    assert list(a.spikes().t_ms) == list(b.spikes().t_ms)
    assert list(a.spikes().neuron) == list(b.spikes().neuron)
    a.close(), b.close()


def test_a_bad_scene_file_raises_with_its_location(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(textwrap.dedent("""\
        name: bad
        duration_s: 1
        step_ms: -3
    """))
    with pytest.raises(neuroloop.InputError) as e:
        neuroloop.load(bad)
    assert (e.value.file, e.value.line, e.value.col) == (str(bad), 3, 10)
    # the same message as the command line's, which exits 2
    cli = run_cli("check", bad)
    assert cli.returncode == 2
    assert str(e.value) in cli.stderr + cli.stdout


def test_invalid_yaml_and_unknown_keys_are_located(tmp_path):
    broken = tmp_path / "broken.yaml"
    broken.write_text("name: broken\nworld: [1, 2\n")
    with pytest.raises(neuroloop.InputError) as e:
        neuroloop.load(broken)
    assert e.value.file == str(broken) and e.value.line >= 2
    typo = tmp_path / "typo.yaml"
    typo.write_text("name: typo\nduraton_s: 1\n")
    with pytest.raises(neuroloop.InputError) as e:
        neuroloop.load(typo)
    assert (e.value.line, e.value.col) == (2, 1) and "duration_s" in str(e.value)  # did you mean


def test_overrides_are_checked_and_name_the_key(scene):
    with pytest.raises(neuroloop.InputError) as e:
        neuroloop.load(scene("coba"), overrides={"duration_s": -1})
    assert "duration_s" in str(e.value) and e.value.line == 0
    with pytest.raises(neuroloop.InputError):
        neuroloop.load(scene("coba"), overrides={"no_such_key": 1})


def test_a_dict_scene_error_names_its_key(scene):
    with pytest.raises(neuroloop.InputError) as e:
        neuroloop.load({"name": "d", "duration_s": 1, "step_ms": 0}, relative_to=ROOT / "scenes")
    assert "step_ms" in str(e.value) and e.value.line > 0


def test_a_missing_scene_file(tmp_path):
    with pytest.raises(neuroloop.InputError) as e:
        neuroloop.load(tmp_path / "nothing.yaml")
    assert "nothing.yaml" in e.value.file
