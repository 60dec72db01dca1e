"""Fill-reducing elimination order of a 2D beam lattice: geometric nested dissection.

SuperLU's default column order (COLAMD) fills the factor of a lattice's stiffness with
about twice the entries of a nested dissection, and its minimum-degree order of A + A^T
takes minutes on 10^5 unknowns. The lattice's node positions give a nested dissection
directly: every piece of nodes is halved at the median of its longer extent; the nodes
of the upper half with a beam to the lower half form the piece's separator, ordered
after both halves (which then share no beam). Vectorised level by level, no Python loop
over pieces. Hubs (nodes with more than ``hub`` beams: the loading points with their
grip ties) would join every separator; they are ordered last.
"""
import numpy as np


def _longer_axis(pos, piece, npiece):
    """Per node the axis (0 x, 1 y) of the longer extent of its piece."""
    ext = np.empty((npiece, 2))
    for d in range(2):
        o = np.lexsort((pos[:, d], piece))
        ps = piece[o]
        first = np.r_[True, ps[1:] != ps[:-1]]
        last = np.r_[ps[1:] != ps[:-1], True]
        ext[ps[first], d] = pos[o[last], d] - pos[o[first], d]
    return np.argmax(ext, axis=1)[piece]


def _upper_half(pos, piece):
    """Per node: in the upper half (by rank along its piece's longer axis) of its piece;
    and the size of its piece."""
    npiece = int(piece.max()) + 1
    c = pos[np.arange(len(pos)), _longer_axis(pos, piece, npiece)]
    o = np.lexsort((c, piece))
    cnt = np.bincount(piece, minlength=npiece)
    start = np.cumsum(cnt) - cnt
    rank = np.empty(len(pos), np.int64)
    rank[o] = np.arange(len(pos)) - start[piece[o]]
    return rank >= cnt[piece] // 2, cnt[piece]


def node_order(pos, i, j, leaf=8, hub=16):
    """Elimination order (a permutation of the rows of ``pos`` (n, 2)) of the graph with
    edges (i[k], j[k]): nested dissection down to pieces of at most ``leaf`` nodes."""
    n = len(pos)
    deg = np.bincount(i, minlength=n) + np.bincount(j, minlength=n)
    active = deg <= hub
    keep = active[i] & active[j]
    i, j = i[keep], j[keep]
    piece = np.zeros(n, np.int64)
    # the order key: one base-3 digit per level, 0 lower half, 1 upper half, 2 separator
    # (a node that left the dissection gets 0 on the later levels: it precedes nothing)
    key = np.zeros(n, np.int64)
    live = active.copy()
    while live.any():
        if key.max() >= 3 ** 38:
            raise ValueError("nested dissection: pieces do not shrink (coincident nodes?)")
        nodes = np.flatnonzero(live)
        upper, size = _upper_half(pos[nodes], piece[nodes])
        side = np.zeros(n, np.int64)
        side[nodes] = np.where(size > leaf, upper, 0)
        cut = live[i] & live[j] & (piece[i] == piece[j]) & (side[i] != side[j])
        sep = np.zeros(n, bool)
        sep[np.where(side[i[cut]] == 1, i[cut], j[cut])] = True
        key *= 3
        key[nodes] += np.where(sep[nodes], 2, side[nodes])
        piece[nodes] = 2 * piece[nodes] + side[nodes]
        live[nodes] = ~sep[nodes] & (size > leaf)
    order = np.argsort(key, kind="stable")
    return np.concatenate([order[active[order]], np.flatnonzero(~active)])


def dof_order(node_order, ndof=3):
    """The order of the unknowns (ndof per node, node-major) for a node order."""
    return (ndof * np.asarray(node_order)[:, None] + np.arange(ndof)).ravel()
