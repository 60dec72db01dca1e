"""The Python sparse solver of tools/beamref/linear_pull.py (nested dissection order,
SuperLU without pivoting, one refinement step), kept as an independent reference of the
package's static solves (bench/bench_elastic_solve.py; the decks load through fix
beam/load): against scipy's default solver within the perturbation bound of the two
backward-stable solutions, the dissection's top separator, and a singular stiffness.
"""
import numpy as np
import pytest
from conftest import REPO  # noqa: F401  (puts tools/ on sys.path)


def grid_frame(nx, ny, seed=3):
    """A perturbed square grid of beams (right and up neighbours) and its stiffness, with
    the 3 unknowns of node 0 held (SPD), for the solver tests."""
    from beamref.element import global_stiffness_batch
    rng = np.random.default_rng(seed)
    ix, iy = np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij")
    pos = np.column_stack([ix.ravel(), 0.7 * iy.ravel()]) + 0.2 * rng.random((nx * ny, 2))
    idx = np.arange(nx * ny).reshape(nx, ny)
    i = np.concatenate([idx[:-1].ravel(), idx[:, :-1].ravel()])
    j = np.concatenate([idx[1:].ravel(), idx[:, 1:].ravel()])
    ke = global_stiffness_batch(1.0e4, 5.0e3, 0.05 + 0.1 * rng.random(len(i)), 1.0, pos[j] - pos[i])
    dof = np.concatenate([3 * i[:, None] + np.arange(3), 3 * j[:, None] + np.arange(3)], axis=1)
    n = 3 * len(pos)
    import scipy.sparse as sp
    K = sp.csr_matrix((ke.ravel(), (np.repeat(dof, 6, axis=1).ravel(), np.tile(dof, (1, 6)).ravel())), shape=(n, n))
    return pos, i, j, K, np.arange(3, n)


def test_nested_dissection_solve_matches_superlu_default():
    """The elastic start's solver (nested dissection order, SuperLU without pivoting,
    one refinement step) against scipy's spsolve (SuperLU, COLAMD, partial pivoting).
    Both are backward stable: each one's normwise backward error
    eta = |b - A x| / (|A| |x| + |b|) (max norms) is a small multiple of the unit
    round-off. Two solutions with backward errors eta1, eta2 then differ by at most
    kappa (eta1 + eta2) / (1 - kappa eta) relative to |x| (first-order perturbation
    bound, kappa = the max-norm condition number of A, computed here: ~2.6e9), whatever
    the CPU's rounding; a factor with fewer entries than COLAMD's."""
    import scipy.sparse.linalg as spla
    from beamref.linear_pull import spd_solver
    from beamref.nested_dissection import dof_order, node_order
    pos, i, j, K, free = grid_frame(40, 30)
    order = node_order(pos, i, j)
    assert np.array_equal(np.sort(order), np.arange(len(pos)))
    b = np.random.default_rng(1).standard_normal(len(free))
    solve = spd_solver(K, free, dof_order(order))
    x = solve(b)
    assert not solve(np.zeros_like(b)).any()                # no load (no drag): no offset
    A = K[free][:, free].tocsc()
    ref = spla.spsolve(A, b)
    dense = A.toarray()
    anorm = np.abs(dense).sum(axis=1).max()
    kappa = anorm * np.abs(np.linalg.inv(dense)).sum(axis=1).max()
    eta = [np.abs(b - A @ y).max() / (anorm * np.abs(y).max() + np.abs(b).max()) for y in (x, ref)]
    eps = np.finfo(float).eps
    assert max(eta) <= 100 * eps, eta                       # both backward stable
    bound = kappa * sum(eta) / (1.0 - kappa * max(eta))
    assert 1e8 < kappa < 1e11 and bound < 1e-4, (kappa, bound)  # a well-posed comparison
    assert np.abs(x - ref).max() <= bound * np.abs(ref).max(), (np.abs(x - ref).max() / np.abs(ref).max(), bound)
    pos_in_free = np.full(K.shape[0], -1)
    pos_in_free[free] = np.arange(len(free))
    p = pos_in_free[dof_order(order)]
    p = p[p >= 0]
    nd = spla.splu(A[p][:, p].tocsc(), permc_spec="NATURAL", diag_pivot_thresh=0.0,
                   options=dict(SymmetricMode=True))
    colamd = spla.splu(A)
    assert nd.L.nnz + nd.U.nnz < 0.8 * (colamd.L.nnz + colamd.U.nnz)


def test_nested_dissection_separates_the_halves():
    """The top level of the dissection: the nodes ordered before the last separator split
    into two halves with no beam between them (each half ordered contiguously)."""
    from beamref.nested_dissection import node_order
    pos, i, j, K, free = grid_frame(40, 30)
    rank = np.empty(len(pos), np.int64)
    rank[node_order(pos, i, j)] = np.arange(len(pos))
    # top cut: along x (the longer extent) at the median: the lower 20 of the 40 grid
    # columns first, then the upper ones but the first, then that column (30 nodes, the
    # separator: the upper nodes with a beam to the lower half)
    lower = rank < len(pos) // 2
    assert np.array_equal(np.sort(np.flatnonzero(lower)), np.arange(20 * 30))
    upper_body = ~lower & (rank < len(pos) - 30)
    assert np.array_equal(np.sort(np.flatnonzero(rank >= len(pos) - 30)), np.arange(20 * 30, 21 * 30))
    assert not np.any((lower[i] & upper_body[j]) | (lower[j] & upper_body[i]))


def test_solver_rejects_a_singular_stiffness():
    """A node without any support or beam makes the stiffness singular: a clear error."""
    from beamref.linear_pull import spd_solver
    from beamref.nested_dissection import dof_order, node_order
    import scipy.sparse as sp
    pos, i, j, K, free = grid_frame(6, 5)
    n = K.shape[0]
    Kx = sp.block_diag([K, sp.csr_matrix((3, 3))]).tocsr()          # one more, loose node
    posx = np.vstack([pos, [[10.0, 10.0]]])
    freex = np.concatenate([free, [n, n + 1, n + 2]])
    with pytest.raises((ValueError, RuntimeError)):
        spd_solver(Kx, freex, dof_order(node_order(posx, i, j)))(np.ones(len(freex)))
