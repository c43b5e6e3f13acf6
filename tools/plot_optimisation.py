#!/usr/bin/env python3
"""Plot a design optimisation written by `ringsim optimise`.

Usage: python3 tools/plot_optimisation.py OUTDIR [--output FILE.png]

Reads OUTDIR/optimisation.json, OUTDIR/history.csv (every evaluation) and the
cycles OUTDIR/baseline_<point>.csv, OUTDIR/optimum_<point>.csv, and writes
OUTDIR/optimisation.png:
  top row      convergence: objective of every evaluation (feasible filled,
               infeasible hollow, finite-difference neighbours small) and the
               best feasible objective so far; worst normalised constraint
               (<= 0 is feasible) on a symlog axis;
  one row per  minimum film h_m and friction power against crank angle,
  point        baseline against optimum.

Needs python3-matplotlib (Debian) and nothing else. The figure is written to
a temporary file and renamed (DESIGN.md: outputs are written atomically).
"""

import argparse
import csv
import json
import math
import os
import sys
import tempfile


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: [float(r[i]) if r[i] not in ("", "nan") else math.nan for r in body]
            for i, name in enumerate(header) if name != "stage"}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("outdir")
    parser.add_argument("--output", help="figure path (default OUTDIR/optimisation.png)")
    args = parser.parse_args()
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("plot_optimisation.py needs python3-matplotlib (apt install python3-matplotlib)")

    with open(os.path.join(args.outdir, "optimisation.json")) as f:
        summary = json.load(f)
    history = read_csv(os.path.join(args.outdir, "history.csv"))
    objective_key = next(k for k in history if k.startswith("objective_"))
    points = summary["operating_points"]

    fig, axes = plt.subplots(1 + len(points), 2, figsize=(11, 3.2 * (1 + len(points))), squeeze=False)
    ev, obj = history["evaluation"], history[objective_key]
    feas, grad = history["feasible"], history["gradient"]
    ax = axes[0][0]
    for filled in (1.0, 0.0):
        xs = [e for e, f, g in zip(ev, feas, grad) if f == filled]
        ys = [o for o, f, g in zip(obj, feas, grad) if f == filled]
        sizes = [8 if g else 20 for f, g in zip(feas, grad) if f == filled]
        ax.scatter(xs, ys, s=sizes, facecolors="C0" if filled else "none", edgecolors="C0",
                   label="feasible" if filled else "infeasible")
    best, best_line = math.inf, []
    for o, f in zip(obj, feas):
        if f == 1.0 and o < best:
            best = o
        best_line.append(best if math.isfinite(best) else math.nan)
    ax.plot(ev, best_line, color="C3", label="best feasible")
    ax.set_xlabel("evaluation")
    ax.set_ylabel(f"{summary['objective']}")
    ax.set_title(f"{summary['algorithm']}: {summary['termination']}, {summary['evaluations']} evaluations")
    ax.legend(fontsize=8)
    ax = axes[0][1]
    ax.plot(ev, history["worst_constraint"], ".", ms=4)
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_yscale("symlog", linthresh=1e-4)
    ax.set_xlabel("evaluation")
    ax.set_ylabel("worst normalised constraint g")

    for row, (name, point) in enumerate(points.items(), start=1):
        base = read_csv(os.path.join(args.outdir, point["baseline_cycle"]))
        opt = read_csv(os.path.join(args.outdir, point["optimum_cycle"]))
        for col, (key, label) in enumerate((("h_min_um", "h_m [µm]"), ("power_W", "friction power [W]"))):
            ax = axes[row][col]
            ax.plot(base["crank_deg"], base[key], label="baseline", color="C7")
            ax.plot(opt["crank_deg"], opt[key], label="optimum", color="C2")
            ax.set_xlim(0, 720)
            ax.set_xticks(range(0, 721, 180))
            ax.set_xlabel("crank angle [deg]")
            ax.set_ylabel(label)
            ax.set_title(f"{name}: mean power {point['baseline']['mean_power_W']:.2f} → "
                         f"{point['optimum']['mean_power_W']:.2f} W" if col else
                         f"{name}: h_min {point['baseline']['h_min_um']:.4f} → "
                         f"{point['optimum']['h_min_um']:.4f} µm")
            if key == "h_min_um":
                ax.set_yscale("log")
            ax.legend(fontsize=8)
    fig.tight_layout()
    out = args.output or os.path.join(args.outdir, "optimisation.png")
    fd, tmp = tempfile.mkstemp(suffix=".png", dir=os.path.dirname(os.path.abspath(out)))
    os.close(fd)
    try:
        fig.savefig(tmp, dpi=110)
        os.replace(tmp, out)
    except BaseException:
        os.unlink(tmp)
        raise
    print(out)


if __name__ == "__main__":
    main()
