"""A trial's failure state, whatever ended it: an error raised in a transfer function, a
numerical blow-up (NumericalError), a closed trial stepped again, and arguments out of range
named as the arguments they are."""
import json
import os

import pytest

import neuroloop

BRAIN = "dt_ms: 0.1\npopulations:\n  - {name: a, size: 2, model: lif_cond}\n"
RUNAWAY = ("dt_ms: 0.1\npopulations:\n  - name: runaway\n    size: 3\n    model: lif_cond\n    integrator: euler\n"
           "    receptors: [{name: e, tau_ms: 1000, e_rev_mV: 0}]\n    init: {g_e: -1000}\n")


def scene_of(tmp_path, brain, duration_s=1):
    (tmp_path / "brain.yaml").write_text(brain)
    scene = tmp_path / "scene.yaml"
    scene.write_text(f"brain: brain.yaml\nduration_s: {duration_s}\nvideo: false\n")
    return str(scene)


def test_an_error_in_a_transfer_function_is_the_trials_failure_and_close_returns_the_summary(tmp_path):
    t = neuroloop.load(scene_of(tmp_path, BRAIN), out=tmp_path / "run")

    @t.transfer(rate_hz=1000, writes=["mine.x"])
    def broken(time):
        if time > 0.01:
            raise ZeroDivisionError("deliberately")
        return 1.0

    with pytest.raises(ZeroDivisionError):
        t.run(0.1)
    assert t.done
    assert t.failure.startswith("ZeroDivisionError: deliberately"), t.failure
    summary = t.close()
    assert summary["status"] == "failed" and "deliberately" in summary["error"]
    assert t.close() is summary
    with pytest.raises(RuntimeError, match="ended by an error in a step: ZeroDivisionError"):
        t.step()


def test_a_numerical_blow_up_raises_numerical_error_naming_the_neuron(tmp_path):
    t = neuroloop.load(scene_of(tmp_path, RUNAWAY), out=tmp_path / "run")
    with pytest.raises(neuroloop.NumericalError, match=r"runaway\[0\].* at t = "):
        t.run()
    assert "runaway[0]" in t.failure and t.done
    with pytest.raises(neuroloop.NumericalError):  # stepping on says it again
        t.step()
    summary = t.close()
    assert summary["status"] == "numerical_failure" and summary["failure"] == t.failure
    assert json.load(open(os.path.join(t.run_dir, "summary.json")))["failure"] == t.failure


def test_a_closed_trial_refuses_to_step(tmp_path):
    t = neuroloop.load(scene_of(tmp_path, BRAIN, 0.05))
    t.run()
    assert t.close()["status"] == "completed"
    with pytest.raises(RuntimeError, match="the trial is closed"):
        t.step()


@pytest.mark.parametrize("call, message", [
    (lambda scene: neuroloop.load(scene, threads=-3), "threads must be a whole number of at least 1"),
    (lambda scene: neuroloop.load(scene, threads=1.5), "threads must be a whole number of at least 1"),
    (lambda scene: neuroloop.load(scene).run(-5), "seconds must be a number of at least 0"),
    (lambda scene: neuroloop.load(scene).run(float("nan")), "seconds must be a number of at least 0"),
    (lambda scene: neuroloop.load(scene).step(-1), "n must be a whole number of at least 0"),
])
def test_arguments_out_of_range_are_named(tmp_path, call, message):
    with pytest.raises(ValueError, match=message) as e:
        call(scene_of(tmp_path, BRAIN))
    assert "incompatible function arguments" not in str(e.value)
