"""Hexagonal ground lattice (Gibson--Ashby convention) and the wall-thickness /
relative-density relation of the hexagonal cell.

Lattice frame: x1 = R (radial, perpendicular to the ``h`` walls), x2 = T
(tangential, along the ``h`` walls).  A cell has two "vertical" walls of length
``h`` (along x2) and four inclined walls of length ``l`` at angle ``theta`` to
x1.  The rectangular lattice period ``a1 x a2 = 2 l cos(theta) x 2 (h + l sin(theta))``
holds two cells, four nodes and six walls (2 ``h`` walls + 4 ``l`` walls).

All lengths are in micrometres.
"""
from dataclasses import dataclass
import math

import numpy as np

WALL_H = 0  # wall kind codes
WALL_L = 1
# the frame convention, as the sidecar states it (both cell shapes)
FRAME = ("R = lattice x1 (perpendicular to h walls), T = lattice x2 (along h walls); "
         "R at angle beta to global x")

# Walls of one period as (node_a, node_b, di, dj, kind): node_a of period (i, j)
# is joined to node_b of period (i + di, j + dj).  Node basis, see HexLattice.basis.
_WALLS = (
    (1, 2, 0, 0, WALL_H),   # B1(i,j) - B2(i,j)
    (3, 0, 0, 1, WALL_H),   # B3(i,j) - B0(i,j+1)
    (0, 1, 0, 0, WALL_L),   # B0(i,j) - B1(i,j)
    (0, 1, 1, 0, WALL_L),   # B0(i,j) - B1(i+1,j)
    (2, 3, 0, 0, WALL_L),   # B2(i,j) - B3(i,j)
    (2, 3, -1, 0, WALL_L),  # B2(i,j) - B3(i-1,j)
)


@dataclass(frozen=True)
class HexLattice:
    """Hexagonal honeycomb with wall lengths ``h``, ``l`` and angle ``theta`` (rad)."""
    h: float
    l: float
    theta: float

    @classmethod
    def from_cell_size(cls, cell_size, h_over_l=1.5, theta_deg=12.0):
        """Lattice whose tangential cell extent ``h + 2 l sin(theta)`` equals ``cell_size``."""
        th = math.radians(theta_deg)
        l = cell_size / (h_over_l + 2.0 * math.sin(th))
        return cls(h=h_over_l * l, l=l, theta=th)

    # ---- geometry -------------------------------------------------------
    @property
    def s(self):
        return math.sin(self.theta)

    @property
    def c(self):
        return math.cos(self.theta)

    @property
    def a1(self):
        """Lattice period along x1 = R (radial cell extent 2 l cos(theta))."""
        return 2.0 * self.l * self.c

    @property
    def a2(self):
        """Lattice period along x2 = T (two cells: 2 (h + l sin(theta)))."""
        return 2.0 * (self.h + self.l * self.s)

    @property
    def cell_size_t(self):
        """Tangential extent of one cell, h + 2 l sin(theta)."""
        return self.h + 2.0 * self.l * self.s

    @property
    def cell_area(self):
        """Area of one hexagonal cell, 2 l cos(theta) (h + l sin(theta))."""
        return self.a1 * self.a2 / 2.0

    @property
    def wall_length_per_cell(self):
        """Centre-line wall length per cell, h + 2 l (each wall shared by two cells)."""
        return self.h + 2.0 * self.l

    def basis(self):
        """The four nodes of a period, in lattice coordinates (shape (4, 2)).

        They lie strictly inside [0, a1) x [0, a2) with margins a1/4 and h/2, so
        a box made of whole periods never has a node on its boundary."""
        lc, ls, h = self.l * self.c, self.l * self.s, self.h
        return np.array([[1.5 * lc, 0.5 * h],
                         [0.5 * lc, 0.5 * h + ls],
                         [0.5 * lc, 1.5 * h + ls],
                         [1.5 * lc, 1.5 * h + 2.0 * ls]])

    def patch(self, i0, i1, j0, j1, periodic=False):
        """Nodes and walls of the periods i0 <= i < i1, j0 <= j < j1.

        Returns ``pos`` (n, 2) lattice coordinates, ``walls`` (m, 2) int64 node
        indices, ``kind`` (m,) int8 (WALL_H / WALL_L) and, if ``periodic``, the
        walls wrap around (the patch is then one periodic box); otherwise walls to
        nodes outside the patch are dropped.  Node index = ((j-j0)*ni + (i-i0))*4 + k.
        """
        ni, nj = i1 - i0, j1 - j0
        if ni <= 0 or nj <= 0:
            return np.zeros((0, 2)), np.zeros((0, 2), np.int64), np.zeros(0, np.int8)
        ii = np.arange(ni, dtype=np.int64)
        jj = np.arange(nj, dtype=np.int64)
        J, I = np.meshgrid(jj, ii, indexing="ij")          # (nj, ni)
        b = self.basis()
        px = (I + i0)[..., None] * self.a1 + b[:, 0]      # (nj, ni, 4)
        py = (J + j0)[..., None] * self.a2 + b[:, 1]
        pos = np.stack([px.ravel(), py.ravel()], axis=1)
        I = I.ravel()
        J = J.ravel()
        walls, kinds = [], []
        for ka, kb, di, dj, kind in _WALLS:
            I2, J2 = I + di, J + dj
            if periodic:
                I2 %= ni
                J2 %= nj
                sel = slice(None)
            else:
                sel = (I2 >= 0) & (I2 < ni) & (J2 >= 0) & (J2 < nj)
            a = (J * ni + I)[sel] * 4 + ka
            bb = (J2 * ni + I2)[sel] * 4 + kb
            walls.append(np.stack([a, bb], axis=1))
            kinds.append(np.full(len(a), kind, np.int8))
        walls = np.concatenate(walls)
        kinds = np.concatenate(kinds)
        order = np.lexsort((walls[:, 1], walls[:, 0]))   # deterministic, by node index
        return pos, walls[order], kinds[order]

    # ---- relative density <-> wall thickness -----------------------------
    @property
    def overlap_coeff(self):
        """K in  rho*/rho_c = [t (h + 2 l) - K t^2] / A_cell,  K = (2 - sin(theta)) / (2 cos(theta)).

        Derived from the inward offset of the hexagon by t/2 (the cell void):
        A_void = A_cell - P t/2 + (t/2)^2 sum_i cot(alpha_i/2) with perimeter
        P = 2h + 4l and interior angles 180-2theta (x2) and 90+theta (x4)."""
        return (2.0 - self.s) / (2.0 * self.c)

    def relative_density(self, t):
        """Overlap-corrected relative density rho*/rho_c of a cell with wall thickness t."""
        t = np.asarray(t, dtype=float)
        return (t * self.wall_length_per_cell - self.overlap_coeff * t * t) / self.cell_area

    @property
    def t_valid_max(self):
        """Largest thickness for which the offset-void formula holds (an edge of the
        void hexagon shrinks to zero): min(2 l cos(theta), h cos(theta) / (1 - sin(theta)))."""
        return min(2.0 * self.l * self.c, self.h * self.c / (1.0 - self.s))

    @property
    def rho_rel_valid_max(self):
        return float(self.relative_density(self.t_valid_max))

    def thickness(self, rho_rel):
        """Exact inverse of :meth:`relative_density` (smaller root of the quadratic),
        written in the cancellation-free form t = 2 rho A / (P + sqrt(P^2 - 4 K rho A))."""
        r = np.asarray(rho_rel, dtype=float)
        P = self.wall_length_per_cell
        q = r * self.cell_area
        disc = P * P - 4.0 * self.overlap_coeff * q
        if np.any(disc < 0) or np.any(r < 0):
            raise ValueError("relative density outside the range of the hexagonal cell")
        return 2.0 * q / (P + np.sqrt(disc))

    def thickness_printed_eq6(self, rho_rel):
        """Eq. 6 exactly as printed in Wittel et al. (for comparison only):
        w = A ((h+2l) - sqrt((h+2l)^2 - cos(theta)(2h + l sin(theta)) 2 l rho/(A)))
        with A = 1 + sin(theta) + cos(theta)."""
        r = np.asarray(rho_rel, dtype=float)
        A = 1.0 + self.s + self.c
        P = self.wall_length_per_cell
        return A * (P - np.sqrt(P * P - self.c * (2 * self.h + self.l * self.s) * 2 * self.l * r / A))


def gibson_ashby_regular(t_over_l):
    """Gibson & Ashby's regular-hexagon result rho*/rho_s = 2/sqrt(3) (t/l)(1 - t/(2 sqrt(3) l))."""
    x = np.asarray(t_over_l, dtype=float)
    return 2.0 / math.sqrt(3.0) * x * (1.0 - x / (2.0 * math.sqrt(3.0)))


def rotation(beta):
    """2x2 rotation matrix for angle beta (rad)."""
    cb, sb = math.cos(beta), math.sin(beta)
    return np.array([[cb, -sb], [sb, cb]])


# ---- the same cell relations for arrays of cells (graded lattice) ---------------

def hex_relative_density(h, l, theta, t):
    """HexLattice.relative_density for arrays of cells (h, l, theta, t broadcast)."""
    h, l, theta, t = np.broadcast_arrays(*(np.asarray(v, float) for v in (h, l, theta, t)))
    s, c = np.sin(theta), np.cos(theta)
    K = (2.0 - s) / (2.0 * c)
    return (t * (h + 2.0 * l) - K * t * t) / (2.0 * l * c * (h + l * s))


def hex_thickness(h, l, theta, rho_rel):
    """HexLattice.thickness (exact inverse of hex_relative_density) for arrays of cells."""
    h, l, theta, r = np.broadcast_arrays(*(np.asarray(v, float) for v in (h, l, theta, rho_rel)))
    s, c = np.sin(theta), np.cos(theta)
    K = (2.0 - s) / (2.0 * c)
    P = h + 2.0 * l
    q = r * 2.0 * l * c * (h + l * s)
    disc = P * P - 4.0 * K * q
    if np.any(disc < 0) or np.any(r < 0):
        raise ValueError("relative density outside the range of the hexagonal cell")
    return 2.0 * q / (P + np.sqrt(disc))


def hex_rho_rel_valid_max(h, l, theta):
    """HexLattice.rho_rel_valid_max for arrays of cells."""
    s, c = np.sin(theta), np.cos(theta)
    tmax = np.minimum(2.0 * l * c, h * c / (1.0 - s))
    return hex_relative_density(h, l, theta, tmax)


def offset_polygon_fraction(vertices, d):
    """Exact solid area fraction of convex cells whose edges carry walls of their own
    thickness: 1 - A_void / A_cell, the void being the cell (centre-line polygon,
    vertices (c, n, 2) counter-clockwise) with edge i (vertex i -> i+1) moved inward by
    d[:, i] = t_i / 2. The corner regions at the nodes are thus split along the centre
    lines exactly (for equal t this is HexLattice.relative_density). Valid while no edge
    of the void vanishes."""
    V = np.asarray(vertices, float)
    d = np.asarray(d, float)
    E = np.roll(V, -1, axis=1) - V
    Ln = np.hypot(E[..., 0], E[..., 1])
    nrm = np.stack([-E[..., 1], E[..., 0]], axis=-1) / Ln[..., None]   # inward (ccw)
    off = np.einsum("cni,cni->cn", nrm, V) + d                          # n_i . x = off_i
    n0, o0 = np.roll(nrm, 1, axis=1), np.roll(off, 1, axis=1)           # edge i-1
    det = n0[..., 0] * nrm[..., 1] - n0[..., 1] * nrm[..., 0]
    x = (o0 * nrm[..., 1] - off * n0[..., 1]) / det
    y = (n0[..., 0] * off - nrm[..., 0] * o0) / det

    def area(px, py):
        return 0.5 * np.sum(px * np.roll(py, -1, axis=1) - np.roll(px, -1, axis=1) * py, axis=1)
    return 1.0 - area(x, y) / area(V[..., 0], V[..., 1])
