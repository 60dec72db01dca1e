"""The wall thickness rule of the ring-graded lattice (graded.py): every cell has, to
round-off, the mean of eq. 5 over its own area.

Cell K (tips on column K, h walls on columns K-1 and K+1, inclined walls of gaps K-1 and
K) has the target cell_targets: eq. 5 averaged over the hexagon, whose width across T is
linear on each gap (eq. 5 depends on R only). The cells tile the ring, so the area mean
of the targets is eq. 5's ring mean, the interface cells (latewood and earlywood on one
cell) included.

Thickness of a wall: the local rule t0 (the local regular cell's exact inversion at the
eq. 5 density of the wall midpoint, lattice.hex_thickness with GradedLattice.local_cells;
every cell within 2.3e-4 of its target away from the ring interface, 14 % off beside it)
times exp(mu_a + mu_b), the factors by which the wall's two cells scale all their walls
(the h wall on column K: cells K-1, K+1; the inclined walls of gap K: cells K, K+1). The
N factors of a ring are fixed by its N cells (Newton on the closed-form solid fraction
cell_fraction: strips minus corner kites, analytic Jacobian, pentadiagonal periodic,
solved dense). Why this parameterisation (measured on the default, spruce and woodcal's
lattices, doc/specimen_tool.md): a cell that corrects all its own walls keeps the
correction local (below 0.2 % twelve columns from the interface); one density per column
(the h wall and the inclined walls of a gap at one local-cell density) couples one-sided
and carries the interface's correction as a 5-25 % oscillation through the latewood;
additive thickenings (t0 + mu_a + mu_b) thin the earlywood walls beside the interface by
more (-18 % against -13 %) and reach zero thickness in rings with large latewood cells, the
factors keep every wall positive.
The check cell_densities is the independent polygon-offset formula
(lattice.offset_polygon_fraction).
"""
from dataclasses import dataclass

import numpy as np

from .errors import SpecimenError
from .lattice import WALL_H, hex_thickness, offset_polygon_fraction

RESIDUAL_TOL = 1e-13        # relative: the cells' fractions against their targets


def cell_targets(g, ring, rho_c):
    """Mean of eq. 5 over the area of every cell of the ring (relative density, (N,)).
    On gap k the cell of column k+1 is h + 2 s v wide and the cell of column k
    h + 2 s (1 - v), v = (x - X_k) / D_k: two moments of eq. 5 per gap (segment_moments)."""
    u1 = np.append(g.X[1:], g.W) / g.W
    M0, M1 = ring.segment_moments(g.X / g.W, u1)
    left = g.h * M0 + 2.0 * g.s * M1                 # gap k as the left half of cell k+1
    right = (g.h + 2.0 * g.s) * M0 - 2.0 * g.s * M1  # gap k as the right half of cell k
    area = (np.roll(g.gaps, 1) + g.gaps) * g.P
    return g.W * (np.roll(left, 1) + right) / area / rho_c


def _kite(da, db, alpha):
    """Solid area that the strips L d of two walls (offsets da, db into the cell) count
    twice at a corner of interior angle alpha, and its derivatives: the distances p_a, p_b
    of the void corner from the cell corner along the two walls."""
    sa, ca = np.sin(alpha), np.cos(alpha)
    return (da * db + 0.5 * (da * da + db * db) * ca) / sa, (db + da * ca) / sa, (da + db * ca) / sa


def cell_fraction(g, t_h, t_l):
    """Solid fraction of every cell of the ring with column thicknesses t_h (h wall on
    column K), t_l (inclined walls of gap K): (frac, d frac / d (t_h[K-1], t_l[K-1],
    t_l[K], t_h[K+1]) as (4, N), the shortest void edge (N,), > 0 while the formula holds).
    The solid of a convex cell with walls offset d_i = t_i / 2 inward is
    sum L_i d_i - sum over corners of the kite overlap; d solid / d d_i = the void edge."""
    K = np.arange(g.N)
    D, s, h = g.gaps, g.s, g.h
    th = np.arctan2(s, D)
    L = np.hypot(D, s)
    dhL, dhR = 0.5 * t_h[K - 1], 0.5 * t_h[(K + 1) % g.N]
    dlL, dlR = 0.5 * t_l[K - 1], 0.5 * t_l
    thL, LL = th[K - 1], L[K - 1]
    tip, tip_l, tip_r = _kite(dlL, dlR, np.pi - thL - th)
    rgt, rgt_l, rgt_h = _kite(dlR, dhR, 0.5 * np.pi + th)
    lft, lft_l, lft_h = _kite(dlL, dhL, 0.5 * np.pi + thL)
    solid = 2.0 * (L * dlR + LL * dlL) + h * (dhL + dhR) - 2.0 * (tip + rgt + lft)
    e_lR, e_lL = L - tip_r - rgt_l, LL - tip_l - lft_l
    e_hR, e_hL = h - 2.0 * rgt_h, h - 2.0 * lft_h
    area = (np.roll(D, 1) + D) * g.P
    dfrac = 0.5 * np.stack([e_hL, 2.0 * e_lL, 2.0 * e_lR, e_hR]) / area
    return solid / area, dfrac, np.min(np.stack([e_lR, e_lL, e_hR, e_hL]), axis=0)


@dataclass(frozen=True)
class RingWalls:
    """The solved rule of one ring: thicknesses of the h wall on column K (t_h) and the
    inclined walls of gap K (t_l), the local rule's (t0_h, t0_l), the cells' log factors
    mu and targets, the largest relative residual |fraction / target - 1|."""
    t_h: np.ndarray
    t_l: np.ndarray
    t0_h: np.ndarray
    t0_l: np.ndarray
    mu: np.ndarray
    target: np.ndarray
    residual: float
    iterations: int

    def thickness(self, K, kind):
        """Thickness of walls of kind on column K (inclined walls: the left column)."""
        K = np.asarray(K, np.int64) % len(self.t_h)
        return np.where(kind == WALL_H, self.t_h[K], self.t_l[K])

    def thickness_range(self):
        t = np.concatenate([self.t_h, self.t_l])
        return float(t.min()), float(t.max())

    def max_rel_change(self):
        """Largest |t / t0 - 1| (the correction against the local rule)."""
        return float(max(np.abs(self.t_h / self.t0_h - 1).max(), np.abs(self.t_l / self.t0_l - 1).max()))


def local_rule(g, ring, rho_c):
    """(t0_h, t0_l): the local cells' thicknesses at eq. 5 of the wall midpoints (h walls
    on the column, x = 0 on the ring interface; inclined walls mid-gap)."""
    cell_h, cell_l = g.local_cells()
    xh, xl = g.X / g.W, (g.X + 0.5 * g.gaps) / g.W
    return hex_thickness(*cell_h, ring.density(xh) / rho_c), hex_thickness(*cell_l, ring.density(xl) / rho_c)


def _walls(g, t0_h, t0_l, mu):
    K = np.arange(g.N)
    Kp = (K + 1) % g.N
    return t0_h * np.exp(mu[K - 1] + mu[Kp]), t0_l * np.exp(mu + mu[Kp])


def _jacobian(g, dfrac, t_h, t_l):
    """d fraction_K / d mu_j: the four wall groups of cell K (h K-1, gap K-1, gap K,
    h K+1) with their second cells K-2, K-1, K+1, K+2; every group also has cell K
    (d t / d mu = t)."""
    K = np.arange(g.N)
    dfrac = dfrac * np.stack([t_h[K - 1], t_l[K - 1], t_l, t_h[(K + 1) % g.N]])
    J = np.zeros((g.N, g.N))
    np.add.at(J, (K, K), dfrac.sum(axis=0))
    for row, dk in zip(dfrac, (-2, -1, 1, 2)):
        np.add.at(J, (K, (K + dk) % g.N), row)
    return J


def solve_ring_walls(g, ring, rho_c, max_iter=30):
    """RingWalls of the GradedLattice g with eq. 5 (ring) and wall density rho_c: Newton
    on cell_fraction(mu) = cell_targets. SpecimenError if it does not converge or a
    cell's void loses an edge."""
    target = cell_targets(g, ring, rho_c)
    try:
        t0_h, t0_l = local_rule(g, ring, rho_c)
    except ValueError:
        raise SpecimenError("graded walls: eq. 5 is denser than a local cell can be") from None
    mu = np.zeros(g.N)
    for it in range(max_iter + 1):
        t_h, t_l = _walls(g, t0_h, t0_l, mu)
        frac, dfrac, edge = cell_fraction(g, t_h, t_l)
        F = frac - target
        res = float(np.max(np.abs(F / target)))
        if res < 0.05 * RESIDUAL_TOL or it == max_iter:
            break
        try:
            step = np.linalg.solve(_jacobian(g, dfrac, t_h, t_l), F)
        except np.linalg.LinAlgError:
            break
        if not np.any(step) or not np.all(np.isfinite(step)):
            break
        mu = mu - step
    if not res < RESIDUAL_TOL:
        raise SpecimenError(f"graded walls: no solution (cell densities {res:.2g} from their targets after "
                            f"{it} Newton steps)")
    if np.any(edge <= 0):
        k = int(np.argmin(edge))
        raise SpecimenError(f"graded walls: the walls of the cell on column {k} (x = {g.X[k] / g.W:.3g}) are too "
                            "thick for its shape (a void edge vanishes): eq. 5 too dense for the cells")
    return RingWalls(t_h=t_h, t_l=t_l, t0_h=t0_h, t0_l=t0_l, mu=mu, target=target, residual=res, iterations=it)


def cell_densities(g, t_h, t_l):
    """Exact solid fraction (offset_polygon_fraction, independent of cell_fraction) and
    area of the cell on every column of the ring with column thicknesses t_h, t_l."""
    K = np.arange(g.N)
    Kp = (K + 1) % g.N
    # edges: tip->right-low (gap K), right h wall, right-up->top tip (gap K), top->left (gap K-1), left h, left-low->tip
    d = 0.5 * np.stack([t_l, t_h[Kp], t_l, t_l[K - 1], t_h[K - 1], t_l[K - 1]], axis=1)
    frac = offset_polygon_fraction(g.cell_vertices(K), d)
    return frac, (g.column_x(K + 1) - g.column_x(K - 1)) * g.P
