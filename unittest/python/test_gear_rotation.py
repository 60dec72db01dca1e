"""fix gear `rotation series` (the default: the quaternion from the series of cos and
sin of theta/2, no libm call per atom-step) against `rotation exact` (libm's cos, sin
at every update, the reference): the same trajectories to round-off on a vibrating,
drifting Timoshenko honeycomb over 2500 steps (1e-11 of the size), and free spins
through many turns (theta up to 1000 rad). The restart, split-run and MPI tests of
test_gear_lattice.py, the `set quat` test of test_gear.py and the np4 = np1 test of
test_stress.py run with the default.
"""
import math

import pytest

from test_gear import DUMP, PAIR_DATA, PAIR_HEAD, K_BOND, R0, read_dump
from test_gear_lattice import PERTURB, lattice_run, max_err

# round-off growth allowed between the two ways of keeping the quaternion (relative to
# the largest coordinate, and absolute on theta); the observed difference is printed
TOL_REL = 1e-11


def test_series_and_exact_give_the_same_lattice_trajectory(lmp):
    perturb = PERTURB + "velocity all set 1.0 0.5 0.0\nset atom 7 omega 0 0 2.0\n"
    runs = {}
    for rot in ("series", "exact"):
        _, runs[rot] = lattice_run(lmp, 0.004, 2500, integ=f"gear rotation {rot}", nx=6, ny=4,
                                   perturb=perturb, name=f"final_{rot}")
    s, e = runs["series"], runs["exact"]
    scale = max(abs(e[i][0]) for i in e)
    theta_max = max(abs(e[i][5]) for i in e)
    diffs = [max_err(s, e, col) for col in range(6)]
    print("max |series - exact| of x, y, vx, vy, omegaz, theta:", diffs, "scale", scale,
          "max |theta|", theta_max)
    assert theta_max > 0.05              # the nodes turned: the quaternions matter
    for col in range(6):
        assert diffs[col] <= TOL_REL * scale, col
    # control: the tolerance is far below the change of the trajectory over one step
    _, shorter = lattice_run(lmp, 0.004, 2499, nx=6, ny=4, perturb=perturb, name="short")
    assert max_err(shorter, e, 0) > 1e3 * TOL_REL * scale


@pytest.mark.parametrize("omega", [0.5, 40.0])
def test_free_spin_theta_and_quaternion(lmp, omega):
    """A free node spinning at omega (dt 0.01, 25 time units: theta = 12.5 and 1000 rad,
    0.005 and 0.4 rad per step): theta = omega t and the quaternion is unit to round-off,
    the same angle in both modes."""
    out = {}
    for rot in ("series", "exact"):
        (lmp.dir / "pair.data").write_text(PAIR_DATA.format(x2=R0))
        script = PAIR_HEAD.format(K=K_BOND, R0=R0, dt=0.01) + f"""
set atom 1 omega 0 0 {omega}
fix 1 all gear rotation {rot}
run 2500
""" + DUMP.format(name=f"d_{rot}")
        lmp(script)
        out[rot] = read_dump(lmp.dir / f"d_{rot}")
        lines = (lmp.dir / f"d_{rot}").read_text().splitlines()
        q = [float(v) for v in lines[-2].split()[6:8]]       # atom 1 (sorted by id)
        assert abs(q[0] ** 2 + q[1] ** 2 - 1.0) < 1e-14
    # theta is integrated in both modes alike: its own round-off grows with |theta|
    tol = 2e-13 * omega * 25.0
    for rot in out:
        assert abs(math.remainder(out[rot][1][5] - omega * 25.0, 2 * math.pi)) < tol, rot
    assert abs(math.remainder(out["series"][1][5] - out["exact"][1][5], 2 * math.pi)) < 1e-12


def test_bad_rotation_value(lmp):
    (lmp.dir / "pair.data").write_text(PAIR_DATA.format(x2=R0))
    res = lmp(PAIR_HEAD.format(K=K_BOND, R0=R0, dt=0.01) + "fix 1 all gear rotation fast\n",
              check=False)
    assert any("Fix gear rotation must be 'series' or 'exact', not 'fast'" in e
               for e in res.errors()), res.text[-1500:]
