#!/usr/bin/python3
"""COBA and COBAHH benchmark networks (Brette et al. 2007, benchmarks 1 and 3)
in Brian 2's C++ standalone mode: the reference that neuroloop is timed against.

    tools/brette2007_brian2.py [--network coba|cobahh] --duration-s 1 --threads 1 --repeats 3 [--json]

Runs under Debian's /usr/bin/python3 because that is where python3-brian lives.
The models must stay identical to brains/coba.yaml and brains/cobahh.yaml. The code is compiled once
per build directory; repeats re-run the same binary. Each run builds a new
random network (no fixed seed unless --seed is given). Only Brian's
simulation-loop time (device._last_run_time) is reported; code generation,
compilation and network construction are left out.
"""
import argparse
import json
import os
import sys
import tempfile
import time

import numpy as np

N_E, N_I = 3200, 800
N = N_E + N_I


def isi_cv(i, t):
    """Mean over neurons with >= 3 spikes of std(ISI)/mean(ISI)."""
    if len(i) == 0:
        return float('nan')
    order = np.lexsort((t, i))          # sort by neuron, then by time
    i, t = i[order], t[order]
    isi = np.diff(t)
    same = np.diff(i) == 0              # drop differences across neurons
    isi, owner = isi[same], i[1:][same]
    cvs = []
    for n in np.unique(owner):
        x = isi[owner == n]
        if len(x) >= 2:
            cvs.append(x.std() / x.mean())
    return float(np.mean(cvs)) if cvs else float('nan')


def coba(b2, method):
    """Benchmark 1: conductance LIF neurons."""
    from brian2 import ms, mV, nS, pF
    ns = dict(C=200 * pF, gL=10 * nS, EL=-60 * mV, Vt=-50 * mV, Vr=-60 * mV,
              Ee=0 * mV, Ei=-80 * mV, taue=5 * ms, taui=10 * ms,
              we=6 * nS, wi=67 * nS)    # 0.6 gL and 6.7 gL
    eqs = '''
    dv/dt = (gL*(EL - v) + ge*(Ee - v) + gi*(Ei - v)) / C : volt (unless refractory)
    dge/dt = -ge/taue : siemens
    dgi/dt = -gi/taui : siemens
    '''
    # 'euler': what Brian itself falls back to here ('exact' does not apply
    # to the bilinear g*v terms), and the first-order Euler of the published
    # script.
    P = b2.NeuronGroup(N, eqs, threshold='v > Vt', reset='v = Vr',
                       refractory=5 * ms, method=method, namespace=ns)
    Se, Si = connect(b2, P, ns)
    # Initial state as in the published Brian script of Brette et al. 2007
    # (ModelDB 83319, COBA.py): there v is relative to rest and set to
    # randn()*5-5 mV, i.e. v ~ N(-65 mV, 5 mV) absolute (not N(-55, 5) and
    # not Vr + rand()*(Vt-Vr)); ge, gi are in units of gL: N(4, 1.5) and
    # N(20, 12). Negative draws are kept, as in the original.
    P.v = '-65*mV + 5*mV*randn()'
    P.ge = '(4 + 1.5*randn()) * 10*nS'
    P.gi = '(20 + 12*randn()) * 10*nS'
    return P, Se, Si


def cobahh(b2, method):
    """Benchmark 3: Traub-Miles Hodgkin-Huxley neurons, as Brian 2's COBAHH example."""
    from brian2 import ms, mV, nS, umetre, ufarad, cm, siemens, msiemens
    area = 20000 * umetre ** 2
    ns = dict(area=area, Cm=1 * ufarad * cm ** -2 * area, gl=5e-5 * siemens * cm ** -2 * area,
              El=-60 * mV, EK=-90 * mV, ENa=50 * mV, g_na=100 * msiemens * cm ** -2 * area,
              g_kd=30 * msiemens * cm ** -2 * area, VT=-63 * mV, taue=5 * ms, taui=10 * ms,
              Ee=0 * mV, Ei=-80 * mV, we=6 * nS, wi=67 * nS)
    eqs = '''
    dv/dt = (gl*(El-v) + ge*(Ee-v) + gi*(Ei-v) - g_na*(m*m*m)*h*(v-ENa) - g_kd*(n*n*n*n)*(v-EK))/Cm : volt
    dm/dt = alpha_m*(1-m) - beta_m*m : 1
    dn/dt = alpha_n*(1-n) - beta_n*n : 1
    dh/dt = alpha_h*(1-h) - beta_h*h : 1
    dge/dt = -ge/taue : siemens
    dgi/dt = -gi/taui : siemens
    alpha_m = 0.32*(mV**-1)*4*mV/exprel((13*mV-v+VT)/(4*mV))/ms : Hz
    beta_m = 0.28*(mV**-1)*5*mV/exprel((v-VT-40*mV)/(5*mV))/ms : Hz
    alpha_h = 0.128*exp((17*mV-v+VT)/(18*mV))/ms : Hz
    beta_h = 4./(1+exp((40*mV-v+VT)/(5*mV)))/ms : Hz
    alpha_n = 0.032*(mV**-1)*5*mV/exprel((15*mV-v+VT)/(5*mV))/ms : Hz
    beta_n = .5*exp((10*mV-v+VT)/(40*mV))/ms : Hz
    '''
    P = b2.NeuronGroup(N, eqs, threshold='v > -20*mV', refractory=3 * ms,
                       method=method, namespace=ns)
    Se, Si = connect(b2, P, ns)
    P.v = '-65*mV + 5*mV*randn()'   # El + (randn() * 5 - 5) mV; gates start at 0
    P.ge = '(4 + 1.5*randn()) * 10*nS'
    P.gi = '(20 + 12*randn()) * 10*nS'
    return P, Se, Si


def connect(b2, P, ns):
    # No delay given: a spike is added to g in the step it is emitted, after
    # that step's integration, so it acts from the next step on.
    Se = b2.Synapses(P[:N_E], P, on_pre='ge += we', namespace=ns)
    Si = b2.Synapses(P[N_E:], P, on_pre='gi += wi', namespace=ns)
    Se.connect(p=0.02)                  # every pair, self-connections included
    Si.connect(p=0.02)
    return Se, Si


def run(duration_s, threads, directory, repeats=1, method='euler', seed=None, network='coba'):
    import brian2 as b2
    from brian2 import ms, second

    b2.set_device('cpp_standalone', directory=directory, build_on_run=False)
    b2.prefs.devices.cpp_standalone.openmp_threads = threads
    # Brian's default '-j' (unbounded) would swamp a small shared machine.
    b2.prefs.devices.cpp_standalone.extra_make_args_unix = ['-j2']
    if seed is not None:
        b2.seed(seed)
    b2.defaultclock.dt = 0.1 * ms

    # Brian's run() collects the objects named in this frame: keep the synapses here
    P, Se, Si = (cobahh if network == 'cobahh' else coba)(b2, method)
    spikes = b2.SpikeMonitor(P)
    b2.run(duration_s * second)

    t0 = time.time()
    b2.device.build(directory=directory, compile=True, run=True,
                    with_output=False)
    build_s = time.time() - t0 - b2.device.timers.get('run_binary', 0.0)

    results = []
    for k in range(repeats):
        if k:                           # re-run the already compiled binary
            b2.device.run(directory, False, [])
        i = np.asarray(spikes.i[:])
        t = np.asarray(spikes.t[:] / second)
        results.append(dict(run_wall_s=b2.device._last_run_time,
                            mean_rate_hz=len(i) / N / duration_s,
                            isi_cv=isi_cv(i, t), n_spikes=int(len(i))))
    return dict(engine='brian2', version=b2.__version__, threads=threads,
                duration_s=duration_s, method=method, build_s=build_s,
                runs=results)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--duration-s', type=float, default=1.0)
    ap.add_argument('--threads', type=int, default=1,
                    help='OpenMP threads (0 = no OpenMP, 1 = OpenMP with one thread)')
    ap.add_argument('--repeats', type=int, default=1)
    ap.add_argument('--dir', help='build directory (kept; default: a fresh temp dir)')
    ap.add_argument('--method', default='euler')
    ap.add_argument('--network', default='coba', choices=['coba', 'cobahh'])
    ap.add_argument('--seed', type=int)
    ap.add_argument('--json', action='store_true', help='print JSON only')
    a = ap.parse_args()

    directory = a.dir or tempfile.mkdtemp(prefix=f'coba_brian2_t{a.threads}_')
    res = run(a.duration_s, a.threads, os.path.abspath(directory),
              a.repeats, a.method, a.seed, a.network)
    res['dir'] = directory
    if a.json:
        json.dump(res, sys.stdout)
        print()
        return
    print(f"Brian {res['version']}, {a.threads} thread(s), {a.duration_s:g} s simulated,"
          f" build {res['build_s']:.1f} s, dir {directory}")
    for r in res['runs']:
        print(f"  loop {r['run_wall_s']:.3f} s  ({r['run_wall_s'] / a.duration_s:.3f} s/s)"
              f"  rate {r['mean_rate_hz']:.2f} Hz  ISI CV {r['isi_cv']:.2f}")


if __name__ == '__main__':
    main()
