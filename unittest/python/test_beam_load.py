"""fix beam/load (src/WOODBEAM/fix_beam_load.cpp, beam_static_lattice.cpp) on a small
notched RT specimen of woodspec, in a deck of its own (the fix's syntax, not the examples').

* The pre-load is the beams' corotational equilibrium: LAMMPS' own force computation (the
  bond style's SIMD loop, fix beam/grip's ties, ghosts and reverse communication) leaves
  no force on the free nodes (< 1e-8 of the pull load; Newton's residual bound is 1e-9),
  its ties' reaction on the pulled loading point is the fix's load (1e-9), and the
  criticality is the target within ctol.
* The independent linear reference: at criticality 0.01 (strain ~1e-5, geometric
  nonlinearity ~1e-5) the load per pull is the stiffness of tools/beamref/linear_pull.py
  (the linear Timoshenko element of tools/beamref, scipy's solver) within 1e-4.
* The decomposition: np 1, 2 and 4 give the same pre-loaded state (positions within
  1e-9 um) and, pulled on to separation, the same broken walls and peak.
* A restart mid-pull continues as the uninterrupted run (positions to 1e-9 um).
* The ramp: without a pre-load the pulled group moves at rate (1 - cos(pi t / T)) / 2,
  and the run stops at separation (the load below 0.25 of its peak for 4 checks).
* Bad input: each a clear ERROR.
"""
import math
import os
import re
import subprocess
import sys

import numpy as np
import pytest

from conftest import LMP, MPI_ENV, MPIRUN, REPO

sys.path.insert(0, str(REPO / "tools"))
from woodspec.lammps_io import read_dump  # noqa: E402

TOOL = ["--length", "0.6", "--width", "0.3", "--notch-depth", "0.075", "--notch-width", "0.03"]

HEAD = """units micro
dimension 2
boundary s s p
atom_style bpm/sphere
atom_modify map array
newton on on
special_bonds lj/coul 0.0 1.0 1.0
bond_style timoshenko
read_data ../small.data
include ../small.vars
comm_modify vel yes cutoff ${ghost_cut}
group lattice type 1
group left id ${lp_left}
group right id ${lp_right}
group ties_left molecule 2
group ties_right molecule 3
fix gear all gear disc damp 10 10 lattice enforce2d
fix tie_left ties_left beam/grip ${lp_left} ${tie_lo}
fix tie_right ties_right beam/grip ${lp_right} ${tie_hi}
fix brk lattice beam/break weibull 6 0.0055 4711 p2 2.0 peel 5.0e3 ${peel_area} ${ring_angle}
timestep 0.0008
"""
THERMO = "thermo_style custom step f_load[1] f_load[2] f_load[3] f_load[4] f_load[5] f_load[6] f_brk[1] f_brk[2] f_tie_right[1]\nthermo_modify format float %.15g\nthermo 500\n"


@pytest.fixture(scope="module")
def root(tmp_path_factory):
    r = tmp_path_factory.mktemp("beam_load")
    subprocess.run(["/usr/bin/python3", str(REPO / "tools" / "woodspec_cli.py"), "rt", "--size", "default",
                    "--lattice", "paper", "--grips", "fix", *TOOL, "-o", "small.data"], cwd=r, check=True,
                   capture_output=True)
    subprocess.run(["/usr/bin/python3", str(REPO / "tools" / "woodspec" / "deck_vars.py"), "small.json",
                    "small.vars"], cwd=r, check=True)
    return r


def run(root, name, deck, np_=1, ok=True):
    d = root / name
    d.mkdir(exist_ok=True)
    (d / "in.deck").write_text(deck)
    cmd = ([MPIRUN, "--oversubscribe", "-np", str(np_)] if np_ > 1 else []) + [LMP, "-in", "in.deck", "-log", "log.lammps"]
    p = subprocess.run(cmd, cwd=d, capture_output=True, text=True, timeout=600, stdin=subprocess.DEVNULL,
                       env={**os.environ, **MPI_ENV})
    out = p.stdout + p.stderr
    if ok:
        assert p.returncode == 0, out[-3000:]
    return out, d


def thermo(out):
    """rows of the thermo lines (step and the 9 values of THERMO)"""
    rows = re.findall(r"^\s+(\d+(?:\s+[-+.eE0-9]+){9})\s*$", out, re.M)
    return np.array([[float(v) for v in r.split()] for r in rows])


def preload_line(out):
    m = re.search(r"static pre-load to (\S+) \(criticality (\S+), target (\S+)\), load (\S+); "
                  r"(\d+) solves \((\d+) factorisations\), (\d+) Newton iterations, residual (\S+);", out)
    assert m, out[-3000:]
    return dict(pull=float(m[1]), crit=float(m[2]), target=float(m[3]), load=float(m[4]),
                solves=int(m[5]), factorisations=int(m[6]), newton=int(m[7]), residual=float(m[8]))


@pytest.mark.parametrize("drag", [False, True], ids=["no_drag", "drag_offset"])
def test_preload_is_the_corotational_equilibrium(root, drag):
    """without drag: the beams' forces vanish on the free nodes; with fix gear's drag and the
    fix's drag offset: the beams' forces balance the drag of the quasi-static velocity field
    (fix gear adds the drag to the setup forces)"""
    head = HEAD if drag else HEAD.replace(" damp 10 10 lattice", "")
    deck = head + "fix load all beam/load held left pulled right rate 0.1 preload 0.9" + \
        (" drag 10 10 lattice" if drag else "") + "\n" + THERMO + \
        "run 0\nrun 0\nwrite_dump lattice custom forces.dump id fx fy tqz modify sort id\n"
    out, d = run(root, "equilibrium_drag" if drag else "equilibrium", deck)
    pre = preload_line(out)
    assert abs(pre["crit"] - 0.9) <= 0.01 * 0.9 and pre["residual"] <= 1e-9, pre
    t = thermo(out)
    # the second run 0: the forces of LAMMPS' own evaluation at the pre-loaded state
    load_lammps, reaction = t[-1][2], t[-1][9]
    if not drag:    # (the drag offset moves the state, and the load, past the static solve's)
        np.testing.assert_allclose(load_lammps, pre["load"], rtol=1e-9)
    np.testing.assert_allclose(-reaction, load_lammps, rtol=1e-12)    # the ties' reaction on the point
    np.testing.assert_allclose(t[-1][1], pre["pull"], rtol=1e-12)      # displacement = the pull
    f = read_dump(d / "forces.dump", last=True)
    fmax = np.abs(np.column_stack([f.column("fx"), f.column("fy")])).max()
    assert fmax <= 1e-8 * pre["load"], (fmax, pre["load"])
    assert np.abs(f.column("tqz")).max() / 20.0 <= 1e-8 * pre["load"]     # torque over a wall length


def test_small_preload_is_the_linear_reference(root):
    sys.path.insert(0, str(REPO / "tools"))
    from beamref.linear_pull import unit_pull
    from woodspec.lammps_io import read_data
    import json
    data = read_data(root / "small.data")
    meta = json.loads((root / "small.json").read_text())
    _, _, k_lin, _ = unit_pull(data, meta)
    deck = HEAD + "fix load all beam/load held left pulled right rate 0.1 preload 0.01 curve curve.csv\n" + \
        THERMO + "run 0\n"
    out, d = run(root, "linear", deck)
    pre = preload_line(out)
    assert abs(pre["crit"] - 0.01) <= 0.01 * 0.01
    np.testing.assert_allclose(pre["load"] / pre["pull"], k_lin, rtol=1e-4)
    # keyword curve: from the unloaded state, every equilibrium solved on the linear branch
    c = np.genfromtxt(d / "curve.csv", delimiter=",", names=True)
    assert c.dtype.names == ("pull", "load", "load_held", "criticality", "walls_broken")
    assert tuple(c[0]) == (0, 0, 0, 0, 0) and len(c) >= 2 and (np.diff(c["pull"]) > 0).all()
    np.testing.assert_allclose(c["load"][1:] / c["pull"][1:], k_lin, rtol=1e-4)
    assert any(np.isclose(r["pull"], pre["pull"], rtol=1e-12) and np.isclose(r["load"], pre["load"], rtol=1e-12)
               for r in c)


def test_decompositions_give_the_same_state_and_breaks(root):
    deck = HEAD + "fix load all beam/load held left pulled right rate 0.1 preload 0.9 drag 10 10 lattice\n" + THERMO + \
        "run 0\nwrite_dump all custom pre.dump id x y modify sort id format float %.15g\n" \
        "run 20000\nwrite_dump all local broken.dump f_brk[1] f_brk[2] f_brk[3]\n"
    res = {}
    for np_ in (1, 2, 4):
        out, d = run(root, f"np{np_}", deck, np_=np_)
        assert "separated at step" in out, out[-2000:]
        x = read_dump(d / "pre.dump", last=True)
        t = thermo(out)
        ev = np.loadtxt(d / "broken.dump", skiprows=9, ndmin=2)
        walls = {tuple(sorted(map(int, r[1:3]))) for r in ev} if len(ev) else set()
        res[np_] = (np.column_stack([x.column("x"), x.column("y")]), t[-1], walls)
    for np_ in (2, 4):
        assert np.abs(res[np_][0] - res[1][0]).max() <= 1e-9
        assert res[np_][2] == res[1][2] and len(res[1][2]) > 10
        np.testing.assert_allclose(res[np_][1][5], res[1][1][5], rtol=1e-6)     # peak load


def test_restart_continues_the_pull(root):
    body = "fix load all beam/load held left pulled right rate 0.1 preload 0.9 drag 10 10 lattice\n" + THERMO
    whole = HEAD + body + "run 600\nwrite_restart mid.restart\nrun 600\n" \
        "write_dump all custom end.dump id x y modify sort id format float %.15g\n"
    out_a, da = run(root, "restart_whole", whole)
    rest = HEAD.replace("read_data ../small.data", "read_restart ../restart_whole/mid.restart") \
        .replace("bond_style timoshenko\n", "") + body + "run 600\n" \
        "write_dump all custom end.dump id x y modify sort id format float %.15g\n"
    out_b, db = run(root, "restart_resumed", rest)
    assert "static pre-load" not in out_b                 # not pre-loaded again
    xa, xb = read_dump(da / "end.dump", last=True), read_dump(db / "end.dump", last=True)
    for c in ("x", "y"):
        assert np.abs(xa.column(c) - xb.column(c)).max() <= 1e-9
    ta, tb = thermo(out_a), thermo(out_b)
    np.testing.assert_allclose(tb[-1][1:7], ta[-1][1:7], rtol=1e-9)


def test_ramp_and_stop_at_separation(root):
    rate, t_ramp = 0.2, 2.0
    deck = HEAD + f"fix load all beam/load held left pulled right rate {rate} ramp {t_ramp}\n" + THERMO + \
        "variable vx equal vx[${lp_right}]\nfix v all print 100 \"$(step) ${vx}\" file v.txt screen no\n" \
        "fix pk all print 1 \"$(f_load[1]:%.17g) $(f_load[2]:%.17g) $(f_load[5]:%.17g) $(f_load[10]:%.17g)\" " \
        "file peak.txt screen no\nrun 100000\n"
    out, d = run(root, "ramp", deck)
    # outputs 5 and 10: the largest load of every step so far (from 0, before the pull) and
    # the displacement it had
    disp, load, peak, disp_peak = np.loadtxt(d / "peak.txt", comments="#", unpack=True)
    i = int(np.argmax(load))
    assert (peak[-1], disp_peak[-1]) == (load[i], disp[i]) and peak[-1] > 0.0
    np.testing.assert_array_equal(peak, np.maximum.accumulate(np.maximum(load, 0.0)))
    step, v = np.loadtxt(d / "v.txt", comments="#", unpack=True)
    t = step * 0.0008
    ref = np.where(t < t_ramp, 0.5 * rate * (1 - np.cos(math.pi * t / t_ramp)), rate)
    np.testing.assert_allclose(v, ref, rtol=1e-12, atol=1e-15)
    m = re.search(r"separated at step (\d+) \(load (\S+) below 0.25 x peak (\S+) for 4 checks", out)
    assert m and int(m[1]) < 100000 and float(m[2]) < 0.25 * float(m[3]), out[-2000:]


BAD = [
    ("fix load all beam/load held left pulled left rate 0.1", "atoms are in both the held group left and the pulled group left"),
    ("group none empty\nfix load all beam/load held none pulled right rate 0.1", "the held group none has no atoms"),
    ("fix load all beam/load held left pulled right rate 0.1 preload 1.2", "preload must be a criticality in (0, 1)"),
    ("fix load all beam/load held left pulled right rate -1", "rate must be > 0"),
    ("fix load all beam/load held left pulled right rate 0.1 wobble 3", "unknown keyword wobble"),
    ("fix load all beam/load held left pulled right rate 0.1 preload 0.5 curve no/such/dir/c.csv",
     "cannot write the curve file no/such/dir/c.csv"),
    ("fix load all beam/load held left pulled right rate 0.1 preload 0.5 solver magic", "unknown solver magic"),
    ("fix load all beam/load held left pulled right rate 0.1 preload 0.5 petsc \"-ksp_tpye cg\"",
     "unknown or unused PETSc option(s): -load_ksp_tpye"),
    ("fix load all beam/load held left pulled right rate 0.1 preload 0.5 solver gamg petsc \"-ksp_max_it 2\"",
     "the linear solve did not converge"),
    ("create_atoms 1 single 300.0 150.0 0.0\nset atom 474 diameter 1.0 density 1.0\n"
     "fix load all beam/load held left pulled right rate 0.1 preload 0.5", "atom 474 of the fix group has no beam and no tie"),
    ("create_atoms 1 single 300.0 150.0 0.0\ncreate_atoms 1 single 320.0 150.0 0.0\n"
     "set atom 474*475 diameter 1.0 density 1.0\ncreate_bonds single/bond 1 474 475\n"
     "fix load all beam/load held left pulled right rate 0.1 preload 0.5", "the stiffness matrix is singular"),
    ("unfix brk\nfix load all beam/load held left pulled right rate 0.1 preload 0.5", "requires fix beam/break"),
]


@pytest.mark.parametrize("line,message", BAD, ids=[m[:30] for _, m in BAD])
def test_bad_input_is_an_error(root, line, message):
    name = "bad_" + re.sub(r"\W+", "_", message)[:40]
    out, _ = run(root, name, HEAD + line + "\nrun 0\n", ok=False)
    assert "ERROR" in out and message in out, out[-2000:]


@pytest.fixture(scope="module")
def rt_default(tmp_path_factory):
    r = tmp_path_factory.mktemp("beam_load_rt")
    subprocess.run(["/usr/bin/python3", str(REPO / "tools" / "woodspec_cli.py"), "rt", "--size", "default",
                    "--lattice", "paper", "--grips", "fix", "-o", "small.data"], cwd=r, check=True,
                   capture_output=True)
    subprocess.run(["/usr/bin/python3", str(REPO / "tools" / "woodspec" / "deck_vars.py"), "small.json",
                    "small.vars"], cwd=r, check=True)
    return r


def test_sequentially_linear_breaks_are_isolated_static_breaks(rt_default):
    """The default RT specimen, seed 42: one isolated early break. It is broken statically
    (by fix beam/break, recorded at the pre-load's step, the wall out of the bonds), in the
    state that meets the criterion (its rupture measure >= 1 or its pull over the peel
    threshold); the pre-load then goes on to the target in the damaged lattice, whose
    state is the equilibrium (LAMMPS' own forces < 1e-8 of the load), and without breaks
    the same seed pre-loads the intact lattice to a smaller pull."""
    # the walls of the grips' cells do not break (as in examples/common/tension.lmp)
    gauge = "region gauge block $(0.15*v_length_um) $(0.85*v_length_um) INF INF INF INF\n" \
        "group gauge region gauge\ngroup breakable intersect lattice gauge\nfix brk breakable"
    head = HEAD.replace(" damp 10 10 lattice", "").replace("4711", "42").replace("fix brk lattice", gauge)
    fix = "fix load all beam/load held left pulled right rate 0.1 preload 0.95"
    tail = THERMO + "run 0\nrun 0\nwrite_dump lattice custom forces.dump id fx fy tqz modify sort id\n" \
        "write_dump all local broken.dump f_brk[*]\n"
    out, d = run(rt_default, "sla", head + fix + " breaks 8 curve curve.csv\n" + tail)
    m = re.search(r"(\d+) static breaks \((\d+) walls\)", out)
    assert m and int(m[1]) == 1 and int(m[2]) == 1, out[-3000:]
    pre = preload_line(out)
    # the curve: the intact lattice from the unloaded state to the break, where the lattice
    # without the wall carries less at the same pull; the damaged one on to the pre-load
    c = np.genfromtxt(d / "curve.csv", delimiter=",", names=True)
    intact, damaged = c[c["walls_broken"] == 0], c[c["walls_broken"] == 1]
    assert tuple(c[0]) == (0, 0, 0, 0, 0) and len(intact) >= 2 and len(damaged) >= 1 and len(c) == len(intact) + len(damaged)
    for part in (intact, damaged):
        assert (np.diff(part["pull"]) >= 0).all() and (np.diff(part["load"]) > 0).all() and (np.diff(part["criticality"]) > 0).all()
    s_break = float(re.search(r"break 1 at pull (\S+):", out)[1])
    at = damaged[np.isclose(damaged["pull"], s_break, rtol=1e-12)]
    below = intact[intact["pull"] <= s_break * (1 + 1e-12)]
    assert len(at) == 1 and at["load"][0] < below["load"][-1] and below["criticality"][-1] >= 1.0
    np.testing.assert_allclose([damaged["pull"][-1], damaged["load"][-1]], [pre["pull"], pre["load"]], rtol=1e-12)
    t = thermo(out)
    assert t[0][7] + t[0][8] == 1 and t[0][0] == 0            # one wall broken, at step 0
    ev = np.loadtxt(d / "broken.dump", skiprows=9, ndmin=2)
    assert len(ev) == 1 and ev[0][0] == 0                     # recorded at step 0
    mech, eps_d, measure = ev[0][4], ev[0][10], ev[0][11]
    area = float(re.search(r"peel_area equal (\S+)", (rt_default / "small.vars").read_text())[1])
    assert (mech == 1 and measure >= 1.0) or (mech == 2 and measure >= 5.0e3 * area * eps_d / 0.0055), ev
    f = read_dump(d / "forces.dump", last=True)
    fmax = np.abs(np.column_stack([f.column("fx"), f.column("fy")])).max()
    assert fmax <= 1e-8 * pre["load"], (fmax, pre["load"])
    out0, _ = run(rt_default, "sla_none", head + fix + "\n" + tail)
    assert "static breaks" not in out0 and preload_line(out0)["pull"] < pre["pull"]
    # 2 and 4 ranks: the same static break and pre-load
    for np_ in (2, 4):
        outn, dn = run(rt_default, f"sla_np{np_}", head + fix + " breaks 8\n" + tail, np_=np_)
        pn = preload_line(outn)
        np.testing.assert_allclose([pn["pull"], pn["load"]], [pre["pull"], pre["load"]], rtol=1e-9)
        evn = np.loadtxt(dn / "broken.dump", skiprows=9, ndmin=2)
        assert len(evn) == 1 and set(evn[0][2:4]) == set(ev[0][2:4])


def test_a_killed_run_resumes_from_its_checkpoint(rt_default):
    """checkpoint 500 ckpt: the run is killed (SIGKILL) mid-fracture; resumed from the newer
    of its two checkpoint files it ends with the same broken walls and the same peak as
    the uninterrupted run."""
    import signal
    import time
    gauge = "region gauge block $(0.15*v_length_um) $(0.85*v_length_um) INF INF INF INF\n" \
        "group gauge region gauge\ngroup breakable intersect lattice gauge\nfix brk breakable"
    head = HEAD.replace("fix brk lattice", gauge)
    fix = "fix load all beam/load held left pulled right rate 0.1 preload 0.95 drag 10 10 lattice checkpoint 500 ckpt\n"
    tail = THERMO.replace("thermo 500", "thermo 100") + "thermo_modify flush yes\nrun 100000\n" \
        "write_dump all local broken.dump f_brk[3] f_brk[4] modify sort 1\nprint \"DISP_PEAK $(f_load[10]:%.17g)\"\n"
    out, d = run(rt_default, "whole", head + fix + tail)
    peak_whole = thermo(out)[-1][5]
    disp_peak_whole = float(re.search(r"^DISP_PEAK (\S+)", out, re.M)[1])
    ev_whole = np.loadtxt(d / "broken.dump", skiprows=9, ndmin=2)
    # the same run, killed once it has broken walls
    k = rt_default / "killed"
    k.mkdir()
    (k / "in.deck").write_text(head + fix + tail)
    p = subprocess.Popen([LMP, "-in", "in.deck", "-log", "none"], cwd=k, stdout=subprocess.PIPE, text=True,
                         stdin=subprocess.DEVNULL, env={**os.environ, **MPI_ENV})
    killed_at = None
    for line in p.stdout:
        row = line.split()
        if len(row) == 10 and row[0].isdigit() and int(row[0]) >= 1600 and float(row[7]) + float(row[8]) > 0:
            p.send_signal(signal.SIGKILL)
            killed_at = int(row[0])
            break
    p.wait()
    assert killed_at is not None and p.returncode == -signal.SIGKILL
    # the newer checkpoint, or the older one if the kill tore the newer one (LAMMPS: "Invalid
    # LAMMPS restart file"): the reason there are two
    files = sorted((f for f in (k / "ckpt.a", k / "ckpt.b") if f.exists()), key=lambda f: -f.stat().st_mtime)
    for ckpt in files:
        resume = head.replace("read_data ../small.data", f"read_restart {ckpt.name}").replace("bond_style timoshenko\n", "")
        out2, _ = run(rt_default, "killed", resume + fix + tail, ok=False)
        if "Invalid LAMMPS restart file" not in out2:
            break
    assert "ERROR" not in out2, out2[-3000:]
    assert "static pre-load" not in out2 and "separated at step" in out2
    ev = np.loadtxt(k / "broken.dump", skiprows=9, ndmin=2)
    assert len(ev) == len(ev_whole) > 10
    assert {tuple(r) for r in ev.astype(int)} == {tuple(r) for r in ev_whole.astype(int)}
    np.testing.assert_allclose(thermo(out2)[-1][5], peak_whole, rtol=1e-9)
    np.testing.assert_allclose(float(re.search(r"^DISP_PEAK (\S+)", out2, re.M)[1]), disp_peak_whole, rtol=1e-9)


def test_the_tension_deck_with_grip_fix_and_tie_bonds(tmp_path):
    """examples/common/tension.lmp -var protocol static: with fix beam/grip and with tie bonds
    (the same beams, woodspec --grips fix | bonds) the same pre-load (1e-9) and peak (1e-6)."""
    from test_pull_protocol import run as deck_run
    (tmp_path / "common").symlink_to(REPO / "examples" / "common")
    (tmp_path.parent / "tools").exists() or (tmp_path.parent / "tools").symlink_to(REPO / "tools")
    res = {}
    for grips in ("fix", "bonds"):
        p, log, d = deck_run(tmp_path, grips, protocol="static", es_target=0.9, grips=grips,
                             spec="small" if grips == "fix" else "small_bonds")
        assert p.returncode == 0, (p.stdout + p.stderr)[-3000:]
        out = p.stdout + log
        ld = np.genfromtxt(d / "out" / f"{'small' if grips == 'fix' else 'small_bonds'}_load_displacement.csv",
                           delimiter=",", names=True)
        res[grips] = (preload_line(out), ld["load_nN"].max(), ld["disp_um"][0])
        assert "separated at step" in out
    np.testing.assert_allclose(res["bonds"][0]["pull"], res["fix"][0]["pull"], rtol=1e-9)
    np.testing.assert_allclose(res["bonds"][0]["load"], res["fix"][0]["load"], rtol=1e-9)
    np.testing.assert_allclose(res["bonds"][1], res["fix"][1], rtol=1e-6)
    np.testing.assert_allclose(res["fix"][2], res["fix"][0]["pull"], rtol=1e-9)    # the curve starts at the pre-load
