#!/usr/bin/python3
"""Time neuroloop against Brian 2 (C++ standalone) on the COBA or COBAHH benchmark network.

    tools/compare_brian2.py [--network coba|cobahh] [--duration-s 1] [--repeats 3] [--threads 1,2] [--json]

Both sides report the wall time of the simulation loop only (Brian:
device._last_run_time, neuroloop: summary.json run_wall_s, which the
neuroloop module's Trial.close() returns), so code generation, compilation,
loading and network construction are not counted. Brian runs in a
subprocess; neuroloop runs in this process through the module.
Repeats are interleaved (Brian, then neuroloop, in every repeat) so that
background load hits both sides alike; medians are reported.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'python'))  # this checkout's module, without setting PYTHONPATH
import neuroloop  # noqa: E402
# python3-brian is installed for Debian's interpreter only, not the one on PATH.
BRIAN_PYTHON = '/usr/bin/python3'
BRIAN_MODEL = os.path.join(ROOT, 'tools', 'brette2007_brian2.py')
TARGET = 0.5        # goal: neuroloop loop time <= 0.5 x Brian 2 at one thread


def log(msg):
    print(msg, file=sys.stderr, flush=True)


def call(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode:
        sys.exit(f"failed ({p.returncode}): {' '.join(cmd)}\n{p.stdout}{p.stderr}")
    return p.stdout


def run_brian(duration_s, threads, build_dir, method, network):
    # One thread = Brian without OpenMP (openmp_threads=0): its fastest serial
    # code; with OpenMP set to one thread it is markedly slower. The build
    # directory is kept, so only the first call compiles; later calls regenerate
    # identical sources, make finds nothing to do, and the binary just runs.
    omp = 0 if threads == 1 else threads
    out = call([BRIAN_PYTHON, BRIAN_MODEL, '--duration-s', str(duration_s),
                '--threads', str(omp), '--dir', build_dir, '--method', method,
                '--network', network, '--json'])
    r = json.loads(out.strip().splitlines()[-1])['runs'][0]
    return r['run_wall_s'], r['mean_rate_hz']


def run_neuroloop(scene, duration_s, threads):
    s = neuroloop.load(scene, {'duration_s': duration_s}, threads=threads, video=False).run().close()
    return s['run_wall_s'], s['metrics']['mean_rate_hz']


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--duration-s', type=float, default=1.0)
    ap.add_argument('--network', default='coba', choices=['coba', 'cobahh'])
    ap.add_argument('--scene', help='neuroloop scene (default scenes/<network>.yaml)')
    ap.add_argument('--repeats', type=int, default=3)
    ap.add_argument('--threads', default='1,2', help='comma-separated thread counts')
    # Must match neuroloop's integrator: in Brian, exponential_euler costs ~3x
    # the loop time of euler on this network (one exp() per neuron and step).
    ap.add_argument('--brian-method',
                    help="Brian integration method (default: euler for coba, exponential_euler for cobahh, as neuroloop's brain files)")
    ap.add_argument('--json', action='store_true', help='print the results as JSON')
    a = ap.parse_args()
    a.scene = a.scene or os.path.join(ROOT, 'scenes', f'{a.network}.yaml')
    a.brian_method = a.brian_method or ('euler' if a.network == 'coba' else 'exponential_euler')
    threads = sorted({int(t) for t in a.threads.split(',')})
    brian_threads = sorted({1} | set(threads))      # Brian at 1 thread is the reference

    if not os.path.isfile(a.scene):
        print(f"error: {a.scene} not found (write it first, or pass --scene)", file=sys.stderr)
        sys.exit(2)
    if not os.path.isfile(BRIAN_PYTHON):
        print(f"error: {BRIAN_PYTHON} not found (needs Debian's python3-brian)", file=sys.stderr)
        sys.exit(2)

    samples = {(e, n): [] for e, ns in (('brian2', brian_threads), ('neuroloop', threads))
               for n in ns}
    log(f"{a.network}: Brian 2 ({a.brian_method}) against {a.scene}")
    with tempfile.TemporaryDirectory(prefix='compare_brian2_') as tmp:
        for k in range(a.repeats):
            for n in brian_threads:
                log(f"[{k + 1}/{a.repeats}] brian2 {n} thread(s)"
                    + (' (first call compiles)' if k == 0 else ''))
                samples['brian2', n].append(
                    run_brian(a.duration_s, n, os.path.join(tmp, f'brian_t{n}'),
                              a.brian_method, a.network))
            for n in threads:
                log(f"[{k + 1}/{a.repeats}] neuroloop {n} thread(s)")
                samples['neuroloop', n].append(run_neuroloop(a.scene, a.duration_s, n))

    rows = []
    for (engine, n), runs in samples.items():
        wall = statistics.median(w for w, _ in runs)
        rows.append(dict(engine=engine, threads=n, wall_s=wall,
                         s_per_sim_s=wall / a.duration_s,
                         mean_rate_hz=statistics.median(r for _, r in runs),
                         wall_s_all=[w for w, _ in runs]))
    med = {(r['engine'], r['threads']): r['wall_s'] for r in rows}
    ratios = {f'neuroloop_t{n}/brian2_t{n}': med['neuroloop', n] / med['brian2', n]
              for n in threads}
    ratios.update({f'neuroloop_t{n}/brian2_t1': med['neuroloop', n] / med['brian2', 1]
                   for n in threads if n != 1})
    # The target compares like with like: neuroloop at its fewest threads
    # (normally 1) against Brian at one thread.
    n0 = threads[0]
    ratio = med['neuroloop', n0] / med['brian2', 1]
    verdict = (f"{'MET' if ratio <= TARGET else 'NOT MET'}: neuroloop ({n0} thread(s)) "
               f"takes {ratio:.2f} x Brian 2 (1 thread); target <= {TARGET}")
    # A speed ratio means little if the two networks do not do the same work.
    rates = [r['mean_rate_hz'] for r in rows]
    warning = None
    if max(rates) > 1.2 * min(rates):
        warning = f"mean rates differ by more than 20% ({min(rates):.1f}-{max(rates):.1f} Hz)"

    if a.json:
        json.dump(dict(network=a.network, duration_s=a.duration_s, repeats=a.repeats,
                       brian_method=a.brian_method, rows=rows,
                       ratios=ratios, target=TARGET, target_ratio=ratio,
                       target_met=ratio <= TARGET, verdict=verdict,
                       warning=warning), sys.stdout, indent=2)
        print()
        return
    print(f"{a.network.upper()}, 4000 neurons, {a.duration_s:g} s simulated, median of {a.repeats}, "
          f"Brian method {a.brian_method}")
    print(f"{'engine':<10} {'threads':>7} {'loop wall [s]':>14} {'s / sim s':>10} {'rate [Hz]':>10}")
    for r in rows:
        print(f"{r['engine']:<10} {r['threads']:>7} {r['wall_s']:>14.3f} "
              f"{r['s_per_sim_s']:>10.3f} {r['mean_rate_hz']:>10.2f}")
    for name, v in ratios.items():
        print(f"{name:<26} {v:.2f}")
    print(verdict)
    if warning:
        print(f"warning: {warning}")


if __name__ == '__main__':
    main()
