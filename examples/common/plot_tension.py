#!/usr/bin/python3
"""Plots of a WOODBEAM tension run: load-displacement curve and crack pattern.

usage: plot_tension.py SPEC OUTDIR
reads SPEC.data, OUTDIR/SPEC_load_displacement.csv, OUTDIR/nodes.final.dump and
OUTDIR/cracks.final.dump; writes OUTDIR/SPEC_load_displacement.png and
OUTDIR/SPEC_cracks.png.
"""
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

import summary  # noqa: E402  (same folder)
from crack_metrics import read_bonds  # noqa: E402  (same folder)


def read_dump_last(path):
    """(columns, array) of the last snapshot of a dump custom/local file."""
    lines = Path(path).read_text().splitlines()
    starts = [i for i, l in enumerate(lines) if l.startswith(("ITEM: ATOMS", "ITEM: ENTRIES", "ITEM: BONDS"))]
    if not starts:
        return [], np.zeros((0, 0))
    s = starts[-1]
    cols = lines[s].split()[2:]
    rows = [l.split() for l in lines[s + 1:] if l and not l.startswith("ITEM")]
    return cols, np.array(rows, dtype=float).reshape(len(rows), len(cols))


def plot_load(spec, out, title):
    d = np.genfromtxt(out / f"{spec}_load_displacement.csv", delimiter=",", names=True)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(d["disp_um"], d["stress_MPa"], "k-")
    ax.set_xlabel("displacement of the loading points (um)")
    ax.set_ylabel("nominal stress load/(width x depth) (MPa)")
    ax2 = ax.twinx()
    ax2.plot(d["disp_um"], d["ruptures"], "r:", label="wall ruptures")
    ax2.plot(d["disp_um"], d["peels"], "b:", label="peeling")
    ax2.set_ylabel("broken beams")
    ax2.legend(loc="center right")
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    png = out / f"{spec}_load_displacement.png"
    fig.savefig(png, dpi=120)
    return png


def plot_cracks(spec, out, data, title):
    cols, nodes = read_dump_last(out / "nodes.final.dump")
    idc, xc, yc = cols.index("id"), cols.index("x"), cols.index("y")
    ids = nodes[:, idc].astype(np.int64)
    pos = np.zeros((ids.max() + 1, 2))
    pos[ids] = nodes[:, [xc, yc]]
    bonds = read_bonds(data)
    ccols, cr = read_dump_last(out / "cracks.final.dump")
    broken = {}
    if cr.size:
        for row in cr:
            a, b, mech = int(row[2]), int(row[3]), int(row[4])
            broken[(min(a, b), max(a, b))] = mech
    key = [(min(a, b), max(a, b)) for a, b in bonds[:, 2:4]]
    mech = np.array([broken.get(k, 0) for k in key])
    lp = set(np.unique(nodes[nodes[:, cols.index("type")] > 1][:, idc].astype(int)))
    tie = np.array([a in lp or b in lp for a, b in bonds[:, 2:4]])
    seg = np.stack([pos[bonds[:, 2]], pos[bonds[:, 3]]], axis=1) * 1e-3
    fig, ax = plt.subplots(figsize=(10, 5.5))
    ok = (mech == 0) & ~tie
    ax.add_collection(LineCollection(seg[ok], colors="0.6", linewidths=0.3))
    for m, c, lab in ((1, "red", "wall rupture"), (2, "blue", "peeling")):
        sel = mech == m
        ax.add_collection(LineCollection(seg[sel], colors=c, linewidths=1.2, label=f"{lab} ({sel.sum()})"))
    ax.autoscale()
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.legend(loc="upper right")
    ax.set_title(f"{title}\nbroken cell walls at the end of the run", fontsize=10)
    fig.tight_layout()
    png = out / f"{spec}_cracks.png"
    fig.savefig(png, dpi=150)
    return png


def main(spec, out):
    out = Path(out)
    title = f"{spec}: " + summary.headline(summary.tension(spec, out))
    p1 = plot_load(spec, out, title)
    p2 = plot_cracks(spec, out, f"{spec}.data", title)
    print(f"WOODBEAM: plots {p1} {p2}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
