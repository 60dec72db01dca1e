"""The specimen pipeline (Wittel et al., section 3(d)): a lattice patch over the outline,
cut to it, ring-graded walls quantised into bond types, lumped masses, the loading points
and the sidecar's summary. The cell geometry is a strategy: regular_cells.RegularCells
(one cell shape) or graded_cells.GradedCells (the radial size follows the ring); every
other stage is the same for both.

Internal units: micrometre, picogram, microsecond (LAMMPS ``units micro``).
"""
from dataclasses import dataclass, field
import math

import numpy as np

from .atoms import attach_loading_points, lump_masses, node_box
from .cutting import cut_to_outline, rotated_patch
from .graded_cells import GradedCells
from .grading import grade
from .lattice import HexLattice, WALL_H
from .outline import Outline
from .params import Params
from .regular_cells import RegularCells
from .rings import RingFunction
from .summary import summary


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
    wall_col: np.ndarray = None    # graded cell shape: the column of every wall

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


def build(params):
    """Build the specimen for ``params`` (a :class:`Params`; resolved here)."""
    p = params.resolved()
    ring = RingFunction(p.rho_min, p.ring_a, p.ring_b, p.ring_c)
    cells = GradedCells(p, ring) if p.graded else RegularCells(p, ring)
    patch = cells.periodic_patch() if p.periodic else rotated_patch(p, cells)
    cut = cut_to_outline(patch)
    patch.drop_lattice()
    grading = grade(p, cells, ring, patch, cut)
    mw, Lw = cells.wall_masses(cut, grading.wq)
    mass, inertia = lump_masses(mw, Lw, cut.walls, len(cut.pos))
    atoms = attach_loading_points(p, patch.outline, cells.cell, cut.pos, cut.walls, mass, inertia, grading)
    box = patch.box if patch.box is not None else node_box(atoms.pos, cells.cell)
    spec = Specimen(params=p, lattice=cells.lattice, ring=ring, pos=atoms.pos, atype=atoms.atype, mass=atoms.mass,
                    inertia=atoms.inertia, bonds=atoms.bonds, btype=atoms.btype, n_nodes=len(cut.pos),
                    n_walls=len(cut.walls), wall_kind=cut.kind, wall_x=grading.x, wall_rho=grading.rho,
                    wall_w=grading.w, wall_wq=grading.wq, type_w=atoms.type_w, box=box,
                    periodic=p.periodic, outline=patch.outline, lp_ids=atoms.lp_ids, molecule=atoms.molecule,
                    **cells.specimen_fields(cut, Lw))
    spec.meta = summary(spec, cells, patch, grading, atoms)
    return spec
