"""Synthetic broken-wall sets with known crack paths, on the real lattice (issue 30, item 1;
used by test_crack_path.py and described in doc/crack_path.md).

A crack is a polyline that starts at the notch tip. Its broken walls are the specimen's
walls that the polyline crosses, i.e. what a crack line through the lattice cuts, in the
order in which it crosses them. band() thickens the crack into a rupture band: it adds a
share of the other walls whose midpoints lie within a half-width of the polyline. The
break times put one wall every dt in order of the distance along the polyline (a band's
walls by their projection onto it). Each leg has its own dt, so a fast last leg is the
"sudden" failure. Everything is deterministic: numpy Generators with fixed seeds.

Legs are given in the rings' frame, with lengths in cells:
- ("R", n): radial;
- ("T", n): along the rings;
- ("D", n): at 45 degrees to both (RT45's load-perpendicular direction).
R and T point into the specimen (+y, or +x when they lie along x).

The specimens are built in-process with woodspec (the default size, grips fix: walls
only, no tie bonds); no LAMMPS is needed.
"""
import json
import math
import sys
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
for _p in (REPO / "tools", REPO / "examples" / "common"):
    if str(_p) not in sys.path:
        sys.path.insert(0, str(_p))
import crack_path as CP  # noqa: E402
import woodspec as ws  # noqa: E402
from woodspec import events as E  # noqa: E402
from woodspec.cli import make_parser, params_from_args  # noqa: E402
from woodspec.lattices import lattice_defaults  # noqa: E402


@dataclass
class Lattice:
    """A built specimen: its walls' end points (um) and atom IDs, and its JSON metadata."""
    spec: object
    meta: dict
    a: np.ndarray          # (n_walls, 2) first node of every wall
    b: np.ndarray          # second node
    ids: np.ndarray        # (n_walls, 2) 1-based atom IDs (the crack dump's atom1, atom2)

    @property
    def mid(self):
        return 0.5 * (self.a + self.b)

    @property
    def cell(self):
        return CP.cell_size(self.meta)

    @property
    def tip(self):
        return CP.notch_tip(self.meta)

    def direction(self, kind):
        """Unit vector of R, T or D = (R + T) / sqrt 2 of the rings, pointing into the specimen."""
        def into(u):
            return u if (u[1] > 1e-9 or (abs(u[1]) <= 1e-9 and u[0] > 0)) else -u
        tan = math.radians(self.meta["ring_tangent_angle_deg"])
        t = into(np.array([math.cos(tan), math.sin(tan)]))
        r = into(np.array([-t[1], t[0]]))
        return {"R": r, "T": t, "D": (r + t) / math.sqrt(2.0)}[kind]


def params(preset="rt45", ring_phase=0.25, named="paper", **kw):
    """woodspec Params of a preset at the default size with grips fix, of the named lattice
    (woodspec --lattice NAME: its option defaults, as the CLI applies them); kw: more
    Params fields (beta_deg=225 turns RT45's rings)."""
    ap = make_parser()
    ap.set_defaults(**lattice_defaults(named))
    p = params_from_args(ap.parse_args([preset, "--grips", "fix", "--ring-phase", repr(ring_phase)]))
    return replace(p, **kw)


def lattice(preset="rt45", ring_phase=0.25, named="paper", **kw):
    """The specimen of params(...), built in-process."""
    spec = ws.build(params(preset, ring_phase, named, **kw))
    meta = json.loads(ws.json_text(spec))
    w = spec.bonds[:spec.n_walls]
    return Lattice(spec, meta, spec.pos[w[:, 0]], spec.pos[w[:, 1]], w + 1)


def phase_for(preset, radial_cells, at="early/late", **kw):
    """The ring phase that puts ring position `at` ("early/late": eq. 5's mid-value, "ring
    border", or a number in [0, 1)) radial_cells along R from the notch tip (R into the
    specimen, as the legs run)."""
    probe = lattice(preset, **kw)
    rings = CP.Rings.from_meta(probe.meta)
    x_t = rings.x_mid if at == "early/late" else 0.0 if at == "ring border" else float(at)
    n = np.array([math.cos(math.radians(rings.normal_deg)), math.sin(math.radians(rings.normal_deg))])
    sign = float(np.sign(probe.direction("R") @ n))
    return float((x_t - sign * radial_cells * probe.cell / rings.width_um) % 1.0)


def polyline(lat, legs, start=None):
    """Vertices (m, 2) of the legs from start (default: the notch tip)."""
    pts = [lat.tip if start is None else np.asarray(start, float)]
    for kind, n in legs:
        pts.append(pts[-1] + lat.direction(kind) * n * lat.cell)
    return np.array(pts)


def project(poly, q):
    """(distance along poly, distance from it) of the points q."""
    return CP.project(q, poly)


def crossed(lat, poly):
    """(wall indices, distance along poly of the crossing) of the walls that poly crosses,
    in order along it (a wall crossed twice counts once, at its first crossing)."""
    walls, where, s0 = [], [], 0.0
    e = lat.b - lat.a
    for p, q in zip(poly[:-1], poly[1:]):
        d = q - p
        w = lat.a - p
        den = d[0] * e[:, 1] - d[1] * e[:, 0]
        with np.errstate(divide="ignore", invalid="ignore"):
            tp = (w[:, 0] * e[:, 1] - w[:, 1] * e[:, 0]) / den       # along the leg
            tw = (w[:, 0] * d[1] - w[:, 1] * d[0]) / den             # along the wall
        hit = np.flatnonzero((np.abs(den) > 1e-12) & (tp >= 0) & (tp < 1) & (tw >= 0) & (tw <= 1))
        walls.append(hit)
        where.append(s0 + tp[hit] * math.hypot(*d))
        s0 += math.hypot(*d)
    walls, s = np.concatenate(walls), np.concatenate(where)
    order = np.argsort(s, kind="stable")
    walls, s = walls[order], s[order]
    first = np.sort(np.unique(walls, return_index=True)[1])
    return walls[first], s[first]


def band(lat, poly, half_width_cells=1.5, share=0.6, seed=1):
    """(wall indices, distance along poly) of a rupture band 2 x half_width_cells wide: the
    crossed walls and a share of the other walls whose midpoints lie within
    half_width_cells of poly (not behind its start), in order along it."""
    w0, s0 = crossed(lat, poly)
    s, r = project(poly, lat.mid)
    near = np.flatnonzero((r <= half_width_cells * lat.cell) & (s > 0))
    near = near[~np.isin(near, w0)]
    extra = near[np.random.default_rng(seed).random(len(near)) < share]
    walls, ss = np.r_[w0, extra], np.r_[s0, s[extra]]
    order = np.argsort(ss, kind="stable")
    return walls[order], ss[order]


def leg_of(poly, s):
    """Index of the leg of poly at each distance s along it."""
    ends = np.cumsum(np.hypot(*np.diff(poly, axis=0).T))
    return np.minimum(np.searchsorted(ends, s, side="right"), len(ends) - 1)


def break_times(poly, s, dt=(1.0,), t0=0.0):
    """One break every dt[leg] (us) in order of s; the last value of dt repeats."""
    step = np.asarray([dt[min(k, len(dt) - 1)] for k in leg_of(poly, s)], float)
    return t0 + np.cumsum(step) - step[0]


def shuffle_within_legs(poly, s, t, seed=2):
    """The same break times, permuted among the walls of each leg."""
    rng = np.random.default_rng(seed)
    leg, t = leg_of(poly, s), t.copy()
    for k in np.unique(leg):
        sel = np.flatnonzero(leg == k)
        t[sel] = t[rng.permutation(sel)]
    return t


def events(lat, walls, t, dt_step=1e-3):
    """The (n, 14) crack-dump rows of the walls broken at times t (us; step = t / dt_step)."""
    cr = np.zeros((len(walls), len(E.EVENT_COLUMNS)))
    cr[:, E.TIME] = t
    cr[:, E.STEP] = np.round(np.asarray(t) / dt_step)
    cr[:, E.ATOMS] = lat.ids[walls]
    cr[:, E.MECH] = E.RUPTURE
    cr[:, E.XY] = lat.mid[walls]
    return cr


def crack(lat, poly, dt=(1.0,), half_width_cells=None, seed=1, shuffle=False, t0=0.0):
    """The crack-dump rows of the crack along poly: the crossed walls, or a band of
    half_width_cells (band()); break times by break_times(), shuffled within each leg."""
    w, s = crossed(lat, poly) if half_width_cells is None else band(lat, poly, half_width_cells, seed=seed)
    t = break_times(poly, s, dt, t0)
    if shuffle:
        t = shuffle_within_legs(poly, s, t, seed=seed + 1)
    return events(lat, w, t)


def random_walk(lat, legs=10, leg_cells=4.0, seed=1, turn_deg=(45.0, 150.0), gap_cells=1.5, tries=200,
                restarts=100):
    """A self-avoiding random walk from the notch tip: `legs` straight legs of leg_cells.
    The first leg has a uniformly random direction; every next one turns by a uniformly
    random angle in turn_deg, to either side. Every leg keeps gap_cells from all earlier
    legs but the one before it, and stays in the specimen above the notch tip and a cell
    from its edges. A walk that traps itself starts again (same Generator). No
    persistence at the scale of the measure's segments: no dominant direction."""
    rng = np.random.default_rng(seed)
    L, W, c = lat.meta["specimen"]["length_um"], lat.meta["specimen"]["width_um"], lat.cell
    k = np.linspace(0.0, 1.0, int(2 * leg_cells) + 1)[1:, None]         # samples every half cell
    for _ in range(restarts):
        pts, samples, heading = [lat.tip.copy()], [], None
        while len(pts) <= legs:
            for _ in range(tries):
                a = (rng.uniform(0.0, 2.0 * math.pi) if heading is None
                     else heading + rng.choice((-1.0, 1.0)) * math.radians(rng.uniform(*turn_deg)))
                q = pts[-1] + leg_cells * c * np.array([math.cos(a), math.sin(a)])
                new = pts[-1] + k * (q - pts[-1])
                inside = (new[:, 0].min() >= c and new[:, 0].max() <= L - c and new[:, 1].min() >= lat.tip[1]
                          and new[:, 1].max() <= W - c)
                old = np.concatenate(samples[:-1]) if len(samples) > 1 else np.zeros((0, 2))
                if inside and (len(old) == 0 or np.hypot(*(old[None] - new[:, None]).transpose(2, 0, 1)).min()
                               >= gap_cells * c):
                    pts.append(q)
                    samples.append(new)
                    heading = a
                    break
            else:
                break
        if len(pts) > legs:
            return np.array(pts)
    raise RuntimeError("random_walk: no walk of that length")


def write_dump(path, cr):
    """A crack dump of the rows cr (dump local with the decks' header, crack_columns.lmp)."""
    step = int(cr[:, E.STEP].max()) if len(cr) else 0
    head = (f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF BONDS\n{len(cr)}\nITEM: BOX BOUNDS ss ss pp\n"
            f"0 1\n0 1\n-0.5 0.5\nITEM: BONDS {' '.join(E.DUMP_NAMES)}\n")
    Path(path).write_text(head + "".join(" ".join(f"{v:.10g}" for v in row) + "\n" for row in cr))
