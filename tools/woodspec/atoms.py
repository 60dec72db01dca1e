"""The data file's atoms and bonds from the cut, graded lattice: the lumped node masses,
the walls' orientation (balance_owners: LAMMPS' per-atom bond storage) and, for the
tension presets, the two loading points with their ties."""
from dataclasses import dataclass, field

import numpy as np

from .errors import SpecimenError
from .params import PRESETS


def lump_masses(mw, Lw, walls, n_nodes):
    """Half of every wall's mass mw and rotational inertia (rod of length Lw) to each end."""
    half = 0.5 * mw
    Iw = half * (0.5 * Lw) ** 2 / 3.0
    mass = np.bincount(walls[:, 0], half, n_nodes) + np.bincount(walls[:, 1], half, n_nodes)
    inertia = np.bincount(walls[:, 0], Iw, n_nodes) + np.bincount(walls[:, 1], Iw, n_nodes)
    return mass, inertia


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


@dataclass
class Atoms:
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


def attach_loading_points(p, outline, cell, pos, walls, mass, inertia, grading):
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
    atoms = Atoms(pos, np.ones(n_nodes, np.int64), mass, inertia, walls, walls, grading.k + 1, grading.type_w)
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


def node_box(pos, cell):
    """Non-periodic box: the atoms plus a margin of two cells."""
    m = 2.0 * cell
    return ((float(pos[:, 0].min() - m), float(pos[:, 0].max() + m)),
            (float(pos[:, 1].min() - m), float(pos[:, 1].max() + m)))
