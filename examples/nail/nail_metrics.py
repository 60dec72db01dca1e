#!/usr/bin/python3
"""Crack measures and picture of a nail run (examples/nail).

usage: nail_metrics.py DECKDIR OUTDIR [SPEC]  (SPEC default nail_default; prints the measures, writes OUTDIR/nail_cracks.png)

Broken beams outside the final nail radius + one cell (the crushed contact zone is left
out) are the cracks grown from the nail. With the nail centre C, R = global x, T = global y:
* t_share: fraction of those whose midpoint lies within 45 deg of the T axis seen from C
  (0.5 for an isotropic pattern; > 0.5 = cracks grow mainly in the tangential direction);
* anisotropy: RMS distance along T / RMS distance along R of their midpoints;
* reach_T_um, reach_R_um: largest distance of a broken beam from C along T and along R;
* peel_share of all broken beams.
"""
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "common"))
import crack_metrics  # noqa: E402  (puts tools/ on the path)
from woodspec import events as E  # noqa: E402
from woodspec.lammps_io import read_data  # noqa: E402
import summary  # noqa: E402


def metrics(deck, out=None, spec="nail_default"):
    deck = Path(deck)
    out = Path(out) if out else deck / "out"
    meta = json.load(open(deck / f"{spec}.json"))
    c = np.array(meta["nail"]["center_um"])
    cr = crack_metrics.read_cracks(out / "cracks.final.dump")
    rad = np.genfromtxt(out / f"{spec}_radius.csv", delimiter=",", names=True)
    R = float(rad["radius_um"][-1])
    m = dict(radius_um=R, n_broken=int(len(cr)))
    if len(cr) == 0:
        return m
    mech = cr[:, E.MECH].astype(int)
    m["n_rupture"], m["n_peel"] = int((mech == E.RUPTURE).sum()), int((mech == E.PEEL).sum())
    m["peel_share"] = m["n_peel"] / len(cr)
    d = cr[:, E.XY] - c
    r = np.hypot(d[:, 0], d[:, 1])
    out_ = r > R + 30.0
    m["n_outside"] = int(out_.sum())
    if out_.sum() >= 3:
        do = d[out_]
        m["t_share"] = float((np.abs(do[:, 1]) > np.abs(do[:, 0])).mean())
        m["anisotropy"] = float(np.sqrt((do[:, 1] ** 2).mean() / (do[:, 0] ** 2).mean()))
        m["reach_T_um"] = float(np.abs(do[:, 1]).max())
        m["reach_R_um"] = float(np.abs(do[:, 0]).max())
    return m


def describe(m):
    s = (f"Final nail radius {m['radius_um']:.0f} µm: {m['n_broken']} broken walls "
         f"({m.get('n_rupture', 0)} ruptures, {m.get('n_peel', 0)} peels, peel share {m.get('peel_share', 0):.2f}); ")
    if "t_share" in m:
        s += (f"{m['n_outside']} outside the contact zone, of which {100 * m['t_share']:.0f} % lie within 45° of "
              f"the T axis (50 % = isotropic); RMS extent T/R = {m['anisotropy']:.2f}; reach along T "
              f"{m['reach_T_um']:.0f} µm, along R {m['reach_R_um']:.0f} µm.")
    return s


def plot(deck, out, spec="nail_default"):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from plot_tension import broken_mechanism, draw_rings, final_segments
    cr = crack_metrics.read_cracks(Path(out) / "cracks.final.dump")
    bonds = read_data(Path(deck) / f"{spec}.data")["bonds"]
    meta = json.load(open(Path(deck) / f"{spec}.json"))
    fig, ax = plt.subplots(figsize=(7.5, 6))
    draw_rings(fig, ax, final_segments(Path(out), bonds), bonds, meta, broken_mechanism(bonds, cr))
    for mech, col, lab in ((E.RUPTURE, "red", "wall rupture"), (E.PEEL, "blue", "peeling")):
        s = cr[:, E.MECH] == mech
        ax.scatter(cr[s, E.XY][:, 0] * 1e-3, cr[s, E.XY][:, 1] * 1e-3, s=4, c=col, label=f"{lab} ({s.sum()})")
    ax.set_aspect("equal")
    ax.set_xlabel("x = R (mm)")
    ax.set_ylabel("y = T (mm)")
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title(f"{spec}: " + summary.headline(summary.nail(spec, out)) + "\nbroken cell walls (midpoints)", fontsize=9)
    fig.tight_layout()
    fig.savefig(Path(out) / "nail_cracks.png", dpi=130)


def main(deck, out=None, spec="nail_default"):
    """The measures (printed: a WOODBEAM: line and their JSON) and the picture."""
    m = metrics(deck, out, spec)
    plot(deck, out, spec)
    print("WOODBEAM: " + describe(m))
    print(json.dumps(m), flush=True)


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    main(*sys.argv[1:])
