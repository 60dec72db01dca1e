"""Ring grading of the cut lattice (eq. 5 and 6): the ring position and density of every
wall, its thickness (the cell-geometry strategy's rule) and the thickness quantisation
into bond types."""
from dataclasses import dataclass
import math

import numpy as np

from .rings import ring_position


@dataclass
class Grading:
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


def wall_ring_position(p, patch, pos, walls):
    """Relative ring position of the wall midpoints (minimum image in periodic boxes), the
    ring growth direction and origin."""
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


def grade(p, cells, ring, patch, cut):
    """The Grading of the cut lattice: eq. 5 density at the walls' ring positions, the
    thicknesses of ``cells`` (a cell-geometry strategy) quantised into p.ntypes bins over
    the strategy's thickness range."""
    wx, ring_normal, ring_origin = wall_ring_position(p, patch, cut.pos, cut.walls)
    rho = ring.density(wx)
    w, w_range = cells.wall_thickness(cut, rho)
    k, type_w_walls, qbound = quantise(w, w_range[0], w_range[1], p.ntypes)
    wq = type_w_walls[k]
    qerr = float(np.max(np.abs(wq - w) / w)) if len(w) else 0.0
    return Grading(wx, rho, w, k, wq, type_w_walls, w_range, qbound, qerr, ring_normal, ring_origin)
