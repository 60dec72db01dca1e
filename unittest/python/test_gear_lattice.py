"""fix gear on a small Timoshenko honeycomb (bond_style timoshenko): convergence of x and
theta against a tiny-dt reference, Gear vs velocity Verlet, energy drift at the
recommended dt, critical-dt messages, blow-up detection, split runs, restart, MPI.
"""
import math
import re

import pytest

from test_gear import DUMP, GEAR, VERLET, growth_per_step, read_dump, slope
from woodspec.lammps_io import write_data
from woodspec.lattice import HexLattice

E_WALL, W_WALL, DEPTH, L_WALL = 1000.0, 1.0, 1.0, 10.0
C_GEAR = 1.1065666703


def write_lattice(path, nx=3, ny=3, margin=40.0):
    """Regular honeycomb (walls of length L_WALL) of about nx x ny cells: nx x ceil(ny/2)
    periods of the specimen tool's lattice, as a data file; returns the node count."""
    lat = HexLattice(h=L_WALL, l=L_WALL, theta=math.radians(30.0))
    pos, bonds, _ = lat.patch(0, nx, 0, (ny + 1) // 2)
    box = (pos[:, 0].min() - margin, pos[:, 0].max() + margin, pos[:, 1].min() - margin, pos[:, 1].max() + margin)
    with open(path, "w") as fh:
        write_data(fh, "honeycomb for fix gear tests", box, pos, 2.0, 1.0, bonds=bonds)
    return len(pos)


LAT_HEAD = f"""units micro
dimension 2
boundary f f p
atom_style bpm/sphere
read_data hc.data
bond_style timoshenko
bond_coeff 1 {E_WALL} {W_WALL} {DEPTH}
comm_modify vel yes
timestep {{dt!r}}
compute gq all property/atom quatw quatk
run 0 post no
"""
# from rest: a smooth displacement field and a rotation of a few nodes
PERTURB = """variable dx atom 0.5*sin(0.1*y)
variable dy atom 0.3*cos(0.07*x)
displace_atoms all move v_dx v_dy 0
set atom 5 quat 0 0 1 4.0
set atom 12 quat 0 0 1 -3.0
"""
ENERGY = """compute ke all ke
compute om all property/atom omegaz
variable er atom {factor}*0.5*mass*radius*radius*c_om*c_om
compute er all reduce sum v_er
variable et equal pe+c_ke+c_er
thermo_style custom step pe c_ke c_er v_et
thermo_modify format float %.17g
"""


def lattice_run(lmp, dt, nsteps, integ=GEAR, extra="", nx=3, ny=3, np=1, perturb=PERTURB,
                thermo=None, name="final", check=True):
    write_lattice(lmp.dir / "hc.data", nx, ny)
    script = LAT_HEAD.format(dt=dt) + perturb + f"""
fix 1 all {integ}
fix 2d all enforce2d
{ENERGY.format(factor=0.5)}
thermo {thermo or max(nsteps // 10, 1)}
{extra}
run {nsteps}
""" + DUMP.format(name=name)
    res = lmp(script, np=np, check=check)
    return res, (read_dump(lmp.dir / name) if res.returncode == 0 else None)


def omega_max_bound(res):
    m = re.search(r"Fix gear: omega_max <= ([0-9.eE+-]+) \(Gershgorin bound of bond timoshenko\)",
                  res.text)
    assert m, res.text[-3000:]
    return float(m.group(1))


def max_err(a, b, col):
    return max(abs(a[i][col] - b[i][col]) for i in a)


# --------------------------------------------------------------- convergence

T_LAT = 2.56


@pytest.fixture(scope="module")
def convergence(tmp_path_factory):
    from test_gear import _Runner
    out = {"dts": [T_LAT / n for n in (80, 160, 320, 640)]}
    ref_lmp = _Runner(tmp_path_factory.mktemp("ref"))
    _, out["ref"] = lattice_run(ref_lmp, T_LAT / 5120, 5120, thermo=5120)
    res, out["verlet_ref"] = lattice_run(_Runner(tmp_path_factory.mktemp("vref")), T_LAT / 5120,
                                         5120, VERLET, thermo=5120)
    for integ in (GEAR, VERLET):
        runs = []
        for dt in out["dts"]:
            lmp = _Runner(tmp_path_factory.mktemp("lat"))
            res, st = lattice_run(lmp, dt, round(T_LAT / dt), integ, thermo=10000)
            runs.append(st)
            if integ == GEAR:
                out.setdefault("wmax", omega_max_bound(res))
        out[integ] = runs
    return out


def test_lattice_convergence_order_x_and_theta(convergence):
    ref, dts = convergence["ref"], convergence["dts"]
    wmax = convergence["wmax"]
    print("omega_max bound", wmax, "w dt", [wmax * d for d in dts])
    ex = [max_err(st, ref, 0) + max_err(st, ref, 1) for st in convergence[GEAR]]
    et = [max_err(st, ref, 5) for st in convergence[GEAR]]
    px, pt = slope(dts, ex), slope(dts, et)
    print("gear x errors", ex, "slope", px)
    print("gear theta errors", et, "slope", pt)
    # the lattice starts from rest, so the start-up is consistent: ~5th order
    assert px > 4.3 and pt > 4.3
    assert abs(px - pt) < 0.7          # rotation converges at the same order
    vx = [max_err(st, ref, 0) + max_err(st, ref, 1) for st in convergence[VERLET]]
    vt = [max_err(st, ref, 5) for st in convergence[VERLET]]
    print("verlet x errors", vx, "slope", slope(dts, vx), "theta", vt, slope(dts, vt))
    assert slope(dts, vx) == pytest.approx(2.0, abs=0.15)
    assert slope(dts, vt) == pytest.approx(2.0, abs=0.15)
    assert all(g < v for g, v in zip(ex, vx))


def test_lattice_gear_and_verlet_converge_to_the_same_reference(convergence):
    g, v = convergence["ref"], convergence["verlet_ref"]
    # Verlet at the reference dt is ~(w dt)^2 accurate; its difference to Gear's reference
    # is what Verlet's 2nd-order error predicts from the dt/2 sweep (factor 4 per halving)
    vx_last = max_err(convergence[VERLET][-1], g, 0)
    d = max_err(v, g, 0)
    print("gear ref vs verlet ref", d, "verlet at dt_min", vx_last)
    assert d < vx_last / 20 and d < 1e-4
    assert max_err(v, g, 5) < max_err(convergence[VERLET][-1], g, 5) / 20


# -------------------------------------------------------------- energy, stability

def test_lattice_energy_drift_at_recommended_dt(lmp):
    """1e5 undamped steps at dt = 0.1/omega_max (Gershgorin bound): energy change below
    the bound exp(2 g(0.1) n) - 1 = 0.74 % of the stiffest possible mode."""
    res, _ = lattice_run(lmp, 0.001, 0)
    wmax = omega_max_bound(res)
    n = 100000
    dt = 0.1 / wmax
    res, _ = lattice_run(lmp, dt, n, thermo=10000)
    assert "WARNING: Fix gear" not in res.text
    e = res.thermo()["v_et"]
    drift = max(abs(v / e[0] - 1.0) for v in e)
    bound = math.exp(2 * growth_per_step(0.1) * n) - 1.0
    print("lattice energy drift", drift, "bound", bound)
    assert drift < bound
    # Verlet at the same dt: bounded fluctuation, no drift
    res, _ = lattice_run(lmp, dt, n, VERLET, thermo=10000)
    e = res.thermo()["v_et"]
    print("verlet fluctuation", max(abs(v / e[0] - 1.0) for v in e))


def test_lattice_critical_dt_message_and_blowup(lmp):
    res, _ = lattice_run(lmp, 0.001, 0)
    wmax = omega_max_bound(res)
    dtc = C_GEAR / wmax
    m = re.search(r"critical timestep dt_c = [0-9.]+/omega_max = ([0-9.eE+-]+)", res.text)
    assert float(m.group(1)) == pytest.approx(dtc, rel=1e-5)
    # above dt_c: WARNING at setup and an ERROR naming dt and dt_c, before any NaN
    res, _ = lattice_run(lmp, 1.3 * dtc, 100000, check=False,
                         extra="dump d all custom 50 dump.txt id x y vx vy")
    warn = [l for l in res.text.splitlines() if l.startswith("WARNING: Fix gear")]
    assert warn and "above the critical estimate" in warn[0]
    num = r"([0-9.eE+-]+)"
    m = re.search(rf"timestep {num} is above the critical estimate dt_c = {num}", warn[0])
    assert float(m.group(1)) == pytest.approx(1.3 * dtc, rel=1e-5)
    assert float(m.group(2)) == pytest.approx(dtc, rel=1e-5)
    err = res.errors()
    assert err and err[0].startswith("ERROR: Fix gear: integration blew up at step")
    m = re.search(rf"timestep = {num}, critical estimate dt_c = {num}", err[0])
    assert m, err[0]
    assert float(m.group(1)) == pytest.approx(1.3 * dtc, rel=1e-5)
    assert float(m.group(2)) == pytest.approx(dtc, rel=1e-5)
    assert "Gershgorin bound of bond timoshenko" in err[0]
    assert "nan" not in (lmp.dir / "dump.txt").read_text().lower()
    # below dt_c but w dt = 0.4: the weak instability is announced for a long run
    res, _ = lattice_run(lmp, 0.4 / wmax, 10000, check=False)
    warn = [l for l in res.text.splitlines() if l.startswith("WARNING: Fix gear")]
    assert warn and "weak instability" in warn[0], res.text[-2000:]


def test_check_zero_disables_the_blowup_check(lmp):
    res, _ = lattice_run(lmp, 0.001, 0)
    dtc = C_GEAR / omega_max_bound(res)
    res, _ = lattice_run(lmp, 1.3 * dtc, 300, integ="gear check 0", check=False)
    assert not any("blew up" in e for e in res.errors())


# ------------------------------------------------------ split runs, restart, MPI

def test_split_run_and_restart_continue_the_same_trajectory(lmp):
    dt, n = 0.004, 400
    _, whole = lattice_run(lmp, dt, 2 * n, name="whole")
    write_lattice(lmp.dir / "hc.data")
    script = LAT_HEAD.format(dt=dt) + PERTURB + f"""
fix 1 all gear
fix 2d all enforce2d
run {n}
write_restart half.restart
run {n}
""" + DUMP.format(name="split")
    lmp(script)
    split = read_dump(lmp.dir / "split")
    restart = """units micro
dimension 2
read_restart half.restart
comm_modify vel yes
compute gq all property/atom quatw quatk
fix {fid} all gear
fix 2d all enforce2d
run {n}
""" + DUMP.format(name="restarted")
    res = lmp(restart.format(fid=1, n=n))
    assert "Resetting peratom fix info from restart file:\n  fix style: gear, fix ID: 1" in res.text
    rest = read_dump(lmp.dir / "restarted")
    scale = max(abs(whole[i][0]) for i in whole)
    for col in range(6):
        assert max_err(split, whole, col) <= 1e-12 * scale, col
        assert max_err(rest, whole, col) <= 1e-12 * scale, col
    # the same restart file read on 2 MPI ranks
    lmp(restart.format(fid=1, n=n), np=2)
    rest2 = read_dump(lmp.dir / "restarted")
    for col in range(6):
        assert max_err(rest2, whole, col) <= 1e-10 * scale, col
    # control: a fix with another ID does not get the state and restarts the scheme
    lmp(restart.format(fid="other", n=n))
    other = read_dump(lmp.dir / "restarted")
    assert max_err(other, whole, 5) > 1e3 * max(max_err(rest, whole, 5), 1e-15)


@pytest.mark.parametrize("np", [1, 2])
def test_fused_passes_give_the_trajectory_of_separate_ones(lmp, np):
    """The corrector and the next predictor in one pass (when nothing reads the corrected
    state between them; f_1[5] counts those steps) give the trajectory of separate passes
    bit for bit: thermo on every step makes every step separate. A drifting lattice on
    np ranks (exchange of atoms), two runs; an end_of_step fix (fix print every 7 steps),
    output steps, a run's first and last steps are not fused."""
    perturb = PERTURB + "velocity all set 5.0 1.0 0.0\n"
    count = """variable nf equal f_1[5]
fix p all print 7 "step $(step)" screen no
"""
    report = 'print "fused ${nf}"\n'
    n = 400
    runs = {}
    for thermo in (40, 1):
        res, runs[thermo] = lattice_run(lmp, 0.004, n, nx=6, ny=4, perturb=perturb, np=np, thermo=thermo,
                                        name=f"t{thermo}", extra=count + f"run {n}\n" + report)
        runs[thermo, "fused"] = [int(v) for v in re.findall(r"^fused (\d+)", res.text, re.M)]
    # the first run's separate steps: the first (atoms new to the fix), thermo at
    # multiples of 40 (the last step is one), print at multiples of 7 (280 is both)
    sep = {1} | {k for k in range(1, n + 1) if k % 40 == 0 or k % 7 == 0}
    assert runs[40, "fused"] == [n - len(sep)], runs[40, "fused"]
    assert runs[1, "fused"] == [0]
    assert runs[40] == runs[1]         # every value of the %.17g dump, bit for bit


@pytest.mark.parametrize("np", [2, 4])
def test_mpi_reproduces_serial_trajectory(lmp, np):
    """A drifting, vibrating 6x4 lattice: atoms cross sub-domains (exchange of the Gear
    state); np 2 and 4 give the serial trajectory to round-off."""
    perturb = PERTURB + "velocity all set 5.0 1.0 0.0\n"
    _, serial = lattice_run(lmp, 0.004, 1500, nx=6, ny=4, perturb=perturb, name="serial")
    res, par = lattice_run(lmp, 0.004, 1500, nx=6, ny=4, perturb=perturb, np=np, name="par")
    assert "on {} procs".format(np) in res.text or f"{np} by" in res.text
    # the drift moves every atom by 30 um, across the sub-domain boundaries
    assert min(serial[i][0] for i in serial) > 25.0
    scale = max(abs(serial[i][0]) for i in serial)
    for col in range(6):
        assert max_err(par, serial, col) <= 1e-10 * max(scale, 1.0), col


def test_atom_sorting_keeps_the_trajectory(lmp):
    """Spatial sorting reorders the local atoms (copy_arrays of the Gear state)."""
    perturb = PERTURB + "velocity all set 5.0 1.0 0.0\n"
    _, plain = lattice_run(lmp, 0.004, 600, nx=6, ny=4, perturb=perturb, name="plain")
    _, srt = lattice_run(lmp, 0.004, 600, nx=6, ny=4, name="sorted",
                         perturb="atom_modify sort 20 8.0\n" + perturb,
                         extra="run 0 post no\nwrite_dump all custom order.txt id\n")
    order = [int(l) for l in (lmp.dir / "order.txt").read_text().splitlines()[9:]]
    assert order != sorted(order)         # the atoms were reordered
    scale = max(abs(plain[i][0]) for i in plain)
    for col in range(6):
        assert max_err(srt, plain, col) <= 1e-12 * scale, col


def test_weak_instability_warning_is_net_of_the_drag(lmp):
    """The drag of keyword damp takes at least gamma/(2 m) dt per step off a mode's amplitude
    (m the largest mass of the damped atoms; gamma_r/(2 I) for the rotations, I = m r^2/2,
    the disc): fix gear's warning of the weak instability states the growth g(w dt) of the
    Gear scheme (the eigenvalues here, numpy) less that drag, and gives none once the drag
    exceeds g. The masses and radii are LAMMPS' own (compute property/atom)."""
    probe = """compute pm all property/atom mass radius
variable mr2 atom c_pm[1]*c_pm[2]^2
compute mx all reduce max c_pm[1] v_mr2
thermo_style custom step c_mx[1] c_mx[2]
run 0 post no
print "MASSES $(c_mx[1]:%.17g) $(c_mx[2]:%.17g)"
"""
    res, _ = lattice_run(lmp, 0.001, 0, extra=probe)
    wmax = omega_max_bound(res)
    mmax, mr2 = map(float, re.search(r"^MASSES (\S+) (\S+)$", res.text, re.M).groups())
    dt, n = 0.4 / wmax, 10000
    g = growth_per_step(0.4)
    per_gamma = 0.5 * min(1.0 / mmax, 1.0 / (0.5 * mr2)) * dt     # drag per step per unit gamma
    half = 0.5 * g / per_gamma                                      # takes off half of g
    res, _ = lattice_run(lmp, dt, n, integ=f"gear damp {half!r} {half!r}", check=False)
    warn = [ln for ln in res.text.splitlines() if ln.startswith("WARNING: Fix gear")]
    assert warn and "weak instability" in warn[0], res.text[-2000:]
    net = float(re.search(r"net of the drag ([0-9.eE+-]+) per step", warn[0]).group(1))
    assert net == pytest.approx(0.5 * g, rel=5e-3)                  # printed with 3 digits
    res, _ = lattice_run(lmp, dt, n, integ=f"gear damp {2.2 * half!r} {2.2 * half!r}", check=False)
    assert not any("weak instability" in ln for ln in res.text.splitlines()), res.text[-2000:]
