"""Exact linear homogenisation of an arbitrary periodic 2D Timoshenko beam frame.

The generalisation of :mod:`beamref.honeycomb` to any periodic network (any number of
nodes, walls of their own lengths and thicknesses): displacements are affine plus
periodic, u(X) = H X + w(node), node rotations are free periodic unknowns,
H = [[e11, g12/2], [g12/2, e22]] (Voigt e = (e11, e22, g12)). A beam runs from node i
at X_i to the periodic image of node j at X_j + shift. Eliminating the fluctuations
(w of node 0 fixed removes the translations) by the Schur complement gives the exact
effective stiffness C = (K_ee - K_qe^T K_qq^-1 K_qe) / (area x depth). Sparse, so a
whole periodic specimen (thousands of nodes) is solved directly.
"""
import numpy as np

from .element import global_stiffness_batch


def _strain_rows(X):
    """(m, 2, 3): H X = B e for positions X (m, 2)."""
    B = np.zeros((len(X), 2, 3))
    B[:, 0, 0] = X[:, 0]
    B[:, 0, 2] = 0.5 * X[:, 1]
    B[:, 1, 1] = X[:, 1]
    B[:, 1, 2] = 0.5 * X[:, 0]
    return B


def periodic_frame_stiffness(pos, beams, shift, t, area, E=1.0, G=None, depth=1.0):
    """Effective 3x3 Voigt stiffness (stress = C e) of a periodic beam frame.

    ``pos`` (n, 2) node positions; ``beams`` (m, 2) node indices (i, j); ``shift``
    (m, 2): the beam ends at pos[j] + shift (the periodic image); ``t`` wall thickness
    (scalar or (m,)); ``area`` the area of the periodic cell; E, G scalars or (m,)
    (G default E/2)."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.linalg import splu
    pos = np.asarray(pos, float)
    beams = np.asarray(beams, np.int64)
    n, m = len(pos), len(beams)
    G = 0.5 * np.asarray(E, float) if G is None else G
    xi = pos[beams[:, 0]]
    xj = pos[beams[:, 1]] + np.asarray(shift, float)
    Ke = global_stiffness_batch(E, G, t, depth, xj - xi)
    # z = (w_x, w_y, phi per node, e11, e22, g12); element dofs = Pm z
    Pm = np.zeros((m, 6, 9))
    Pm[:, :, :6] = np.eye(6)
    Pm[:, 0:2, 6:9] = _strain_rows(xi)
    Pm[:, 3:5, 6:9] = _strain_rows(xj)
    Kf = np.swapaxes(Pm, 1, 2) @ Ke @ Pm                  # (m, 9, 9)
    N = 3 * n
    dof = np.concatenate([3 * beams[:, :1] + np.arange(3), 3 * beams[:, 1:] + np.arange(3),
                          np.broadcast_to(N + np.arange(3), (m, 3))], axis=1)
    rows = np.broadcast_to(dof[:, :, None], (m, 9, 9)).ravel()
    cols = np.broadcast_to(dof[:, None, :], (m, 9, 9)).ravel()
    K = coo_matrix((Kf.ravel(), (rows, cols)), shape=(N + 3, N + 3)).tocsc()
    q = np.arange(2, N)                                    # w of node 0 fixed
    e = np.arange(N, N + 3)
    Kqq = K[q][:, q].tocsc()
    Kqe = K[q][:, e].toarray()
    Kee = K[e][:, e].toarray()
    X = splu(Kqq).solve(Kqe)
    C = Kee - Kqe.T @ X
    return 0.5 * (C + C.T) / (area * depth)


def specimen_stiffness(spec, thickness="quantised"):
    """Exact periodic-frame stiffness of a periodic woodspec specimen (its walls only;
    thickness 'quantised' = the bond types' values as written to the data file,
    'continuous' = the eq. 5/6 value of every wall). Lattice frame of the data file:
    global x, y."""
    if not spec.periodic:
        raise ValueError("specimen_stiffness needs a periodic specimen")
    (xlo, xhi), (ylo, yhi) = spec.box
    Lx, Ly = xhi - xlo, yhi - ylo
    w = spec.bonds[:spec.n_walls]
    pos = spec.pos[:spec.n_nodes]
    d = pos[w[:, 1]] - pos[w[:, 0]]
    img = -np.stack([Lx * np.round(d[:, 0] / Lx), Ly * np.round(d[:, 1] / Ly)], axis=1)
    t = spec.wall_wq if thickness == "quantised" else spec.wall_w
    p = spec.params
    return periodic_frame_stiffness(pos, w, img, t, Lx * Ly, E=p.Ec, G=p.Gc, depth=p.depth_um)
