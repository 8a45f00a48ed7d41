"""The NeuroSnake's brain-driven eye and head: visual pursuit (seed 001 Fig. 7c, d) and head turning
(Fig. 3c)."""
import matplotlib.pyplot as plt
import numpy as np

from .run_dir import metrics, raster, spikes


def pursuit(run, tr):
    """Per target frequency, the target and the eye over time (Fig. 7c), and the brain's raster over
    the whole run (Fig. 7d)."""
    m_all = metrics(run)
    t, target = tr["pursuit.target_deg"]
    _, eye = tr["pursuit.eye_deg"]
    t_f, f_of_t = tr["world.ball.frequency_hz"]
    freqs = sorted(set(f_of_t))
    sp = spikes(run)
    fig, axes = plt.subplots(len(freqs) + 1, 1, figsize=(10, 2.6 * len(freqs) + 3.2), squeeze=False,
                             gridspec_kw={"height_ratios": [1] * len(freqs) + [1.3]})
    f_at = np.interp(t, t_f, f_of_t)
    for ax, f in zip(axes[:-1, 0], freqs):
        m = f_at == f
        ax.plot(t[m] / 1000, target[m], label="target", color="tab:green")
        ax.plot(t[m] / 1000, eye[m], label="eye (version)", color="tab:blue")
        key = f"pursuit_{f:g}hz."
        if key + "gain" in m_all:
            ax.set_title(f"{f:g} Hz: gain {m_all[key + 'gain']:.2f}, lag {m_all[key + 'phase_lag_deg']:.1f}°, "
                         f"RMS error {m_all[key + 'rms_error']:.2f}°", fontsize=10)
        else:
            ax.set_title(f"{f:g} Hz", fontsize=10)
        ax.set_ylabel("horizontal angle [°]")
        ax.set_xlabel("time [s]")
        ax.legend(loc="upper right", fontsize=8)
    ax = axes[-1, 0]
    raster(ax, sp, [p for p in ("poisson_left", "poisson_right", "neurons") if p in sp] or sorted(sp))
    for k in np.flatnonzero(np.diff(f_of_t)):
        ax.axvline(t_f[k + 1] / 1000, color="0.5", lw=0.8, ls="--")
    ax.set_xlim(0, t[-1] / 1000)
    ax.set_xlabel("time [s] (dashed: the target's frequency changes)")
    ax.set_title("spikes of the brain network (Fig. 7d): Poisson inputs, sensor neurons 0–4, motor neurons 6–7", fontsize=10)
    fig.suptitle("NeuroSnake visual pursuit: target and eye position, and the brain's spikes (seed 001, Fig. 7c, d)")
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
