"""bond_style timoshenko: the per-rank beam batch follows every change of LAMMPS' bond list.

The style copies the bond list into arrays (src/WOODBEAM/beam_batch.h) and reuses them
until LAMMPS rebuilds the list. Each case changes what the copy holds and checks the
loads against an independent evaluation:

* new coefficients between runs (Neighbor::init() restarts LAMMPS' build counter):
  all loads scale with E exactly (1e-12);
* beams deleted between runs (delete_bonds ... remove): the remaining loads equal those
  of a fresh instance built from a data file without those beams (1e-12);
* atoms reordered during a run (atom_modify sort every 10 steps: the bond list and the
  atom indices change at each sort): the trajectory equals the unsorted one to round-off;
* large rotations mixed with small ones in one lattice (the exact atan2 path for some
  beams of a batch, the series for the others): the bond energy equals an independent
  numpy evaluation with arctan2 (1e-11), and the loads balance (force and moment).
"""
import numpy as np

import beamlib as bl

E, W, DEPTH = 1000.0, 1.0, 1.0


def lattice():
    return bl.honeycomb(6, 5, 10.0, h=15.0, theta_deg=12.0)


def deform(D, n, amp_x=0.3, amp_t=0.02, seed=1):
    rng = np.random.default_rng(seed)
    p = D.positions() + amp_x * rng.uniform(-1, 1, (n, 2))
    th = amp_t * rng.uniform(-1, 1, n)
    return p, th


def test_new_coefficients_between_runs(lammps_py, tmp_path):
    lat = lattice()
    D = bl.start(lammps_py, tmp_path, lat, f"* {E} {W} {DEPTH} {0.5 * E}")
    p, th = deform(D, D.n)
    D.set_state(pos=p, theta=th)
    e1, f1, t1 = D.evaluate()
    D.L.command(f"bond_coeff * {2 * E} {W} {DEPTH} {E}")
    e2, f2, t2 = D.evaluate()
    assert abs(f1).max() > 1e-3
    np.testing.assert_allclose(f2, 2 * f1, rtol=1e-12, atol=1e-12 * abs(f1).max())
    np.testing.assert_allclose(t2, 2 * t1, rtol=1e-12, atol=1e-12 * abs(t1).max())
    assert abs(e2 - 2 * e1) <= 1e-12 * e1


def test_deleted_beams_between_runs(lammps_py, tmp_path):
    lat = lattice()
    bonds = np.asarray(lat["bonds"])
    drop = np.arange(0, len(bonds), 4)           # every fourth beam, as bond type 2
    keep = np.setdiff1d(np.arange(len(bonds)), drop)
    types = np.ones(len(bonds), int)
    types[drop] = 2
    for sub in "ab":
        (tmp_path / sub).mkdir()
    D = bl.start(lammps_py, tmp_path / "a", lat, [f"1 {E} {W} {DEPTH}", f"2 {E} {W} {DEPTH}"],
                 bond_types=types)
    p, th = deform(D, D.n)
    D.set_state(pos=p, theta=th)
    e_all, _, _ = D.evaluate()
    D.L.command("delete_bonds all bond 2 remove")
    e_del, f_del, t_del = D.evaluate()
    # reference: a fresh instance with only the kept beams, same reference geometry
    R = bl.start(lammps_py, tmp_path / "b", dict(lat, bonds=bonds[keep]), f"* {E} {W} {DEPTH}")
    R.set_state(pos=p, theta=th)
    e_ref, f_ref, t_ref = R.evaluate()
    assert e_del < 0.9 * e_all
    np.testing.assert_allclose(f_del, f_ref, rtol=1e-12, atol=1e-12 * abs(f_ref).max())
    np.testing.assert_allclose(t_del, t_ref, rtol=1e-12, atol=1e-12 * abs(t_ref).max())
    assert abs(e_del - e_ref) <= 1e-12 * e_ref


def test_sorting_during_a_run(lammps_py, tmp_path):
    lat = bl.honeycomb(8, 8, 10.0, h=15.0, theta_deg=12.0, periodic=True)
    out = []
    for sort in ("0 0.0", "10 20.0"):
        d = tmp_path / sort.split()[0]
        d.mkdir()
        D = bl.start(lammps_py, d, lat, f"* {E} {W} {DEPTH}", boundary="p p p", diameter=2.0)
        D.L.command(f"atom_modify sort {sort}")
        D.L.command("velocity all create 1e-3 4711 dist gaussian loop geom")
        D.L.command("fix nve all nve/bpm/sphere disc")
        D.L.command("timestep 0.002")
        D.L.command("run 200 post no")
        ids = np.array(D.L.extract_atom("id")[0:D.n])    # local (storage) order
        if sort != "0 0.0":
            assert (np.diff(ids) < 0).any()    # the atoms were really reordered
        order = np.argsort(ids)
        x = np.array([[D.L.extract_atom("x")[k][0], D.L.extract_atom("x")[k][1]] for k in range(D.n)])
        q = np.array([[D.L.extract_atom("quat")[k][c] for c in range(4)] for k in range(D.n)])
        out.append((x[order], bl.theta_of_quat(q[order]), D.L.get_thermo("ebond")))
    (p0, t0, e0), (p1, t1, e1) = out
    assert e0 > 0
    np.testing.assert_allclose(p1, p0, rtol=0, atol=1e-9)
    np.testing.assert_allclose(t1, t0, rtol=0, atol=1e-9)
    assert abs(e1 - e0) <= 1e-8 * e0


def numpy_energy(lat, pos, th, ref_pos):
    """Independent corotational energy (angles by numpy arctan2, no series)."""
    b = np.asarray(lat["bonds"])
    i, j = b[:, 0], b[:, 1]
    d0 = ref_pos[j] - ref_pos[i]
    d = pos[j] - pos[i]
    L = np.hypot(d0[:, 0], d0[:, 1])
    l = np.hypot(d[:, 0], d[:, 1])
    psi = np.arctan2(d[:, 1], d[:, 0]) - np.arctan2(d0[:, 1], d0[:, 0])
    wrap = lambda a: np.arctan2(np.sin(a), np.cos(a))
    pi, pj = wrap(th[i] - psi), wrap(th[j] - psi)
    U = 0.0
    for n in range(len(b)):
        ka, kb, kc, _ = bl.stiffness_constants(E, W, DEPTH, L[n])
        U += 0.5 * (ka * (l[n] - L[n]) ** 2 + kb * (pi[n] ** 2 + pj[n] ** 2)) + kc * pi[n] * pj[n]
    return U, np.maximum(abs(pi), abs(pj))


def test_mixed_large_and_small_rotations(lammps_py, tmp_path):
    lat = lattice()
    D = bl.start(lammps_py, tmp_path, lat, f"* {E} {W} {DEPTH}")
    ref_pos = D.positions()
    rng = np.random.default_rng(7)
    for trial in range(3):
        p = ref_pos + 0.2 * rng.uniform(-1, 1, (D.n, 2))
        big = rng.uniform(size=D.n) < 0.3
        th = np.where(big, rng.uniform(-3.0, 3.0, D.n), 0.01 * rng.uniform(-1, 1, D.n))
        D.set_state(pos=p, theta=th)
        e, f, t = D.evaluate()
        U, phimax = numpy_energy(lat, p, th, ref_pos)
        # both paths of the loop are taken in every trial
        assert (phimax > 0.25).sum() > 10 and (phimax < 0.15).sum() > 10
        assert abs(e - U) <= 1e-11 * U
        # equilibrium of the whole patch (no external load): sum F = 0, sum of moments = 0
        assert abs(f.sum(axis=0)).max() <= 1e-11 * abs(f).max() * D.n
        mom = (p[:, 0] * f[:, 1] - p[:, 1] * f[:, 0]).sum() + t.sum()
        assert abs(mom) <= 1e-10 * (abs(f).max() * abs(p).max() + abs(t).max()) * D.n
