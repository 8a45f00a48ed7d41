#!/usr/bin/python3
"""Figures of a run directory, in the style of the seed papers' figures.

    tools/plot_run.py pursuit RUN_DIR    # seed 001 Fig. 7c: target and eye over time, per frequency
    tools/plot_run.py headturn RUN_DIR   # seed 001 Fig. 3c: ratios, decoded inputs, motor, command
    tools/plot_run.py vnr_dog RUN_DIR    # seed 000 Fig. 3: actor events, column rasters, behaviour
    tools/plot_run.py learning RUN_DIR   # reward learning: response per trial, learned weights
    tools/plot_run.py path RUN_DIR       # a robot's path toward an LED, seen from above, and its distance
    tools/plot_run.py climb RUN_DIR      # seed 001 Fig. 8: the stages toward a pole, from above, and the height climbed

Writes RUN_DIR/figure.png. Scenes name their figure with `figure:`, so `neuroloop run` draws it.
Needs numpy and matplotlib (Debian: python3-numpy, python3-matplotlib).
"""
import csv
import json
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def traces(run):
    """probe -> (t_ms array, value array)"""
    rows = defaultdict(list)
    with open(run / "traces.csv") as f:
        for r in csv.DictReader(f):
            rows[r["probe"]].append((float(r["t_ms"]), float(r["value"])))
    return {k: (np.array([t for t, _ in v]), np.array([x for _, x in v])) for k, v in rows.items()}


def events(run):
    with open(run / "events.csv") as f:
        return list(csv.DictReader(f))


def spikes(run):
    by_pop = defaultdict(lambda: ([], []))
    with open(run / "spikes.csv") as f:
        for r in csv.DictReader(f):
            t, n = by_pop[r["population"]]
            t.append(float(r["t_ms"]))
            n.append(int(r["neuron"]))
    return by_pop


def pursuit(run, tr):
    metrics = json.loads((run / "summary.json").read_text())["metrics"]
    t, target = tr["pursuit.target_deg"]
    _, eye = tr["pursuit.eye_deg"]
    t_f, f_of_t = tr["world.ball.frequency_hz"]
    freqs = sorted(set(f_of_t))
    fig, axes = plt.subplots(len(freqs), 1, figsize=(10, 2.6 * len(freqs)), squeeze=False)
    for ax, f in zip(axes[:, 0], freqs):
        m = np.interp(t, t_f, f_of_t) == f
        ax.plot(t[m] / 1000, target[m], label="target", color="tab:green")
        ax.plot(t[m] / 1000, eye[m], label="eye (version)", color="tab:blue")
        key = f"pursuit_{f:g}hz."
        if key + "gain" in metrics:
            ax.set_title(f"{f:g} Hz: gain {metrics[key + 'gain']:.2f}, lag {metrics[key + 'phase_lag_deg']:.1f}°, "
                         f"RMS error {metrics[key + 'rms_error']:.2f}°", fontsize=10)
        ax.set_ylabel("horizontal angle [°]")
        ax.legend(loc="upper right", fontsize=8)
    axes[-1, 0].set_xlabel("time [s]")
    fig.suptitle("NeuroSnake visual pursuit: target and eye position (seed 001, Fig. 7c)")
    return fig


def headturn(run, tr):
    t, a_l = tr["sense.dvs.alpha_left"]
    _, a_r = tr["sense.dvs.alpha_right"]
    fig, ax = plt.subplots(4, 1, figsize=(10, 9), sharex=True)
    s = t / 1000
    ax[0].plot(s, a_l, label="α_L", lw=0.8)
    ax[0].plot(s, a_r, label="α_R", lw=0.8)
    ax[0].set_ylabel("event ratio")
    for side in ("left", "right"):
        t_d, x = tr[f"brain.alpha_{side}.decoded[0]"]
        ax[1].plot(t_d / 1000, x, label=f"decoded α_{side[0].upper()}", lw=0.8)
    ax[1].set_ylabel("decoded input")
    sp = spikes(run).get("motor")
    if sp:
        ax[2].plot(np.array(sp[0]) / 1000, sp[1], "|", ms=1.5, mew=0.3, color="k")
    ax[2].set_ylabel("motor neuron")
    _, left = tr["world.led_left.enabled"]
    _, right = tr["world.led_right.enabled"]
    t_led = tr["world.led_left.enabled"][0] / 1000
    ax[3].plot(t_led, left - right, label="desired M (eq. 1, from the LEDs)", color="tab:green", lw=2)
    t_m, m = tr["brain.command.decoded[0]"]
    ax[3].plot(t_m / 1000, m, label="decoded M", color="tab:red", lw=0.8)
    ax[3].set_ylabel("motor command")
    ax[3].set_xlabel("time [s]")
    for a in ax[[0, 1, 3]]:
        a.legend(loc="upper right", fontsize=8)
    fig.suptitle("NeuroSnake head turning with the NEF (seed 001, Fig. 3c)")
    return fig


def vnr_dog(run, tr):
    ev = events(run)
    sp = spikes(run)
    cols = [p for p in sp if p.startswith("col_")]
    fig, ax = plt.subplots(len(cols) + 2, 1, figsize=(10, 1.2 * len(cols) + 3), sharex=True,
                           gridspec_kw={"height_ratios": [1] + [1.4] * len(cols) + [1]})
    for e in ev:
        if e["source"].startswith("actor."):
            t = float(e["t_ms"]) / 1000
            ax[0].axvline(t, color="tab:orange", lw=0.8)
            ax[0].text(t, 0.5, e["event"], rotation=90, fontsize=7, va="center")
    ax[0].set_yticks([])
    ax[0].set_ylabel("actor")
    for a, p in zip(ax[1:-1], cols):
        t, n = sp[p]
        a.plot(np.array(t) / 1000, n, "|", ms=3, color="k")
        a.set_ylabel(p.removeprefix("col_"), rotation=0, ha="right", fontsize=8)
        a.set_yticks([])
    spans = behaviour_spans(ev, json.loads((run / "summary.json").read_text())["simulated_s"])
    labels = sorted({n for _, _, n in spans})
    for t0, t1, n in spans:
        ax[-1].barh(labels.index(n), t1 - t0, left=t0, color="tab:blue")
    ax[-1].set_yticks(range(len(labels)), labels, fontsize=8)
    ax[-1].set_ylabel("dog")
    ax[-1].set_xlabel("time [s]")
    fig.suptitle("Friend or foe: actor, pre-motor column rasters, behaviour (seed 000, Fig. 3)")
    return fig


def behaviour_spans(ev, end_s):
    starts = [(float(e["t_ms"]) / 1000, e["detail"]) for e in ev if e["event"] == "sequence"]
    return [(t0, t1, n) for (t0, n), t1 in zip(starts, [t for t, _ in starts[1:]] + [end_s])]


def learning(run, tr):
    """A trial runs from each offer_bone to the reward (pet or say) after it. Its response is the
    firing rate of the pre-motor populations (named m_*) and the time spent standing and wagging."""
    ev = events(run)
    sp = spikes(run)
    end = json.loads((run / "summary.json").read_text())["simulated_s"]
    actions = [(float(e["t_ms"]) / 1000, e["event"]) for e in ev if e["source"].startswith("actor.")]
    trials = []
    for i, (t, a) in enumerate(actions):
        if a == "offer_bone":
            reward = next((u for u, b in actions[i:] if b in ("pet", "say")), None)
            if reward is not None:
                trials.append((t, reward))
    spans = behaviour_spans(ev, end)
    motor = [p for p in sp if p.startswith("m_")]
    fig, ax = plt.subplots(3, 1, figsize=(9, 8))
    k = np.arange(1, len(trials) + 1)
    for p in motor:
        t = np.array(sp[p][0]) / 1000
        n = max(sp[p][1]) + 1 if sp[p][1] else 1
        rate = [np.count_nonzero((t >= a) & (t < b)) / (b - a) / n for a, b in trials]
        ax[0].plot(k, rate, "o-", label=f"{p} (per neuron)")
    ax[0].set_ylabel("rate during the cue [Hz]")
    ax[0].legend(fontsize=8)
    standing = [sum(max(0, min(b, t1) - max(a, t0)) for t0, t1, n in spans if n.startswith("stand")) / (b - a) for a, b in trials]
    ax[1].bar(k, standing, color="tab:blue")
    ax[1].set_ylim(0, 1)
    ax[1].set_ylabel("fraction standing")
    ax[1].set_xlabel("trial")
    for name, (t, w) in tr.items():
        if name.endswith(".weight"):
            ax[2].plot(t / 1000, w, label=name.removeprefix("brain."))
    for t, a in actions:
        if a in ("pet", "say"):
            ax[2].axvline(t, color="tab:orange", lw=0.6)
    ax[2].set_ylabel("mean weight [nS]")
    ax[2].set_xlabel("time [s] (orange: rewards)")
    ax[2].legend(fontsize=8)
    fig.suptitle("Reward learning: the response to the cue over trials, and the learned weights")
    return fig


def path(run, tr):
    """The first robot's root link from above, with every blinker (an LED) that publishes a position."""
    robot = next(k.split(".")[1] for k in tr if k.startswith("world.") and k.endswith(".imu.yaw"))
    _, x = tr[f"world.{robot}.pos.x"]
    _, y = tr[f"world.{robot}.pos.y"]
    leds = [k.split(".")[1] for k in tr if k.endswith(".enabled")]
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.5), gridspec_kw={"width_ratios": [1.2, 1]})
    ax[0].plot(x, y, color="tab:blue", label=f"{robot} (head)")
    ax[0].plot(x[:1], y[:1], "o", color="tab:blue")
    for led in leds:
        ax[0].plot(tr[f"world.{led}.pos.x"][1][:1], tr[f"world.{led}.pos.y"][1][:1], "*", ms=14, color="tab:red", label=led)
    ax[0].set_aspect("equal")
    ax[0].set_xlabel("x [m]")
    ax[0].set_ylabel("y [m]")
    ax[0].legend(fontsize=8)
    ax[0].set_title("path from above")
    if "goal.distance_m" in tr:
        t, d = tr["goal.distance_m"]
        ax[1].plot(t[1:] / 1000, d[1:], color="tab:blue")  # the first sample precedes the first run
        metrics = json.loads((run / "summary.json").read_text())["metrics"]
        reached = next((v for k, v in metrics.items() if k.endswith(".reached_s")), -1)
        if reached >= 0:
            ax[1].axvline(reached, color="tab:green", lw=0.8, label=f"reached at {reached:.1f} s")
            ax[1].legend(fontsize=8)
        ax[1].set_xlabel("time [s]")
        ax[1].set_ylabel("distance to the LED [m]")
    for k in ("motor.gait.bias_deg",):
        if k in tr:
            twin = ax[1].twinx()
            twin.plot(tr[k][0] / 1000, tr[k][1], color="tab:orange", lw=0.6)
            twin.set_ylabel("turning bias [deg]", color="tab:orange")
    fig.suptitle("Slithering toward the LED (seed 001, section V-B)")
    return fig


def climb(run, tr):
    """A stages transfer function's stages on the robot's path from above, and its centre of mass's height."""
    robot = next(k.split(".")[1] for k in tr if k.startswith("world.") and k.endswith(".com.z"))
    t, cx = tr[f"world.{robot}.com.x"]
    _, cy = tr[f"world.{robot}.com.y"]
    _, cz = tr[f"world.{robot}.com.z"]
    t = t / 1000
    stages = [(float(e["t_ms"]) / 1000, e["detail"]) for e in events(run) if e["event"] == "stage"]
    colours = plt.cm.tab10(np.arange(len(stages)) % 10)
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.8), gridspec_kw={"width_ratios": [1.2, 1]})
    ax[0].plot(tr[f"world.{robot}.pos.x"][1], tr[f"world.{robot}.pos.y"][1], color="0.75", lw=0.6, label="head")
    for k, (start, name) in enumerate(stages):
        end = stages[k + 1][0] if k + 1 < len(stages) else t[-1]
        span = (t >= start) & (t <= end)
        ax[0].plot(cx[span], cy[span], color=colours[k], lw=1.6, label=name)
        ax[1].axvspan(start, end, color=colours[k], alpha=0.15)
        ax[1].text(start, 1.0, name, rotation=90, va="top", fontsize=7, transform=ax[1].get_xaxis_transform())
    leds = {k.split(".")[1] for k in tr if k.endswith(".enabled")}
    for thing in sorted({k.split(".")[1] for k in tr if k.startswith("world.") and k.endswith(".pos.x")} - {robot}):
        px, py = tr[f"world.{thing}.pos.x"][1][0], tr[f"world.{thing}.pos.y"][1][0]
        if thing in leds:
            ax[0].plot(px, py, "*", ms=12, color="tab:red", label=thing)
        else:
            ax[0].plot(px, py, "o", ms=9, mfc="none", color="tab:brown", label=thing)
    ax[0].set_aspect("equal")
    ax[0].set_xlabel("x [m]")
    ax[0].set_ylabel("y [m]")
    ax[0].legend(fontsize=7, ncol=2)
    ax[0].set_title("centre of mass from above, by stage")
    ax[1].plot(t, cz, color="tab:blue")
    ax[1].set_xlabel("time [s]")
    ax[1].set_ylabel("centre of mass height [m]")
    metrics = json.loads((run / "summary.json").read_text())["metrics"]
    gained = next((v for k, v in metrics.items() if k.endswith(".max") and k.startswith("height")), None)
    ax[1].set_title(f"height gained {gained:.2f} m" if gained is not None else "height")
    fig.suptitle("Semi-autonomous pole climbing (seed 001, Fig. 8)")
    return fig


def main():
    figures = {"pursuit": pursuit, "headturn": headturn, "vnr_dog": vnr_dog, "learning": learning, "path": path, "climb": climb}
    if len(sys.argv) != 3 or sys.argv[1] not in figures:
        sys.exit(__doc__)
    run = Path(sys.argv[2])
    fig = figures[sys.argv[1]](run, traces(run))
    fig.tight_layout()
    fig.savefig(run / "figure.png", dpi=110)
    print(f"figure → {run / 'figure.png'}")


if __name__ == "__main__":
    main()
