#!/usr/bin/env python3
"""Bands and Sobol' index bars of one study written by `ringsim uq`.

Usage: python3 tools/plot_uq.py OUTDIR [--output FILE.png] [--output-name NAME]

Reads OUTDIR/bands.csv (crank_deg, P5/P50/P95 of the friction and of the
minimum film over the base samples) and OUTDIR/uq.json, and writes
OUTDIR/uq.png with
  - the friction band against crank angle (P50 line, P5-P95 shaded), N;
  - the minimum-film band, um (log scale: the film spans decades);
  - when the study has Sobol' indices, first-order and total indices of one
    output (--output-name, default cycle_mean_power_W) per input, with their
    bootstrap intervals as error bars.
Needs python3-matplotlib (Debian) and nothing else. The figure is written
to a temporary file and renamed (DESIGN.md: outputs are written atomically).
"""

import argparse
import csv
import json
import os
import sys
import tempfile


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) if r[k] else float("nan") for r in rows] for k in (rows[0].keys() if rows else [])}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--output", help="PNG to write (default OUTDIR/uq.png)")
    ap.add_argument("--output-name", default="cycle_mean_power_W", help="output whose Sobol' indices are drawn")
    args = ap.parse_args()
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("plot_uq.py needs matplotlib (Debian: apt-get install python3-matplotlib)")

    bands = read_csv(os.path.join(args.outdir, "bands.csv"))
    with open(os.path.join(args.outdir, "uq.json")) as f:
        summary = json.load(f)
    sobol = summary.get("sobol", {}).get(args.output_name)
    if "sobol" in summary and sobol is None:
        sys.exit("no Sobol' indices of %r in uq.json; outputs: %s" % (args.output_name, ", ".join(summary["sobol"])))

    panels = 3 if sobol else 2
    fig, axes = plt.subplots(panels, 1, figsize=(8, 3.2 * panels))
    theta = bands["crank_deg"]
    for ax, key, label, log in ((axes[0], "friction", "friction [N]", False), (axes[1], "h_min", "minimum film [um]", True)):
        unit = "N" if key == "friction" else "um"
        ax.fill_between(theta, bands["%s_p05_%s" % (key, unit)], bands["%s_p95_%s" % (key, unit)],
                        color="tab:blue", alpha=0.3, label="P5-P95")
        ax.plot(theta, bands["%s_p50_%s" % (key, unit)], color="tab:blue", label="P50")
        ax.set_xlim(0, 720)
        ax.set_xticks(range(0, 721, 90))
        ax.set_ylabel(label)
        if log:
            ax.set_yscale("log")
        ax.grid(alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    axes[0].set_title("%d samples (%s), %d failed of %d runs" % (summary["samples"], summary["sampler"],
                                                                summary["failed"], summary["runs"]))
    axes[1].set_xlabel("crank angle [deg]")

    if sobol:
        ax = axes[2]
        names = [p for p in summary["paths"] if p in sobol]  # design order (JSON objects are sorted)
        x = range(len(names))

        def bars(kind, offset, color):
            values = [sobol[n][kind] if sobol[n][kind] is not None else float("nan") for n in names]
            lo = [v - (sobol[n][kind + "_ci"][0] or v) for n, v in zip(names, values)]
            hi = [(sobol[n][kind + "_ci"][1] or v) - v for n, v in zip(names, values)]
            ax.bar([i + offset for i in x], values, width=0.38, color=color, label=kind,
                   yerr=[lo, hi], capsize=3)

        bars("first", -0.2, "tab:orange")
        bars("total", 0.2, "tab:green")
        ax.set_xticks(list(x))
        ax.set_xticklabels(names, rotation=20, ha="right", fontsize=8)
        ax.set_ylabel("Sobol' index of %s" % args.output_name)
        ax.axhline(0, color="black", lw=0.5)
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3, axis="y")

    fig.tight_layout()
    out = args.output or os.path.join(args.outdir, "uq.png")
    fd, tmp = tempfile.mkstemp(suffix=".png", dir=os.path.dirname(os.path.abspath(out)))
    os.close(fd)
    try:
        fig.savefig(tmp, dpi=120)
        os.replace(tmp, out)
    except BaseException:
        os.unlink(tmp)
        raise
    print(out)


if __name__ == "__main__":
    main()
