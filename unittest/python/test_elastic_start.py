"""The static elastic start of the tension decks (-var protocol elastic:
tools/woodspec/elastic_start.py, examples/common/elastic_start.lmp) on a small notched RT
specimen with the examples' own deck.

* The linear solve against LAMMPS: the deck applies the unit-pull solution scaled to a
  small pre-load (criticality 0.01, well inside the linear range); the forces and torques
  LAMMPS' beams and grips (fix beam/grip) then leave on the free nodes vanish relative
  to the pull load (an unsolved or misassembled field leaves loads of the order of the
  pull load per node), the held loading point carries the pull load, and the pull load
  over the pre-load is the solver's stiffness.
* The drag offset: with it the beams' loads on the free nodes balance fix gear's drag
  of the quasi-static velocity field (the steady state of the pull), without it they
  do not.
* The deck path: pre-load to the default criticality target (0.7) within its tolerance,
  pulled on at vel from there; the load-displacement curve starts at the pre-load and
  the first wall breaks later; peak and displacement at the peak agree with the
  constant protocol (ramp from rest) to 1 % and 2 % (measured: +0.25 %, +1.07 %).
"""
import re
import sys

import numpy as np
import pytest
from conftest import MPIRUN, REPO
from test_pull_protocol import root, run as deck_run  # noqa: F401  (the deck runner, its fixture)

sys.path.insert(0, str(REPO / "tools"))
from woodspec.lammps_io import read_dump  # noqa: E402

HOOK = "write_dump all custom out/preload.dump id type fx fy tqz modify sort id\n"


def run(root, name, np_=1, **var):
    p, log, d = deck_run(root, name, files={"hookforces.lmp": HOOK}, np_=np_, **var)
    assert p.returncode == 0, (p.stdout + p.stderr)[-3000:]
    return p.stdout + log, d


def curve(d):
    return np.genfromtxt(d / "out" / "small_load_displacement.csv", delimiter=",", names=True)


def test_linear_solve_leaves_no_load_on_the_free_nodes(root):
    log, d = run(root, "elastic_linear", protocol="elastic", es_target=0.01, nsteps_max=250, hook_run="hookforces",
                 damp=0.0)                                 # no drag: no drag offset
    k = float(re.search(r"unit pull solved for \d+ atoms, stiffness (\S+) nN/um", log).group(1))
    m = re.findall(r"^WOODBEAM: elastic start: pre-load (\S+) um, criticality (\S+) .* load (\S+) nN$", log, re.M)
    s, c, load = map(float, m[-1])
    assert abs(c - 0.01) <= 0.01 * 0.01 + 1e-12 and 0.0 < s < 0.05, m
    f = read_dump(d / "out" / "preload.dump", last=True)
    typ = f.column("type")
    free = typ == 1
    fmax = np.abs(np.column_stack([f.column("fx"), f.column("fy")])[free]).max()
    assert fmax < 2e-3 * load, (fmax, load)
    # a torque over the longest wall (~25 um) is a force
    assert np.abs(f.column("tqz")[free]).max() / 25.0 < 2e-3 * load
    np.testing.assert_allclose(load / s, k, rtol=2e-3)
    ld = curve(d)
    np.testing.assert_allclose(ld["load_left_nN"][0], ld["load_nN"][0], rtol=2e-3)   # held = pulled


def test_drag_offset_balances_the_drag_of_the_pull(root):
    """With the drag offset the beams' loads on the nodes balance fix gear's drag of the
    quasi-static velocity field, gamma vel (ux, uy) per node (vel 1: the drag well above
    the corotational beams' nonlinear residual at this pre-load)."""
    gamma, vel = 10.0, 1.0
    log, d = run(root, "elastic_drag", protocol="elastic", es_target=0.03, nsteps_max=250, hook_run="hookforces",
                 damp=gamma, vel=vel)
    assert "criticality 0.03" in log or re.search(r"pre-loaded to .* \(criticality 0\.029", log), log[-2000:]
    f = read_dump(d / "out" / "preload.dump", last=True)
    free = f.column("type") == 1
    ids = f.column("id").astype(int)
    for col, name in (("fx", "ux"), ("fy", "uy")):
        u = np.zeros(ids.max() + 1)
        a = np.loadtxt(d / "out" / f"small_elastic_{name}.atom", skiprows=2)
        u[a[:, 0].astype(int)] = a[:, 1]
        drag = gamma * vel * u[ids][free]
        slope = np.dot(f.column(col)[free], drag) / np.dot(drag, drag)
        assert abs(slope - 1.0) < 0.03, (col, slope)      # measured 1.002, 1.011
    log0, d0 = run(root, "elastic_nodrag", protocol="elastic", es_target=0.03, nsteps_max=250,
                   hook_run="hookforces", damp=gamma, vel=vel, es_drag="no")
    f0 = read_dump(d0 / "out" / "preload.dump", last=True)
    assert np.abs(f0.column("fx")[free]).max() < 0.3 * np.abs(f.column("fx")[free]).max()


def test_deck_preloads_to_the_target_and_pulls_to_failure(root):
    log, d = run(root, "elastic", protocol="elastic")
    m = re.search(r"^WOODBEAM: elastic start: pre-loaded to (\S+) um \(criticality (\S+), target (\S+)\)", log, re.M)
    s, c, target = map(float, m.groups())
    assert target == 0.7 and abs(c - target) <= 0.01 * target, m.group(0)
    v = [float(x) for x in re.findall(r"^velocity right set ([-+.eE0-9]+) 0\.0 0\.0$", log, re.M)]
    assert v and all(x == 0.1 for x in v)                  # no ramp
    ld = curve(d)
    np.testing.assert_allclose(ld["disp_um"][0], s, rtol=2e-5)      # (printed to 5 digits)
    # the displacement counts the pre-load
    assert ld["ruptures"][0] + ld["peels"][0] == 0 and ld["ruptures"][-1] > 0
    ref = curve(run(root, "elastic_constant_ref", protocol="constant")[1])
    i, j = np.argmax(ld["load_nN"]), np.argmax(ref["load_nN"])
    np.testing.assert_allclose(ld["load_nN"][i], ref["load_nN"][j], rtol=0.01)
    # the displacement at the peak to 2 %: the constant pull itself is 1.7-3.5 % off the
    # slow reference at the default size (bench/README.md)
    np.testing.assert_allclose(ld["disp_um"][i], ref["disp_um"][j], rtol=0.02)
    assert len(ld) < 0.3 * len(ref)                        # the elastic ramp skipped



@pytest.mark.skipif(MPIRUN is None, reason="no mpirun")
def test_elastic_start_is_decomposition_independent(root):
    """The elastic start on 2 ranks (solve on rank 0, atomfiles read by all, run 0 search):
    the same pre-load, curve and broken walls as on 1 rank, to round-off (1e-8 of the peak)."""
    runs = [run(root, f"elastic_np{n}", np_=n, protocol="elastic") for n in (1, 2)]
    pre = [re.search(r"^WOODBEAM: elastic start: pre-loaded to (\S+) um", log, re.M).group(1) for log, _ in runs]
    assert pre[0] == pre[1]
    a, b = (curve(d) for _, d in runs)
    assert len(a) == len(b)
    np.testing.assert_allclose(b["load_nN"], a["load_nN"], rtol=0, atol=1e-8 * a["load_nN"].max())
    assert (a["ruptures"] == b["ruptures"]).all() and (a["peels"] == b["peels"]).all()


def grid_frame(nx, ny, seed=3):
    """A perturbed square grid of beams (right and up neighbours) and its stiffness, with
    the 3 unknowns of node 0 held (SPD), for the solver tests."""
    from beamref.frame import _global_stiffness_many
    rng = np.random.default_rng(seed)
    ix, iy = np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij")
    pos = np.column_stack([ix.ravel(), 0.7 * iy.ravel()]) + 0.2 * rng.random((nx * ny, 2))
    idx = np.arange(nx * ny).reshape(nx, ny)
    i = np.concatenate([idx[:-1].ravel(), idx[:, :-1].ravel()])
    j = np.concatenate([idx[1:].ravel(), idx[:, 1:].ravel()])
    ke = _global_stiffness_many(1.0e4, 5.0e3, 0.05 + 0.1 * rng.random(len(i)), 1.0, pos[j] - pos[i])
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
    from woodspec.elastic_start import spd_solver
    from woodspec.nested_dissection import dof_order, node_order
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
    from woodspec.nested_dissection import node_order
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
    from woodspec.elastic_start import spd_solver
    from woodspec.nested_dissection import dof_order, node_order
    import scipy.sparse as sp
    pos, i, j, K, free = grid_frame(6, 5)
    n = K.shape[0]
    Kx = sp.block_diag([K, sp.csr_matrix((3, 3))]).tocsr()          # one more, loose node
    posx = np.vstack([pos, [[10.0, 10.0]]])
    freex = np.concatenate([free, [n, n + 1, n + 2]])
    with pytest.raises((ValueError, RuntimeError)):
        spd_solver(Kx, freex, dof_order(node_order(posx, i, j)))(np.ones(len(freex)))
