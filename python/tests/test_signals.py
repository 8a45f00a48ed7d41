"""Signals read and written by name between steps, with the wiring's checks."""
import pytest

import neuroloop


def test_signals_read_what_the_world_publishes(scene):
    t = neuroloop.load(scene("snake_slither"), overrides={"duration_s": 0.2})
    assert "world.snake.pos.x" in t.signals
    x0 = t["world.snake.pos.x"]
    t.run()
    assert t["world.snake.pos.x"] != x0  # it slithered
    assert "steer" in t.writer("motor.gait.bias_deg")
    with pytest.raises(KeyError, match="did you mean"):
        t["world.snake.pos.xx"]


def test_python_drives_a_channel_no_one_writes(scene):
    # the turning bias steers the snake, set from Python: to the right (+) it ends up to the right (−y)
    def heading_after(bias):
        spec_overrides = {"duration_s": 6, "transfer_functions": []}
        t = neuroloop.load(scene("snake_slither"), overrides=spec_overrides)
        t["motor.gait.bias_deg"] = bias
        assert t.writer("motor.gait.bias_deg") == "python"
        t.run()
        y = t["world.snake.pos.y"]
        t.close()
        return y

    assert heading_after(-20) > heading_after(20) + 0.2


def test_a_channel_with_a_writer_cannot_be_set(scene):
    t = neuroloop.load(scene("snake_slither"), overrides={"duration_s": 0.1})
    with pytest.raises(neuroloop.InputError, match="steer"):
        t["motor.gait.bias_deg"] = 3
