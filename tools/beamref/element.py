"""Linear 2D Timoshenko beam element (shear correction factor 1, as in Wittel et al.).

Degrees of freedom per node: (u_x, u_y, theta); element vector
d = (u_i, v_i, phi_i, u_j, v_j, phi_j). The stiffness is the standard one
(e.g. Przemieniecki, Theory of Matrix Structural Analysis, 1968), with
Phi = 12 E I / (G A L^2):

    K = [ EA/L   0          0                 -EA/L   0          0               ]
        [ 0      12c        6cL              0       -12c        6cL             ]
        [ 0      6cL        (4+Phi)cL^2      0       -6cL        (2-Phi)cL^2     ]
        [ ...symmetric...                                                       ]
    c = E I / (L^3 (1 + Phi))

K d is the vector of external nodal loads that hold the element in the
configuration d; the element exerts -K d on its nodes.
"""
import numpy as np


def section(w, depth=1.0):
    """Area and second moment of a rectangular wall w x depth (bending in the w direction)."""
    return w * depth, depth * w ** 3 / 12.0


def local_stiffness(E, G, A, I, L):
    """6x6 element stiffness in the beam's local frame (x along i -> j)."""
    Phi = 12.0 * E * I / (G * A * L * L)
    c = E * I / (L ** 3 * (1.0 + Phi))
    a = E * A / L
    K = np.zeros((6, 6))
    K[0, 0] = K[3, 3] = a
    K[0, 3] = K[3, 0] = -a
    kb = np.array([[12.0, 6.0 * L, -12.0, 6.0 * L],
                   [6.0 * L, (4.0 + Phi) * L * L, -6.0 * L, (2.0 - Phi) * L * L],
                   [-12.0, -6.0 * L, 12.0, -6.0 * L],
                   [6.0 * L, (2.0 - Phi) * L * L, -6.0 * L, (4.0 + Phi) * L * L]]) * c
    idx = [1, 2, 4, 5]
    K[np.ix_(idx, idx)] = kb
    return K


def rotation_matrix(cx, cy):
    """T with d_local = T d_global for a beam of direction (cx, cy)."""
    R = np.array([[cx, cy, 0.0], [-cy, cx, 0.0], [0.0, 0.0, 1.0]])
    T = np.zeros((6, 6))
    T[:3, :3] = R
    T[3:, 3:] = R
    return T


def global_stiffness(E, G, A, I, xi, xj):
    """6x6 stiffness in global coordinates for the beam from xi to xj."""
    d = np.asarray(xj, float) - np.asarray(xi, float)
    L = float(np.hypot(d[0], d[1]))
    T = rotation_matrix(d[0] / L, d[1] / L)
    return T.T @ local_stiffness(E, G, A, I, L) @ T


def global_stiffness_batch(E, G, t, depth, d):
    """(m, 6, 6) global stiffnesses of m beams with end-to-end vectors d (m, 2), thickness t
    and depth (A = t depth, I = depth t^3 / 12): global_stiffness for many beams at once."""
    m = len(d)
    E, G, t = (np.broadcast_to(np.asarray(v, float), (m,)) for v in (E, G, t))
    L = np.hypot(d[:, 0], d[:, 1])
    A, I = t * depth, depth * t ** 3 / 12.0
    Phi = 12.0 * E * I / (G * A * L * L)
    c = E * I / (L ** 3 * (1.0 + Phi))
    a = E * A / L
    K = np.zeros((m, 6, 6))
    K[:, 0, 0] = K[:, 3, 3] = a
    K[:, 0, 3] = K[:, 3, 0] = -a
    kb = np.array([[12.0 + 0 * L, 6.0 * L, -12.0 + 0 * L, 6.0 * L],
                   [6.0 * L, (4.0 + Phi) * L * L, -6.0 * L, (2.0 - Phi) * L * L],
                   [-12.0 + 0 * L, -6.0 * L, 12.0 + 0 * L, -6.0 * L],
                   [6.0 * L, (2.0 - Phi) * L * L, -6.0 * L, (4.0 + Phi) * L * L]]) * c
    idx = [1, 2, 4, 5]
    K[:, np.array(idx)[:, None], np.array(idx)[None, :]] = np.moveaxis(kb, -1, 0)
    cx, cy = d[:, 0] / L, d[:, 1] / L
    T = np.zeros((m, 6, 6))
    for o in (0, 3):
        T[:, o, o] = T[:, o + 1, o + 1] = cx
        T[:, o, o + 1] = cy
        T[:, o + 1, o] = -cy
        T[:, o + 2, o + 2] = 1.0
    return np.swapaxes(T, 1, 2) @ K @ T          # T^T K T (batched matmul: ~9x faster than einsum)


def assemble(pos, beams, props):
    """Global stiffness (3n x 3n) of a frame. ``beams`` (m,2) node indices;
    ``props`` one (E, G, A, I) tuple or a list of them per beam."""
    pos = np.asarray(pos, float)
    n = len(pos)
    K = np.zeros((3 * n, 3 * n))
    props = np.atleast_2d(np.asarray(props, float))
    if len(props) == 1:
        props = np.repeat(props, len(beams), axis=0)
    for k, (i, j) in enumerate(beams):
        E, G, A, I = props[k]
        Ke = global_stiffness(E, G, A, I, pos[i], pos[j])
        dofs = [3 * i, 3 * i + 1, 3 * i + 2, 3 * j, 3 * j + 1, 3 * j + 2]
        K[np.ix_(dofs, dofs)] += Ke
    return K


def solve_frame(K, loads, fixed):
    """Solve K d = loads with the DOFs in ``fixed`` set to zero. Returns (d, reactions)."""
    n = K.shape[0]
    free = np.setdiff1d(np.arange(n), np.asarray(fixed, int))
    d = np.zeros(n)
    d[free] = np.linalg.solve(K[np.ix_(free, free)], np.asarray(loads, float)[free])
    return d, K @ d - loads


def cantilever_tip(E, G, A, I, Ltot, P=0.0, M=0.0):
    """Closed-form Timoshenko cantilever (clamped at x = 0, shear factor 1) under a
    transverse tip load P and tip moment M: returns functions v(x), theta(x)."""
    def v(x):
        x = np.asarray(x, float)
        return (P / (E * I) * (Ltot * x ** 2 / 2.0 - x ** 3 / 6.0) + P * x / (G * A)
                + M * x ** 2 / (2.0 * E * I))

    def theta(x):
        x = np.asarray(x, float)
        return P / (E * I) * (Ltot * x - x ** 2 / 2.0) + M * x / (E * I)
    return v, theta
