#!/usr/bin/env python3
"""Runs PyNN's own system scenarios (test/system/scenarios/ of a PyNN source checkout) against one
PyNN backend, each in its own subprocess with a timeout, and prints passed / failed / crashed /
not applicable per scenario with totals.

Why: these 64 scenarios are the suite PyNN's backends (pyNN.neuron, pyNN.nest, pyNN.brian2) are
held to; running them on pyNN.neuron gives the reference numbers that pyNN.neuroloop is compared
against. PyNN drives them through nose generators (test/system/test_<sim>.py yields each
registered scenario with the simulator module, skipping those whose @register(exclude=...) names
that simulator). This does the same without nose: nose.tools, nose.plugins.skip and testconfig are
replaced by small stand-ins when they are not installed, and a segfault or hang in one scenario
costs only that scenario.

  /usr/bin/python3 tools/pynn_system_scenarios.py SRC neuron        # pyNN.neuron
  /usr/bin/python3 tools/pynn_system_scenarios.py SRC neuroloop     # pyNN.neuroloop
  ... SRC neuroloop --module M --pythonpath DIR   backend module M (not pyNN.neuroloop), DIR first on sys.path
  --all             also run the scenarios whose registration excludes this simulator
  --only NAME ...   just these scenarios;  --timeout S (300);  -j N parallel jobs (1)
  --logs DIR        keep each scenario's output in DIR/NAME.log
SRC is the checkout (only its test/system/ is imported; pyNN itself comes from sys.path, e.g.
Debian's python3-pynn). Exit status 1 when any scenario failed or crashed.
"""
import argparse
import json
import os
import signal
import subprocess
import sys
import tempfile
import traceback
import types
from concurrent.futures import ThreadPoolExecutor


def install_stand_ins():
    """nose (unmaintained, not in Debian's python3 set here) and nose-testconfig, as used by the scenarios."""
    import unittest
    try:
        import nose.tools  # noqa: F401
        import nose.plugins.skip  # noqa: F401
    except ImportError:
        class _Case(unittest.TestCase):
            maxDiff = None

            def nop(self):
                pass
        case = _Case("nop")
        tools = types.ModuleType("nose.tools")
        for name in dir(case):  # assertAlmostEqual -> assert_almost_equal, as nose.tools does
            if name.startswith("assert") and "_" not in name:
                pep8 = "".join("_" + c.lower() if c.isupper() else c for c in name)
                setattr(tools, pep8, getattr(case, name))
        skip = types.ModuleType("nose.plugins.skip")
        skip.SkipTest = unittest.SkipTest
        nose = types.ModuleType("nose")
        nose.tools, nose.plugins = tools, types.ModuleType("nose.plugins")
        nose.plugins.skip = skip
        sys.modules.update({"nose": nose, "nose.tools": tools, "nose.plugins": nose.plugins,
                            "nose.plugins.skip": skip})
    try:
        import testconfig  # noqa: F401
    except ImportError:
        testconfig = types.ModuleType("testconfig")
        testconfig.config = {}
        sys.modules["testconfig"] = testconfig


def load_registry(src):
    install_stand_ins()
    sys.path.insert(0, os.path.join(src, "test", "system"))
    import scenarios  # noqa: F401  (importing it registers every scenario)
    from scenarios.registry import registry
    return registry


def excludes(scenario):
    ex = scenario.exclude
    return [ex] if isinstance(ex, str) else list(ex)


def worker(args):
    """In the child: run one scenario, write {status, detail} to the result file."""
    import unittest
    result = {"status": "crashed", "detail": "no result"}
    try:
        registry = load_registry(args.src)
        scenario = next(s for s in registry if s.__name__ == args.worker)
        sim = import_simulator(args)
        scenario(sim)
        result = {"status": "passed", "detail": ""}
    except unittest.SkipTest as e:
        result = {"status": "not applicable", "detail": "skipped: %s" % (str(e) or "SkipTest")}
    except BaseException as e:
        tb = traceback.extract_tb(e.__traceback__)
        where = next((f for f in reversed(tb) if os.sep + "scenarios" + os.sep in f.filename), tb[-1] if tb else None)
        first = (str(e).strip().splitlines() or [""])[0]
        loc = " (%s:%d)" % (os.path.basename(where.filename), where.lineno) if where else ""
        result = {"status": "failed", "detail": "%s: %s%s" % (type(e).__name__, first, loc)}
        traceback.print_exc()
    with open(args.result, "w") as f:
        json.dump(result, f)
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(0)  # skip interpreter teardown: a backend that crashes at exit has still passed


def import_simulator(args):
    import importlib
    sys.path[:0] = args.pythonpath
    return importlib.import_module(args.module or "pyNN." + args.simulator)


def child_cmd(args, *extra):
    cmd = [sys.executable, os.path.abspath(__file__), args.src, args.simulator] + list(extra)
    cmd += sum((["--pythonpath", p] for p in args.pythonpath), []) + (["--module", args.module] if args.module else [])
    return cmd


def run_one(args, name):
    with tempfile.TemporaryDirectory(prefix="pynn-scenario-") as tmp:
        res = os.path.join(tmp, "result.json")
        cmd = child_cmd(args, "--worker", name, "--result", res)
        env = dict(os.environ, MPLBACKEND="Agg")
        try:
            p = subprocess.run(cmd, cwd=tmp, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               timeout=args.timeout)
            out, rc = p.stdout.decode(errors="replace"), p.returncode
        except subprocess.TimeoutExpired as e:
            out, rc = (e.stdout or b"").decode(errors="replace"), None
        if args.logs:
            with open(os.path.join(args.logs, name + ".log"), "w") as f:
                f.write(out)
        if rc is None:
            return {"status": "crashed", "detail": "timeout after %g s" % args.timeout}
        if os.path.exists(res):
            with open(res) as f:
                return json.load(f)
        why = ("killed by %s" % signal.Signals(-rc).name) if rc < 0 else "exit code %d" % rc
        last = [l.strip() for l in out.splitlines() if l.strip()][-1:] or [""]
        return {"status": "crashed", "detail": "%s; last output: %s" % (why, last[0][:150])}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("src", help="PyNN source checkout")
    ap.add_argument("simulator", help="backend name: imports pyNN.<name>, matched against exclude lists")
    ap.add_argument("--module", help="import this module as the backend instead of pyNN.<simulator>")
    ap.add_argument("--all", action="store_true", help="ignore the registrations' exclude lists")
    ap.add_argument("--only", nargs="+", default=[])
    ap.add_argument("--timeout", type=float, default=300.0)
    ap.add_argument("-j", "--jobs", type=int, default=1)
    ap.add_argument("--logs")
    ap.add_argument("--pythonpath", action="append", default=[])
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    ap.add_argument("--result", help=argparse.SUPPRESS)
    ap.add_argument("--check-import", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    args.src = os.path.abspath(args.src)
    args.pythonpath = [os.path.abspath(p) for p in args.pythonpath]
    if args.check_import:  # the backend must at least import; else one clear error, not 64
        print(import_simulator(args).__name__)
        return 0
    if args.worker:
        return worker(args)
    if args.logs:
        os.makedirs(args.logs, exist_ok=True)

    check = subprocess.run(child_cmd(args, "--check-import"), stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, timeout=max(args.timeout, 120))
    if check.returncode:
        err = [l for l in check.stderr.decode(errors="replace").splitlines() if l.strip()][-1:] or ["?"]
        print("cannot import the backend %s with %s: %s" % (
            args.module or "pyNN." + args.simulator, sys.executable, err[0]), file=sys.stderr)
        return 2
    modname = check.stdout.decode().split()[-1]
    registry = load_registry(args.src)  # here only for names and exclude lists
    short = args.simulator.split(".")[-1]
    rows, todo = [], []
    for s in registry:
        if args.only and s.__name__ not in args.only:
            continue
        row = {"name": s.__name__, "module": s.__module__.split(".")[-1]}
        if short in excludes(s) and not args.all:
            row.update(status="not applicable", detail="registration excludes %r" % short)
        else:
            todo.append(row)
        rows.append(row)
    print("running %d of %d scenarios from %s on %s (timeout %g s)" % (
        len(todo), len(registry), args.src, modname, args.timeout), flush=True)
    with ThreadPoolExecutor(max(1, args.jobs)) as pool:
        for row, res in zip(todo, pool.map(lambda r: run_one(args, r["name"]), todo)):
            row.update(res)
            print("  %-14s %s" % (row["status"], row["name"]), flush=True)

    width = max(len(r["name"]) for r in rows) if rows else 10
    print("\n%-*s  %-26s  %-14s  %s" % (width, "scenario", "file", "result", "detail"))
    for r in rows:
        print("%-*s  %-26s  %-14s  %s" % (width, r["name"], r["module"], r["status"], r["detail"]))
    counts = {k: sum(r["status"] == k for r in rows) for k in ("passed", "failed", "crashed", "not applicable")}
    print("\ntotals: " + ", ".join("%d %s" % (n, k) for k, n in counts.items()) + " (of %d)" % len(rows))
    return 1 if counts["failed"] or counts["crashed"] else 0


if __name__ == "__main__":
    sys.exit(main())
