#!/usr/bin/python3
"""Plots of a WOODBEAM tension run: load-displacement curve and crack pattern.

usage: plot_tension.py SPEC OUTDIR
reads SPEC.data, SPEC.json, OUTDIR/SPEC_load_displacement.csv (and the static pre-load's
equilibria OUTDIR/SPEC_static.csv, from the unloaded state, if the run wrote them),
OUTDIR/nodes.final.dump and OUTDIR/cracks.final.dump; writes OUTDIR/SPEC_load_displacement.png and
OUTDIR/SPEC_cracks.png. The crack picture shades the intact walls by their thickness
(grey, thin = light, thick = dark, with a colour bar): the annual rings show under the
broken walls (red: rupture, blue: peeling), so one sees where in the ring a crack runs.
"""
import json
import os
import sys
from pathlib import Path

import numpy as np
# the Figure API with the Agg canvas, not pyplot: pyplot's import and figure manager
# cost ~0.3 s of the main job's ~2 s of plotting (no window is ever opened)
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection
from matplotlib.colors import LinearSegmentedColormap, Normalize
from matplotlib.figure import Figure

import summary  # noqa: E402  (same folder)
from crack_metrics import bond_thickness  # noqa: E402  (same folder)
sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
from woodspec import events as E  # noqa: E402
from woodspec.lammps_io import read_data, read_dump, read_events  # noqa: E402


# zlib level 1 instead of the default: the same pixels, faster to write (the main job's
# crack picture came out smaller, 308 against 344 kB)
PNG_FAST = {"compress_level": 1}


def new_figure(size):
    """A figure of `size` inches on the Agg canvas and its one axes."""
    fig = Figure(figsize=size)
    FigureCanvasAgg(fig)
    return fig, fig.add_subplot()


def plot_static(ax, static, d):
    """The pre-load's static equilibria (fix beam/load curve: pull, load, ..., walls broken
    before it; from the unloaded state), one line of points per lattice (walls broken
    statically so far), on the nominal stress of the run's CSV d."""
    s = np.atleast_1d(np.genfromtxt(static, delimiter=",", names=True))
    rows = np.abs(d["load_nN"]) > 0
    k = float(np.median(d["stress_MPa"][rows] / d["load_nN"][rows])) if rows.any() else 0.0
    for n, w in enumerate(np.unique(s["walls_broken"])):
        sel = s["walls_broken"] == w
        ax.plot(s["pull"][sel], k * s["load"][sel], "o-", color="tab:green", ms=3, lw=0.8,
                label="static equilibria (fix beam/load)" if n == 0 else None)


def plot_load(spec, out, title):
    d = np.genfromtxt(out / f"{spec}_load_displacement.csv", delimiter=",", names=True)
    fig, ax = new_figure((6, 4))
    static = out / f"{spec}_static.csv"
    if static.is_file():
        plot_static(ax, static, d)
    ax.plot(d["disp_um"], d["stress_MPa"], "k-", label="pull (fix gear)")
    ax.set_xlim(left=0.0)
    ax.legend(loc="upper left", fontsize=8)
    ax.set_xlabel("displacement of the loading points (um)")
    ax.set_ylabel("nominal stress load/(width x depth) (MPa)")
    ax2 = ax.twinx()
    ax2.plot(d["disp_um"], d["ruptures"], "r:", label="wall ruptures")
    ax2.plot(d["disp_um"], d["peels"], "b:", label="peeling")
    ax2.set_ylabel("broken beams")
    ax2.legend(loc="center right")
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    png = load_png(spec, out)
    fig.savefig(png, dpi=120, pil_kwargs=PNG_FAST)
    return png


def load_png(spec, out):
    return out / f"{spec}_load_displacement.png"


RING_CMAP = LinearSegmentedColormap.from_list("ring", ["0.8", "0.2"])   # thin walls light, thick dark


def ring_layer(seg, thickness, intact):
    """The intact walls (segments seg, mm) shaded by their thickness (um): a LineCollection
    whose array is the thickness, grey from RING_CMAP over the specimen's wall range, the
    line width growing with it (0.25 to 0.9 pt), so the rings show under the cracks."""
    w = np.asarray(thickness, float)
    walls = ~np.isnan(w)
    lo, hi = float(np.min(w[walls])), float(np.max(w[walls]))
    norm = Normalize(lo, hi if hi > lo else lo + 1.0)
    sel = intact & walls
    lc = LineCollection(seg[sel], cmap=RING_CMAP, norm=norm, linewidths=0.3 + 0.6 * norm(w[sel]).clip(0, 1))
    lc.set_array(w[sel])
    return lc


def broken_mechanism(bonds, cr):
    """Mechanism of every bond row (0 = intact) from the crack events (a wall's last event)."""
    key = lambda ij: np.sort(ij.astype(np.int64), axis=1) @ np.array([1 << 32, 1])    # noqa: E731
    kb, ke = key(bonds[:, 2:4]), key(cr[:, E.ATOMS])
    mech = np.zeros(len(kb), dtype=int)
    if len(ke):
        last = len(ke) - 1 - np.unique(ke[::-1], return_index=True)[1]    # as a dict, the last wins
        order = np.argsort(ke[last])
        ks, ms = ke[last][order], cr[last, E.MECH].astype(int)[order]
        pos = np.minimum(np.searchsorted(ks, kb), len(ks) - 1)
        mech = np.where(ks[pos] == kb, ms[pos], 0)
    return mech


def final_segments(out, bonds):
    """(m, 2, 2) end points (mm) of the data file's bonds at the nodes' final positions."""
    nodes = read_dump(out / "nodes.final.dump", last=True)
    ids = nodes.column("id").astype(np.int64)
    pos = np.zeros((ids.max() + 1, 2))
    pos[ids] = np.column_stack([nodes.column("x"), nodes.column("y")])
    return np.stack([pos[bonds[:, 2]], pos[bonds[:, 3]]], axis=1) * 1e-3


def draw_rings(fig, ax, seg, bonds, meta, mech):
    """The ring layer of the intact walls with its colour bar."""
    rings = ax.add_collection(ring_layer(seg, bond_thickness(bonds, meta), mech == 0))
    fig.colorbar(rings, ax=ax, shrink=0.8, pad=0.01, label="intact wall thickness (um): the annual rings")


def plot_cracks(spec, out, data, title, meta=None):
    bonds = read_data(data)["bonds"]
    meta = meta or json.loads(Path(data).with_suffix(".json").read_text())
    mech = broken_mechanism(bonds, read_events(out / "cracks.final.dump"))
    seg = final_segments(out, bonds)
    fig, ax = new_figure((10, 5.5))
    draw_rings(fig, ax, seg, bonds, meta, mech)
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
    fig.savefig(png, dpi=150, pil_kwargs=PNG_FAST)
    return png


def side_by_side(first, second):
    """first() in a forked child (the imports are done: the two figures render on two
    cores), second() here; second()'s result, after first() succeeded."""
    if not hasattr(os, "fork"):
        first()
        return second()
    sys.stdout.flush()
    pid = os.fork()
    if pid == 0:
        code = 1
        try:
            first()
            code = 0
        finally:
            os._exit(code)
    try:
        return second()
    finally:
        if os.waitpid(pid, 0)[1] != 0:
            raise RuntimeError("plot_tension: the load-displacement plot failed (see above)")


def main(spec, out):
    out = Path(out)
    title = f"{spec}: " + summary.headline(summary.tension(spec, out))
    p2 = side_by_side(lambda: plot_load(spec, out, title), lambda: plot_cracks(spec, out, f"{spec}.data", title))
    print(f"WOODBEAM: plots {load_png(spec, out)} {p2}", flush=True)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
