"""python3 -m pyNN.neuroloop.export SCRIPT: runs a PyNN script and prints, as JSON, the brain it
builds ({"brain": …}), or where it failed ({"error": {file, line, what}}). A scene's
`brain: {pynn: SCRIPT}` reads it so. The script runs until its first run() call, or to its end;
what it does after (analysis, plots) is not run."""

import json
import os
import runpy
import sys
import traceback


class _Built(Exception):
    pass


def main(script):
    import pyNN.neuroloop as sim
    from . import brain, simulator
    state = simulator.state

    def built(*_args, **_kwargs):
        raise _Built()
    state.run = state.run_until = built
    sys.argv = [script, "neuroloop"]
    out = sys.stdout
    sys.stdout = sys.stderr  # the script's prints are the user's; stdout carries the brain
    try:
        runpy.run_path(script, run_name="__main__")
    except _Built:
        pass
    except SystemExit as e:
        if e.code not in (None, 0):
            return _error(out, script, e, f"the script exited with {e.code}")
    except Exception as e:  # a PyNN error in the script, located at the script's line
        return _error(out, script, e, f"{type(e).__name__}: {e}")
    finally:
        sys.stdout = out
    if not state.populations:
        return _error(out, script, None, "the script made no population")
    _compiled, network = brain.compile_network(state, inline_pairs=True)
    json.dump({"brain": network}, out)
    out.write("\n")
    del sim
    return 0


def _error(out, script, exc, what):
    line = 0
    if exc is not None:
        frames = [f for f in traceback.extract_tb(exc.__traceback__) if os.path.abspath(f.filename) == os.path.abspath(script)]
        line = frames[-1].lineno if frames else 0
    json.dump({"error": {"file": script, "line": line, "col": 1 if line else 0, "what": what,
                         "expected": "a PyNN script that runs with pyNN.neuroloop"}}, out)
    out.write("\n")
    return 2


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: python3 -m pyNN.neuroloop.export SCRIPT.py")
    sys.exit(main(sys.argv[1]))
