"""Linear elastic solve of a woodspec tension specimen for a unit pull: an independent
reference of fix beam/load's static solves (the package's decks load through that fix;
unittest/python/test_beam_load.py, bench/bench_elastic_solve.py).

The specimen is given as read by woodspec.lammps_io.read_data (its data file) and its
JSON sidecar (a dict). Its beams (the data file's bonds, bond_style timoshenko
coefficients E, w, depth, G: A = w depth, I = depth w^3 / 12) and, for ``--grips fix``,
the ties of fix beam/grip (molecule 2 / 3 to the left / right loading point, the section
of the tie bond types of the JSON sidecar) are assembled with the linear 2D Timoshenko
element (element.global_stiffness_batch; the small-displacement limit of the corotational
bond). Boundary conditions of tension.lmp: the left loading point held in x, y, the
right one moved by 1 in x with y held, both free to rotate; every node free in the
plane. The result is per atom (ux, uy, theta) per unit pull displacement. The sparse
solve is SuperLU in a nested dissection order without pivoting (spd_solver).
"""
import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from .element import global_stiffness_batch
from .nested_dissection import dof_order, node_order


def beams(data, meta):
    """(i, j, E, G, w, depth) arrays of atom indices (rows of data['atoms']) of every
    beam: the bonds, and for grips fix the ties of each border node to its loading point."""
    at = data["atoms"]
    row = np.full(int(at[:, 0].max()) + 1, -1, dtype=np.int64)
    row[at[:, 0].astype(np.int64)] = np.arange(len(at))
    bc = data["bond_coeffs"]
    coeff = np.full((int(bc[:, 0].max()) + 1, bc.shape[1] - 1), np.nan)
    coeff[bc[:, 0].astype(np.int64)] = bc[:, 1:]
    b = data.get("bonds", np.zeros((0, 4), np.int64))
    i, j, types = row[b[:, 2]], row[b[:, 3]], [b[:, 1]]
    lp = meta["loading_points"]
    ties = lp.get("ties", {})
    if ties.get("grips") == "fix":
        bt = meta["bond_types"]
        mol = at[:, 1].astype(np.int64)
        for side, t in (("left", bt["tie_left"]), ("right", bt["tie_right"])):
            nodes = np.flatnonzero(mol == ties[f"molecule_{side}"])
            i = np.concatenate([i, nodes])
            j = np.concatenate([j, np.full(len(nodes), row[lp[f"{side}_id"]])])
            types.append(np.full(len(nodes), t))
    c = coeff[np.concatenate(types).astype(np.int64)]
    if np.isnan(c).any():
        raise ValueError("a beam of a bond type without Bond Coeffs")
    G = c[:, 3] if c.shape[1] > 3 else 0.5 * c[:, 0]
    return i, j, c[:, 0], G, c[:, 1], c[:, 2]


def stiffness(data, meta, bm=None):
    """Global sparse stiffness (3n x 3n, DOFs x, y, theta per atom row) of the beams
    ``bm`` (default: beams(data, meta))."""
    pos = data["atoms"][:, 5:7]
    i, j, E, G, w, depth = beams(data, meta) if bm is None else bm
    Ke = global_stiffness_batch(E, G, w, depth, pos[j] - pos[i])
    dof = np.concatenate([3 * i[:, None] + np.arange(3), 3 * j[:, None] + np.arange(3)], axis=1)
    rows = np.repeat(dof, 6, axis=1).ravel()
    cols = np.tile(dof, (1, 6)).ravel()
    n = 3 * len(pos)
    return sp.csr_matrix((Ke.ravel(), (rows, cols)), shape=(n, n))


def spd_solver(K, free, order, rtol=1e-12):
    """x = solve(b) for K[free][:, free] x = b (symmetric positive definite), factorised
    once in the elimination ``order`` (of all unknowns; the fixed ones are skipped):
    SuperLU without pivoting (an SPD matrix needs none) in that order as given, plus one
    step of iterative refinement. The normwise backward error
    |b - A x| / (|A| |x| + |b|) (max norms) of the result must be <= ``rtol``: round-off
    leaves ~1e-16; a matrix that is not SPD (no pivoting) leaves far more, and raises."""
    pos = np.full(K.shape[0], -1)
    pos[free] = np.arange(len(free))
    p = pos[order]
    p = p[p >= 0]
    A = K[free[p]][:, free[p]].tocsc()
    lu = spla.splu(A, permc_spec="NATURAL", diag_pivot_thresh=0.0, relax=3, panel_size=20,
                   options=dict(SymmetricMode=True))

    anorm = abs(A).sum(axis=1).max()

    def solve(b):
        bp = b[p]
        y = lu.solve(bp)
        y += lu.solve(bp - A @ y)
        r = np.abs(bp - A @ y).max()
        scale = anorm * np.abs(y).max() + np.abs(bp).max()
        eta = r / scale if scale > 0.0 else (0.0 if r == 0.0 else np.inf)     # b = 0: x = 0
        if not eta <= rtol:
            raise ValueError(f"elastic solve: backward error {eta:.3g} > {rtol:g} "
                             "(the stiffness is singular or not positive definite)")
        x = np.empty(len(free))
        x[p] = y
        return x
    return solve


def unit_pull(data, meta, damp=(0.0, 0.0)):
    """Per atom row (ux, uy, theta) for a unit pull of the right loading point; the
    offset of a steady pull at unit velocity under fix gear's drag on the lattice nodes
    (atom type 1; force -damp[0] v, torque -damp[1] omega, with v, omega = the unit field:
    the static response to that load with the supports held); and the pull force (the
    reaction on the right loading point, x) per unit displacement and per unit velocity."""
    bm = beams(data, meta)
    K = stiffness(data, meta, bm)
    at = data["atoms"]
    lp = meta["loading_points"]
    rid = {int(a): r for r, a in enumerate(at[:, 0])}
    left, right = rid[lp["left_id"]], rid[lp["right_id"]]
    n = K.shape[0]
    fixed = np.array([3 * left, 3 * left + 1, 3 * right, 3 * right + 1])
    u = np.zeros(n)
    u[3 * right] = 1.0
    free = np.setdiff1d(np.arange(n), fixed)
    deg = np.asarray(abs(K).sum(axis=1)).ravel()
    if np.any(deg[free] == 0.0):
        raise ValueError("atoms without beams: the stiffness is singular")
    solve = spd_solver(K, free, dof_order(node_order(at[:, 5:7], bm[0], bm[1])))
    u[free] = solve(-K[free] @ u)
    drag = -(u.reshape(-1, 3) * np.array([damp[0], damp[0], damp[1]])) * (at[:, 2] == 1)[:, None]
    d = np.zeros(n)
    d[free] = solve(drag.ravel()[free])
    return u.reshape(-1, 3), d.reshape(-1, 3), float((K @ u)[3 * right]), float((K @ d)[3 * right])
