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
sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
from woodspec import events as E  # noqa: E402
from woodspec.lammps_io import read_data, read_dump, read_events  # noqa: E402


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
    nodes = read_dump(out / "nodes.final.dump", last=True)
    ids = nodes.column("id").astype(np.int64)
    pos = np.zeros((ids.max() + 1, 2))
    pos[ids] = np.column_stack([nodes.column("x"), nodes.column("y")])
    bonds = read_data(data)["bonds"]
    cr = read_events(out / "cracks.final.dump")
    broken = {}
    for a, b, mech in zip(cr[:, E.ATOM1].astype(int), cr[:, E.ATOM2].astype(int), cr[:, E.MECH].astype(int)):
        broken[(min(a, b), max(a, b))] = mech
    key = [(min(a, b), max(a, b)) for a, b in bonds[:, 2:4]]
    mech = np.array([broken.get(k, 0) for k in key])
    lp = set(ids[nodes.column("type") > 1].tolist())
    tie = np.array([a in lp or b in lp for a, b in bonds[:, 2:4]])
    seg = np.stack([pos[bonds[:, 2]], pos[bonds[:, 3]]], axis=1) * 1e-3
    fig, ax = plt.subplots(figsize=(10, 5.5))
    ok = (mech == 0) & ~tie
    ax.add_collection(LineCollection(seg[ok], colors="0.6", linewidths=0.3))
    for m, c, lab in ((E.RUPTURE, "red", "wall rupture"), (E.PEEL, "blue", "peeling")):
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
