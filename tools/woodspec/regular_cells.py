"""The regular cell shape (``--cell-shape regular``, the paper's simplification): one
hexagonal cell (lattice.HexLattice) everywhere, only the wall thickness follows the ring.

One of the two cell-geometry strategies of the pipeline (specimen.build; the other is
graded_cells.GradedCells), with the same methods: the lattice window of a rotated patch,
the periodic patch, the walls' thickness rule and masses, and the sidecar's lattice and
density sections.
"""
import math

import numpy as np

from .cutting import Patch
from .errors import SpecimenError
from .lattice import FRAME, HexLattice, WALL_H
from .outline import Outline
from .params import KGM3


class RegularCells:
    """The regular lattice of resolved Params p with the ring function ``ring``."""
    def __init__(self, p, ring):
        self.p, self.ring = p, ring
        self.lattice = HexLattice.from_cell_size(p.cell_size_um, p.h_over_l, p.theta_deg)
        lat = self.lattice
        self.cell = max(lat.cell_size_t, lat.a1)     # largest cell extent: tie border, box margin
        self.ring_width = p.ring_width_mm * 1e3

    def lattice_window(self, outline, beta, lc):
        """Whole lattice periods covering the outline corners lc (lattice frame, origin at
        the outline centre): (lattice positions, walls, kinds, columns None, periods, keep None)."""
        lat = self.lattice
        i0 = math.floor(lc[:, 0].min() / lat.a1) - 1
        i1 = math.ceil(lc[:, 0].max() / lat.a1) + 1
        j0 = math.floor(lc[:, 1].min() / lat.a2) - 1
        j1 = math.ceil(lc[:, 1].max() / lat.a2) + 1
        lpos, walls, kind = lat.patch(i0, i1, j0, j1)
        return lpos, walls, kind, None, (int(i1 - i0), int(j1 - j0)), None

    def periodic_patch(self):
        """Whole lattice periods in a periodic box; R along x (beta 0) or along y (beta 90);
        the ring width adjusted to whole rings in the box."""
        p, lat, cell = self.p, self.lattice, self.cell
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
        return Patch(Outline(L, W), gpos, walls, kind, np.ones(len(gpos), bool), np.ones(len(walls), bool),
                     ring_w_eff, ((0.0, L), (0.0, W)), (int(n1), int(n2)), notes)

    def wall_thickness(self, cut, rho):
        """Eq. 6 of the walls at the eq. 5 densities rho, and that of the ring's extremes."""
        p, lat = self.p, self.lattice
        w = lat.thickness(rho / p.rho_c)
        rlo, rhi = self.ring.extremes()
        return w, (float(lat.thickness(rlo / p.rho_c)), float(lat.thickness(rhi / p.rho_c)))

    def wall_masses(self, cut, wq):
        """Mass (pg) and length (um) of every wall with quantised thickness wq."""
        p, lat, kind = self.p, self.lattice, cut.kind
        Lw = np.where(kind == WALL_H, lat.h, lat.l)
        rho_c = p.rho_c * KGM3
        if p.mass_model == "wall":
            mw = rho_c * wq * Lw * p.depth_um
        else:
            mw = rho_c * lat.relative_density(wq) * Lw * lat.cell_area / lat.wall_length_per_cell * p.depth_um
        return mw, Lw

    def lattice_summary(self, periods):
        """The sidecar's lattice section."""
        p, lat = self.p, self.lattice
        return dict(h_um=lat.h, l_um=lat.l, theta_deg=p.theta_deg, h_over_l=p.h_over_l,
                    cell_size_um=lat.cell_size_t, cell_extent_R_um=lat.a1,
                    cell_area_um2=lat.cell_area, period_um=[lat.a1, lat.a2],
                    overlap_coeff_K=lat.overlap_coeff, periods=periods,
                    beta_deg=p.beta_deg, frame=FRAME)

    def density_summary(self, spec):
        """The sidecar's density section."""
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

    def wall_length_max(self, spec):
        return max(self.lattice.h, self.lattice.l)

    def specimen_fields(self, cut, Lw):
        """The Specimen's fields of this cell shape: none (its walls have two lengths)."""
        return {}
