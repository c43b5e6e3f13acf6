#!/usr/bin/env python3
"""Figures of one rigid-vs-elastic study written by `ringsim study`.

Usage: python3 tools/plot_study.py OUTDIR

Reads OUTDIR/study.json (per-stroke figures of every model and speed) and
OUTDIR/friction_tdc.csv (the friction traces around firing TDC) and writes,
like the seed paper's figures,
  - fig5_film.png: minimum film per stroke, bars per model, one panel per speed;
  - fig8_friction_power.png: maximum friction power per stroke, likewise;
  - fig9_oil_flow.png: maximum oil flow per stroke, likewise;
  - fig6_7_friction_tdc.png: boundary (asperity) friction (Figure 6), viscous
    friction (Figure 7) and friction power against crank angle around 360 deg,
    rigid vs elastic, one column per speed.
Bars carry the elastic-vs-rigid difference in percent when both models ran.
Needs python3-matplotlib (Debian) and nothing else. Each figure is written
to a temporary file and renamed (DESIGN.md: outputs are written atomically).
"""

import argparse
import csv
import json
import os
import sys
import tempfile

COLOURS = {"rigid": "tab:blue", "elastic": "tab:orange"}
BARS = (
    ("fig5_film.png", "h_min_um", "minimum film [um]", "Minimum film per stroke (seed Figure 5)"),
    ("fig8_friction_power.png", "power_max_W", "max friction power [W]",
     "Maximum friction power per stroke (seed Figure 8)"),
    ("fig9_oil_flow.png", "oil_flow_max_g_s", "max oil flow [g/s]", "Maximum oil flow per stroke (seed Figure 9)"),
)
TRACES = (
    ("friction_boundary_N", "boundary friction [N]", "seed Figure 6"),
    ("friction_viscous_N", "viscous friction [N]", "seed Figure 7"),
    ("power_W", "friction power [W]", None),
)


def rpm_key(rpm):
    """The JSON key of a speed: its shortest decimal form, as ringsim writes it."""
    return repr(float(rpm)) if rpm != int(rpm) else str(int(rpm))


def save(fig, path):
    fd, tmp = tempfile.mkstemp(prefix=".plot_study.", suffix=".png", dir=os.path.dirname(path) or ".")
    os.close(fd)
    try:
        fig.savefig(tmp, dpi=120)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def bar_figure(plt, study, key, ylabel, title):
    speeds, models, strokes = study["speeds_rpm"], study["models"], study["strokes"]
    diff = study.get("differences_pct")
    fig, axes = plt.subplots(1, len(speeds), figsize=(4.2 * len(speeds), 3.8), squeeze=False, sharey=True)
    width = 0.8 / len(models)
    for ax, rpm in zip(axes[0], speeds):
        rk = rpm_key(rpm)
        for i, model in enumerate(models):
            values = [study["results"][model][rk][s][key] for s in strokes]
            values = [v if v is not None else float("nan") for v in values]
            x = [k + (i - (len(models) - 1) / 2) * width for k in range(len(strokes))]
            ax.bar(x, values, width, label=model, color=COLOURS.get(model))
        if diff:
            for k, s in enumerate(strokes):
                d = diff[rk][s][key]
                top = max(study["results"][m][rk][s][key] or 0.0 for m in models)
                if d is not None:
                    ax.annotate("%+.1f%%" % d, (k, top), ha="center", va="bottom", fontsize=7)
        ax.set_xticks(range(len(strokes)))
        ax.set_xticklabels(strokes, fontsize=8)
        ax.set_title("%s rpm" % rk)
        ax.grid(axis="y", alpha=0.3)
    axes[0][0].set_ylabel(ylabel)
    axes[0][0].legend(loc="best", fontsize=8)
    fig.suptitle("%s: %s" % (study["problem"], title))
    fig.tight_layout()
    return fig


def trace_figure(plt, study, rows):
    speeds, models = study["speeds_rpm"], study["models"]
    fig, axes = plt.subplots(len(TRACES), len(speeds), figsize=(4.2 * len(speeds), 2.6 * len(TRACES)),
                             squeeze=False, sharex=True)
    for c, rpm in enumerate(speeds):
        for r, (col, label, seed) in enumerate(TRACES):
            ax = axes[r][c]
            for model in models:
                sel = [row for row in rows if row["model"] == model and float(row["speed_rpm"]) == rpm]
                # The rigid line wide and the elastic one dashed on top: both
                # stay visible where they coincide.
                ax.plot([float(s["crank_deg"]) for s in sel], [float(s[col]) for s in sel], label=model,
                        color=COLOURS.get(model), lw=2.4 if model == "rigid" else 1.2,
                        ls="-" if model == "rigid" else "--")
            ax.axvline(360.0, color="grey", lw=0.6, ls=":")
            ax.grid(alpha=0.3)
            if c == 0:
                ax.set_ylabel(label + ("\n(%s)" % seed if seed else ""), fontsize=8)
            if r == 0:
                ax.set_title("%s rpm" % rpm_key(rpm))
            if r == len(TRACES) - 1:
                ax.set_xlabel("crank angle [deg]")
    axes[0][0].legend(loc="best", fontsize=8)
    fig.suptitle("%s: friction around firing TDC (360 +- %g deg)" % (study["problem"], study["trace_window_deg"]))
    fig.tight_layout()
    return fig


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdir")
    args = ap.parse_args()
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("plot_study.py needs matplotlib (Debian: apt-get install python3-matplotlib)")

    with open(os.path.join(args.outdir, "study.json")) as f:
        study = json.load(f)
    with open(os.path.join(args.outdir, "friction_tdc.csv"), newline="") as f:
        rows = list(csv.DictReader(f))

    for name, key, ylabel, title in BARS:
        fig = bar_figure(plt, study, key, ylabel, title)
        save(fig, os.path.join(args.outdir, name))
        plt.close(fig)
    fig = trace_figure(plt, study, rows)
    save(fig, os.path.join(args.outdir, "fig6_7_friction_tdc.png"))
    plt.close(fig)


if __name__ == "__main__":
    main()
