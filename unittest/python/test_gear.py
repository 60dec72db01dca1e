"""fix gear: the 5-value Gear predictor-corrector of WOODBEAM (issue 4).

What is checked, against independent references:
  * harmonic pair (bond_style harmonic, exact solution): order of the global error
    of Gear (>= 4) and of velocity Verlet (2), both converging to the exact solution;
  * weak energy growth of an undamped oscillator over 1e5 steps at the recommended
    w*dt = 0.1, against the growth predicted by the amplification matrix;
  * rotation: fix viscous/sphere torque decay (exact solution), start zero vs jerk;
  * timestep changes (rescaling of the derivatives), split runs, restart, MPI 1/2/4;
  * a small Timoshenko honeycomb: order of x and theta, Gear vs Verlet reference,
    energy drift at the recommended dt, critical-dt message, blow-up detection;
  * an atom created in a run (fix deposit) starts from its force (exact parabola);
  * composition with other fixes, and bad input.
"""
import math
import re

import pytest

from woodspec.lammps_io import read_dump as read_lammps_dump

# --------------------------------------------------------------------------- systems

PAIR_DATA = """harmonic pair

2 atoms
1 bonds
1 atom types
1 bond types
-10 10 xlo xhi
-10 10 ylo yhi
-0.5 0.5 zlo zhi

Atoms # bpm/sphere

1 1 1 1.0 1.0 0 0 0
2 1 1 1.0 1.0 {x2!r} 0 0

Bonds

1 1 1 2
"""

K_BOND, R0, DELTA0 = 50.0, 1.0, 0.1       # E = K (r - r0)^2, masses 1
OMEGA = math.sqrt(2 * 2 * K_BOND)         # spring 2K, reduced mass 1/2

PAIR_HEAD = """units lj
dimension 2
boundary f f p
atom_style bpm/sphere
read_data pair.data
set type 1 mass 1.0
bond_style harmonic
bond_coeff 1 {K} {R0}
comm_modify vel yes
timestep {dt!r}
compute gq all property/atom quatw quatk
"""

# the compute must exist before the first run: it is in every head below
DUMP = ("write_dump all custom {name} id x y vx vy omegaz c_gq[1] c_gq[2] "
        "modify sort id format float %.17g\n")

GEAR = "gear"
VERLET = "nve/bpm/sphere disc"


def read_dump(path):
    """{id: [x, y, vx, vy, omegaz, theta]} from a write_dump of the columns in DUMP."""
    out = {}
    for row in read_lammps_dump(path, last=True).data.tolist():
        v = row[1:]
        out[int(row[0])] = v[:5] + [2.0 * math.atan2(v[6], v[5])]
    return out


def pair_run(lmp, dt, nsteps, integ=GEAR, extra="", x2=R0 + DELTA0, name="final"):
    (lmp.dir / "pair.data").write_text(PAIR_DATA.format(x2=x2))
    script = PAIR_HEAD.format(K=K_BOND, R0=R0, dt=dt) + f"""
fix 1 all {integ}
fix 2d all enforce2d
{extra}
variable r equal x[2]-x[1]
thermo_style custom step v_r pe ke etotal
thermo_modify format float %.17g
thermo {max(nsteps // 10, 1)}
run {nsteps}
""" + DUMP.format(name=name)
    res = lmp(script)
    return res, read_dump(lmp.dir / name)


def slope(dts, errs):
    """Least-squares slope of log(err) against log(dt)."""
    lx = [math.log(d) for d in dts]
    ly = [math.log(e) for e in errs]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)


def growth_per_step(h):
    """|lambda|max - 1 of the Gear amplification matrix for w*dt = h (numpy, independent
    of the C++ eigenvalue code)."""
    import numpy as np
    c = np.array([19 / 120, 3 / 4, 1.0, 1 / 2, 1 / 12])
    P = np.array([[1, 1, 1, 1, 1], [0, 1, 2, 3, 4], [0, 0, 1, 3, 6], [0, 0, 0, 1, 4],
                  [0, 0, 0, 0, 1]], float)
    M = P + np.outer(c, -0.5 * h * h * P[0] - P[2])
    return max(abs(np.linalg.eigvals(M))) - 1.0


# ---------------------------------------------------------------- harmonic pair

T_PAIR = 1.0                                # w T = 14.1, 2.25 periods
N_PAIR = [36, 72, 144, 288, 576]            # w dt = 0.39 ... 0.025


def exact_r(t):
    return R0 + DELTA0 * math.cos(OMEGA * t)


class _Runner:
    """The lmp fixture's call, usable from module-scoped fixtures."""

    def __init__(self, d):
        self.dir = d

    def __call__(self, script, **kw):
        from conftest import run_lmp
        return run_lmp(script, self.dir, **kw)


@pytest.fixture(scope="module")
def pair_errors(tmp_path_factory):
    out = {}
    for integ in (GEAR, VERLET):
        errs = []
        for n in N_PAIR:
            lmp = _Runner(tmp_path_factory.mktemp("pair"))
            _, st = pair_run(lmp, T_PAIR / n, n, integ)
            errs.append(abs(st[2][0] - st[1][0] - exact_r(T_PAIR)))
        out[integ] = errs
    return out


def test_pair_order_gear_vs_verlet(pair_errors):
    dts = [T_PAIR / n for n in N_PAIR]
    pg, pv = slope(dts, pair_errors[GEAR]), slope(dts, pair_errors[VERLET])
    print("gear errors", pair_errors[GEAR], "slope", pg)
    print("verlet errors", pair_errors[VERLET], "slope", pv)
    # started from rest (jerk = 0 exactly): Gear's global error is ~5th order
    # (measured 5.65 over w dt = 0.39 ... 0.025)
    assert 4.5 < pg < 6.2
    assert 1.9 < pv < 2.1
    # both converge to the exact solution; Gear is far more accurate per step
    assert pair_errors[GEAR][-1] < 1e-9 * DELTA0 * 100
    assert pair_errors[VERLET][-1] < 1e-3 * DELTA0
    assert all(g < v for g, v in zip(pair_errors[GEAR], pair_errors[VERLET]))


def test_pair_energy_growth_matches_amplification_matrix(lmp):
    """Undamped oscillator, 1e5 steps at the recommended w dt = 0.1: Gear's energy grows
    by exp(2 g n) - 1 = 0.74 % (weak instability of the scheme, g from the eigenvalues
    of the amplification matrix); velocity Verlet's stays bounded."""
    h, n = 0.1, 100000
    res, _ = pair_run(lmp, h / OMEGA, n)
    e = res.thermo()["TotEng"]
    drift = e[-1] / e[0] - 1.0
    expected = math.exp(2.0 * growth_per_step(h) * n) - 1.0
    print("gear energy drift", drift, "expected", expected)
    assert drift == pytest.approx(expected, rel=0.03)
    assert drift < 1e-2          # the bound stated in doc/derivations.md (fix gear)
    res, _ = pair_run(lmp, h / OMEGA, n, VERLET)
    e = res.thermo()["TotEng"]
    assert max(abs(v / e[0] - 1.0) for v in e) < 3e-3      # ~ (w dt)^2 / 4, no drift


def test_pair_gear_continues_across_timestep_change(lmp):
    """Half of the run at dt, half at dt/2: the derivatives are rescaled, so the error stays
    at the level of an uninterrupted run; re-initialising them (unfix + fix) costs an O(dt^2)
    start-up error because the atoms are moving."""
    n = 144
    dt = T_PAIR / n

    def run(between):
        extra_run = f"""run {n // 2}
{between}
timestep {dt / 2!r}
run {n}
"""
        (lmp.dir / "pair.data").write_text(PAIR_DATA.format(x2=R0 + DELTA0))
        script = PAIR_HEAD.format(K=K_BOND, R0=R0, dt=dt) + f"""
fix 1 all gear
fix 2d all enforce2d
{extra_run}
""" + DUMP.format(name="final")
        lmp(script)
        st = read_dump(lmp.dir / "final")
        return abs(st[2][0] - st[1][0] - exact_r(T_PAIR))

    err_cont = run("")
    err_reinit = run("unfix 1\nfix 1 all gear")
    _, st = pair_run(lmp, dt, n)
    err_uninterrupted = abs(st[2][0] - st[1][0] - exact_r(T_PAIR))
    print("errors: changed dt", err_cont, "re-initialised", err_reinit, "uninterrupted", err_uninterrupted)
    assert err_cont < err_uninterrupted
    assert err_reinit > 30 * err_cont


def test_constant_force_parabola_exact_through_timestep_changes(lmp):
    (lmp.dir / "pair.data").write_text(PAIR_DATA.format(x2=5.0))
    fx, fy, v0 = 0.3, -0.2, 0.5
    script = PAIR_HEAD.format(K=0.0, R0=R0, dt=0.01) + f"""
velocity all set {v0} 0.0 0.0
fix 1 all gear
fix f all addforce {fx} {fy} 0.0
run 100
timestep 0.004
run 100
timestep 0.025
run 40
""" + DUMP.format(name="final")
    lmp(script)
    st = read_dump(lmp.dir / "final")
    t = 100 * 0.01 + 100 * 0.004 + 40 * 0.025
    assert st[1][0] == pytest.approx(v0 * t + 0.5 * fx * t * t, rel=1e-13, abs=1e-13)
    assert st[1][1] == pytest.approx(0.5 * fy * t * t, rel=1e-13, abs=1e-13)
    assert st[2][2] == pytest.approx(v0 + fx * t, rel=1e-13)


@pytest.mark.parametrize("start,order", [("zero", 2.0), ("jerk", 3.0)])
def test_rotation_order_with_viscous_sphere(lmp, start, order):
    """theta'' = -(gamma/I) theta' (fix viscous/sphere), omega0 != 0: exact solution
    theta = omega0 tau (1 - exp(-t/tau)). A moving start with r3 = 0 costs O(dt^2), the
    'start jerk' estimate O(dt^3); Verlet is 2nd order."""
    inertia = 0.5 * 1.0 * 0.5 ** 2        # disc, m = 1, r = 0.5
    gamma, w0, T = inertia, 2.0, 1.0      # tau = 1
    exact = w0 * (inertia / gamma) * (1 - math.exp(-T * gamma / inertia))
    dts, errs = [], []
    for n in (10, 20, 40, 80):
        (lmp.dir / "pair.data").write_text(PAIR_DATA.format(x2=R0))
        script = PAIR_HEAD.format(K=K_BOND, R0=R0, dt=T / n) + f"""
set atom 1 omega 0 0 {w0}
fix 1 all gear start {start}
fix v all viscous/sphere {gamma}
run {n}
""" + DUMP.format(name="final")
        lmp(script)
        st = read_dump(lmp.dir / "final")
        dts.append(T / n)
        errs.append(abs(st[1][5] - exact))
    p = slope(dts, errs)
    print(start, errs, p)
    assert p == pytest.approx(order, abs=0.25)


def test_theta_stays_continuous_and_quaternion_follows(lmp):
    """Free spin at 3 rad/time: theta is exact and continuous over many turns, the
    quaternion is (cos t/2, 0, 0, sin t/2); a 'set quat' between runs is followed."""
    (lmp.dir / "pair.data").write_text(PAIR_DATA.format(x2=R0))
    script = PAIR_HEAD.format(K=K_BOND, R0=R0, dt=0.01) + """
set atom 1 omega 0 0 3.0
fix 1 all gear
"""
    for k in range(4):
        script += "run 250\n" + DUMP.format(name=f"d{k}")
    script += "set atom 1 quat 0 0 1 90\nrun 100\n" + DUMP.format(name="d4")
    lmp(script)
    for k in range(4):
        st = read_dump(lmp.dir / f"d{k}")
        t = 250 * (k + 1) * 0.01
        assert abs(math.remainder(st[1][5] - 3.0 * t, 2 * math.pi)) < 1e-12
        assert st[1][4] == pytest.approx(3.0, rel=1e-14)
    st = read_dump(lmp.dir / "d4")
    assert abs(math.remainder(st[1][5] - (math.pi / 2 + 3.0 * 1.0), 2 * math.pi)) < 1e-12


def test_composes_with_setforce_and_viscous(lmp):
    """Atom 1 held by fix setforce 0 0 0 (at rest), atom 2 on the spring (k = 2K) and
    damped by fix viscous gamma: x2 - r0 = D exp(-zeta t)(cos wd t + zeta/wd sin wd t)."""
    gamma, dt, n = 2.0, 0.002, 1000
    k, m = 2 * K_BOND, 1.0
    w0 = math.sqrt(k / m)
    zeta = gamma / (2 * m)
    wd = math.sqrt(w0 * w0 - zeta * zeta)
    t = n * dt
    exact = R0 + DELTA0 * math.exp(-zeta * t) * (math.cos(wd * t) + zeta / wd * math.sin(wd * t))
    group = "group one id 1\n"
    errs = {}
    for integ in (GEAR, VERLET):
        _, st = pair_run(lmp, dt, n, integ,
                         extra=group + f"fix s one setforce 0.0 0.0 0.0\nfix v all viscous {gamma}")
        assert st[1][0] == 0.0 and st[1][2] == 0.0
        errs[integ] = abs(st[2][0] - exact)
    print(errs)
    assert errs[GEAR] < 1e-6
    assert errs[VERLET] < 1e-3     # velocity-dependent force at the half-step velocity
    assert errs[GEAR] < errs[VERLET] / 100


# -------------------------------------------------------------------- bad input

ATOMIC = """units lj
dimension {dim}
boundary f f p
atom_style {style}
region box block 0 10 0 10 -0.5 0.5
create_box 1 box
create_atoms 1 single 1 1 0
{mass}
"""


@pytest.mark.parametrize("style,dim,fix,msg", [
    ("atomic", 2, "fix 1 all gear", "ERROR: Fix gear requires atom style bpm/sphere"),
    ("bpm/sphere", 3, "fix 1 all gear", "ERROR: Fix gear requires a 2d simulation"),
    ("bpm/sphere", 2, "fix 1 nosuchgroup gear", "ERROR: Could not find fix group ID"),
    ("bpm/sphere", 2, "fix 1 all gear foo", "ERROR: Unknown fix gear keyword 'foo'"),
    ("bpm/sphere", 2, "fix 1 all gear check -5", "ERROR: Fix gear check interval must be >= 0"),
    ("bpm/sphere", 2, "fix 1 all gear start later", "ERROR: Fix gear start must be 'zero' or 'jerk'"),
    ("bpm/sphere", 2, "fix 1 all gear omega_max -1", "ERROR: Fix gear omega_max must be > 0"),
    ("bpm/sphere", 2, "fix 1 all gear check", "ERROR: Illegal fix gear check command: missing argument"),
])
def test_bad_input(lmp, style, dim, fix, msg):
    res = lmp(ATOMIC.format(dim=dim, style=style, mass="mass * 1.0" if style == "atomic" else "") + fix + "\nrun 1\n", check=False)
    assert res.returncode != 0
    assert any(e.startswith(msg) for e in res.errors()), res.text[-2000:]


def test_point_particle_is_an_error(lmp):
    res = lmp(ATOMIC.format(dim=2, style="bpm/sphere", mass="") + "set atom 1 diameter 0.0\n"
              "fix 1 all gear\nrun 1\n", check=False)
    assert any("Fix gear requires finite-size particles with radius > 0" in e for e in res.errors())


def test_no_estimate_without_timoshenko_and_user_omega_max(lmp):
    res, _ = pair_run(lmp, 0.001, 10)
    assert "Fix gear: no critical time step estimate" in res.text
    # user bound: dt above C/omega_max -> WARNING, then the blow-up is caught with an ERROR
    dt = 1.5 * 1.1065666703 / OMEGA
    (lmp.dir / "pair.data").write_text(PAIR_DATA.format(x2=R0 + DELTA0))
    res = lmp(PAIR_HEAD.format(K=K_BOND, R0=R0, dt=dt) + f"""
fix 1 all gear omega_max {OMEGA} check 10
dump d all custom 10 dump.txt id x y vx vy
run 100000
""", check=False)
    warn = [l for l in res.text.splitlines() if l.startswith("WARNING: Fix gear")]
    assert warn and "is above the critical estimate dt_c = 0.0782" in warn[0], res.text[-3000:]
    err = res.errors()
    assert err and err[0].startswith("ERROR: Fix gear: integration blew up at step "), res.text[-3000:]
    assert f"timestep = {dt:.6g}" in err[0] and "dt_c = 0.0782" in err[0]
    step = int(re.search(r"blew up at step (\d+)", err[0]).group(1))
    assert step < 2000
    # nothing non-finite reached the dump
    assert "nan" not in (lmp.dir / "dump.txt").read_text().lower()


# ------------------------------------------------------------- atoms created during a run

CREATED = """units lj
dimension 2
boundary f f p
atom_style bpm/sphere
region box block -20 20 -5 5 -0.5 0.5
create_box 1 box
create_atoms 1 single -10.0 0.0 0.0
region spot block 0.9 1.1 -0.1 0.1 -0.1 0.1 units box
timestep 0.01
fix push all addforce {F} 0.0 0.0
fix gear all gear disc
run {before}
# fix deposit inserts in the next step of the run (pre_exchange)
fix dep all deposit 1 1 1000 4711 region spot
dump d all custom 1 traj.dump id x vx mass
dump_modify d format float %.17g
run {after}
"""


def test_an_atom_created_in_a_run_starts_from_its_force(lmp):
    """An atom that fix deposit creates in the middle of a run is started from its force
    (the state of a new atom) in the next step, then moves under the constant force as
    the Gear scheme integrates a parabola: exactly (x = x1 + v1 t + F t^2 / 2m from its
    state in that step, to 1e-12). Not started, the jerk and snap of its first corrector
    (zero state) would bend the path by ~1e-6."""
    F, at, n = 0.3, 50, 150
    lmp(CREATED.format(F=F, before=at - 1, after=n - at + 1))
    rows = {}    # step -> (x, vx, mass) of atom 2
    lines = (lmp.dir / "traj.dump").read_text().splitlines()
    for k, line in enumerate(lines):
        if line.startswith("ITEM: TIMESTEP"):
            step = int(lines[k + 1])
        elif line.startswith("2 "):
            _, x, v, m = line.split()
            rows[step] = (float(x), float(v), float(m))
    assert min(rows) == at and max(rows) == n, sorted(rows)[:3]    # created in the run
    s1 = at + 1                          # started from its force in this step's predictor
    x1, v1, m = rows[s1]
    err = max(abs(rows[s][0] - (x1 + v1 * tt + F / (2 * m) * tt * tt))
              for s in range(s1, n + 1) for tt in [(s - s1) * 0.01])
    assert err < 1e-12 * max(abs(r[0]) for r in rows.values()), err
