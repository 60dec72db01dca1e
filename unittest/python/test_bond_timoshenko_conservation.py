"""bond_style timoshenko through LAMMPS: Newton's third law, momentum, angular momentum.

* static, random deformed patch (newton_bond on and off): sum F = 0 and
  sum (r x F + tau) = 0 to 1e-12 of the load scale;
* dynamic, fix nve/bpm/sphere disc from a deformed state with random v and omega:
  total momentum and angular momentum sum m r x v + J omega (J = m r^2/2) are
  conserved to 1e-12 relative over 3000 steps (velocity Verlet conserves them exactly
  when the loads do); total energy (translational + rotational + ebond) fluctuates by
  < 1e-4 relative without drift (a torque of the wrong sign would make it explode);
* a beam that crosses a periodic boundary (x, y, both; reference stored across the
  boundary) gives the same forces and torques as the same beam inside the box (1e-12).
"""
import math

import numpy as np
import pytest

import beamlib as bl

E, W, DEPTH, L0 = 1000.0, 2.0, 1.0, 10.0


def deformed_patch(lammps_py, tmp_path, newton, seed=3):
    lat = bl.honeycomb(3, 2, L0, h=1.5 * L0, theta_deg=12.0)
    D = bl.start(lammps_py, tmp_path, lat, f"1 {E} {W} {DEPTH}", boundary="s s p", newton=newton,
                 extra="set group all quat/random 123")
    rng = np.random.default_rng(seed)
    p0, t0 = D.positions(), D.thetas()
    D.set_state(pos=p0 + rng.normal(0, 0.05 * L0, p0.shape), theta=t0 + rng.normal(0, 0.2, len(t0)))
    return D


@pytest.mark.parametrize("newton", ["on", "off"])
def test_static_balance(lammps_py, tmp_path, newton):
    D = deformed_patch(lammps_py, tmp_path, newton)
    _, F, T = D.evaluate()
    x = D.positions()
    fmax = np.abs(F).max()
    assert fmax > E * W * DEPTH * 0.01                      # loaded
    assert np.abs(F.sum(axis=0)).max() < 1e-12 * fmax
    ang = np.sum(x[:, 0] * F[:, 1] - x[:, 1] * F[:, 0]) + T.sum()
    scale = fmax * np.abs(x).max() + np.abs(T).max()
    assert abs(ang) < 1e-12 * scale, ang / scale
    # without the torques, the forces alone are not balanced (the check can fail)
    assert abs(ang - T.sum()) > 1e-3 * scale


def test_dynamic_conservation(lammps_py, tmp_path):
    lat = bl.honeycomb(3, 2, L0, h=1.5 * L0, theta_deg=12.0)
    m, r = 1.0, 2.0
    J = 0.5 * m * r * r
    D = bl.start(lammps_py, tmp_path, lat, f"1 {E} {W} {DEPTH}", boundary="s s p",
                 diameter=2 * r, density=m / (4.0 / 3.0 * math.pi * r ** 3),
                 extra="set group all quat/random 5")
    rng = np.random.default_rng(8)
    p0, t0 = D.positions(), D.thetas()
    D.set_state(pos=p0 + rng.normal(0, 0.02 * L0, p0.shape), theta=t0 + rng.normal(0, 0.05, len(t0)))
    n = D.n
    v = np.zeros((n, 3))
    v[:, :2] = rng.normal(0, 1.0, (n, 2))
    om = np.zeros((n, 3))
    om[:, 2] = rng.normal(0, 0.3, n)
    D._scatter("v", 3, v)
    D._scatter("omega", 3, om)
    wmax = 2.0 * math.sqrt(3 * 2 * E * W * DEPTH / (L0 * m))
    D.L.commands_string(f"""
        fix integ all nve/bpm/sphere disc
        timestep {0.05 / wmax!r}
        thermo 1000
    """)

    def invariants():
        e, _, _ = D.evaluate()
        x = D.positions()
        v = D._gather("v", 3)[:, :2]
        om = D._gather("omega", 3)[:, 2]
        P = m * v.sum(axis=0)
        Lz = m * np.sum(x[:, 0] * v[:, 1] - x[:, 1] * v[:, 0]) + J * om.sum()
        Ls = m * np.sum(np.abs(x[:, 0] * v[:, 1]) + np.abs(x[:, 1] * v[:, 0])) + J * np.abs(om).sum()
        etot = e + 0.5 * m * (v ** 2).sum() + 0.5 * J * (om ** 2).sum()
        return P, Lz, Ls, etot, e, m * np.abs(v).sum()

    P0, L0z, Ls, E0, eb0, ps = invariants()
    assert eb0 > 0.1 * E0                   # the bonds take part in the exchange
    energies = []
    for _ in range(3):
        D.L.command("run 1000 post no")
        P, Lz, _, Et, _, _ = invariants()
        assert np.abs(P - P0).max() < 1e-12 * ps
        assert abs(Lz - L0z) < 1e-12 * Ls, (Lz - L0z) / Ls
        energies.append(Et)
    assert np.abs(np.array(energies) / E0 - 1).max() < 1e-4, np.array(energies) / E0 - 1


@pytest.mark.parametrize("shift", [(1, 0), (0, 1), (1, 1)])
def test_beam_across_periodic_boundary(lammps_py, tmp_path, shift):
    """Atoms 1-2: beam across the boundary; atoms 3-4: the same beam inside the box."""
    box = 100.0
    d = np.array([8.0, 6.0])                    # beam vector, length 10
    inside = np.array([40.0, 40.0])
    cross = np.array([box - 3.0 if shift[0] else 20.0, box - 2.0 if shift[1] else 20.0])
    unwrapped = np.array([cross, cross + d, inside, inside + d])
    image = np.floor_divide(unwrapped, box).astype(int)    # the data file's beam is the short one
    pos = unwrapped - image * box
    lat = dict(pos=pos, bonds=np.array([[0, 1], [2, 3]]), box=(0.0, box, 0.0, box), l=L0, image=image)
    D = bl.start(lammps_py, tmp_path, lat, f"1 {E} {W} {DEPTH}", boundary="p p p")
    p0, t0 = D.positions(), D.thetas()
    du = np.array([[0.3, -0.2], [-0.4, 0.5]])
    dth = np.array([0.15, -0.1])
    p = p0.copy()
    p[0:2] += du
    p[2:4] += du
    th = t0.copy()
    th[0:2] += dth
    th[2:4] += dth
    D.set_state(pos=p % box, theta=th)
    e, F, T = D.evaluate()
    fs = np.abs(F[2:]).max()
    assert fs > 0.1 * E * W * DEPTH * 0.01
    assert np.abs(F[0:2] - F[2:4]).max() < 1e-12 * fs
    assert np.abs(T[0:2] - T[2:4]).max() < 1e-12 * np.abs(T[2:]).max()
    # the beam really crosses: its atoms are on opposite sides of the box
    x = D.positions()
    assert np.abs(x[1] - x[0]).max() > box / 2
