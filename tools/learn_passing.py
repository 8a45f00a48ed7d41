#!/usr/bin/python3
"""Seed 001's "environment adaptability of slithering gait" (section V-B1), learnt by random exploration.

    tools/learn_passing.py [--episodes 3] [--seed 1] [--gaps 0.2 … 0.45] [--out brains/snake_passing.yaml]

For each gap between two poles (surface to surface, 0.2 … 0.45 m, 0.3 m ahead of the head),
episodes of scenes/snake_pass_explore.yaml slither with a random amplitude scale (uniform in
0.7 … 1.7). An episode's sensory state is how far apart the two LEDs appear in the DVS field
while the snake looks before moving (sense.dvs.spread_x over 0.5–1 s); the pair (spread,
amplitude) is recorded only when the snake passed between the poles without touching either.
The recorded pairs become the samples of an NEF connection in the brain file written to --out,
which scenes/snake_passing.yaml then uses to choose its amplitude. Needs PyYAML (python3-yaml).
"""
import argparse
import random
import sys
from pathlib import Path

from exploration import ROOT, copy_of, load_scene, rule_brain, run_episode

GAPS_M = [0.2, 0.225, 0.25, 0.3, 0.35, 0.4, 0.45]
POLE_RADIUS_M = 0.03
AMPLITUDES = (0.7, 1.7)  # the brain represents (amplitude − 1.2) / 0.5 in [-1, 1]
MID, HALF = 1.2, 0.5


def episode_scene(template, gap_m, amplitude):
    scene = copy_of(template)
    y = gap_m / 2 + POLE_RADIUS_M
    for obj in scene["world"]["objects"]:
        side = 1 if obj["name"].startswith("left") else -1 if obj["name"].startswith("right") else 0
        if side and obj["kind"] == "pole":
            obj["y_m"] = round(side * y, 4)
        elif side:
            x, _, z = obj["xyz_m"]
            obj["xyz_m"] = [x, round(side * y, 4), z]
    scene["motor"][0]["script"][1]["set"]["amplitude_scale"] = round(amplitude, 3)
    return scene


def brain_file(log, episodes):
    comments = [
        "The NeuroSnake's learnt slithering amplitude for passing between two poles (seed 001,",
        f"section V-B1), written by tools/learn_passing.py from {episodes} exploration episodes of",
        "scenes/snake_pass_explore.yaml. `poles` represents how far apart the poles' LEDs appear in",
        f"the DVS field (sense.dvs.spread_x); `gait` represents (amplitude scale − {MID}) / {HALF}. The",
        "connection between them is fitted from every pair recorded, each an episode that passed",
        "between the poles without touching them (gap, LED spread, amplitude, seconds to pass):",
    ]
    comments += [f"  {gap:.3f} m  {x:.3f}  x{amp:.3f}  {t:.2f} s" for gap, x, amp, t in log]
    examples = sorted((x, (amp - MID) / HALF) for _, x, amp, _ in log)
    return rule_brain(comments, "poles", "gait", "led_spread", "amplitude", examples)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--episodes", type=int, default=3, help="episodes per gap")
    p.add_argument("--gaps", type=float, nargs="+", default=GAPS_M, help="gaps between the poles [m]")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--out", default=str(ROOT / "brains" / "snake_passing.yaml"))
    a = p.parse_args()
    rng = random.Random(a.seed)
    template = load_scene("snake_pass_explore.yaml")
    log = []
    total = len(a.gaps) * a.episodes
    for k in range(a.episodes):
        for i, gap in enumerate(a.gaps):
            amplitude = rng.uniform(*AMPLITUDES)
            x, m = run_episode(episode_scene(template, gap, amplitude), "sense.dvs.spread_x", 500, 1000)
            passed, touched = m["past.reached_s"], m["touch.reached_s"]
            recorded = passed >= 0 and touched < 0
            if recorded:
                log.append((gap, x, amplitude, passed))
            done = k * len(a.gaps) + i + 1
            outcome = f"touched a pole at {touched:.1f} s" if touched >= 0 else f"passed in {passed:.1f} s" if passed >= 0 else "did not get through"
            print(f"[{done:3d}/{total}] gap {gap:.3f} m (LED spread {x:.3f}), amplitude x{amplitude:.2f}: {outcome}"
                  + ("  → recorded" if recorded else ""), flush=True)
    if len({gap for gap, *_ in log}) < 2:
        sys.exit("fewer than two gaps were ever passed cleanly: nothing to learn from")
    Path(a.out).write_text(brain_file(log, total))
    print(f"{len(log)} pairs recorded from {len({gap for gap, *_ in log})} gaps → {a.out}")


if __name__ == "__main__":
    main()
