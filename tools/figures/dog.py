"""The friend-or-foe dog of seed 000: the VNR loop as an observer saw it with the robot's eye inset
(Fig. 4 D-F), the Gabor bank's responses and the columns' spikes behind each behaviour (Fig. 3),
and reward learning over trials."""
import matplotlib.pyplot as plt
import numpy as np

from .run_dir import behaviour_spans, events, frame_time, raster, snapshots, spikes, summary

ORIENTATIONS = ("vertical", "horizontal", "diagonal_45", "diagonal_135")
TILES_PER_ROW = 4
MAX_TILES = 8
RESPONSE_S = 1.5  # how long after a cue its snapshot is taken: the dog has answered by then


def cue_moments(run, cues, spans, end_s):
    """(t_s, caption) per actor cue, taken before the next cue and after the dog's answer; at most
    MAX_TILES, spread over the run when there are more cues."""
    cues = [(t, c) for t, c in cues if t < end_s - 0.1]  # a cue the run ended on had no answer
    picks = np.unique(np.linspace(0, len(cues) - 1, min(len(cues), MAX_TILES)).round().astype(int)) if cues else []
    moments = []
    for k in picks:
        t, cue = cues[k]
        nxt = cues[k + 1][0] if k + 1 < len(cues) else end_s
        at = frame_time(run, max(t, min(t + RESPONSE_S, nxt - 0.05, end_s - 0.05)))
        doing = next((n for t0, t1, n in spans if t0 <= at <= t1), "?")
        moments.append((at, f"{cue} ({t:.1f} s) → {doing}"))
    return moments


def gabor_panels(ax_energy, ax_patches, tr, sensor):
    """The engine's own Gabor bank output: each orientation's energy, and the per-patch values the
    columns' spike probabilities come from (16 patches per orientation, in ORIENTATIONS order)."""
    for o in ORIENTATIONS:
        k = f"sense.{sensor}.energy.{o}"
        if k in tr:
            ax_energy.plot(tr[k][0] / 1000, tr[k][1], lw=0.9, label=o.replace("_", " "))
    ax_energy.set_ylabel("Gabor energy\n[mean per pixel]")
    ax_energy.legend(fontsize=7, ncol=4, loc="upper left")
    patches = sorted((int(k.rsplit(".p", 1)[1]), k) for k in tr if k.startswith(f"sense.{sensor}.p"))
    if patches:
        t = tr[patches[0][1]][0] / 1000
        image = np.array([np.interp(t, tr[k][0] / 1000, tr[k][1]) for _, k in patches])
        ax_patches.imshow(image, aspect="auto", origin="lower", cmap="magma", interpolation="nearest",
                          extent=(t[0], t[-1], -0.5, len(patches) - 0.5))
        per = len(patches) // len(ORIENTATIONS)
        ax_patches.set_yticks([per * (i + 0.5) - 0.5 for i in range(len(ORIENTATIONS))], [o.replace("_", " ") for o in ORIENTATIONS], fontsize=7)
        for i in range(1, len(ORIENTATIONS)):
            ax_patches.axhline(per * i - 0.5, color="w", lw=0.6)
    ax_patches.set_ylabel("spike probability\nper patch")


def vnr_dog(run, tr):
    ev = events(run)
    sp = spikes(run)
    end = summary(run)["simulated_s"]
    spans = behaviour_spans(ev, end)
    cues = [(float(e["t_ms"]) / 1000, e["event"]) for e in ev if e["source"].startswith("actor.")]
    sensor = next((k.split(".")[1] for k in tr if k.startswith("sense.") and ".energy." in k), "v1")
    moments = cue_moments(run, cues, spans, end)
    rows = max(1, -(-len(moments) // TILES_PER_ROW))
    fig = plt.figure(figsize=(13, 2.7 * rows + 9))
    grid = fig.add_gridspec(rows + 5, TILES_PER_ROW, height_ratios=[2.7] * rows + [0.6, 1.3, 1.5, 2.2, 1.2])
    tiles = [fig.add_subplot(grid[k // TILES_PER_ROW, k % TILES_PER_ROW]) for k in range(max(1, len(moments)))]
    snapshots(tiles, run, moments, "observer's view with the robot's eye")
    ax = [fig.add_subplot(grid[rows, :])]
    ax += [fig.add_subplot(grid[rows + i, :], sharex=ax[0]) for i in range(1, 5)]
    for k, (t, cue) in enumerate(cues):
        ax[0].axvline(t, color="tab:orange", lw=0.8)
        ax[0].text(t, (0.75, 0.45, 0.15)[k % 3], f" {cue}", fontsize=7, va="center")  # staggered: cues come close together
    ax[0].set_yticks([])
    ax[0].set_ylabel("actor")
    gabor_panels(ax[1], ax[2], tr, sensor)
    raster(ax[3], sp, [p for p in sp if p.startswith("col_")])
    ax[3].set_ylabel("pre-motor column")
    labels = sorted({n for _, _, n in spans})
    for t0, t1, n in spans:
        ax[4].barh(labels.index(n), t1 - t0, left=t0, color="tab:blue")
    ax[4].set_yticks(range(len(labels)), labels, fontsize=7)
    ax[4].set_ylabel("dog")
    ax[4].set_xlabel("time [s]")
    ax[4].set_xlim(0, end)
    for a in ax[:-1]:
        a.tick_params(labelbottom=False)
    fig.suptitle("Friend or foe: the VNR loop seen from outside, robot's eye inset (seed 000, Fig. 4 D–F);\n"
                 "actor, Gabor responses, pre-motor column rasters and behaviour (seed 000, Fig. 3)")
    return fig


def learning(run, tr):
    """A trial runs from each offer_bone to the reward (pet or say) after it. Its response is the
    firing rate of the pre-motor populations (named m_*) and the time spent standing and wagging."""
    ev = events(run)
    sp = spikes(run)
    end = summary(run)["simulated_s"]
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
