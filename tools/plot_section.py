#!/usr/bin/env python3
"""Contour plots of one cross-section analysis written by `ringsim section`.

Usage: python3 tools/plot_section.py OUTDIR [--output FILE.png] [--scale S]

Reads OUTDIR/section_nodes.csv (one row per mesh node: r_m, z_m, u_r_m,
u_z_m, sigma_rr_Pa, sigma_zz_Pa, sigma_tt_Pa, tau_rz_Pa, von_mises_Pa),
OUTDIR/section_interface.csv (the coating-core interface, bottom to top) and
OUTDIR/section.json (the summary), and writes OUTDIR/section.png with
  - the von Mises stress over the section (MPa), the maximum marked, the
    outline deformed by --scale (default: 10 % of the radial width for the
    largest displacement) drawn over the undeformed one;
  - tau_rz over the section (MPa);
  - along the interface: |u| (um) and the normal and shear stress (MPa).
Positions are in mm, r horizontal (the running face on the right), z up.

Needs python3-matplotlib (Debian; numpy comes with it) and nothing else.
The figure is written to a temporary file and renamed (DESIGN.md: outputs
are written atomically).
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
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in (rows[0].keys() if rows else [])}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--output", help="PNG to write (default OUTDIR/section.png)")
    ap.add_argument("--scale", type=float, help="displacement magnification of the outline")
    args = ap.parse_args()

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.tri as mtri

    nodes = read_csv(os.path.join(args.outdir, "section_nodes.csv"))
    interface_path = os.path.join(args.outdir, "section_interface.csv")
    interface = read_csv(interface_path) if os.path.exists(interface_path) else {}
    with open(os.path.join(args.outdir, "section.json")) as f:
        summary = json.load(f)
    if not nodes:
        sys.exit("plot_section.py: section_nodes.csv has no rows")

    r = [v * 1e3 for v in nodes["r_m"]]
    z = [v * 1e3 for v in nodes["z_m"]]
    tri = mtri.Triangulation(r, z)
    vm = [v * 1e-6 for v in nodes["von_mises_Pa"]]
    trz = [v * 1e-6 for v in nodes["tau_rz_Pa"]]
    umax = max(math.hypot(a, b) for a, b in zip(nodes["u_r_m"], nodes["u_z_m"])) or 1.0
    width = max(r) - min(r)
    scale = args.scale if args.scale else 0.1 * width * 1e-3 / umax

    fig = plt.figure(figsize=(11, 8))
    grid = fig.add_gridspec(2, 2, height_ratios=(1.2, 1.0))
    ax1 = fig.add_subplot(grid[0, 0])
    ax2 = fig.add_subplot(grid[0, 1])
    ax3 = fig.add_subplot(grid[1, :])

    c1 = ax1.tricontourf(tri, vm, levels=24, cmap="viridis")
    fig.colorbar(c1, ax=ax1, label="von Mises [MPa]")
    loc = summary.get("von_mises_max_location_m", [math.nan, math.nan])
    ax1.plot(loc[0] * 1e3, loc[1] * 1e3, "r*", ms=12,
             label="max %.4g MPa" % (summary["von_mises_max_Pa"] * 1e-6))
    # Outline of the deformed section (boundary nodes only, magnified).
    rmin, rmax, zmin, zmax = min(r), max(r), min(z), max(z)
    edge = [i for i in range(len(r))
            if math.isclose(r[i], rmin) or math.isclose(r[i], rmax) or math.isclose(z[i], zmin)
            or math.isclose(z[i], zmax)]
    cr, cz = 0.5 * (rmin + rmax), 0.5 * (zmin + zmax)
    edge.sort(key=lambda i: math.atan2(z[i] - cz, r[i] - cr))
    edge.append(edge[0])
    ax1.plot([r[i] + scale * nodes["u_r_m"][i] * 1e3 for i in edge],
             [z[i] + scale * nodes["u_z_m"][i] * 1e3 for i in edge], "w--", lw=1,
             label="deformed x%.3g" % scale)
    ax1.set_xlabel("r [mm]")
    ax1.set_ylabel("z [mm]")
    ax1.set_aspect("equal")
    ax1.legend(loc="lower left", fontsize=8)
    ax1.set_title("von Mises stress")

    c2 = ax2.tricontourf(tri, trz, levels=24, cmap="RdBu_r")
    fig.colorbar(c2, ax=ax2, label="tau_rz [MPa]")
    ax2.set_xlabel("r [mm]")
    ax2.set_aspect("equal")
    ax2.set_title("shear stress tau_rz")

    if interface:
        zi = [v * 1e3 for v in interface["z_m"]]
        ax3.plot(zi, [v * 1e-6 for v in interface["normal_Pa"]], label="sigma_rr [MPa]")
        ax3.plot(zi, [v * 1e-6 for v in interface["shear_Pa"]], label="tau_rz [MPa]")
        ax3.set_ylabel("interface stress [MPa]")
        ax3b = ax3.twinx()
        ax3b.plot(zi, [math.hypot(a, b) * 1e6 for a, b in zip(interface["u_r_m"], interface["u_z_m"])],
                  "k:", label="|u| [um]")
        ax3b.set_ylabel("interface |u| [um]")
        ax3.legend(loc="upper left", fontsize=8)
        ax3b.legend(loc="upper right", fontsize=8)
    ax3.set_xlabel("z along the coating interface [mm]")
    ax3.grid(True, alpha=0.3)
    title = "%s: %d elements, %d nodes" % (summary.get("problem", ""), summary["elements"], summary["nodes"])
    loads = summary.get("loads", {})
    if loads.get("source") == "simulated":
        title += ", crank %.1f deg" % loads["crank_deg"]
    fig.suptitle(title)
    fig.tight_layout()

    out = args.output or os.path.join(args.outdir, "section.png")
    fd, tmp = tempfile.mkstemp(suffix=".png", dir=os.path.dirname(os.path.abspath(out)))
    os.close(fd)
    try:
        fig.savefig(tmp, dpi=120)
        os.replace(tmp, out)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    print(out)


if __name__ == "__main__":
    main()
