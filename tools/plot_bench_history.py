#!/usr/bin/python3
"""Draws `neuroloop bench --history FILE` over the commits: steps/s (this machine's absolute
figure) and the cost ratio against the in-run reference (the figure that holds on any machine),
one line per benchmark entry, one point per recorded run.

    tools/plot_bench_history.py bench-history.jsonl [-o bench-history.png] [--filter coba]
"""
import argparse
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_runs(path):
    runs = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            if not line.strip():
                continue
            try:
                runs.append(json.loads(line))
            except json.JSONDecodeError as e:
                sys.exit(f"{path}:{number}: not a JSON line ({e})")
    return runs


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("history", help="file written by neuroloop bench --history")
    ap.add_argument("-o", "--out", default="bench-history.png", help="the PNG to write")
    ap.add_argument("--filter", default="", help="only entries whose name contains this")
    args = ap.parse_args()

    runs = read_runs(args.history)
    if not runs:
        sys.exit(f"{args.history}: no runs recorded")
    # one x position per run, labelled by its commit and date: a commit benchmarked twice shows twice
    labels = [f"{r.get('commit', '?')}\n{r.get('date', '')[:10]}" for r in runs]
    names = []
    for r in runs:
        for e in r.get("results", []):
            if args.filter in e["name"] and e["name"] not in names:
                names.append(e["name"])
    if not names:
        sys.exit(f"{args.history}: no entry matches '{args.filter}'")

    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(max(8, 1.2 * len(runs) + 6), 9))
    colours = plt.get_cmap("tab20")
    for k, name in enumerate(names):
        xs, steps, ratios, spreads = [], [], [], []
        for x, r in enumerate(runs):
            for e in r.get("results", []):
                if e["name"] == name:
                    xs.append(x)
                    steps.append(e["steps_per_s"])
                    ratios.append(e.get("cost_ratio", 0) or float("nan"))
                    spreads.append(e.get("cost_ratio_spread", 0) * (e.get("cost_ratio", 0) or 0))
        style = dict(color=colours(k % 20), marker="o", markersize=4, linestyle="-" if k < 20 else "--", label=name)
        top.plot(xs, steps, **style)
        # the bar is the run's own spread (max − min over its repeats), around the median; an
        # entry without an in-run reference has no ratio to draw
        if any(r == r for r in ratios):
            bottom.errorbar(xs, ratios, yerr=[s / 2 for s in spreads], capsize=2, **style)
    top.set_yscale("log")
    top.set_ylabel("steps/s (this machine)")
    top.set_title("neuroloop bench over commits")
    bottom.set_ylabel("cost ratio against the in-run reference\n(bare brain loop, or world over ODE)")
    bottom.set_xticks(range(len(runs)))
    bottom.set_xticklabels(labels, rotation=45, ha="right", fontsize=8)
    for ax in (top, bottom):
        ax.grid(True, alpha=0.3)
    top.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7, ncol=1 + len(names) // 24)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}: {len(names)} entries over {len(runs)} runs")


if __name__ == "__main__":
    main()
