"""Ring-graded cell shape (``--cell-shape graded``): the radial cell size follows the
ring, earlywood to latewood (Wittel et al.'s table: radial size 12-40 um, tangential
30 um; Fig. 2: the cell aspect ratio varies across the ring).

Construction (lattice frame x1 = R, x2 = T, as in lattice.py). The nodes lie on
"columns" x1 = X_K; each column carries one h wall (along T) per T period
a2 = 2 (h + s), s = l sin(theta) being the rise of an inclined wall, the h walls of
neighbouring columns being offset by a2 / 2. Between columns K and K+1 ("gap" K,
width D_K) run the inclined walls, of length sqrt(D_K^2 + s^2) at angle
atan(s / D_K) to R. h and s, hence the tangential period and the tangential cell size
h + 2 s, are the same everywhere; only the gaps vary. A cell has its h walls on
columns K-1 and K+1 and its tips on column K: radial size D_{K-1} + D_K, a hexagon
with parallel h walls, symmetric about its R axis. With all gaps equal to l cos(theta)
this is the regular lattice. The gaps follow the radial size profile
d(x) = d_early + (d_late - d_early) f(x), f = (rho(x) - rho(0)) / (rho(1) - rho(0))
(eq. 5): column positions X_K = W Phi^-1(K / N), Phi(x) the normalised integral of
2 / d, N the even number of gaps nearest to W int 2/d dx (so the sizes are scaled by a
common factor close to 1, reported). Column 0 lies on the ring interface.
The wall thicknesses (every cell the mean of eq. 5 over its area): graded_walls.py.
"""
from dataclasses import dataclass
import math

import numpy as np

from .errors import SpecimenError
from .graded_walls import solve_ring_walls
from .lattice import HexLattice, WALL_H, WALL_L, hex_rho_rel_valid_max
from .rings import RingFunction


@dataclass(frozen=True)
class RadialProfile:
    """Radial cell size (um) at the ring start (earlywood) and the ring end (latewood)."""
    d_early: float = 40.0
    d_late: float = 12.0

    def size(self, ring, x):
        x = np.asarray(x, float)
        r0, r1 = float(ring.density(0.0)), float(ring.density(1.0))
        f = x if r1 == r0 else (ring.density(x) - r0) / (r1 - r0)
        return self.d_early + (self.d_late - self.d_early) * f


def ring_columns(ring, profile, ring_width, n_quad=20001):
    """Column positions X_0 = 0 < X_1 < ... < X_{N-1} < W of one ring and the size
    scale factor N_exact / N (the radial sizes realised are d(x) N_exact / N)."""
    x = np.linspace(0.0, 1.0, n_quad)
    g = 2.0 / profile.size(ring, x)                 # gaps per um
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (g[1:] + g[:-1]) * np.diff(x))])
    n_exact = ring_width * cum[-1]
    N = max(4, 2 * int(round(0.5 * n_exact)))
    X = ring_width * np.interp(np.arange(N) / N, cum / cum[-1], x)
    return X, n_exact / N


@dataclass(frozen=True)
class GradedLattice:
    """Columns of one ring (X, ring width W) with tangential geometry h, s."""
    h: float
    s: float
    X: np.ndarray
    W: float

    @classmethod
    def from_params(cls, lat, ring, profile, ring_width):
        X, scale = ring_columns(ring, profile, ring_width)
        g = cls(h=lat.h, s=lat.l * lat.s, X=X, W=ring_width)
        return g, scale

    @property
    def N(self):
        return len(self.X)

    @property
    def P(self):
        return self.h + self.s

    @property
    def a2(self):
        return 2.0 * self.P

    @property
    def gaps(self):
        """D_k = X_{k+1} - X_k of the ring (k = 0..N-1, the last one to X_0 + W)."""
        return np.diff(np.concatenate([self.X, [self.W]]))

    def column_x(self, K):
        K = np.asarray(K, np.int64)
        return (K // self.N) * self.W + self.X[K % self.N]

    def gap(self, K):
        return self.gaps[np.asarray(K, np.int64) % self.N]

    def cell_geometry(self, D):
        """(h, l, theta) of the regular cell with inclined-wall run D (the local cell)."""
        D = np.asarray(D, float)
        return np.full(D.shape, self.h), np.hypot(D, self.s), np.arctan2(self.s, D)

    def wall_local_run(self, K, kind):
        """Local cell run of a wall: its gap (inclined walls), the mean of the two gaps
        beside its column (h walls; on the ring interface, where the wall takes the
        earlywood density x = 0, the earlywood gap)."""
        K = np.asarray(K, np.int64)
        run_h = np.where(K % self.N == 0, self.gap(K), 0.5 * (self.gap(K - 1) + self.gap(K)))
        return np.where(kind == WALL_H, run_h, self.gap(K))

    def patch(self, K0, K1, j0, j1, periodic=False):
        """Nodes and walls of columns K0 <= K < K1, T periods j0 <= j < j1 (cf.
        HexLattice.patch). Returns pos (lattice coordinates, x1 = column_x(K)), walls,
        kind and the column index K of every wall (inclined walls: the left column).
        Node index = ((j - j0) nK + (K - K0)) 2 + (0 bottom, 1 top)."""
        nK, nj = K1 - K0, j1 - j0
        if periodic and nK % 2:
            raise ValueError("a periodic graded patch needs an even number of columns")
        K, J = np.meshgrid(np.arange(K0, K1), np.arange(j0, j1), indexing="xy")   # (nj, nK)
        K, J = K.ravel(), J.ravel()
        cy = self.P * (0.5 + (K % 2)) + self.a2 * J
        x = self.column_x(K)
        pos = np.empty((2 * len(K), 2))
        pos[0::2, 0] = pos[1::2, 0] = x
        pos[0::2, 1] = cy - 0.5 * self.h
        pos[1::2, 1] = cy + 0.5 * self.h
        odd = K % 2
        walls, kinds, cols = [], [], []
        # (end a, end b, column step, period step for even K, for odd K, kind)
        for ea, eb, dk, dj_e, dj_o, kd in ((0, 1, 0, 0, 0, WALL_H), (1, 0, 1, 0, 1, WALL_L),
                                           (0, 1, 1, -1, 0, WALL_L)):
            K2 = K + dk
            J2 = J + np.where(odd == 1, dj_o, dj_e)
            if periodic:
                K2 = K0 + (K2 - K0) % nK
                J2 = j0 + (J2 - j0) % nj
                sel = slice(None)
            else:
                sel = (K2 >= K0) & (K2 < K1) & (J2 >= j0) & (J2 < j1)
            a = ((J - j0) * nK + (K - K0))[sel] * 2 + ea
            b = ((J2 - j0) * nK + (K2 - K0))[sel] * 2 + eb
            walls.append(np.stack([a, b], axis=1))
            kinds.append(np.full(len(a), kd, np.int8))
            cols.append(K[sel])
        walls, kinds, cols = np.concatenate(walls), np.concatenate(kinds), np.concatenate(cols)
        order = np.lexsort((walls[:, 1], walls[:, 0]))
        return pos, walls[order], kinds[order], cols[order]

    # ---- per-wall geometry ---------------------------------------------------
    def wall_length(self, K, kind):
        return np.where(kind == WALL_H, self.h, np.hypot(self.gap(K), self.s))

    def local_cells(self):
        """(h, l, theta) of the local regular cells of every column K: that of its h wall
        (wall_local_run) and that of the inclined walls of gap K."""
        K = np.arange(self.N)
        return self.cell_geometry(self.wall_local_run(K, WALL_H)), self.cell_geometry(self.gap(K))

    def rho_rel_valid_max(self):
        """Densest local cell of every column (h-wall and inclined-wall cells)."""
        cell_h, cell_l = self.local_cells()
        return np.minimum(hex_rho_rel_valid_max(*cell_h), hex_rho_rel_valid_max(*cell_l))

    def cell_vertices(self, K):
        """Centre-line hexagons (counter-clockwise, (n, 6, 2)) of the cells with tips on
        columns K (relative to the bottom tip)."""
        K = np.asarray(K, np.int64)
        x0, x1, x2 = self.column_x(K - 1), self.column_x(K), self.column_x(K + 1)
        h, s = self.h, self.s
        z = np.zeros_like(x1)
        return np.stack([np.stack([x1, z], -1), np.stack([x2, z + s], -1),
                         np.stack([x2, z + s + h], -1), np.stack([x1, z + 2 * s + h], -1),
                         np.stack([x0, z + s + h], -1), np.stack([x0, z + s], -1)], axis=1)

    def summary(self, scale):
        D = self.gaps
        size = D + np.roll(D, 1)            # cell on column K spans gaps K-1, K
        return dict(cell_shape="graded", h_um=self.h, rise_um=self.s, tangential_size_um=self.h + 2 * self.s,
                    period_T_um=self.a2, columns_per_ring=int(self.N), cells_per_ring=int(self.N // 2),
                    radial_size_um=[float(size.min()), float(size.max())],
                    radial_size_first_um=float(size[1]), radial_size_last_um=float(size[-1]),
                    size_scale=float(scale), inclined_length_um=[float(np.hypot(D, self.s).min()),
                                                                 float(np.hypot(D, self.s).max())],
                    inclined_angle_deg=[float(np.degrees(np.arctan2(self.s, D)).min()),
                                        float(np.degrees(np.arctan2(self.s, D)).max())])


def graded_lattice_of(p):
    """The GradedLattice of resolved Params p (ring width: p.ring_width_mm) and the scale."""
    lat = HexLattice.from_cell_size(p.cell_size_um, p.h_over_l, p.theta_deg)
    ring = RingFunction(p.rho_min, p.ring_a, p.ring_b, p.ring_c)
    return GradedLattice.from_params(lat, ring, RadialProfile(*p.radial_size_um), p.ring_width_mm * 1e3)


def validate_graded(p):
    """Checks of the graded cell shape (SpecimenError with a one-line message)."""
    if p.radial_size_um is None or len(p.radial_size_um) != 2 or not all(
            v is not None and math.isfinite(v) and v > 0 for v in p.radial_size_um):
        raise SpecimenError("radial cell sizes (earlywood, latewood) must be two positive numbers")
    if p.ring_tilt_deg != 0.0:
        raise SpecimenError("the graded cell shape follows the rings: it needs ring tilt 0")
    if max(p.radial_size_um) >= 0.5 * p.ring_width_mm * 1e3:
        raise SpecimenError(f"radial cell size {max(p.radial_size_um):g} um is not smaller than half a ring")
    g, _ = graded_lattice_of(p)
    ring = RingFunction(p.rho_min, p.ring_a, p.ring_b, p.ring_c)
    xs = np.linspace(0.0, 1.0, 2001)
    Kx = np.searchsorted(g.X, xs * g.W, side="right") - 1
    rmax = np.minimum(g.rho_rel_valid_max()[Kx], g.rho_rel_valid_max()[(Kx + 1) % g.N]) * p.rho_c
    bad = ring.density(xs) >= rmax
    if bad.any():
        i = int(np.argmax(bad))
        raise SpecimenError(f"ring function reaches {float(ring.density(xs[i])):.4g} kg/m^3 at x = {xs[i]:.3g}, "
                            f"above the densest local cell there ({float(rmax[i]):.4g} kg/m^3)")
    solve_ring_walls(g, ring, p.rho_c)      # SpecimenError if no walls give every cell eq. 5
