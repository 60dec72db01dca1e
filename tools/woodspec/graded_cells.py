"""The ring-graded cell shape (``--cell-shape graded``): the radial cell size follows the
ring (graded.GradedLattice), every cell has eq. 5's mean over it (graded_walls).

One of the two cell-geometry strategies of the pipeline (specimen.build; the other is
regular_cells.RegularCells), with the same methods. Its patches are whole rings of
columns (the lattice origin on a ring interface), and every wall carries its column
(CutLattice.cols) for its length, thickness and local cell.
"""
import math

import numpy as np

from .cutting import Patch
from .graded import graded_lattice_of
from .graded_walls import cell_densities, solve_ring_walls
from .lattice import FRAME, HexLattice, hex_relative_density
from .outline import Outline
from .params import KGM3


class GradedCells:
    """The graded lattice of resolved Params p with the ring function ``ring``."""

    def __init__(self, p, ring):
        self.p, self.ring = p, ring
        self.graded, self.scale = graded_lattice_of(p)
        g = self.graded
        self.lattice = HexLattice.from_cell_size(p.cell_size_um, p.h_over_l, p.theta_deg)   # the reference cell
        # largest cell extent (tangential, or the widest radial pair of gaps): tie border, box margin
        self.cell = max(g.h + 2 * g.s, float((g.gaps + np.roll(g.gaps, 1)).max()))
        self.ring_width = g.W
        self.ring_walls = solve_ring_walls(g, ring, p.rho_c)     # the thickness rule of one ring

    def _interface_offset(self, outline, beta):
        """Lattice x1 of a ring interface (the lattice origin is the outline centre)."""
        p = self.p
        origin = outline.tip if outline.notch_depth > 0 else outline.center
        n = np.array([math.cos(beta), math.sin(beta)])
        return -p.ring_phase * p.ring_width_mm * 1e3 - float((outline.center - origin) @ n)

    def lattice_window(self, outline, beta, lc):
        """Whole rings of columns covering the outline corners lc (lattice frame, origin at
        the outline centre), shifted to put an interface where the ring phase says:
        (lattice positions, walls, kinds, columns, periods, the nodes near the outline)."""
        g = self.graded
        x_if = self._interface_offset(outline, beta)
        r0 = math.floor((lc[:, 0].min() - x_if) / g.W) - 1
        r1 = math.ceil((lc[:, 0].max() - x_if) / g.W) + 1
        j0 = math.floor(lc[:, 1].min() / g.a2) - 1
        j1 = math.ceil(lc[:, 1].max() / g.a2) + 1
        lpos, walls, kind, cols = g.patch(r0 * g.N, r1 * g.N, j0, j1)
        lpos[:, 0] += x_if
        # whole rings reach far beyond the outline: only the columns near it can be inside
        keep = (lpos[:, 0] > lc[:, 0].min() - 2 * g.W / g.N * 4) & (lpos[:, 0] < lc[:, 0].max() + 8 * g.W / g.N)
        return lpos, walls, kind, cols, (int((r1 - r0) * g.N), int(j1 - j0)), keep

    def periodic_patch(self):
        """Whole rings along R and whole T periods in a periodic box (beta 0 or 90); the box
        adjusted to whole rings."""
        p, g = self.p, self.graded
        L, W = p.length_mm * 1e3, p.width_mm * 1e3
        LR, LT = (L, W) if p.beta_deg == 0.0 else (W, L)
        n_rings = max(1, round(LR / g.W))
        n2 = max(2, round(LT / g.a2))
        LR, LT = n_rings * g.W, n2 * g.a2
        lpos, walls, kind, cols = g.patch(0, n_rings * g.N, 0, n2, periodic=True)
        outline = Outline(LR, LT) if p.beta_deg == 0.0 else Outline(LT, LR)
        # ring interface at relative position -phase from the box centre (as grading.wall_ring_position)
        lpos[:, 0] = np.mod(lpos[:, 0] + 0.5 * LR - p.ring_phase * g.W, LR)
        gpos = lpos if p.beta_deg == 0.0 else np.stack([LT - lpos[:, 1], lpos[:, 0]], axis=1)
        notes = []
        if abs(LR - (p.length_mm if p.beta_deg == 0.0 else p.width_mm) * 1e3) > 1e-9 * LR:
            notes.append(f"box adjusted to {n_rings} whole rings ({LR:.6g} um) along R")
        return Patch(outline, gpos, walls, kind, np.ones(len(gpos), bool), np.ones(len(walls), bool),
                     g.W, ((0.0, outline.L), (0.0, outline.W)), (int(n_rings * g.N), int(n2)), notes, cols)

    def wall_thickness(self, cut, rho):
        """The ring's solved thickness of every wall (by column, not by rho) and its range."""
        return self.ring_walls.thickness(cut.cols, cut.kind), self.ring_walls.thickness_range()

    def wall_masses(self, cut, wq):
        """Mass (pg) and length (um) of every wall with quantised thickness wq."""
        p, g, kind, cols = self.p, self.graded, cut.kind, cut.cols
        Lw = g.wall_length(cols, kind)
        rho_c = p.rho_c * KGM3
        if p.mass_model == "wall":
            mw = rho_c * wq * Lw * p.depth_um
        else:
            h, l, th = g.cell_geometry(g.wall_local_run(cols, kind))
            area, per = 2 * l * np.cos(th) * (h + l * np.sin(th)), h + 2 * l
            mw = rho_c * hex_relative_density(h, l, th, wq) * Lw * area / per * p.depth_um
        return mw, Lw

    def lattice_summary(self, periods):
        """The sidecar's lattice section: the graded geometry, the reference cell's shape."""
        p = self.p
        return dict(self.graded.summary(self.scale), theta_deg_reference=p.theta_deg,
                    h_over_l_reference=p.h_over_l, radial_size_profile_um=list(p.radial_size_um),
                    periods=periods, beta_deg=p.beta_deg, frame=FRAME)

    def density_summary(self, spec):
        """The sidecar's density section: the cells' exact densities against their targets."""
        p, ring, g, rw, Lw = spec.params, spec.ring, self.graded, self.ring_walls, spec.wall_len
        frac, area = cell_densities(g, rw.t_h, rw.t_l)
        rho_q = hex_relative_density(*g.cell_geometry(g.wall_local_run(spec.wall_col, spec.wall_kind)),
                                     spec.wall_wq) * p.rho_c
        lw = Lw.sum()
        return dict(
            ring_mean_kgm3=ring.mean(), ring_min_kgm3=ring.extremes()[0], ring_max_kgm3=ring.extremes()[1],
            cells_mean_kgm3=float((frac * area).sum() / area.sum() * p.rho_c),
            cells_max_rel_dev_target=float(np.max(np.abs(frac / rw.target - 1))),
            cells_target_kgm3=[float(rw.target.min() * p.rho_c), float(rw.target.max() * p.rho_c)],
            wall_rule_newton_steps=rw.iterations, walls_max_rel_change_local_rule=rw.max_rel_change(),
            walls_quantised_mean_kgm3=float((rho_q * Lw).sum() / lw),
            lumped_mean_kgm3=float(spec.mass[:spec.n_nodes].sum() / (spec.outline.area * p.depth_um) / KGM3),
            note="cells_*: exact area fraction of every cell of a ring with its walls' continuous thicknesses "
                 "(area-weighted mean; largest deviation from its target, the mean of eq. 5 over the cell, "
                 "every cell); walls_max_rel_change_local_rule: largest |t / t0 - 1| against the local cells' rule "
                 "(graded_walls.py); walls_quantised: local-cell density of the quantised walls, wall-length weighted")

    def wall_length_max(self, spec):
        return float(spec.wall_len.max())

    def specimen_fields(self, cut, Lw):
        """The Specimen's fields of this cell shape: every wall's length and column, the lattice."""
        return dict(wall_len=Lw, graded=self.graded, wall_col=cut.cols)
