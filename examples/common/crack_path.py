#!/usr/bin/python3
"""The crack from the notch as a path: its segments, their directions to the rings, where in
the ring each one lies, how fast each one broke, and a verdict (issue 30, item 1).

usage: crack_path.py CRACKS.dump SPEC.json [SPEC.data]

Reads the last snapshot of a crack dump (the 14 columns of tools/woodspec/events.py) and
the specimen tool's JSON (ring tangent, ring function and origin, notch tip, cell size),
and prints analyse()'s summary as JSON. With SPEC.data, every segment also counts its
broken walls by family (crack_metrics.wall_families: t walls along T, r walls the others).

Lengths are in cells c (the JSON's parameters.cell_size_um, 30 um). The rules and their
numbers (Rules; doc/crack_path.md):

1. Notch crack: the broken-wall midpoints are linked when closer than 1.5 c. The notch
   crack is the cluster of the wall nearest the notch tip, if that wall lies within 2 c of
   it (crack_metrics.notch_crack). The second crack is the largest other cluster.
2. Spine: the shortest path (Dijkstra over the links' lengths) from the wall nearest the
   tip to the wall farthest from it along the crack. Every wall is projected onto the
   spine and gets its distance s along it. Walls farther than 3 c from the spine are side
   branches: they are counted and left out.
3. Path: the walls are binned every 1 c of s. Each bin's point is a Gaussian-weighted
   (sigma 0.75 c) straight-line fit of the walls' positions against s, taken at the bin's
   mean s. The projection, binning and fit are done three times, each time onto the last
   path. The result is the crack's centre line, whatever the width of its rupture band.
   The break times play no part in the geometry: the path follows the distance along the
   crack, not the breaking order.
4. Pieces: the path is simplified by Ramer-Douglas-Peucker with a 1 c tolerance (a vertex
   wherever the path departs more than a cell from the chord). Three clean-ups follow:
   - a piece shorter than 2 c loses the end vertex whose removal departs least;
   - a diagonal piece shorter than 3 c between a radial and an along-ring piece is a band's
     rounded corner, and is replaced by a vertex at its middle;
   - a piece at either end shorter than 3 c is merged into its neighbour when the merged
     chord keeps the neighbour's class and turns it by 15 degrees at most (the cap at a
     band's far end, the spread of its walls at the tip).
5. Class of a piece: a is the angle of its chord to the ring tangent T, folded into
   [0, 90] degrees. "T" (along the rings) for a <= 30, "R" (radial) for a >= 60, and
   "D" (diagonal, its own class) for 30 < a < 60. RT45's crack perpendicular to the load
   has a = 45: it is D, 15 degrees from either bound. A segment is a run of consecutive
   pieces of one class; its length is summed along its pieces, its direction is its chord.
6. Where in the ring: every wall has a ring position x in [0, 1) (woodspec's
   rings.ring_position with the JSON's origin, growth direction, effective width and
   phase). A segment's position is the circular mean of its walls' x. There are two
   transitions:
   - the ring border, x = 0, where the density drops from the latewood maximum to the
     earlywood minimum (the largest density gradient);
   - the early/latewood transition inside the ring, where eq. 5 crosses the mid-value of
     its range (x = 0.763 for the defaults).
   A segment lies at a transition when its mean position is within 1.5 c (45 um) of one;
   `transition` names which.
7. Breaking rate of a segment of n walls: 0.8 (n - 1) / (t_90 - t_10), in walls per us,
   with t_10 and t_90 the 10 % and 90 % quantiles of its break times: (n - 1) over the
   span for evenly spaced breaks, and a few walls out of order at the segment's ends do not
   count. Times are the dump's time column (the step column if the times do not differ). The last
   segment's rate is compared with the median rate of the segments between the first and
   the last; with two segments, with the first; with one segment, the last third of its
   breaks (in time) is compared with the middle third. The failure is "sudden" when the
   ratio is >= 2.5.
8. Verdict, in this order:
   - "no notch crack": no wall within 2 c of the tip;
   - "too short": the path is shorter than 3 c;
   - "two cracks": the second crack has at least half as many walls as the notch crack;
   - "random": the tortuosity (path length over end-to-end chord) is above 1.6;
   - "radial", "along rings" or "diagonal": one class only;
   - "zigzag": R-T-R or R-T-R-T-R, every radial segment in the same sense (no U-turn),
     every along-ring segment at a transition; "zigzag off transition" when an
     along-ring segment is not at one;
   - "random": 4 or more segments (no dominant direction);
   - else "mixed " + the class sequence, e.g. "mixed R-T" (radial, then along the rings
     to the end).
   `path_class` is the verdict of the notch path alone (what "two cracks" overrides).

Resolution: a segment of 4 c (120 um) or more is resolved, in a crack one wall wide and
in a rupture band 3 c wide (unittest/python/test_crack_path.py). A deflection of 2 c is
not: it reads as radial, or as R-D-R in a band.

test_crack_path.py pins these answers on synthetic cracks on the real lattice
(unittest/python/synthetic_cracks.py). That test freezes the rules above: change a number
only together with the test, and before any model run is judged with them.
"""
import json
import math
import sys
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
sys.path.insert(0, str(Path(__file__).resolve().parent))
import crack_metrics as CM  # noqa: E402
from woodspec import events as E  # noqa: E402
from woodspec.lammps_io import read_data, read_events  # noqa: E402
from woodspec.rings import RingFunction, ring_position  # noqa: E402


@dataclass(frozen=True)
class Rules:
    """The measure's numbers: lengths in cells of the specimen, angles in degrees."""
    link_cells: float = 1.5          # walls of one crack: midpoints closer than this
    reach_cells: float = 2.0         # the notch crack's first wall lies this close to the tip
    band_cells: float = 3.0          # walls farther from the spine are side branches
    bin_cells: float = 1.0           # the path's bins along s
    smooth_cells: float = 0.75       # sigma of the path's Gaussian-weighted line fits along s
    eps_cells: float = 1.0           # Ramer-Douglas-Peucker tolerance
    min_piece_cells: float = 2.0     # a shorter piece loses a vertex
    corner_cells: float = 3.0        # a shorter D piece between R and T is a band's rounded corner;
                                     # a shorter end piece may go to its neighbour:
    end_turn_deg: float = 15.0       # if that keeps its class and turns its chord by this at most
    along_max_deg: float = 30.0      # T: angle to the ring tangent <= this
    radial_min_deg: float = 60.0     # R: angle to the ring tangent >= this; D in between
    transition_cells: float = 1.5    # at a transition: the mean ring position is this close
    sudden_ratio: float = 2.5        # sudden: last segment's rate / the middle ones' >= this
    second_share: float = 0.5        # two cracks: the second has this share of the notch crack's walls
    min_path_cells: float = 3.0      # a shorter path is "too short"
    zigzag_segments: tuple = (3, 5)  # a zigzag: R-T-R or R-T-R-T-R
    random_segments: int = 4         # random: this many segments or more (not one class, not a zigzag)
    tortuosity_max: float = 1.6      # random: a tortuosity above this, whatever the segments


RULES = Rules()
CLASS_NAMES = {"R": "radial", "T": "along rings", "D": "diagonal"}


def cell_size(meta):
    """The specimen's cell size c (um): the tangential cell extent of its parameters."""
    return float(meta["parameters"]["cell_size_um"])


def notch_tip(meta):
    """(x, y) of the notch tip of a woodspec specimen (its JSON metadata)."""
    return np.array([meta["notch"]["center_x_um"], meta["notch"]["depth_um"]], float)


def mid_density_position(f, n=100001):
    """The first x in [0, 1] where eq. 5 (RingFunction f) reaches the mid-value of its range."""
    x = np.linspace(0.0, 1.0, n)
    rho = f.density(x)
    lo, hi = f.extremes()
    k = int(np.argmax(rho >= 0.5 * (lo + hi)))
    if k == 0:
        return 0.0
    return float(x[k - 1] + (x[k] - x[k - 1]) * (0.5 * (lo + hi) - rho[k - 1]) / (rho[k] - rho[k - 1]))


@dataclass(frozen=True)
class Rings:
    """A specimen's annual rings (from its JSON): their directions, the ring coordinate and
    the two transitions."""
    tangent_deg: float               # ring tangent T, degrees from x
    normal_deg: float                # growth direction R (x increases along it)
    origin: np.ndarray               # the point at ring position `phase`
    width_um: float
    phase: float
    x_mid: float                     # early/latewood transition: eq. 5 at its mid-value

    @classmethod
    def from_meta(cls, meta):
        r = meta["rings"]
        f = RingFunction(r["rho_min_kgm3"], r["a"], r["b"], r["c"])
        return cls(float(meta["ring_tangent_angle_deg"]), float(r["growth_direction_deg"]),
                   np.asarray(r["origin_um"], float), float(r["ring_width_effective_um"]),
                   float(r["phase_at_origin"]), mid_density_position(f))

    def position(self, xy):
        """Relative ring position x in [0, 1) of the points xy (n, 2)."""
        return ring_position(np.asarray(xy, float).reshape(-1, 2), self.origin, math.radians(self.normal_deg),
                             self.width_um, self.phase)

    def distances(self, x):
        """(to the ring border, to the early/latewood transition), in um, of ring positions x."""
        x = np.asarray(x, float)
        d_mid = np.abs(x - self.x_mid)
        return self.width_um * np.minimum(x, 1.0 - x), self.width_um * np.minimum(d_mid, 1.0 - d_mid)


def ring_class(angle_to_tangent, rules=RULES):
    """"T", "R" or "D" of a direction at angle_to_tangent degrees from the ring tangent."""
    a = CM.fold(angle_to_tangent)
    return "T" if a <= rules.along_max_deg else "R" if a >= rules.radial_min_deg else "D"


def circular_mean(x):
    """Mean of ring positions x in [0, 1) on the circle (a segment across a ring border)."""
    z = np.exp(2j * np.pi * np.asarray(x)).mean()
    return float((np.angle(z) / (2 * np.pi)) % 1.0)


def spine(p, start, link):
    """Indices of the shortest path from p[start] to the point farthest from it, in the graph
    of the points p linked when closer than `link` (Euclidean link lengths)."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import dijkstra
    from scipy.spatial import cKDTree
    ij = cKDTree(p).query_pairs(link, output_type="ndarray")
    w = np.hypot(*(p[ij[:, 0]] - p[ij[:, 1]]).T) + 1e-9           # coincident points stay linked
    g = coo_matrix((w, (ij[:, 0], ij[:, 1])), shape=(len(p), len(p))).tocsr()
    dist, pred = dijkstra(g, directed=False, indices=start, return_predecessors=True)
    path = [int(np.argmax(np.where(np.isfinite(dist), dist, -1.0)))]
    while path[-1] != start:
        path.append(int(pred[path[-1]]))
    return np.array(path[::-1])


def project(q, poly):
    """(distance along the polyline poly (m, 2), distance from it) of the points q (n, 2)."""
    if len(poly) == 1:
        return np.zeros(len(q)), np.hypot(*(q - poly[0]).T)
    a, d = poly[:-1], np.diff(poly, axis=0)
    L = np.hypot(*d.T)
    rel = q[:, None, :] - a[None]                                       # (n, m-1, 2)
    t = np.clip((rel * d[None]).sum(-1) / np.maximum(L * L, 1e-300)[None], 0.0, 1.0)
    r = np.hypot(*(rel - t[..., None] * d[None]).transpose(2, 0, 1))
    k = np.argmin(r, axis=1)
    i = np.arange(len(q))
    return np.r_[0.0, np.cumsum(L)][k] + t[i, k] * L[k], r[i, k]


def local_linear(s, p, inv, sigma):
    """For the points p (n, 2) at distances s along a path, in bins inv (0 .. m-1): the value
    at each bin's mean s of a Gaussian-weighted (sigma) straight-line fit of p against s
    over all the points (unbiased on straight paths, to their ends)."""
    cnt = np.bincount(inv).astype(float)
    d = s[None, :] - (np.bincount(inv, s) / cnt)[:, None]               # (m, n)
    w = np.exp(-0.5 * (d / sigma) ** 2)
    S0, S1, S2 = w.sum(1), (w * d).sum(1), (w * d * d).sum(1)
    T0, T1 = w @ p, (w * d) @ p
    den = S0 * S2 - S1 * S1
    ok = den > 1e-9 * S0 * S2
    out = T0 / S0[:, None]
    out[ok] = (S2[ok, None] * T0[ok] - S1[ok, None] * T1[ok]) / den[ok, None]
    return out


def centre_line(p, start, cell, rules=RULES, passes=3):
    """The centre line of the crack of the points p from p[start] (module doc, steps 2-3):
    (s of every point, mask of the points on the path (not side branches), the bin of each
    of those, the path (m, 2): one point per bin)."""
    poly = p[spine(p, start, rules.link_cells * cell)]
    for _ in range(passes):
        s, r = project(p, poly)
        on = r <= rules.band_cells * cell
        _, inv = np.unique(np.floor(s[on] / (rules.bin_cells * cell)).astype(int), return_inverse=True)
        poly = local_linear(s[on], p[on], inv, rules.smooth_cells * cell)
        if len(poly) == 1:
            break
    return s, on, inv, poly


def _deviation(q, i, j):
    """Distances of q[i+1:j] from the chord q[i] - q[j]."""
    d = q[j] - q[i]
    L = math.hypot(*d)
    rel = q[i + 1:j] - q[i]
    return np.abs(rel[:, 0] * d[1] - rel[:, 1] * d[0]) / L if L > 0 else np.hypot(*rel.T)


def rdp(q, eps):
    """Vertex indices of the Ramer-Douglas-Peucker simplification of the polyline q."""
    keep, stack = {0, len(q) - 1}, [(0, len(q) - 1)]
    while stack:
        i, j = stack.pop()
        if j > i + 1:
            dev = _deviation(q, i, j)
            k = int(np.argmax(dev))
            if dev[k] > eps:
                keep.add(i + 1 + k)
                stack += [(i, i + 1 + k), (i + 1 + k, j)]
    return sorted(keep)


def _turn(d1, d2):
    """Angle (degrees) between the directions d1 and d2."""
    c = float(d1 @ d2) / max(float(np.hypot(*d1) * np.hypot(*d2)), 1e-300)
    return math.degrees(math.acos(min(1.0, max(-1.0, c))))


def _piece_class(q, a, b, rings, rules):
    d = q[b] - q[a]
    return ring_class(math.degrees(math.atan2(d[1], d[0])) - rings.tangent_deg, rules)


def simplify(q, cell, rings, rules=RULES):
    """Vertex indices of the pieces of the path q (module doc, step 4): RDP, then the
    clean-ups one at a time (the shortest piece first) until none applies."""
    v = rdp(q, rules.eps_cells * cell)
    while len(v) > 2:
        lengths = [math.hypot(*(q[b] - q[a])) for a, b in zip(v[:-1], v[1:])]
        short = [k for k, L in enumerate(lengths) if L < rules.min_piece_cells * cell]
        if short:
            k = min(short, key=lambda k: lengths[k])
            drop = min((c for c in (k, k + 1) if 0 < c < len(v) - 1),
                       key=lambda c: _deviation(q, v[c - 1], v[c + 1]).max(initial=0.0))
            v = v[:drop] + v[drop + 1:]
            continue
        cls = [_piece_class(q, a, b, rings, rules) for a, b in zip(v[:-1], v[1:])]
        corner = [k for k in range(1, len(v) - 2) if cls[k] == "D" and {cls[k - 1], cls[k + 1]} == {"R", "T"}
                  and lengths[k] < rules.corner_cells * cell]
        if corner:
            k = min(corner, key=lambda k: lengths[k])
            v = v[:k] + [(v[k] + v[k + 1]) // 2] + v[k + 2:]
            continue
        ends = [k for k, nb, (a, b) in ((0, 1, (v[0], v[2])), (len(v) - 2, len(v) - 3, (v[-3], v[-1])))
                if lengths[k] < rules.corner_cells * cell and _piece_class(q, a, b, rings, rules) == cls[nb]
                and _turn(q[b] - q[a], q[v[nb + 1]] - q[v[nb]]) <= rules.end_turn_deg]
        if not ends:
            break
        v = v[:1] + v[2:] if min(ends, key=lambda k: lengths[k]) == 0 else v[:-2] + v[-1:]
    return v


def runs(q, v, rings, rules=RULES):
    """The segments: [(first vertex, last vertex, class, pieces)] of the runs of consecutive
    pieces q[v[k]] - q[v[k+1]] of one class."""
    out = []
    for a, b in zip(v[:-1], v[1:]):
        c = _piece_class(q, a, b, rings, rules)
        if out and out[-1][2] == c:
            out[-1] = (out[-1][0], b, c, out[-1][3] + 1)
        else:
            out.append((a, b, c, 1))
    return out


def rate(t, q=0.1):
    """Walls per unit time of the break times t of n walls: (n - 1) over the time between
    their q and 1 - q quantiles, scaled to the whole span ((n - 1) / (last - first) for
    evenly spaced times; a few walls out of order at a segment's ends do not count);
    inf if they broke at once."""
    t = np.asarray(t, float)
    if len(t) < 2:
        return float("nan")
    lo, hi = np.quantile(t, [q, 1.0 - q])
    return (len(t) - 1) * (1.0 - 2.0 * q) / (hi - lo) if hi > lo else float("inf")


def _ratio(a, b):
    if math.isnan(a) or math.isnan(b) or (math.isinf(a) and math.isinf(b)):
        return float("nan")
    if math.isinf(b):
        return 0.0
    return a / b if b > 0 else float("nan")


def last_rate_ratio(seg_times):
    """The last segment's rate against the middle ones (module doc, step 7)."""
    rates = [rate(x) for x in seg_times]
    if len(rates) >= 3:
        return _ratio(rates[-1], float(np.median(rates[1:-1])))
    if len(rates) == 2:
        return _ratio(rates[1], rates[0])
    t = np.sort(seg_times[0]) if rates else np.zeros(0)
    if len(t) < 6:
        return float("nan")
    thirds = np.array_split(t, 3)
    return _ratio(rate(thirds[2]), rate(thirds[1]))


def break_times(cr):
    """(break times, "us" or "step") of a crack array: its time column, or its step column
    if the times do not differ."""
    t = cr[:, E.TIME]
    return (t, "us") if len(t) and np.ptp(t) > 0 else (cr[:, E.STEP].astype(float), "step")


def is_zigzag(segs, rules=RULES):
    """R-T-R or R-T-R-T-R: radial first and last, alternating with along-ring segments,
    every radial segment in the same sense as the first (no U-turn)."""
    seq = [g["class"] for g in segs]
    if len(seq) not in rules.zigzag_segments or any(c != "RT"[k % 2] for k, c in enumerate(seq)):
        return False
    d = np.array([g["chord_um"] for g in segs[::2]])
    return bool((d @ d[0] > 0).all())


def path_class(segs, tortuosity, rules=RULES):
    """The class of a notch path of segments segs (module doc, step 8, after "two cracks")."""
    seq = [g["class"] for g in segs]
    if tortuosity > rules.tortuosity_max:
        return "random"
    if len(set(seq)) == 1:
        return CLASS_NAMES[seq[0]]
    if is_zigzag(segs, rules):
        return "zigzag" if all(g["at_transition"] for g in segs if g["class"] == "T") else "zigzag off transition"
    if len(segs) >= rules.random_segments:
        return "random"
    return "mixed " + "-".join(seq)


def _segment(a, b, c, pieces, v, q, s, t, x, sel, rings, cell, rules):
    d = q[b] - q[a]
    ang = math.degrees(math.atan2(d[1], d[0]))
    xm = circular_mean(x[sel])
    d_border, d_mid = (float(z) for z in rings.distances(xm))
    near = min((d_border, "ring border"), (d_mid, "early/late"))
    at = near[0] <= rules.transition_cells * cell
    L = float(np.hypot(*np.diff(q[[u for u in v if a <= u <= b]], axis=0).T).sum())
    xa, xb = rings.position(q[[a, b]])
    return {"class": c, "pieces": pieces, "length_um": L, "length_cells": L / cell,
            "angle_to_rings_deg": CM.fold(ang - rings.tangent_deg), "angle_to_x_deg": CM.fold(ang),
            "chord_um": d.tolist(), "n_walls": int(sel.sum()),
            "s_from_um": float(s[sel].min()), "s_to_um": float(s[sel].max()),
            "ring_x": xm, "ring_x_from": float(xa), "ring_x_to": float(xb),
            "to_border_um": d_border, "to_early_late_um": d_mid,
            "at_transition": bool(at), "transition": near[1] if at else None, "rate": rate(t[sel])}


def analyse(cr, meta, rules=RULES, data=None):
    """The summary dict of the crack array cr (n, 14) of the specimen whose JSON is meta
    (module doc). data: the read_data dict of its data file, for the wall families of
    every segment."""
    cell, rings, tip = cell_size(meta), Rings.from_meta(meta), notch_tip(meta)
    xy = cr[:, E.XY]
    t_all, unit = break_times(cr)
    out = dict(n_broken=int(len(cr)), cell_um=cell, rate_unit=f"walls/{unit}", ring_tangent_deg=rings.tangent_deg,
               early_late_x=rings.x_mid, rules=asdict(rules))
    link = rules.link_cells * cell
    nc = CM.notch_crack(xy, tip, link, rules.reach_cells * cell)
    lab = CM.clusters(xy, link) if len(cr) else np.zeros(0, int)
    out.update(n_notch=int(nc.sum()), n_second=int(np.bincount(lab[~nc]).max()) if (~nc).any() else 0)
    empty = dict(segments=[], sequence="", path_um=[], last_rate_ratio=float("nan"), sudden=False)
    if not nc.any():
        return dict(out, **empty, verdict="no notch crack", path_class="no notch crack")
    idx = np.flatnonzero(nc)
    p = xy[idx]
    s, on, inv, q = centre_line(p, int(np.argmin(np.hypot(*(p - tip).T))), cell, rules)
    idx, s, t = idx[on], s[on], t_all[idx][on]
    length = float(np.hypot(*np.diff(q, axis=0).T).sum())
    chord = float(math.hypot(*(q[-1] - q[0])))
    out.update(n_branch=int((~on).sum()), length_um=length, length_cells=length / cell, chord_um=chord,
               tortuosity=length / chord if chord > 0 else float("inf"))
    from scipy.stats import spearmanr
    out["growth_order"] = float(spearmanr(s, t)[0]) if np.ptp(t) > 0 and np.ptp(s) > 0 else float("nan")
    if length < rules.min_path_cells * cell:
        return dict(out, **dict(empty, path_um=q.tolist()), verdict="too short", path_class="too short")
    v = simplify(q, cell, rings, rules)
    x = rings.position(xy[idx])
    segs, seg_times = [], []
    for a, b, c, pieces in runs(q, v, rings, rules):
        sel = (inv >= a) & ((inv <= b) if b == v[-1] else (inv < b))
        g = _segment(a, b, c, pieces, v, q, s, t, x, sel, rings, cell, rules)
        if data is not None:
            g.update(CM.wall_families(cr[idx[sel]], data, rings.tangent_deg))
        segs.append(g)
        seg_times.append(t[sel])
    ratio = last_rate_ratio(seg_times)
    cls = path_class(segs, out["tortuosity"], rules)
    out.update(segments=segs, sequence="-".join(g["class"] for g in segs), path_um=q.tolist(),
               vertices=[int(u) for u in v], last_rate_ratio=ratio,
               sudden=bool(ratio >= rules.sudden_ratio) if not math.isnan(ratio) else False, path_class=cls,
               verdict="two cracks" if out["n_second"] >= rules.second_share * out["n_notch"] else cls)
    return out


def jsonable(o):
    """o with its non-finite floats as None (NaN) or "inf" / "-inf": strict JSON."""
    if isinstance(o, dict):
        return {k: jsonable(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [jsonable(v) for v in o]
    if isinstance(o, float) and not math.isfinite(o):
        return None if math.isnan(o) else ("inf" if o > 0 else "-inf")
    return o


def main(argv):
    if len(argv) not in (3, 4):
        sys.exit(__doc__)
    meta = json.loads(Path(argv[2]).read_text())
    data = read_data(argv[3]) if len(argv) == 4 else None
    out = analyse(read_events(argv[1]), meta, data=data)
    for k in ("path_um", "vertices"):        # the summary; analyse() keeps the polyline for pictures
        out.pop(k, None)
    print(json.dumps(jsonable(out), indent=1, allow_nan=False))


if __name__ == "__main__":
    main(sys.argv)
