#!/usr/bin/env python3
"""Map of the 2D film around the ring through the cycle.

Usage: python3 tools/plot_film_map.py OUTDIR [--output FILE.png]

Reads OUTDIR/film_phi.csv, written by `ringsim simulate` for a problem with
`[solver] conjunction = "2d"` (one row per crank angle and column:
crank_deg, phi_deg, in_gap, h_min_um, film_load_N_per_mm), and writes
OUTDIR/film_map.png: two colour maps over crank angle (x, 0-720 deg, strokes
marked) and circumferential angle from the ring gap centre (y): the minimum
film of each column [µm, log colour scale] and its film load [N/mm]. The gap
sector is masked.

Needs python3-matplotlib (Debian; numpy comes with it). The figure is
written to a temporary file and renamed (outputs are written atomically).
"""

import argparse
import csv
import os
import sys
import tempfile

COLUMNS = ("crank_deg", "phi_deg", "in_gap", "h_min_um", "film_load_N_per_mm")


class PlotError(Exception):
    """A problem with the input file, reported as one clear line."""


def read_map(path):
    if not os.path.isfile(path):
        raise PlotError(f"{path}: file not found (run `ringsim simulate` on a 2D problem first)")
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.reader(f)
        try:
            header = [h.strip() for h in next(reader)]
        except StopIteration:
            raise PlotError(f"{path}: empty file") from None
        missing = [c for c in COLUMNS if c not in header]
        if missing:
            raise PlotError(f"{path}:1: missing column(s) {', '.join(missing)}")
        index = [header.index(c) for c in COLUMNS]
        rows = []
        for line, row in enumerate(reader, start=2):
            try:
                rows.append([float(row[i]) for i in index])
            except (ValueError, IndexError):
                raise PlotError(f"{path}:{line}: expected {len(header)} numeric cells") from None
    if not rows:
        raise PlotError(f"{path}: no data rows")
    return rows


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("outdir")
    ap.add_argument("--output", help="PNG path (default OUTDIR/film_map.png)")
    args = ap.parse_args(argv)
    try:
        rows = read_map(os.path.join(args.outdir, "film_phi.csv"))
        try:
            import matplotlib

            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
            import numpy as np
            from matplotlib.colors import LogNorm
        except ImportError as exc:
            raise PlotError(f"cannot import matplotlib ({exc}); install python3-matplotlib") from exc
        data = np.array(rows)
        crank = np.unique(data[:, 0])
        phi = np.unique(data[:, 1])
        if len(crank) * len(phi) != len(data):
            raise PlotError("film_phi.csv: rows do not form a full crank x phi grid")
        order = np.lexsort((data[:, 1], data[:, 0]))
        grid = data[order].reshape(len(crank), len(phi), len(COLUMNS))
        gap = grid[0, :, 2] > 0.5
        film = np.ma.masked_where(np.broadcast_to(gap, grid[:, :, 3].shape), grid[:, :, 3])
        load = np.ma.masked_where(np.broadcast_to(gap, grid[:, :, 4].shape), grid[:, :, 4])
        fig, axes = plt.subplots(2, 1, figsize=(10, 7), sharex=True, constrained_layout=True)
        positive = film.compressed()
        positive = positive[positive > 0]
        norm = LogNorm(vmin=positive.min(), vmax=positive.max()) if positive.size else None
        m0 = axes[0].pcolormesh(crank, phi, film.T, shading="nearest", norm=norm, cmap="viridis")
        fig.colorbar(m0, ax=axes[0], label="minimum film of the column [µm]")
        m1 = axes[1].pcolormesh(crank, phi, load.T, shading="nearest", cmap="magma")
        fig.colorbar(m1, ax=axes[1], label="film load ∫p dx [N/mm]")
        for ax in axes:
            ax.set_ylabel("φ from the gap centre [deg]")
            for x in (180, 360, 540):
                ax.axvline(x, color="white", lw=0.6, ls="--")
        axes[1].set_xlabel("crank angle [deg] (360 = firing TDC)")
        axes[0].set_title("2D ring film around the circumference")
        out = args.output or os.path.join(args.outdir, "film_map.png")
        fd, tmp = tempfile.mkstemp(suffix=".png", dir=os.path.dirname(os.path.abspath(out)))
        os.close(fd)
        fig.savefig(tmp, dpi=120)
        os.replace(tmp, out)
        print(out)
        return 0
    except PlotError as exc:
        print(f"plot_film_map.py: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
