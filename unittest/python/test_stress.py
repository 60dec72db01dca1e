"""Stress tests of fix gear, bond_style timoshenko and fix beam/break on small specimens.

* time-step sweep of fix gear up to blow-up (bisection of the measured critical dt,
  compared with the dt_c fix gear prints at setup), and the ERROR above it;
* a long undamped run (energy drift bound), a periodic lattice sheared to 50 % and
  back, a patch rigidly rotated by 10 turns (energy stays ~0: rotation invariance);
* fracture extremes: every beam broken at once, fragments leaving a non-periodic box
  (Lost atoms ERROR / thermo_modify lost ignore), MPI ranks with empty subdomains;
* restart in the middle of a fracture run continues identically.

Specimens come from the specimen tool (tools/woodspec_cli.py); units micro.
"""
import json
import math
import re
import subprocess
from pathlib import Path

import pytest

from conftest import MPIRUN, run_lmp

REPO = Path(__file__).resolve().parents[2]
TOOL = REPO / "tools" / "woodspec_cli.py"
NAN = re.compile(r"\b(nan|inf)\b", re.I)


def make_spec(d, name, *args):
    out = Path(d) / f"{name}.data"
    subprocess.run(["/usr/bin/python3", str(TOOL), *args, "-o", str(out)], check=True,
                   capture_output=True, text=True, timeout=60)
    return out, json.loads(out.with_suffix(".json").read_text())


@pytest.fixture(scope="module")
def specs(tmp_path_factory):
    d = tmp_path_factory.mktemp("specs")
    return dict(
        periodic=make_spec(d, "pblock", "block", "--periodic", "--length", "0.2", "--width", "0.2"),
        block=make_spec(d, "block", "block", "--length", "0.2", "--width", "0.2"),
        rt=make_spec(d, "rt", "rt", "--length", "0.4", "--width", "0.2", "--notch-depth", "0.05",
                     "--notch-width", "0.03"),
    )


HEAD = """units micro
dimension 2
boundary {boundary}
atom_style bpm/sphere
atom_modify map array
bond_style timoshenko{reference}
read_data {data}
comm_modify vel yes cutoff {ghost}
"""

# total energy: pe + translational ke + rotational ke of a disc (I = m r^2 / 2, as fix gear disc)
ENERGY = """compute ke all ke
compute om all property/atom omegaz
variable er atom 0.25*mass*radius*radius*c_om*c_om
compute er all reduce sum v_er
variable et equal pe+c_ke+c_er
"""


def head(spec, boundary="p p p", ghost=60.0):
    periodic = spec[1]["box"].get("periodic")    # a periodic block's walls wrap around the box
    return HEAD.format(boundary=boundary, data=spec[0], ghost=ghost,
                       reference=" reference minimum_image" if periodic else "")


def thermo_col(res, col):
    return res.thermo()[col]


# --- time-step sweep ------------------------------------------------------------

SWEEP_STEPS = 2000


def sweep_run(d, spec, dt, check=100, thermo=100, nsteps=SWEEP_STEPS):
    script = head(spec) + ENERGY + f"""
velocity all create 1.0 4711 dist gaussian loop geom
fix g all gear check {check}
timestep {dt!r}
thermo_style custom step pe c_ke c_er v_et f_g
thermo_modify format float %.10g
thermo {thermo}
run {nsteps}
"""
    return run_lmp(script, d, check=False, timeout=60)


def is_stable(res, factor=10.0):
    """Stable: the run completes and the total energy stays below factor x its initial value."""
    if res.returncode != 0:
        return False
    et = thermo_col(res, "v_et")
    return len(et) > 1 and all(math.isfinite(e) for e in et) and max(et) < factor * et[0]


@pytest.fixture(scope="module")
def critical(specs, tmp_path_factory):
    d = tmp_path_factory.mktemp("sweep")
    res = sweep_run(d, specs["periodic"], 1e-4, nsteps=10)
    m = re.search(r"critical timestep\s+dt_c = 1.1065666703/omega_max = ([0-9.eE+-]+)", res.text)
    assert m, res.text[-3000:]
    dt_c = float(m.group(1))
    lo, hi = 0.1 * dt_c, 10.0 * dt_c
    assert is_stable(sweep_run(d, specs["periodic"], lo))
    assert not is_stable(sweep_run(d, specs["periodic"], hi))
    while hi / lo > 1.02:
        mid = math.sqrt(lo * hi)
        if is_stable(sweep_run(d, specs["periodic"], mid)):
            lo = mid
        else:
            hi = mid
    return dict(dt_c=dt_c, measured=lo, ratio=lo / dt_c, dir=d)


def test_measured_critical_dt_matches_reported(critical):
    """Measured (energy bounded by 10x over 2000 steps, bisection to 2 %) / reported
    dt_c = 1.1066/omega_max (Gershgorin bound). The bound over-estimates omega_max
    (raises the limit) and the weak Gear instability (growth 2 g(h) per step) lowers
    the measured limit; measured 0.00234543 / 0.00280768 = 0.835, asserted in 0.5 - 4."""
    print(f"dt_c reported {critical['dt_c']:.6g}, measured {critical['measured']:.6g}, "
          f"ratio {critical['ratio']:.4f}")
    assert 0.5 <= critical["ratio"] <= 4.0


@pytest.mark.parametrize("factor,check", [(1.5, 10), (3.0, 10), (10.0, 1)])
def test_above_critical_dt_stops_with_error_not_nan(critical, specs, factor, check):
    """Above the measured limit, fix gear (thermo every 10 steps) stops the run with its
    ERROR naming the timestep and dt_c; no NaN/inf is ever printed. At 10x the blow-up
    loses atoms within 7 steps, so only 'check 1' catches it before LAMMPS' own
    'Bond atoms missing' ERROR (see test_bad_input.py, xfail)."""
    dt = factor * critical["measured"]
    res = sweep_run(critical["dir"], specs["periodic"], dt, check=check, thermo=10, nsteps=100000)
    assert res.returncode == 1, res.text[-3000:]
    errs = res.errors()
    assert any("Fix gear: integration blew up at step" in e and "timestep =" in e and "dt_c" in e
               for e in errs), errs or res.text[-3000:]
    assert not NAN.search(res.stdout)


# --- long undamped run ----------------------------------------------------------

LONG_STEPS = 1000000


def test_long_undamped_run_energy_drift(lmp, specs):
    """10^6 steps at the recommended dt = 0.1/omega_max (~30 s) of the undamped periodic
    block (112 nodes, random initial velocities): the total energy (pe + translational
    + rotational ke) deviates by less than 3e-3 relative at every 10^4 steps (doc bound
    for a mode at omega_max: 2 g N = 7.4e-2)."""
    res = lmp(head(specs["periodic"]) + ENERGY + f"""
velocity all create 1.0 4711 dist gaussian loop geom
fix g all gear
run 0 post no
timestep $(0.1/f_g[2])
thermo_style custom step pe c_ke c_er v_et
thermo_modify format float %.15g
thermo 10000
run {LONG_STEPS}
""", timeout=85)
    et = thermo_col(res, "v_et")
    assert len(et) == LONG_STEPS // 10000 + 1
    drift = max(abs(e - et[0]) for e in et) / et[0]
    print(f"long run: {LONG_STEPS} steps, max relative energy deviation {drift:.3e}")
    assert drift < 3e-3


# --- large deformations ---------------------------------------------------------


def test_shear_50_percent_and_back(lmp, specs):
    """Periodic lattice sheared to xy = 0.5 Ly (50 % engineering shear) with fix deform
    (remap x), damped, then back to 0: no ERROR, energy positive and finite when sheared,
    and back to < 1e-6 of the sheared energy after unloading (elastic, no breaking)."""
    res = lmp(head(specs["periodic"]) + ENERGY + """
change_box all triclinic
fix g all gear
fix v all viscous 2000.0
fix vs all viscous/sphere 2000.0
timestep 0.001
thermo_style custom step xy ly pe c_ke v_et
thermo_modify format float %.12g
thermo 1000
variable g0 equal 0.5*ly
fix d all deform 1 xy final ${g0} remap x flip no
run 20000
unfix d
run 5000
variable esh equal pe
variable esheared equal ${esh}
fix d all deform 1 xy final 0.0 remap x flip no
run 20000
unfix d
run 20000
print "SHEARED ${esheared} FINAL $(pe:%.6g)"
""", timeout=80)
    m = re.search(r"SHEARED (\S+) FINAL (\S+)", res.stdout)
    esh, efin = float(m.group(1)), float(m.group(2))
    print(f"shear: energy at 50 % {esh:.6g}, after unloading {efin:.3g}")
    assert math.isfinite(esh) and esh > 0
    assert efin < 1e-6 * esh
    assert not NAN.search(res.stdout)


def test_rigid_rotation_ten_turns(lmp, specs):
    """fix move rotate (period 2000 steps) on all atoms of a free patch for 10 turns:
    the bond energy stays < 1e-12 x the energy of a 1 % stretch during the rotation and
    after 10 turns (corotational invariance, quaternions rotated by fix move)."""
    res = lmp(head(specs["block"], boundary="f f p", ghost=60.0) + """
change_box all x final -400 600 y final -400 600
variable xc equal 107.0
variable yc equal 107.0
timestep 0.001
thermo_style custom step pe ebond
thermo_modify format float %.15g
thermo 500
run 0
fix m all move rotate ${xc} ${yc} 0 0 0 1 2.0
run 20000
variable erot equal ebond
print "EROT $(ebond:%.6g)"
unfix m
change_box all x scale 1.01 y scale 1.01 remap
run 0
print "ESTRETCH $(ebond:%.6g)"
""", timeout=80)
    rot = re.findall(r"^\s+(\d+)\s+(\S+)\s+(\S+)\s*$", res.stdout.split("EROT")[0], re.M)
    steps = [int(r[0]) for r in rot]
    emax = max(float(r[2]) for r in rot)
    assert steps[-1] == 20000 and len(steps) >= 40
    stretch = float(re.search(r"ESTRETCH (\S+)", res.stdout).group(1))
    blocks = re.findall(r"EROT (\S+)", res.stdout)
    assert stretch > 0
    erot = float(blocks[0])
    print(f"rotation: ebond after 10 turns {erot:.3g}, 1 % stretch {stretch:.3g}")
    print(f"rotation: max ebond during the 10 turns {emax:.3g}")
    assert erot < 1e-12 * stretch
    assert emax < 1e-12 * stretch


# --- fracture extremes ----------------------------------------------------------


def test_every_beam_breaks_at_once(lmp, specs):
    """eps0 = 1e-12: every beam breaks in the first steps; the run continues,
    ebond = 0 and the broken count equals the number of beams."""
    spec = specs["periodic"]
    res = lmp(head(spec) + """
velocity all create 1.0 4711 dist gaussian loop geom
fix g all gear
fix b all beam/break weibull 6 1e-12 4711
timestep 0.001
thermo_style custom step ebond f_b[1] f_b[2] f_b[3] ke
thermo_modify format float %.15g
thermo 100
run 1000
""")
    th = res.thermo()
    nbonds = int(re.search(r"(\d+) bonds", Path(spec[0]).read_text()[:500]).group(1))
    assert th["f_b[3]"][-1] == nbonds
    assert th["f_b[1]"][-1] + th["f_b[2]"][-1] == nbonds
    assert th["E_bond"][-1] == 0.0
    assert th["Step"][-1] == 1000


FLY = """variable vx atom 200.0*(x-107)/107
variable vy atom 200.0*(y-107)/107
velocity all set v_vx v_vy 0.0
fix g all gear
fix b all beam/break weibull 6 1e-12 4711
timestep 0.0005
variable n equal count(all)
thermo_style custom step atoms v_n ebond f_b[3]
thermo 200
"""


def test_fragments_leaving_box_lost_atoms_error(lmp, specs):
    res = lmp(head(specs["block"], boundary="f f p") + FLY + "run 5000\n", check=False, timeout=60)
    assert res.returncode == 1
    assert any("Lost atoms: original" in e for e in res.errors()), res.text[-3000:]


@pytest.mark.parametrize("mode", ["ignore", "warn"])
def test_fragments_leaving_box_lost_ignore(lmp, specs, mode):
    res = lmp(head(specs["block"], boundary="f f p") + FLY + f"thermo_modify lost {mode}\nrun 5000\n",
              check=False, timeout=60)
    assert res.returncode == 0, res.text[-3000:]
    assert ("WARNING: Lost atoms: original" in res.text) == (mode == "warn")
    res.stdout = "\n".join(l for l in res.stdout.splitlines() if not l.startswith("WARNING"))
    th = res.thermo()   # (the harness parser stops at a WARNING line inside the thermo block)
    assert th["v_n"][0] == th["Atoms"][0] > 0
    assert th["v_n"][-1] < 0.5 * th["v_n"][0]
    print(f"lost {mode}: atoms {th['v_n'][0]:.0f} -> {th['v_n'][-1]:.0f}, thermo 'atoms' {th['Atoms'][-1]:.0f}")


EMPTY = """change_box all x final -10 {xhi} y final -10 230
velocity all create 1.0e10 4711 dist gaussian loop geom
fix g all gear
fix b all beam/break weibull 6 0.002 4711
timestep 0.001
thermo_style custom step pe ke ebond f_b[3]
thermo_modify format float %.15g
thermo 500
run 3000
"""


@pytest.mark.skipif(MPIRUN is None, reason="no mpirun")
def test_empty_subdomains_np4_equal_np1(lmp, specs):
    """Patch in the first quarter of a 4x wider box, processors 4 1 1: three ranks own
    no atom. Thermo (pe, ke, ebond, broken count) equals the serial run to 1e-10.
    Hot enough (1e10 K) that most beams break and the beams are bent well above round-off:
    at 1 K they bend by ~1e-9 rad and one rounding flip of the force sums (other order on
    4 ranks) moves pe by ~1e-7 relative (bench/results/np1_np4_seed_study.txt)."""
    s = head(specs["block"], boundary="f f p") + EMPTY.format(xhi=4 * 230 - 10)
    r1 = lmp(s)
    r4 = lmp(s.replace("read_data", "processors 4 1 1\nread_data"), np=4)
    t1, t4 = r1.thermo(), r4.thermo()
    assert "4 by 1 by 1 MPI processor grid" in r4.text
    assert t1["Step"] == t4["Step"]
    print(f"empty subdomains: final pe {t1['PotEng'][-1]:.6g} (np1) {t4['PotEng'][-1]:.6g} (np4)")
    assert t1["f_b[3]"][-1] >= 50, t1["f_b[3]"]    # most of the patch's ~150 beams break
    for c in ("PotEng", "KinEng", "E_bond", "f_b[3]"):
        for a, b in zip(t1[c], t4[c]):
            assert b == pytest.approx(a, rel=1e-10, abs=1e-300), (c, a, b)


# --- restart in the middle of fracture -----------------------------------------

PULL = """group lattice type 1
variable lpl equal {left}
variable lpr equal {right}
group left id ${{lpl}}
group right id ${{lpr}}
group breakable subtract lattice left right
fix g all gear
fix hold left setforce 0.0 0.0 0.0
fix pull right setforce 0.0 0.0 0.0
fix v lattice viscous 50.0
fix vs lattice viscous/sphere 50.0
fix b breakable beam/break weibull 6 0.0055 4711 p2 2.0
thermo_style custom step pe ke ebond f_b[1] f_b[2] f_b[3] f_b[4] f_pull[1]
thermo_modify format float %.17g norm no
thermo 250
"""


def test_restart_mid_fracture_continues_identically(lmp, specs):
    spec = specs["rt"]
    lp = spec[1]["loading_points"]
    pull = PULL.format(left=lp["left_id"], right=lp["right_id"])
    base = head(spec, boundary="s s p", ghost=130.0) + pull
    n, m = 1000, 2000    # beams break from step ~500 to ~2750
    r1 = lmp(base + f"""velocity right set 2.0 0.0 0.0
timestep 0.0008
run {n}
write_restart mid.restart
run {m}
""")
    full = r1.thermo()
    r2 = lmp("""read_restart mid.restart
comm_modify vel yes cutoff 130.0
""" + pull + f"""run {m}
""")
    cont = r2.thermo()
    assert full["Step"] == cont["Step"]
    for c in full:
        for a, b in zip(full[c], cont[c]):
            assert b == pytest.approx(a, rel=1e-10, abs=1e-200), (c, a, b)
    print(f"restart: broken at step {n}: {cont['f_b[3]'][0]:.0f}, at step {n + m}: {cont['f_b[3]'][-1]:.0f}")
    assert cont["f_b[3]"][0] > 0, "no beam broken before the restart"
    assert cont["f_b[3]"][-1] > cont["f_b[3]"][0], "no beam broke after the restart"
