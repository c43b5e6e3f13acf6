#!/usr/bin/env python3
"""Plot a calibration written by `ringsim calibrate`.

Usage: python3 tools/plot_fit.py OUTDIR [--output FILE.png]

Reads OUTDIR/calibration.json and OUTDIR/fit_<trace>.csv and writes
OUTDIR/fit.png: one row per trace with
  left   measured friction (points, with ±σ bars when σ is given) and the
         fitted model (line) against crank angle;
  right  residual (model − measured) against crank angle, with ±2σ bands;
and a bottom row with the cost per Levenberg–Marquardt iteration.

Needs python3-matplotlib (Debian) and nothing else. The figure is written to
a temporary file and renamed (DESIGN.md: outputs are written atomically).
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
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}


def stem(name):
    return "".join(c if c.isalnum() or c in "-_" else "_" for c in name)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("outdir")
    ap.add_argument("--output", default=None)
    args = ap.parse_args()
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("plot_fit.py needs matplotlib (Debian: apt-get install python3-matplotlib)")

    with open(os.path.join(args.outdir, "calibration.json")) as f:
        cal = json.load(f)
    traces = list(cal["traces"].keys())
    fig, axes = plt.subplots(len(traces) + 1, 2, figsize=(12, 3.2 * (len(traces) + 1)), squeeze=False)
    for row, name in enumerate(traces):
        d = read_csv(os.path.join(args.outdir, "fit_%s.csv" % stem(name)))
        ax, axr = axes[row]
        ax.errorbar(d["crank_deg"], d["measured_N"], yerr=d["sigma_N"], fmt=".", ms=3, lw=0.5,
                    color="0.4", label="measured")
        ax.plot(d["crank_deg"], d["model_N"], "-", color="C0", lw=1.2, label="fitted model")
        ax.set_ylabel("friction [N]")
        ax.set_title("%s: rms residual %.3g N" % (name, cal["traces"][name]["rms_residual_N"]))
        ax.legend(loc="best", fontsize=8)
        axr.plot(d["crank_deg"], d["residual_N"], ".", ms=3, color="C3")
        two_sigma = [2 * s for s in d["sigma_N"]]
        axr.fill_between(d["crank_deg"], [-s for s in two_sigma], two_sigma, color="C3", alpha=0.12,
                         label="±2σ")
        axr.axhline(0.0, color="k", lw=0.5)
        axr.set_ylabel("model − measured [N]")
        axr.legend(loc="best", fontsize=8)
        for a in (ax, axr):
            a.set_xlim(0, 720)
            a.set_xticks(range(0, 721, 90))
    for a in axes[-2]:
        a.set_xlabel("crank angle [deg]")
    log = cal.get("iteration_log", [])
    ax = axes[-1][0]
    ax.semilogy([it["iteration"] for it in log], [it["cost"] for it in log], "o-")
    ax.set_xlabel("iteration")
    ax.set_ylabel("cost ½Σr²")
    ax.set_title("%s, %d iterations, %d simulations, %.1f s" % (
        cal["termination"], cal["iterations"], cal["model_evaluations"], cal["wall_time_s"]))
    ax = axes[-1][1]
    ax.axis("off")
    lines = []
    for name in cal["parameter_order"]:
        p = cal["parameters"][name]
        se = "n/ident." if p["std_error"] is None else "± %.3g" % p["std_error"]
        lines.append("%s = %.5g %s" % (name, p["value"], se))
    ax.text(0.0, 1.0, "\n".join(lines + cal.get("warnings", [])[:3]), va="top", family="monospace",
            fontsize=7, wrap=True)
    fig.tight_layout()
    out = args.output or os.path.join(args.outdir, "fit.png")
    fd, tmp = tempfile.mkstemp(suffix=".png", dir=os.path.dirname(os.path.abspath(out)))
    os.close(fd)
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, out)
    print(out)


if __name__ == "__main__":
    main()
