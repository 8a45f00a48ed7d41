"""Python transfer functions in the stage plan: declared reads and writes, run at their rate."""
import numpy as np
import pytest

import neuroloop

LEDS = ["1.0 0.35 0.05", "0.95 -0.3 0.05"]  # the scene's own, and one to the right


def slither(scene, led, python_steering):
    import yaml

    spec = yaml.safe_load(open(scene("snake_slither")))
    spec["duration_s"] = 30
    for o in spec["world"]["objects"]:
        if o["name"] == "led":
            o["xyz_m"] = led
    calls = []
    if python_steering:
        spec["transfer_functions"] = [tf for tf in spec["transfer_functions"] if tf["name"] != "steer"]
    t = neuroloop.load(spec, relative_to=scene("snake_slither"))
    if python_steering:
        @t.transfer(rate_hz=100, reads=["sense.dvs.centroid_x"], writes=["motor.gait.bias_deg"])
        def steer(time, centroid_x):
            calls.append(time)
            return 30 * centroid_x

        assert t.writer("motor.gait.bias_deg") == "python.steer"
        assert any(line.split()[:2] == ["motor.gait.bias_deg", "python.steer"] for line in t.wiring().splitlines())
    t.run()
    metrics = t.close()["metrics"]
    return metrics["reach.reached_s"], calls


@pytest.mark.parametrize("led", LEDS)
def test_python_steering_reaches_the_led_as_the_expression_does(scene, led):
    builtin, _ = slither(scene, led, python_steering=False)
    python, calls = slither(scene, led, python_steering=True)
    assert builtin > 0, "the built-in steering did not reach the LED"
    assert python > 0, "the Python steering did not reach the LED"
    # the same rule, run at the same point of the same steps: the same trial
    assert python == pytest.approx(builtin, abs=0.02)
    # at its declared rate: every 10 ms until the goal was reached and beyond
    assert len(calls) == 3000 and calls[0] == pytest.approx(0.01) and np.allclose(np.diff(calls), 0.01)


def drive_spikes(scene, rate_hz):
    """The closed-loop demo with its Poisson drive's rate set from Python instead of its eye."""
    t = neuroloop.load(scene("closed_loop_demo"), overrides={"duration_s": 0.5, "transfer_functions": []})
    counts = []

    @t.transfer(rate_hz=100, reads=["spikes.drive"], writes=["brain.drive.rate_hz"])
    def drive(time, n):
        counts.append(n)
        return rate_hz

    t.run()
    assert sum(counts) == t.spike_counts()["drive"] and len(counts) == 50
    return t.spike_counts()["drive"]


def test_reading_spikes_and_writing_a_brain_input(scene):
    # 100 Poisson neurons for about 0.5 s: 40 Hz gives 4× the spikes of 10 Hz
    slow, fast = drive_spikes(scene, 10), drive_spikes(scene, 40)
    assert slow == pytest.approx(100 * 10 * 0.49, rel=0.25)
    assert fast == pytest.approx(100 * 40 * 0.49, rel=0.15)


def test_a_camera_frame_as_an_array(scene):
    t = neuroloop.load(scene("snake_slither"), overrides={"duration_s": 0.1})
    seen = []

    @t.transfer(rate_hz=100, reads=["camera.dvs"])
    def look(time, image):
        seen.append(image)

    t.run()
    assert seen[-1].shape == (64, 64, 3) and seen[-1].dtype == np.uint8
    assert seen[-1].std() > 0  # the floor and the LED, not a blank frame
    image, taken = t.frame("dvs")
    assert taken > 0 and np.array_equal(image, seen[-1])


def test_wiring_checks_apply_to_python_functions(scene):
    t = neuroloop.load(scene("snake_slither"), overrides={"duration_s": 0.1})
    with pytest.raises(neuroloop.InputError, match="steer") as e:
        @t.transfer(rate_hz=100, writes=["motor.gait.bias_deg"])
        def second_writer(time):
            return 0
    assert e.value.file.endswith("test_transfer.py") and e.value.line > 0
    with pytest.raises(neuroloop.InputError, match="did you mean"):
        t.transfer(rate_hz=100, reads=["sense.dvs.centroid_xx"])(lambda time, x: None)
    with pytest.raises(neuroloop.InputError, match="whole number of loop steps"):
        t.transfer(rate_hz=300, reads=["sense.dvs.centroid_x"])(lambda time, x: None)
    with pytest.raises(neuroloop.InputError, match="population"):
        t.transfer(rate_hz=100, reads=["spikes.nobody"])(lambda time, n: None)
    with pytest.raises(neuroloop.InputError, match="no camera 'eye'"):
        t.transfer(rate_hz=100, reads=["camera.eye"], writes=["mine.a"])(lambda time, im: 1)
    # what was refused left no trace in the wiring: the names are free, the writers unchanged
    t.transfer(rate_hz=100, reads=["sense.dvs.centroid_x"], writes=["mine.a"])(lambda time, x: 2 * x)
    assert t.writer("mine.a") == "python.<lambda>" and "steer" in t.writer("motor.gait.bias_deg")


def test_an_exception_in_a_python_function_ends_the_trial_and_says_why(scene):
    t = neuroloop.load(scene("snake_slither"), overrides={"duration_s": 1})

    @t.transfer(rate_hz=100, reads=["sense.dvs.centroid_x"])
    def broken(time, x):
        if time > 0.2:
            raise ZeroDivisionError("deliberately")

    with pytest.raises(ZeroDivisionError):
        t.run()
    assert t.done
    import json, os
    assert "deliberately" in json.load(open(os.path.join(t.run_dir, "summary.json")))["error"]


def test_a_python_function_cannot_step_or_write_its_own_trial(scene):
    t = neuroloop.load(scene("snake_slither"), overrides={"duration_s": 0.2})

    @t.transfer(rate_hz=100, reads=["sense.dvs.centroid_x"])
    def meddle(time, x):
        t["motor.gait.bias_deg"] = 1

    with pytest.raises(RuntimeError, match="transfer function returns its outputs"):
        t.run()
