"""tools/plot_run.py as a user meets it: help, a kind it does not know, a figure the run cannot give."""
import subprocess
import sys

from conftest import REPO

PLOT_RUN = [sys.executable, str(REPO / "tools" / "plot_run.py")]


def plot_run(*args):
    return subprocess.run(PLOT_RUN + [str(a) for a in args], capture_output=True, text=True, timeout=120)


def test_help_exits_0_and_lists_the_kinds():
    r = plot_run("--help")
    assert r.returncode == 0, r.stderr
    for kind in ("pursuit", "climb", "vnr_dog", "gait"):
        assert f"plot_run.py {kind} RUN_DIR" in r.stdout


def test_an_unknown_kind_is_bad_input():
    r = plot_run("climbing", REPO)
    assert r.returncode == 2
    assert "plot_run.py climb RUN_DIR" in r.stderr


def test_a_figure_the_run_did_not_record_is_a_message_not_a_traceback(run_scene):
    run = run_scene("coba", 0.05)
    r = plot_run("climb", run)
    assert r.returncode == 1
    assert r.stderr.startswith("plot_run: a 'climb' figure needs what this run did not record"), r.stderr
    assert "Traceback" not in r.stderr
    r = plot_run("climb", run / "inputs")
    assert r.returncode == 1 and "is not a run directory" in r.stderr, r.stderr


def test_a_link_planted_at_figure_png_is_replaced_not_written_through(run_scene, tmp_path):
    run = run_scene("snake_slithering", 2)
    victim = tmp_path / "victim.txt"
    victim.write_text("not yours")
    figure = run / "figure.png"
    figure.unlink()
    figure.symlink_to(victim)
    r = plot_run("gait", run)
    assert r.returncode == 0, r.stderr
    assert victim.read_text() == "not yours"
    assert not figure.is_symlink() and figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not (run / "figure.png.part").exists()
