"""Specimen construction: cut the rotated, ring-graded hexagonal lattice to the
specimen outline, assign wall thicknesses / bond types, lump masses and attach
the loading points (Wittel et al., section 3(d)).

Internal units: micrometre, picogram, microsecond (LAMMPS ``units micro``).
"""
from dataclasses import dataclass, field, asdict, replace
import math

import numpy as np

from .errors import SpecimenError
from .lattice import HexLattice, WALL_H, WALL_L, rotation
from .rings import RingFunction, DEFAULT_RING, ring_position, calibrate

KGM3 = 1.0e-3          # 1 kg/m^3 in pg/um^3
GPA = 1.0e6            # 1 GPa in pg/(um us^2)
VERSION = "1.0"

PRESETS = {
    # name: (length_mm, width_mm, beta_deg, notched, loading_points)
    "block": (1.0, 1.0, 0.0, False, False),
    "rt": (2.4, 1.2, 0.0, True, True),
    "tr": (2.4, 1.2, 90.0, True, True),
    "rt45": (2.4, 1.2, 45.0, True, True),
    "nail": (1.5, 1.5, 0.0, False, False),
}
NOTCH_DEFAULT = (0.3, 0.05)   # depth, width (mm) at size "default"
SIZE_FACTOR = {"default": 1.0, "large": 2.5}


@dataclass
class Params:
    preset: str = "rt"
    size: str = "default"
    length_mm: float = None        # specimen extent along global x (loading axis)
    width_mm: float = None         # extent along global y
    beta_deg: float = None         # angle of R to the global x axis
    periodic: bool = False
    notch_depth_mm: float = None
    notch_width_mm: float = None
    notch_shape: str = "round"     # round | straight
    cell_size_um: float = 30.0     # h + 2 l sin(theta)
    h_over_l: float = 1.5
    theta_deg: float = 12.0
    ring_width_mm: float = 1.0
    ring_tilt_deg: float = 0.0
    ring_phase: float = 0.25       # relative ring position x at the notch tip / specimen centre
    rho_min: float = DEFAULT_RING.rho_min
    ring_a: float = DEFAULT_RING.a
    ring_b: float = DEFAULT_RING.b
    ring_c: float = DEFAULT_RING.c
    calibrate: tuple = None        # (rho_min, rho_max, rho_mean) -> a, c (with ring_b)
    rho_c: float = 1500.0          # cell wall density, kg/m^3
    ntypes: int = 64
    Ec: float = 1.1e7              # pg/(um us^2) = 1e3 Pa  (11 GPa)
    Gc: float = None               # default Ec / 2 (paper: b = 2a)
    depth_um: float = 1.0
    lp_offset: float = 0.1         # loading point distance outside the end face / width
    mass_model: str = "wall"       # wall: rho_c w L depth | cell: overlap-corrected
    max_nodes: int = 4_000_000
    cell_shape: str = "regular"    # regular: one cell (the paper's simplification) | graded (graded.py)
    radial_size_um: tuple = (40.0, 12.0)   # graded: radial cell size at ring start / end
    grips: str = "bonds"           # bonds: tie bonds to the loading points | fix: for fix beam/grip

    @property
    def graded(self):
        return self.cell_shape == "graded"

    def resolved(self):
        """Copy with preset defaults filled in and all values checked."""
        p = replace(self)
        if p.preset not in PRESETS:
            raise SpecimenError(f"unknown preset '{p.preset}' (choose {', '.join(PRESETS)})")
        if p.size not in SIZE_FACTOR:
            raise SpecimenError(f"unknown size '{p.size}' (choose default or large)")
        L0, W0, b0, notched, _ = PRESETS[p.preset]
        f = SIZE_FACTOR[p.size]
        if p.length_mm is None:
            p.length_mm = L0 * f
        if p.width_mm is None:
            p.width_mm = W0 * f
        if p.beta_deg is None:
            p.beta_deg = b0
        if notched:
            if p.notch_depth_mm is None:
                p.notch_depth_mm = NOTCH_DEFAULT[0] * f
            if p.notch_width_mm is None:
                p.notch_width_mm = NOTCH_DEFAULT[1] * f
        elif p.notch_depth_mm is not None or p.notch_width_mm is not None:
            raise SpecimenError(f"a notch is only available for the rt, tr and rt45 presets, not '{p.preset}'")
        if p.Gc is None:
            p.Gc = 0.5 * p.Ec
        if p.calibrate is not None:
            try:
                rf = calibrate(*p.calibrate, b=p.ring_b)
            except ValueError as e:
                raise SpecimenError(f"--calibrate: {e}") from None
            p.rho_min, p.ring_a, p.ring_c = rf.rho_min, rf.a, rf.c
            p.calibrate = tuple(float(v) for v in p.calibrate)
        _validate(p)
        return p


def _finite(name, v):
    if v is None or not math.isfinite(v):
        raise SpecimenError(f"{name} must be a finite number")


def _validate(p):
    for name in ("length_mm", "width_mm", "beta_deg", "cell_size_um", "h_over_l", "theta_deg",
                 "ring_width_mm", "ring_tilt_deg", "ring_phase", "rho_min", "ring_a", "ring_b",
                 "ring_c", "rho_c", "Ec", "Gc", "depth_um", "lp_offset"):
        _finite(name, getattr(p, name))
    if not 0.0 < p.theta_deg < 90.0:
        raise SpecimenError(f"theta must lie in (0, 90) degrees, got {p.theta_deg:g}")
    for name, unit in (("length_mm", "mm"), ("width_mm", "mm"), ("cell_size_um", "um"),
                       ("h_over_l", ""), ("ring_width_mm", "mm"), ("depth_um", "um"),
                       ("rho_c", "kg/m^3"), ("Ec", ""), ("Gc", ""), ("lp_offset", ""),
                       ("rho_min", "kg/m^3")):
        if getattr(p, name) <= 0:
            raise SpecimenError(f"{name.replace('_mm', '').replace('_um', '')} must be positive, "
                                f"got {getattr(p, name):g}{(' ' + unit) if unit else ''}")
    if not 0.0 <= p.ring_phase < 1.0:
        raise SpecimenError(f"ring phase must lie in [0, 1), got {p.ring_phase:g}")
    if not -90.0 < p.ring_tilt_deg < 90.0:
        raise SpecimenError(f"ring tilt must lie in (-90, 90) degrees, got {p.ring_tilt_deg:g}")
    if p.ring_b < 0:
        raise SpecimenError(f"ring exponent b must be >= 0, got {p.ring_b:g}")
    if p.notch_shape not in ("round", "straight"):
        raise SpecimenError(f"notch shape must be round or straight, got '{p.notch_shape}'")
    if p.mass_model not in ("wall", "cell"):
        raise SpecimenError(f"mass model must be wall or cell, got '{p.mass_model}'")
    if not isinstance(p.ntypes, int) or not 1 <= p.ntypes <= 100000:
        raise SpecimenError(f"ntypes must be an integer in [1, 100000], got {p.ntypes}")
    lat = HexLattice.from_cell_size(p.cell_size_um, p.h_over_l, p.theta_deg)
    cell = max(lat.cell_size_t, lat.a1)
    if p.ring_width_mm * 1e3 <= cell:
        raise SpecimenError(f"ring width {p.ring_width_mm:g} mm is not larger than a cell ({cell:.4g} um)")
    for name in ("length_mm", "width_mm"):
        if getattr(p, name) * 1e3 < 3 * cell:
            raise SpecimenError(f"{name[:-3]} {getattr(p, name):g} mm is smaller than 3 cells ({3 * cell:.4g} um)")
    if p.notch_depth_mm is not None:
        d, w = p.notch_depth_mm, p.notch_width_mm
        _finite("notch depth", d)
        _finite("notch width", w)
        if d < 0:
            raise SpecimenError(f"notch depth must not be negative, got {d:g} mm")
        if w <= 0:
            raise SpecimenError(f"notch width must be positive, got {w:g} mm")
        if d > 0:
            if d >= p.width_mm - 2 * cell * 1e-3:
                raise SpecimenError(f"notch depth {d:g} mm leaves no ligament in a {p.width_mm:g} mm wide specimen")
            if w >= p.length_mm - 2 * cell * 1e-3:
                raise SpecimenError(f"notch width {w:g} mm is larger than the specimen length {p.length_mm:g} mm")
            if p.notch_shape == "round" and d < 0.5 * w:
                raise SpecimenError(f"a round notch needs depth >= width/2 ({0.5 * w:g} mm), got {d:g} mm")
    if p.cell_shape not in ("regular", "graded"):
        raise SpecimenError(f"cell shape must be regular or graded, got '{p.cell_shape}'")
    if p.grips not in ("bonds", "fix"):
        raise SpecimenError(f"grips must be bonds or fix, got '{p.grips}'")
    if p.graded:
        from .graded import validate_graded
        validate_graded(p)
    if p.periodic:
        if p.preset != "block":
            raise SpecimenError("--periodic is only available for the block preset")
        if p.beta_deg not in (0.0, 90.0):
            raise SpecimenError(f"a periodic block needs beta 0 or 90, got {p.beta_deg:g}")
        if p.ring_tilt_deg != 0.0:
            raise SpecimenError("a periodic block needs ring tilt 0")
    rf = RingFunction(p.rho_min, p.ring_a, p.ring_b, p.ring_c)
    lo, hi = rf.extremes()
    if lo <= 0:
        raise SpecimenError(f"ring function reaches a non-positive density ({lo:g} kg/m^3)")
    rmax = lat.rho_rel_valid_max * p.rho_c
    if hi >= rmax and not p.graded:
        raise SpecimenError(f"ring function reaches {hi:.4g} kg/m^3, above the densest hexagonal cell "
                            f"({rmax:.4g} kg/m^3 for rho_c = {p.rho_c:g})")
    est = 2.0 * p.length_mm * p.width_mm * 1e6 / lat.cell_area
    if est > p.max_nodes:
        raise SpecimenError(f"specimen would have ~{est:.3g} nodes, more than --max-nodes {p.max_nodes}")


# ---------------------------------------------------------------------------
# outline

@dataclass(frozen=True)
class Outline:
    """Rectangle [0, L] x [0, W] (um) with an optional edge notch from y = 0 at x = L/2."""
    L: float
    W: float
    notch_depth: float = 0.0
    notch_width: float = 0.0
    notch_shape: str = "round"

    @property
    def center(self):
        return np.array([0.5 * self.L, 0.5 * self.W])

    @property
    def tip(self):
        """Notch tip (deepest point of the notch)."""
        return np.array([0.5 * self.L, self.notch_depth])

    def in_notch(self, p):
        p = np.asarray(p)
        x, y = p[..., 0] - 0.5 * self.L, p[..., 1]
        if self.notch_depth <= 0:
            return np.zeros(x.shape, bool)
        r = 0.5 * self.notch_width
        if self.notch_shape == "straight":
            return (np.abs(x) < r) & (y < self.notch_depth)
        yc = self.notch_depth - r
        return ((np.abs(x) < r) & (y < yc)) | (x * x + (y - yc) ** 2 < r * r)

    def segment_hits_notch(self, pa, pb):
        """True for segments pa-pb that pass through the (open) notch region: exact
        slab clipping (Liang-Barsky) for the slot and segment-circle distance for
        the rounded tip."""
        xa, ya = pa[:, 0] - 0.5 * self.L, pa[:, 1]
        dx, dy = pb[:, 0] - pa[:, 0], pb[:, 1] - pa[:, 1]
        if self.notch_depth <= 0:
            return np.zeros(len(xa), bool)
        r = 0.5 * self.notch_width
        ytop = self.notch_depth if self.notch_shape == "straight" else self.notch_depth - r
        t_lo = np.zeros(len(xa))
        t_hi = np.ones(len(xa))
        ok = np.ones(len(xa), bool)
        with np.errstate(divide="ignore", invalid="ignore"):
            for alpha, beta in ((xa - r, dx), (-xa - r, -dx), (ya - ytop, dy)):
                # alpha + beta t < 0
                tc = -alpha / beta
                ok &= (beta != 0) | (alpha < 0)
                t_hi = np.where(beta > 0, np.minimum(t_hi, tc), t_hi)
                t_lo = np.where(beta < 0, np.maximum(t_lo, tc), t_lo)
        hit = ok & (t_lo < t_hi)
        if self.notch_shape == "round":
            cy = ytop
            ex, ey = xa, ya - cy
            dd = dx * dx + dy * dy
            t = np.clip(-(ex * dx + ey * dy) / np.where(dd > 0, dd, 1.0), 0.0, 1.0)
            hit |= (ex + t * dx) ** 2 + (ey + t * dy) ** 2 < r * r
        return hit

    def inside(self, p):
        p = np.asarray(p)
        x, y = p[..., 0], p[..., 1]
        return (x >= 0) & (x <= self.L) & (y >= 0) & (y <= self.W) & ~self.in_notch(p)

    @property
    def area(self):
        a = self.L * self.W
        if self.notch_depth > 0:
            r = 0.5 * self.notch_width
            if self.notch_shape == "straight":
                a -= self.notch_width * self.notch_depth
            else:
                a -= self.notch_width * (self.notch_depth - r) + 0.5 * math.pi * r * r
        return a


# ---------------------------------------------------------------------------
# graph helpers

def prune(n, walls, node_ok, wall_ok):
    """Remove walls with a removed node, then iteratively dangling nodes (<= 1 wall),
    then keep the largest connected component.  Returns (node_mask, wall_mask)."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    alive_n = node_ok.copy()
    alive_w = wall_ok & alive_n[walls[:, 0]] & alive_n[walls[:, 1]]
    while True:
        deg = np.bincount(walls[alive_w].ravel(), minlength=n)
        bad = alive_n & (deg <= 1)
        if not bad.any():
            break
        alive_n &= ~bad
        alive_w &= alive_n[walls[:, 0]] & alive_n[walls[:, 1]]
    if not alive_n.any():
        return alive_n, alive_w
    sub = walls[alive_w]
    g = coo_matrix((np.ones(len(sub), np.int8), (sub[:, 0], sub[:, 1])), shape=(n, n))
    _, labels = connected_components(g, directed=False)
    counts = np.bincount(labels[alive_n])
    big = int(np.argmax(counts))          # first label among equals: deterministic
    alive_n &= labels == big
    alive_w &= alive_n[walls[:, 0]]
    return alive_n, alive_w


def quantise(w, w_lo, w_hi, ntypes):
    """Map thicknesses ``w`` onto ``ntypes`` geometric bins spanning [w_lo, w_hi].

    Type k (0-based) has thickness w_lo r^((k + 1/2)/N), r = w_hi/w_lo, i.e. the
    log-centre of its bin; the relative error |w_k - w|/w is at most
    r^(1/(2N)) - 1.  Returns (type index 0..N-1, type thicknesses, bound)."""
    r = w_hi / w_lo
    if r <= 1.0 + 1e-12:
        return np.zeros(len(w), np.int64), np.array([w_lo]), 0.0
    lr = math.log(r)
    k = np.floor(np.log(np.asarray(w) / w_lo) / lr * ntypes).astype(np.int64)
    k = np.clip(k, 0, ntypes - 1)
    wt = w_lo * np.exp((np.arange(ntypes) + 0.5) / ntypes * lr)
    return k, wt, math.expm1(0.5 * lr / ntypes)


# ---------------------------------------------------------------------------

@dataclass
class Specimen:
    params: Params
    lattice: HexLattice
    ring: RingFunction
    pos: np.ndarray            # (n_atoms, 2) um; lattice nodes then loading points
    atype: np.ndarray          # (n_atoms,) 1 node, 2 left LP, 3 right LP
    mass: np.ndarray           # pg
    inertia: np.ndarray        # pg um^2 (about z)
    bonds: np.ndarray          # (n_bonds, 2) 0-based atom indices; walls then ties
    btype: np.ndarray          # (n_bonds,) 1-based bond types
    n_nodes: int
    n_walls: int
    wall_kind: np.ndarray      # (n_walls,) WALL_H / WALL_L
    wall_x: np.ndarray         # relative ring position of wall midpoints
    wall_rho: np.ndarray       # eq. 5 density (kg/m^3)
    wall_w: np.ndarray         # continuous thickness from eq. 6 (um)
    wall_wq: np.ndarray        # quantised thickness (um)
    type_w: np.ndarray         # thickness of every bond type (walls then ties)
    box: tuple                 # ((xlo, xhi), (ylo, yhi))
    periodic: bool
    outline: Outline
    lp_ids: tuple = None       # 1-based atom ids (left, right) or None
    meta: dict = field(default_factory=dict)
    wall_len: np.ndarray = None    # graded cell shape: length of every wall (um)
    graded: object = None          # graded cell shape: the GradedLattice
    molecule: np.ndarray = None    # grips fix: molecule ID = type of the node's loading point, else 1

    @property
    def n_atoms(self):
        return len(self.pos)

    @property
    def radius(self):
        return np.sqrt(2.0 * self.inertia / self.mass)

    @property
    def lammps_density(self):
        r = self.radius
        return self.mass / (4.0 / 3.0 * math.pi * r ** 3)

    @property
    def wall_length(self):
        if self.wall_len is not None:
            return self.wall_len
        return np.where(self.wall_kind == WALL_H, self.lattice.h, self.lattice.l)


def balance_owners(walls, n, ties=None, cap=2):
    """Orient the walls (which end is listed first) so that no node is the first atom of
    more than cap walls (cap - 1 if it also holds a tie beam). LAMMPS (newton_bond on)
    stores a bond with its first atom and sizes the per-atom bond arrays, and those of
    the bond history, by the largest count; a honeycomb has 1.5 walls per node, so 2 is
    always reachable. Over-full nodes hand a wall on along a path of owned walls to a
    node with room (breadth-first search). The physics does not depend on the order."""
    w = np.array(walls, copy=True)
    limit = np.full(n, cap, np.int64) - (ties if ties is not None else 0)
    own = np.bincount(w[:, 0], minlength=n)
    over = np.nonzero(own > limit)[0]
    if len(over) == 0:
        return w
    flat = w.ravel()
    starts = np.concatenate([[0], np.cumsum(np.bincount(flat, minlength=n))])
    inc = np.argsort(flat, kind="stable") // 2        # walls of each node, grouped by node
    for v in over.tolist():
        while own[v] > limit[v]:
            prev, queue, found = {v: None}, [v], None
            while queue and found is None:
                x = queue.pop(0)
                for e in inc[starts[x]:starts[x + 1]].tolist():
                    if w[e, 0] != x:
                        continue
                    u = int(w[e, 1])
                    if u in prev:
                        continue
                    prev[u] = (x, e)
                    if own[u] < limit[u]:
                        found = u
                        break
                    queue.append(u)
            if found is None:
                break                                  # no room reachable: leave as is
            u = found
            while prev[u] is not None:                 # flip the path: u takes one wall
                x, e = prev[u]
                w[e] = w[e, ::-1]
                own[u] += 1
                own[x] -= 1
                u = x
    return w


# ---------------------------------------------------------------------------
# build: lattice patch -> cut -> ring grading -> masses -> loading points -> summary

@dataclass
class _Patch:
    """Lattice nodes and walls in the global frame (um) and what the outline keeps."""
    outline: Outline
    pos: np.ndarray
    walls: np.ndarray
    kind: np.ndarray
    node_ok: np.ndarray
    wall_ok: np.ndarray
    ring_width: float          # effective ring width (um; ring-periodic in a periodic box)
    box: tuple                 # None: around the atoms (_node_box)
    periods: tuple             # lattice periods of the patch along (a1, a2)
    notes: list


@dataclass
class _Grading:
    """Ring position, density and thickness of every wall (eq. 5 and 6) and its bond type."""
    x: np.ndarray              # relative ring position of the wall midpoints
    rho: np.ndarray            # eq. 5 density (kg/m^3)
    w: np.ndarray              # continuous thickness (um)
    k: np.ndarray              # 0-based thickness bin
    wq: np.ndarray             # quantised thickness (um)
    type_w: np.ndarray         # thickness of every wall bond type
    w_range: tuple             # thickness of the ring's density extremes (um)
    qbound: float              # bound of the relative quantisation error
    qerr: float                # largest relative quantisation error
    normal: float              # ring growth direction (rad)
    origin: np.ndarray         # point at relative ring position phase (um)


def _periodic_patch(p, lat, cell):
    """Whole lattice periods in a periodic box; R along x (beta 0) or along y (beta 90)."""
    L, W = p.length_mm * 1e3, p.width_mm * 1e3
    ring_w = p.ring_width_mm * 1e3
    if p.beta_deg == 0.0:
        n1, n2 = max(2, round(L / lat.a1)), max(2, round(W / lat.a2))
        L, W = n1 * lat.a1, n2 * lat.a2
        L_R = L
    else:
        n1, n2 = max(2, round(W / lat.a1)), max(2, round(L / lat.a2))
        L, W = n2 * lat.a2, n1 * lat.a1
        L_R = W
    lpos, walls, kind = lat.patch(0, n1, 0, n2, periodic=True)
    gpos = lpos.copy() if p.beta_deg == 0.0 else np.stack([L - lpos[:, 1], lpos[:, 0]], axis=1)
    n_rings = max(1, round(L_R / ring_w))
    ring_w_eff = L_R / n_rings
    if ring_w_eff <= cell:
        raise SpecimenError(f"periodic ring width {ring_w_eff:.4g} um (box {L_R:.4g} um / {n_rings} rings) "
                            f"is not larger than a cell")
    notes = []
    if abs(ring_w_eff - ring_w) > 1e-9 * ring_w:
        notes.append(f"ring width adjusted to {ring_w_eff:.6g} um ({n_rings} rings) to make the "
                     f"periodic box ring-periodic")
    return _Patch(Outline(L, W), gpos, walls, kind, np.ones(len(gpos), bool), np.ones(len(walls), bool),
                  ring_w_eff, ((0.0, L), (0.0, W)), (int(n1), int(n2)), notes)


def _rotated_patch(p, lat, beta):
    """The lattice rotated by beta about the specimen centre, covering the outline, and the
    nodes and walls inside it."""
    L, W = p.length_mm * 1e3, p.width_mm * 1e3
    nd = (p.notch_depth_mm or 0.0) * 1e3
    nw = (p.notch_width_mm or 0.0) * 1e3
    outline = Outline(L, W, nd, nw if nd > 0 else 0.0, p.notch_shape)
    C = outline.center
    Rm = rotation(beta)
    corners = np.array([[0, 0], [L, 0], [L, W], [0, W]], float) - C
    lc = corners @ Rm          # row-vector form of R^T (global -> lattice)
    i0 = math.floor(lc[:, 0].min() / lat.a1) - 1
    i1 = math.ceil(lc[:, 0].max() / lat.a1) + 1
    j0 = math.floor(lc[:, 1].min() / lat.a2) - 1
    j1 = math.ceil(lc[:, 1].max() / lat.a2) + 1
    lpos, walls, kind = lat.patch(i0, i1, j0, j1)
    gpos = lpos @ Rm.T + C
    del lpos
    node_ok = outline.inside(gpos)
    # a wall must not cross the notch slot (possible for slots narrower than a
    # wall); the rectangle is convex, so walls with both nodes inside are inside it
    wall_ok = np.ones(len(walls), bool)
    if outline.notch_depth > 0:
        wall_ok = ~outline.segment_hits_notch(gpos[walls[:, 0]], gpos[walls[:, 1]])
    return _Patch(outline, gpos, walls, kind, node_ok, wall_ok, p.ring_width_mm * 1e3, None,
                  (int(i1 - i0), int(j1 - j0)), [])


def _cut(patch):
    """Prune the patch (see prune) and renumber: (node positions, walls, wall kinds)."""
    n_alive, w_alive = prune(len(patch.pos), patch.walls, patch.node_ok, patch.wall_ok)
    if n_alive.sum() < 4:
        raise SpecimenError("no lattice left after cutting (specimen too small?)")
    newid = np.cumsum(n_alive) - 1
    return patch.pos[n_alive], newid[patch.walls[w_alive]], patch.kind[w_alive]


def _grade(p, lat, ring, patch, pos, walls):
    """Ring position of the wall midpoints (minimum image in periodic boxes), eq. 5 density,
    eq. 6 thickness and its quantisation into bond types."""
    wx, ring_normal, ring_origin = _wall_ring_position(p, patch, pos, walls)
    rho = ring.density(wx)
    w = lat.thickness(rho / p.rho_c)
    rlo, rhi = ring.extremes()
    w_lo, w_hi = float(lat.thickness(rlo / p.rho_c)), float(lat.thickness(rhi / p.rho_c))
    return _quantised_grading(p, wx, rho, w, (w_lo, w_hi), ring_normal, ring_origin)


def _quantised_grading(p, wx, rho, w, w_range, ring_normal, ring_origin):
    """The _Grading of walls with thicknesses w quantised into p.ntypes bins over w_range."""
    k, type_w_walls, qbound = quantise(w, w_range[0], w_range[1], p.ntypes)
    wq = type_w_walls[k]
    qerr = float(np.max(np.abs(wq - w) / w)) if len(w) else 0.0
    return _Grading(wx, rho, w, k, wq, type_w_walls, w_range, qbound, qerr, ring_normal, ring_origin)


def _wall_ring_position(p, patch, pos, walls):
    """Relative ring position of the wall midpoints, the ring growth direction and origin."""
    outline = patch.outline
    d = pos[walls[:, 1]] - pos[walls[:, 0]]
    if p.periodic:
        d[:, 0] -= outline.L * np.round(d[:, 0] / outline.L)
        d[:, 1] -= outline.W * np.round(d[:, 1] / outline.W)
    mid = pos[walls[:, 0]] + 0.5 * d
    ring_normal = math.radians(p.beta_deg) + math.radians(p.ring_tilt_deg)
    # ring origin: the notch tip of notched specimens (so the crack starts at the same
    # ring position for rt/tr/rt45), else the specimen centre
    ring_origin = outline.tip if outline.notch_depth > 0 else outline.center
    wx = ring_position(mid, ring_origin, ring_normal, patch.ring_width, p.ring_phase)
    return wx, ring_normal, ring_origin


def _lump_masses(p, lat, kind, wq, walls, n_nodes):
    """Lumped mass (pg) and rotational inertia about z (pg um^2) of the nodes: half of
    every wall's mass and inertia to each of its ends."""
    Lw = np.where(kind == WALL_H, lat.h, lat.l)
    rho_c = p.rho_c * KGM3
    if p.mass_model == "wall":
        mw = rho_c * wq * Lw * p.depth_um
    else:
        mw = rho_c * lat.relative_density(wq) * Lw * lat.cell_area / lat.wall_length_per_cell * p.depth_um
    return _lump(mw, Lw, walls, n_nodes)


def _lump(mw, Lw, walls, n_nodes):
    """Half of every wall's mass mw and rotational inertia (rod of length Lw) to each end."""
    half = 0.5 * mw
    Iw = half * (0.5 * Lw) ** 2 / 3.0
    mass = np.bincount(walls[:, 0], half, n_nodes) + np.bincount(walls[:, 1], half, n_nodes)
    inertia = np.bincount(walls[:, 0], Iw, n_nodes) + np.bincount(walls[:, 1], Iw, n_nodes)
    return mass, inertia


@dataclass
class _Atoms:
    """Atoms and bonds of the data file: the nodes and walls, then the loading points and ties."""
    pos: np.ndarray
    atype: np.ndarray
    mass: np.ndarray
    inertia: np.ndarray
    walls: np.ndarray          # oriented (balance_owners)
    bonds: np.ndarray
    btype: np.ndarray
    type_w: np.ndarray
    lp_ids: tuple = None
    ties: dict = field(default_factory=dict)
    molecule: np.ndarray = None


def _attach_loading_points(p, outline, cell, pos, walls, mass, inertia, grading):
    """Orient the walls (balance_owners) and, for the tension presets, add the two loading
    points outside the end faces, tied by one beam to every node within a cell of the face."""
    n_nodes = len(pos)
    preset_lps = PRESETS[p.preset][4]
    L, W = outline.L, outline.W
    ends = np.nonzero(pos[:, 0] <= cell)[0], np.nonzero(pos[:, 0] >= L - cell)[0]
    n_ties = None
    if preset_lps:    # these nodes will also hold a tie beam (below)
        n_ties = np.zeros(n_nodes, np.int64)
        n_ties[np.concatenate(ends)] = 1
    walls = balance_owners(walls, n_nodes, n_ties)
    atoms = _Atoms(pos, np.ones(n_nodes, np.int64), mass, inertia, walls, walls, grading.k + 1, grading.type_w)
    if not preset_lps:
        return atoms
    left, right = ends
    if len(left) < 2 or len(right) < 2:
        raise SpecimenError("specimen falls apart: an end face has no lattice left")
    n_wall_types = len(grading.type_w)
    off = p.lp_offset * W
    lp_pos = np.array([[-off, 0.5 * W], [L + off, 0.5 * W]])
    lp_mass = np.array([mass[left].sum(), mass[right].sum()])
    lp_I = np.array([inertia[left].sum(), inertia[right].sum()])
    iL, iR = n_nodes, n_nodes + 1
    # (node, loading point): LAMMPS (newton_bond on) stores a bond with its first
    # atom, so the nodes hold the ties and max bonds/atom stays at 4
    tie_b = np.concatenate([np.stack([left, np.full(len(left), iL)], 1),
                            np.stack([right, np.full(len(right), iR)], 1)])
    tie_t = np.concatenate([np.full(len(left), n_wall_types + 1), np.full(len(right), n_wall_types + 2)])
    atoms.pos = np.concatenate([pos, lp_pos])
    atoms.mass = np.concatenate([mass, lp_mass])
    atoms.inertia = np.concatenate([inertia, lp_I])
    atoms.atype = np.concatenate([atoms.atype, [2, 3]])
    if p.grips == "fix":    # the ties by fix beam/grip: the border nodes marked, no tie bonds
        atoms.molecule = np.ones(len(atoms.pos), np.int64)
        atoms.molecule[left], atoms.molecule[right] = 2, 3
    else:
        atoms.bonds = np.concatenate([walls, tie_b])
        atoms.btype = np.concatenate([atoms.btype, tie_t])
    w_tie = float(grading.type_w.max())
    atoms.type_w = np.concatenate([grading.type_w, [w_tie, w_tie]])
    atoms.lp_ids = (iL + 1, iR + 1)
    tl = np.hypot(*(atoms.pos[tie_b[:, 0]] - atoms.pos[tie_b[:, 1]]).T)
    atoms.ties = dict(left=int(len(left)), right=int(len(right)), thickness_um=w_tie,
                      length_min_um=float(tl.min()), length_max_um=float(tl.max()),
                      border_distance_um=cell, lp_offset_um=off)
    if p.grips == "fix":
        atoms.ties.update(grips="fix", molecule_left=2, molecule_right=3)
    return atoms


def _node_box(pos, cell):
    """Non-periodic box: the atoms plus a margin of two cells."""
    m = 2.0 * cell
    return ((float(pos[:, 0].min() - m), float(pos[:, 0].max() + m)),
            (float(pos[:, 1].min() - m), float(pos[:, 1].max() + m)))


def build(params):
    """Build the specimen for ``params`` (a :class:`Params`; resolved here)."""
    p = params.resolved()
    if p.graded:
        from .graded_build import build_graded
        return build_graded(p)
    lat = HexLattice.from_cell_size(p.cell_size_um, p.h_over_l, p.theta_deg)
    ring = RingFunction(p.rho_min, p.ring_a, p.ring_b, p.ring_c)
    cell = max(lat.cell_size_t, lat.a1)
    patch = _periodic_patch(p, lat, cell) if p.periodic else _rotated_patch(p, lat, math.radians(p.beta_deg))
    pos, walls, kind = _cut(patch)
    patch.pos = patch.walls = patch.kind = patch.node_ok = patch.wall_ok = None    # free the patch
    n_nodes, n_walls = len(pos), len(walls)
    grading = _grade(p, lat, ring, patch, pos, walls)
    mass, inertia = _lump_masses(p, lat, kind, grading.wq, walls, n_nodes)
    atoms = _attach_loading_points(p, patch.outline, cell, pos, walls, mass, inertia, grading)
    box = patch.box if patch.box is not None else _node_box(atoms.pos, cell)
    spec = Specimen(params=p, lattice=lat, ring=ring, pos=atoms.pos, atype=atoms.atype, mass=atoms.mass,
                    inertia=atoms.inertia, bonds=atoms.bonds, btype=atoms.btype, n_nodes=n_nodes,
                    n_walls=n_walls, wall_kind=kind, wall_x=grading.x, wall_rho=grading.rho,
                    wall_w=grading.w, wall_wq=grading.wq, type_w=atoms.type_w, box=box,
                    periodic=p.periodic, outline=patch.outline, lp_ids=atoms.lp_ids, molecule=atoms.molecule)
    spec.meta = _summary(spec, patch, grading, atoms, cell)
    return spec


# ---------------------------------------------------------------------------
# summary (the JSON sidecar)

def _summary(spec, patch, grading, atoms, cell):
    """The specimen's metadata, in the order of the JSON sidecar."""
    p, lat = spec.params, spec.lattice
    meta = dict(
        tool=f"woodspec {VERSION}",
        units="LAMMPS units micro: um, pg, us, pN; pressure 1 pg/(um us^2) = 1e3 Pa",
        parameters=_params_dict(p),
        notes=patch.notes,
        lattice=dict(h_um=lat.h, l_um=lat.l, theta_deg=p.theta_deg, h_over_l=p.h_over_l,
                     cell_size_um=lat.cell_size_t, cell_extent_R_um=lat.a1,
                     cell_area_um2=lat.cell_area, period_um=[lat.a1, lat.a2],
                     overlap_coeff_K=lat.overlap_coeff, periods=list(patch.periods),
                     beta_deg=p.beta_deg,
                     frame="R = lattice x1 (perpendicular to h walls), T = lattice x2 (along h walls); "
                           "R at angle beta to global x"),
        counts=_counts(spec, atoms.walls),
        loading_points=_loading_point_summary(spec, atoms.ties),
        bond_types=_bond_type_summary(spec, len(grading.type_w)),
        thickness=dict(range_um=list(grading.w_range), walls_min_um=float(grading.w.min()),
                       walls_max_um=float(grading.w.max()),
                       quantisation="geometric bins over range_um, type value = bin log-centre",
                       ntypes_walls=len(grading.type_w), max_rel_error_bound=grading.qbound,
                       max_rel_error=grading.qerr),
        mean_wall_area=float((grading.wq * p.depth_um).mean()),   # um^2, peeling area
        density=_density_summary(spec),
        rings=_ring_summary(spec, patch, grading),
        ring_tangent_angle_deg=p.beta_deg + 90.0 + p.ring_tilt_deg,
        mass=dict(model=p.mass_model, nodes_total_pg=float(spec.mass[:spec.n_nodes].sum()),
                  depth_um=p.depth_um, rho_c_kgm3=p.rho_c,
                  radius_rule="r = sqrt(2 I / m), LAMMPS density = m / (4/3 pi r^3)"),
    )
    meta.update(_outline_summary(spec, cell))
    meta.update(wall_length_max_um=max(lat.h, lat.l),
                bond_length_max_um=max(lat.h, lat.l, tie_bond_length(atoms.ties)))
    return meta


def tie_bond_length(ties):
    """Longest tie bond (0 when fix beam/grip makes the ties: no bonds)."""
    return 0.0 if ties.get("grips") == "fix" else ties.get("length_max_um", 0.0)


def _counts(spec, walls):
    deg = np.bincount(walls.ravel(), minlength=spec.n_nodes)
    kind, nb = spec.wall_kind, len(spec.bonds)
    return dict(atoms=int(spec.n_atoms), nodes=int(spec.n_nodes),
                loading_points=0 if spec.lp_ids is None else 2,
                bonds=int(nb), walls=int(spec.n_walls), walls_h=int((kind == WALL_H).sum()),
                walls_l=int((kind == WALL_L).sum()), tie_beams=int(nb - spec.n_walls),
                nodes_deg3=int((deg == 3).sum()), nodes_deg2=int((deg == 2).sum()),
                atom_types=3, bond_types=int(len(spec.type_w)))


def _loading_point_summary(spec, ties):
    if spec.lp_ids is None:
        return None
    n = spec.n_nodes
    return dict(left_id=spec.lp_ids[0], right_id=spec.lp_ids[1], left_type=2, right_type=3,
                left_pos_um=spec.pos[n].tolist(), right_pos_um=spec.pos[n + 1].tolist(),
                mass_pg=spec.mass[n:].tolist(), inertia_pg_um2=spec.inertia[n:].tolist(),
                inertia_rule="sum of the rotational inertias of the held nodes",
                tie_bond_order="i = lattice node, j = loading point", ties=ties)


def _bond_type_summary(spec, n_wall_types):
    p, lps = spec.params, spec.lp_ids is not None
    return dict(walls=[1, n_wall_types],
                ties=[n_wall_types + 1, n_wall_types + 2] if lps else None,
                tie_left=n_wall_types + 1 if lps else None,
                tie_right=n_wall_types + 2 if lps else None,
                thickness_um=spec.type_w.tolist(), E=p.Ec, G=p.Gc, depth_um=p.depth_um)


def _density_summary(spec):
    p, lat, ring = spec.params, spec.lattice, spec.ring
    Lw = spec.wall_length
    lw = Lw.sum()
    rlo, rhi = ring.extremes()
    rho_q = lat.relative_density(spec.wall_wq) * p.rho_c
    node_mass = spec.mass[:spec.n_nodes].sum()
    return dict(
        ring_mean_kgm3=ring.mean(), ring_min_kgm3=rlo, ring_max_kgm3=rhi,
        walls_mean_kgm3=float((spec.wall_rho * Lw).sum() / lw),
        walls_quantised_mean_kgm3=float((rho_q * Lw).sum() / lw),
        lumped_mean_kgm3=float(node_mass / (spec.outline.area * p.depth_um) / KGM3),
        note="walls_*: wall-length weighted means of eq. 5 (continuous / quantised thickness); "
             "lumped: total node mass / (outline area x depth)")


def _ring_summary(spec, patch, grading):
    p, notched = spec.params, spec.outline.notch_depth > 0
    return dict(function="rho* = rho_min (1 + 2 a x^b exp(c x))", rho_min_kgm3=p.rho_min,
                a=p.ring_a, b=p.ring_b, c=p.ring_c, ring_width_um=p.ring_width_mm * 1e3,
                ring_width_effective_um=patch.ring_width, tilt_deg=p.ring_tilt_deg,
                phase_at_origin=p.ring_phase, growth_direction_deg=math.degrees(grading.normal),
                origin_um=grading.origin.tolist(), origin_is="notch tip" if notched else "specimen centre")


def _outline_summary(spec, cell):
    p, o, box = spec.params, spec.outline, spec.box
    return dict(
        box=dict(x=list(box[0]), y=list(box[1]), z=[-0.5, 0.5], periodic=p.periodic,
                 margin_um=None if p.periodic else 2.0 * cell),
        specimen=dict(length_um=o.L, width_um=o.W, area_um2=o.area, axis="global x",
                      center_um=o.center.tolist()),
        notch=None if o.notch_depth <= 0 else dict(
            edge="y = 0", center_x_um=0.5 * o.L, depth_um=o.notch_depth,
            width_um=o.notch_width, shape=o.notch_shape),
        nail=dict(center_um=o.center.tolist()) if p.preset == "nail" else None)


def _params_dict(p):
    d = asdict(p)
    if p.grips == "bonds":    # the sidecar of tie bonds stays as it was
        del d["grips"]
    if not p.graded:      # the regular lattice's sidecar stays as it was
        del d["cell_shape"], d["radial_size_um"]
    else:
        d["radial_size_um"] = list(d["radial_size_um"])
    if d["calibrate"] is not None:
        d["calibrate"] = list(d["calibrate"])
    return d
