"""The NeuroSnake's gaits on the ground: the CPG outputs per joint (seed 001 Fig. 6), slithering
toward an LED (section V-B) and passing between two poles (section V-B1)."""
import re

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Circle

from .run_dir import after_start, events, metrics, scene, stage_starts, summary


def snake_robot(tr):
    return next(k.split(".")[1] for k in tr if re.fullmatch(r"world\.\w+\.joint_1\.angle", k))


def body_joints(tr, robot):
    """The chain's joint_<n>, in order along the body."""
    found = [re.fullmatch(rf"world\.{robot}\.joint_(\d+)\.angle", k) for k in tr]
    return [f"joint_{n}" for n in sorted(int(m[1]) for m in found if m)]


def joint_traces(ax, tr, robot):
    """Seed 001 Fig. 6, top: the CPG output (the commanded angle) of every joint, stacked head to tail,
    odd (lateral) joints blue, even (dorsal) orange, with the measured angle under it in grey."""
    joints = body_joints(tr, robot)
    angles = {j: np.degrees(tr[f"world.{robot}.{j}.angle"][1]) for j in joints}
    swing = max(np.ptp(a) for a in angles.values())
    spacing = max(5, 5 * np.ceil(swing / 5))
    for k, j in enumerate(joints):
        y0 = -k * spacing
        t, a = tr[f"world.{robot}.{j}.angle"]
        ax.plot(t / 1000, y0 + np.degrees(a), color="0.6", lw=2.2)
        if f"cmd.{robot}.{j}" in tr:
            tc, c = tr[f"cmd.{robot}.{j}"]
            ax.plot(tc / 1000, y0 + np.degrees(c), color="tab:blue" if int(j.split("_")[1]) % 2 else "tab:orange", lw=0.9)
    ax.set_yticks([-k * spacing for k in range(len(joints))], [j.replace("_", " ") for j in joints], fontsize=8)
    ax.set_ylabel(f"joint angle, one row per joint [{spacing:g}° between rows]")
    ax.set_xlabel("time [s]")
    ax.plot([], [], color="tab:blue", label="CPG output, odd joint (lateral)")
    ax.plot([], [], color="tab:orange", label="CPG output, even joint (dorsal)")
    ax.plot([], [], color="0.6", lw=2.2, label="measured angle")
    ax.legend(loc="upper right", fontsize=7, ncol=3, bbox_to_anchor=(1, 1.07))


def cpg_parameters(ax, tr, settings):
    """Seed 001 Fig. 6, bottom: the parameters the loop gives the CPG over time, on top of the
    scene's own gait_settings."""
    for k, label, style in (("motor.gait.amplitude_scale", "amplitude scale", "-"), ("motor.gait.frequency_scale", "frequency scale", "--")):
        if k in tr:
            ax.plot(tr[k][0] / 1000, tr[k][1], style, label=label, lw=1.4)
    ax.set_ylabel("scale (1: the gait's own)")
    ax.set_xlabel("time [s]")
    if "motor.gait.bias_deg" in tr:
        twin = ax.twinx()
        twin.plot(tr["motor.gait.bias_deg"][0] / 1000, tr["motor.gait.bias_deg"][1], color="tab:red", lw=0.9)
        twin.set_ylabel("turning bias [°]", color="tab:red")
    ax.legend(loc="upper left", fontsize=7)
    own = ", ".join(f"{k} {v:g}" for k, v in settings.items())
    ax.set_title("CPG parameters" + (f"\n(gait_settings: {own})" if own else " (the gait's own settings)"), fontsize=9)


def gait(run, tr):
    """A gait on the ground: its CPG outputs per joint, the parameters over time and the path."""
    robot = snake_robot(tr)
    cpg = next((m for m in scene(run).get("motor", []) if m.get("kind") == "cpg"), {})
    fig = plt.figure(figsize=(13, 7.5))
    grid = fig.add_gridspec(2, 2, width_ratios=[1.7, 1], height_ratios=[1.2, 1])
    joint_traces(fig.add_subplot(grid[:, 0]), tr, robot)
    ax = fig.add_subplot(grid[0, 1])
    _, x = after_start(tr, f"world.{robot}.com.x")
    _, y = after_start(tr, f"world.{robot}.com.y")
    ax.plot(x, y, color="tab:blue")
    ax.plot(x[:1], y[:1], "o", color="tab:blue", label="start")
    ax.plot(x[-1:], y[-1:], "s", color="tab:blue", label="end")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(fontsize=7)
    moved = np.hypot(x[-1] - x[0], y[-1] - y[0])
    ax.set_title(f"centre of mass from above: {moved:.2f} m in {summary(run)['simulated_s']:.1f} s", fontsize=10)
    cpg_parameters(fig.add_subplot(grid[1, 1]), tr, cpg.get("gait_settings", {}))
    fig.suptitle(f"NeuroSnake {cpg.get('gait', 'CPG')} gait: CPG output waves per joint (seed 001, Fig. 6)")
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
        reached = next((v for k, v in metrics(run).items() if k.endswith(".reached_s")), -1)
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


def passing(run, tr):
    """The pass between two poles: the path from above by stage, how far apart the LEDs looked and the
    amplitude the learnt rule chose from that, and the distance still to go."""
    robot = snake_robot(tr)
    m = metrics(run)
    spec = scene(run)
    poles = [o for o in spec["world"]["objects"] if o.get("kind") == "pole"]
    stages = stage_starts(events(run))
    t, cx = after_start(tr, f"world.{robot}.com.x")
    _, cy = after_start(tr, f"world.{robot}.com.y")
    t = t / 1000
    colours = plt.cm.tab10(np.arange(max(1, len(stages))) % 10)
    fig = plt.figure(figsize=(13, 6.8))
    grid = fig.add_gridspec(2, 2, height_ratios=[0.6, 1])
    ax = fig.add_subplot(grid[0, :])
    ax.plot(after_start(tr, f"world.{robot}.pos.x")[1], after_start(tr, f"world.{robot}.pos.y")[1], color="0.75", lw=0.6, label="head")
    for k, (start, name) in enumerate(stages):
        end = stages[k + 1][0] if k + 1 < len(stages) else t[-1]
        span = (t >= start) & (t <= end)
        ax.plot(cx[span], cy[span], color=colours[k], lw=1.8, label=f"centre of mass: {name}")
    for o in spec["world"]["objects"]:
        if o.get("kind") == "blinker" and f"world.{o['name']}.pos.x" in tr:
            ax.plot(tr[f"world.{o['name']}.pos.x"][1][-1], tr[f"world.{o['name']}.pos.y"][1][-1], "*", ms=11, color="gold", mec="k", mew=0.5)
    for p in poles:
        touched = f"world.{p['name']}.touch" in tr and tr[f"world.{p['name']}.touch"][1].max() > 0
        ax.add_patch(Circle((p["x_m"], p["y_m"]), p["radius_m"], color="tab:red" if touched else "tab:brown",
                            label=f"{p['name']}" + (" (touched)" if touched else "")))
    if poles:
        ax.axvline(poles[0]["x_m"] + 0.2, color="tab:green", ls="--", lw=0.8, label="0.2 m past the poles")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1))
    ax.set_title("from above", fontsize=10)
    ax = fig.add_subplot(grid[1, 0])
    for k, label in (("pass.rule_amplitude", "rule's amplitude (decoded, scaled)"), ("pass.amplitude", "amplitude chosen"),
                     ("motor.gait.amplitude_scale", "gait amplitude scale")):
        if k in tr:
            ts, v = after_start(tr, k)
            ax.plot(ts / 1000, v, label=label, lw=1.2)
    ax.set_ylabel("amplitude (× the gait's)")
    if "sense.dvs.spread_x" in tr:
        twin = ax.twinx()
        ts, v = after_start(tr, "sense.dvs.spread_x")
        twin.plot(ts / 1000, v, color="0.5", lw=0.7)
        twin.set_ylabel("LED spread in the DVS field", color="0.4")
    for start, name in stages:
        ax.axvline(start, color="0.3", lw=0.6, ls=":")
        ax.text(start, 1.0, f" {name}", fontsize=7, va="top", transform=ax.get_xaxis_transform())
    if stages:  # the look, the choice and the first seconds of the gait it chose
        ax.set_xlim(0, min(t[-1], stages[-1][0] + 3))
    ax.set_xlabel("time [s]")
    ax.legend(fontsize=7, loc="lower right")
    chosen = tr["pass.amplitude"][1][-1] if "pass.amplitude" in tr else float("nan")
    ax.set_title(f"the look and the learnt rule: amplitude {chosen:.2f}", fontsize=10)
    ax = fig.add_subplot(grid[1, 1])
    if "pass.behind_m" in tr:
        ts, v = after_start(tr, "pass.behind_m")
        ax.plot(ts / 1000, v, color="tab:blue", label="centre of mass: distance still to go along x")
    ax.axhline(0, color="tab:green", lw=0.6)
    for key, colour in (("past.reached_s", "tab:green"), ("touch.reached_s", "tab:red")):
        if m.get(key, -1) >= 0:
            ax.axvline(m[key], color=colour, lw=1, label=f"{key.split('.')[0]} at {m[key]:.1f} s")
    ax.set_ylabel("to 0.2 m past the poles [m]")
    ax.set_ylim(bottom=min(-0.05, ax.get_ylim()[0]))
    ax.set_xlabel("time [s]")
    ax.legend(fontsize=7)
    verdict = "passed" if m.get("past.reached_s", -1) >= 0 else "not past yet"
    verdict += ", touching a pole" if m.get("touch.reached_s", -1) >= 0 else ", no pole touched"
    ax.set_title(verdict, fontsize=10)
    fig.suptitle("NeuroSnake passing between two poles with the learnt slithering amplitude (seed 001, section V-B1)")
    return fig
