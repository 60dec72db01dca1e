#!/usr/bin/python3
"""Measured numbers of a crack pattern from a WOODBEAM cracks dump.

usage: crack_metrics.py CRACKS.dump [SPEC.json]

Reads the last snapshot of a `dump local ... f_brk[*]` file (the 14 columns of
tools/woodspec/events.py, doc/fix_beam_break.rst) and prints a JSON dict:

* n_broken, n_rupture, n_peel, peel_share: counts of the mechanisms (all broken beams);
* main crack = the largest cluster of broken-beam midpoints, two midpoints being
  connected when closer than `link_um` (default 1.5 cell sizes = 45 um);
  n_main: its size;
* angle_load_deg: the direction of the main crack (principal axis of its midpoints)
  relative to the load axis x, folded into [0, 90] (90 = perpendicular to the load);
* angle_ring_deg: the same relative to the ring tangent T (from SPEC.json,
  `ring_tangent_angle_deg`), folded into [0, 90] (0 = parallel to the rings);
* tortuosity: length of the crack path / its end-to-end length. The path is the
  polyline through the mean transverse position of the midpoints in bins of one
  cell size along the principal axis (1 = straight);
* extent_um: end-to-end length of the main crack along its principal axis.

growth_phases(cracks, ring_angle) follows the main crack in the order its walls broke:
each wall gets the local direction of the crack around it (principal axis of the main
crack's midpoints within `local_um`, default 75 um = 2.5 cells): radial (within 30 deg of
R), along the rings (within 30 deg of T) or neither; the walls, sorted by step, are split
into `nphase` equal parts (default 3: early, middle, late) and each part reports its
shares of radial and along-ring walls. The paper's RT45 zig-zag (radial, then along the
early/latewood transition, then a sudden radial failure) is radial / along / radial.

notch_crack(xy, tip) is the crack that starts at the notch (the cluster of the broken wall
nearest the notch tip); growth_phases(..., crack=mask) follows it instead of the main crack.
initiation_near(cracks, tip, radius) is the share of the first 10 % of the broken walls
that lie within `radius` of the notch tip.

wall_families(cracks, data_file, ring_angle) counts the broken walls by family and
mechanism: "t" walls lie within 45 deg of the ring tangent (woodspec's h walls, along T),
"r" walls are the others (the l walls, 12 deg from R); wall directions from the
reference positions in the LAMMPS data file.

thick_wall_shares(cracks, data_file, meta) asks where in the ring the walls break: the
share of the specimen's thickest walls (top 20 % by thickness, the latewood) among all
walls, among the peeled and among the ruptured walls (thickness from the bond type and
the specimen tool's JSON, `bond_types.thickness_um`; bond_thickness() gives it per bond).
"""
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
from woodspec import events as E  # noqa: E402  (the 14 columns of a crack dump)
from woodspec.lammps_io import atom_positions, read_data  # noqa: E402
from woodspec.lammps_io import read_events as read_cracks  # noqa: E402,F401  ((n, 14) last snapshot)

def fold(a):
    """Angle between two undirected lines, in [0, 90] degrees."""
    a = abs(a) % 180.0
    return min(a, 180.0 - a)


def clusters(xy, link_um=45.0):
    """Cluster label of each midpoint; midpoints closer than link_um are linked."""
    # scipy where it is used: the plots import this module for bond_thickness only
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree
    pairs = cKDTree(xy).query_pairs(link_um, output_type="ndarray")
    n = len(xy)
    g = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n)) if len(pairs) else coo_matrix((n, n))
    return connected_components(g, directed=False)[1]


def main_crack(xy, link_um=45.0):
    """Mask of the largest cluster of midpoints linked when closer than link_um."""
    lab = clusters(xy, link_um)
    return lab == np.bincount(lab).argmax()


def notch_crack(xy, tip, link_um=45.0, reach_um=60.0):
    """Mask of the crack that starts at the notch: the cluster of the broken wall nearest
    the notch tip, if that wall lies within reach_um of it (else no wall)."""
    if len(xy) == 0:
        return np.zeros(0, bool)
    r = np.hypot(*(np.asarray(xy) - tip).T)
    if r.min() > reach_um:
        return np.zeros(len(xy), bool)
    lab = clusters(xy, link_um)
    return lab == lab[np.argmin(r)]


def initiation_near(cr, tip, radius_um, frac=0.1):
    """Share of the first `frac` of the broken walls (breaking order) whose midpoints lie
    within radius_um of the notch tip: 1 = damage starts at the notch."""
    if len(cr) == 0:
        return float("nan")
    first = np.argsort(cr[:, E.STEP], kind="stable")[:max(1, int(round(frac * len(cr))))]
    return float((np.hypot(*(cr[first, E.XY] - tip).T) < radius_um).mean())


def principal_angle(p):
    """Direction (degrees) of the principal axis of the points p (n, 2)."""
    c = p - p.mean(axis=0)
    d = np.linalg.eigh(c.T @ c)[1][:, -1]
    return float(np.degrees(np.arctan2(d[1], d[0])))


def growth_phases(cr, ring_angle, link_um=45.0, local_um=75.0, nphase=3, crack=None):
    """[{"radial": share, "along_rings": share, "n": walls}] of a crack's walls in nphase
    parts of their breaking order (see the module doc); crack: mask of the crack's walls
    (default: the main crack)."""
    main = main_crack(cr[:, E.XY], link_um) if crack is None else np.asarray(crack, bool)
    if main.sum() < 3 * nphase:
        return []
    from scipy.spatial import cKDTree
    p, step = cr[main, E.XY], cr[main, E.STEP]
    tree = cKDTree(p)
    a = np.array([fold(principal_angle(p[tree.query_ball_point(q, local_um)]) - ring_angle) for q in p])
    order = np.argsort(step, kind="stable")
    return [dict(radial=float((a[k] >= 60.0).mean()), along_rings=float((a[k] <= 30.0).mean()), n=int(len(k)))
            for k in np.array_split(order, nphase)]


def metrics(cr, ring_angle=None, link_um=45.0, bin_um=30.0):
    out = dict(n_broken=int(len(cr)))
    if len(cr) == 0:
        return out
    mech = cr[:, E.MECH].astype(int)
    out["n_rupture"] = int((mech == E.RUPTURE).sum())
    out["n_peel"] = int((mech == E.PEEL).sum())
    out["peel_share"] = out["n_peel"] / len(cr)
    xy = cr[:, E.XY]
    main = main_crack(xy, link_um)
    p = xy[main]
    out["n_main"] = int(main.sum())
    out["peel_share_main"] = float((mech[main] == E.PEEL).mean())
    if len(p) < 3:
        return out
    c = p - p.mean(axis=0)
    w, v = np.linalg.eigh(c.T @ c)
    d = v[:, -1]
    ang = np.degrees(np.arctan2(d[1], d[0]))
    out["angle_load_deg"] = fold(ang)
    if ring_angle is not None:
        out["angle_ring_deg"] = fold(ang - ring_angle)
    s = c @ d
    t = c @ np.array([-d[1], d[0]])
    edges = np.arange(s.min(), s.max() + bin_um, bin_um)
    k = np.digitize(s, edges)
    pts = np.array([[s[k == i].mean(), t[k == i].mean()] for i in np.unique(k)])
    path = np.hypot(*np.diff(pts, axis=0).T).sum() if len(pts) > 1 else 0.0
    chord = np.hypot(*(pts[-1] - pts[0])) if len(pts) > 1 else 0.0
    out["tortuosity"] = float(path / chord) if chord > 0 else float("nan")
    out["extent_um"] = float(s.max() - s.min())
    return out


def rise_balance(ld, lo=0.3, hi=0.9):
    """Held / pulled loading point load in the samples of a load-displacement record (the
    tension decks' CSV: load_nN, load_left_nN) on the rise to the peak, between lo and hi
    times the peak load: 1 = quasi-static (no drag or inertia of the moving nodes)."""
    ip = int(np.argmax(ld["load_nN"]))
    y = ld["load_nN"][:ip]
    sel = (y >= lo * y.max()) & (y <= hi * ld["load_nN"][ip]) if ip > 0 else np.zeros(0, bool)
    return ld["load_left_nN"][:ip][sel] / y[sel]


def wall_families(cr, data_file, ring_angle):
    """{"t_rupture", "t_peel", "r_rupture", "r_peel"}: broken walls by family and mechanism."""
    out = {f"{f}_{m}": 0 for f in "tr" for m in ("rupture", "peel")}
    if len(cr) == 0:
        return out
    pos = atom_positions(data_file)
    d = pos[cr[:, E.ATOM2].astype(np.int64)] - pos[cr[:, E.ATOM1].astype(np.int64)]
    ang = (np.degrees(np.arctan2(d[:, 1], d[:, 0])) - ring_angle) % 180.0
    along_t = np.minimum(ang, 180.0 - ang) < 45.0
    mech = cr[:, E.MECH].astype(int)
    for fam, sel in (("t", along_t), ("r", ~along_t)):
        out[f"{fam}_rupture"] = int(((mech == E.RUPTURE) & sel).sum())
        out[f"{fam}_peel"] = int(((mech == E.PEEL) & sel).sum())
    return out


def bond_thickness(bonds, meta):
    """Wall thickness (um) of every row (id type atom1 atom2) of a data file's Bonds, from
    its bond type and the specimen tool's JSON (`bond_types`); NaN for the tie beams."""
    bt = meta["bond_types"]
    typ = np.asarray(bonds)[:, 1].astype(np.int64)
    wall = (typ >= bt["walls"][0]) & (typ <= bt["walls"][1])
    out = np.full(len(typ), np.nan)
    out[wall] = np.asarray(bt["thickness_um"], dtype=float)[typ[wall] - 1]
    return out


def thick_wall_shares(cr, data_file, meta, q=0.8):
    """{"thick_um", "thick_walls", "thick_peel", "thick_rupture"}: the walls at least as thick
    as the q-quantile of the specimen's wall thicknesses, as a share of all walls, of the
    peeled and of the ruptured walls (NaN for a mechanism with no event)."""
    b = read_data(data_file)["bonds"]
    t = bond_thickness(b, meta)
    walls = ~np.isnan(t)                                                   # not the ties
    w_all = t[walls]
    thick = float(np.quantile(w_all, q))
    key = {(min(i, j), max(i, j)): w for w, i, j in zip(w_all, b[walls, 2], b[walls, 3])}
    out = dict(thick_um=thick, thick_walls=float((w_all >= thick).mean()),
               thick_peel=float("nan"), thick_rupture=float("nan"))
    if len(cr) == 0:
        return out
    ij = np.sort(cr[:, E.ATOMS].astype(int), axis=1)
    w = np.array([key[(a, b)] for a, b in ij])
    mech = cr[:, E.MECH].astype(int)
    for m, name in ((E.PEEL, "thick_peel"), (E.RUPTURE, "thick_rupture")):
        if (mech == m).any():
            out[name] = float((w[mech == m] >= thick).mean())
    return out


def main(argv):
    if len(argv) not in (2, 3):
        sys.exit(__doc__)
    ring = json.load(open(argv[2]))["ring_tangent_angle_deg"] if len(argv) == 3 else None
    print(json.dumps(metrics(read_cracks(argv[1]), ring), indent=1))


if __name__ == "__main__":
    main(sys.argv)
