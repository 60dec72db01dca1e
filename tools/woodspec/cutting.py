"""The pipeline's first stages: a patch of the lattice laid over the specimen outline
(the cell-geometry strategy, regular_cells or graded_cells, gives the lattice) and its
cut to the outline (prune: no dangling walls, one connected piece)."""
from dataclasses import dataclass
import math

import numpy as np

from .errors import SpecimenError
from .lattice import rotation
from .outline import Outline


@dataclass
class Patch:
    """Lattice nodes and walls in the global frame (um) and what the outline keeps."""
    outline: Outline
    pos: np.ndarray
    walls: np.ndarray
    kind: np.ndarray
    node_ok: np.ndarray
    wall_ok: np.ndarray
    ring_width: float          # effective ring width (um; ring-periodic in a periodic box)
    box: tuple                 # None: around the atoms (atoms.node_box)
    periods: tuple             # lattice periods of the patch along (a1, a2)
    notes: list
    cols: np.ndarray = None    # graded cells: the column of every wall (graded.GradedLattice.patch)

    def drop_lattice(self):
        """Free the patch's arrays once it is cut (a large specimen's patch is its largest part)."""
        self.pos = self.walls = self.kind = self.node_ok = self.wall_ok = self.cols = None


@dataclass
class CutLattice:
    """The nodes and walls that the outline keeps, renumbered."""
    pos: np.ndarray            # (n_nodes, 2) um
    walls: np.ndarray          # (n_walls, 2) node indices
    kind: np.ndarray           # WALL_H / WALL_L
    cols: np.ndarray = None    # graded cells: the column of every wall


def specimen_outline(p):
    """The Outline of resolved Params p (um)."""
    nd = (p.notch_depth_mm or 0.0) * 1e3
    nw = (p.notch_width_mm or 0.0) * 1e3
    return Outline(p.length_mm * 1e3, p.width_mm * 1e3, nd, nw if nd > 0 else 0.0, p.notch_shape)


def rotated_patch(p, cells):
    """The lattice of ``cells`` rotated by beta about the specimen centre, covering the
    outline, and the nodes and walls inside it."""
    outline = specimen_outline(p)
    beta = math.radians(p.beta_deg)
    L, W = outline.L, outline.W
    C = outline.center
    Rm = rotation(beta)
    corners = np.array([[0, 0], [L, 0], [L, W], [0, W]], float) - C
    # corners @ Rm: the row-vector form of R^T (global -> lattice)
    lpos, walls, kind, cols, periods, keep = cells.lattice_window(outline, beta, corners @ Rm)
    gpos = lpos @ Rm.T + C
    del lpos
    node_ok = outline.inside(gpos)
    if keep is not None:
        node_ok &= keep
    # a wall must not cross the notch slot (possible for slots narrower than a
    # wall); the rectangle is convex, so walls with both nodes inside are inside it
    wall_ok = np.ones(len(walls), bool)
    if outline.notch_depth > 0:
        wall_ok = ~outline.segment_hits_notch(gpos[walls[:, 0]], gpos[walls[:, 1]])
    return Patch(outline, gpos, walls, kind, node_ok, wall_ok, cells.ring_width, None, periods, [], cols)


def prune(n, walls, node_ok, wall_ok):
    """Remove walls with a removed node, then iteratively dangling nodes (<= 1 wall),
    then keep the largest connected component.  Returns (node_mask, wall_mask)."""
    # scipy when a specimen is cut: `import woodspec` stays light for the file readers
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


def cut_to_outline(patch):
    """Prune the patch (see prune) and renumber its nodes."""
    n_alive, w_alive = prune(len(patch.pos), patch.walls, patch.node_ok, patch.wall_ok)
    if n_alive.sum() < 4:
        raise SpecimenError("no lattice left after cutting (specimen too small?)")
    newid = np.cumsum(n_alive) - 1
    cols = None if patch.cols is None else patch.cols[w_alive]
    return CutLattice(patch.pos[n_alive], newid[patch.walls[w_alive]], patch.kind[w_alive], cols)
