"""fix beam/grip against the tie bonds it replaces (examples/common/tension.lmp -var grips).

The specimen tool writes the same specimen twice: --grips bonds (a tie bond from every
border node to its loading point) and --grips fix (no tie bonds; the border nodes in
molecules 2 and 3, tied by fix beam/grip with the section of the tie bond types).
Checks, to round-off (1e-12 of the largest load; the two sum the same terms in another
order):
* the force and torque on every atom, loading points included, after the loading points
  and a node are moved and turned from the reference, on 1 and 2 ranks; the fix's vector
  is the load on its loading point; the ties' energy (pe - ebond) equals the bonds' share;
* the notched RT deck on the small specimen to final failure: load-displacement curves
  (both loading points, 1e-9 of the peak) and the broken walls (same set, steps, mechanisms);
* restart: read_restart continues the run as the run that wrote the file does;
* hold yes against fix setforce on the loading points: the same pull bit for bit, the
  fix's vector equals setforce's load;
* memory: no special list of the loading points' length (max special 3, not the ties);
* bad input: each a LAMMPS ERROR naming the problem; the deck refuses a specimen written
  for the other grips and an unknown -var grips.
"""
import json
import re
import sys
import subprocess
from pathlib import Path

import numpy as np
import pytest

from conftest import LMP, copy_examples, run_lmp
from rt_runs import differences, finish_rt, start_rt

REPO = Path(__file__).resolve().parents[2]
TOOL = REPO / "tools" / "woodspec_cli.py"
SPEC_VARS = REPO / "tools" / "woodspec" / "deck_vars.py"
SMALL = ["--length", "0.8", "--width", "0.4", "--notch-depth", "0.1"]
PY = "/usr/bin/python3"


@pytest.fixture(scope="module")
def specs(tmp_path_factory):
    d = tmp_path_factory.mktemp("grip")
    for g in ("bonds", "fix"):
        subprocess.run([PY, str(TOOL), "rt", *SMALL, "--grips", g, "-o", str(d / f"{g}.data")], check=True,
                       capture_output=True)
        subprocess.run([PY, str(SPEC_VARS), str(d / f"{g}.json"), str(d / f"{g}.vars")], check=True)
    return d


HEAD = """units micro
dimension 2
boundary s s p
atom_style bpm/sphere
atom_modify map array sort 0 0.0
special_bonds lj/coul 0.0 1.0 1.0
newton on on
bond_style timoshenko
read_data {g}.data
comm_modify vel yes cutoff {cut}
include {g}.vars
"""
GRIPS = """group tl molecule 2
group tr molecule 3
fix tl tl beam/grip ${lp_left} ${tie_lo}
fix tr tr beam/grip ${lp_right} ${tie_hi}
"""
# references at the first run, then the loading points and node 5 moved and turned
LOADS = """run 0
set atom ${lp_right} x $(x[v_lp_right]+3.0) y $(y[v_lp_right]+1.0) quat 0 0 1 5
set atom ${lp_left} x $(x[v_lp_left]-0.5) quat 0 0 1 -3
set atom 5 x $(x[5]+0.3) quat 0 0 1 2
thermo_style custom step pe ebond
thermo_modify format float %.17g
run 0
write_dump all custom forces.{g}.{np}.dump id type fx fy tqz modify format float %.17g sort id
"""
VEC = 'print "GRIPVEC $(f_tr[1]:%.17g) $(f_tr[2]:%.17g) $(f_tr[3]:%.17g) $(f_tr[4]) $(f_tl[4])"\n'


def deck(g, np_=1, body=LOADS, cut=None):
    head = HEAD.replace("{g}", g).replace("{cut}", str(cut or (1500.0 if g == "bonds" else 40.0)))
    return head + (GRIPS if g == "fix" else "") + body.replace("{g}", g).replace("{np}", str(np_))


def forces(path):
    return np.loadtxt(path, skiprows=9)


def test_tool_writes_the_tied_nodes_instead_of_the_ties(specs):
    """--grips fix: the same atoms and walls, no tie bonds; molecule 2 (3) = exactly the
    nodes tied to the left (right) loading point by --grips bonds; short ghost cutoff."""
    sys.path.insert(0, str(REPO / "tools"))
    from woodspec.lammps_io import read_data
    b, f = read_data(specs / "bonds.data"), read_data(specs / "fix.data")
    np.testing.assert_array_equal(b["atoms"][:, [0, 2, 3, 4, 5, 6]], f["atoms"][:, [0, 2, 3, 4, 5, 6]])
    np.testing.assert_array_equal(b["bond_coeffs"], f["bond_coeffs"])
    jb = json.loads((specs / "bonds.json").read_text())
    ties = np.arange(len(b["bonds"])) >= len(f["bonds"])
    np.testing.assert_array_equal(b["bonds"][~ties], f["bonds"])
    mol = dict(zip(f["atoms"][:, 0].astype(int), f["atoms"][:, 1].astype(int)))
    for side, lp, m in (("left", "left_id", 2), ("right", "right_id", 3)):
        tied = b["bonds"][ties & (b["bonds"][:, 3] == jb["loading_points"][lp]), 2]
        assert len(tied) == jb["loading_points"]["ties"][side] > 0
        assert sorted(tied) == sorted(i for i, v in mol.items() if v == m)
    assert set(mol.values()) == {1, 2, 3}
    vb, vf = ((specs / f"{g}.vars").read_text() for g in ("bonds", "fix"))
    cut = lambda v: float(re.search(r"ghost_cut equal (\S+)", v).group(1))
    lat = jb["lattice"]
    assert cut(vf) == round(1.2 * max(lat["h_um"], lat["l_um"]) + 10.0, 3) < cut(vb)
    assert "grip_fix equal 1" in vf and "grip_fix equal 0" in vb


@pytest.mark.parametrize("np_", [1, 2])
def test_loads_equal_tie_bonds(specs, np_):
    rb = run_lmp(deck("bonds", np_), specs, np=np_)
    rf = run_lmp(deck("fix", np_, LOADS + VEC), specs, np=np_)
    a, b = forces(specs / f"forces.bonds.{np_}.dump"), forces(specs / f"forces.fix.{np_}.dump")
    assert (a[:, :2] == b[:, :2]).all()
    scale = np.abs(a[:, 2:]).max(axis=0)
    assert (scale > 0).all()
    np.testing.assert_array_less(np.abs(a[:, 2:] - b[:, 2:]).max(axis=0), 1e-12 * scale)
    # the loading points' loads are large (the moved ends), not round-off
    lp = a[:, 1] == 3
    assert np.hypot(a[lp, 2], a[lp, 3])[0] > 1e-3 * scale[:2].max()
    # the fix's vector: the load on its loading point, and the number of ties
    vec = [l.split()[1:] for l in rf.text.splitlines() if l.startswith("GRIPVEC")][-1]
    np.testing.assert_allclose([float(v) for v in vec[:3]], b[lp, 2:][0], rtol=0, atol=1e-12 * scale.max())
    nb = int(re.search(r"(\d+) bonds", (specs / "bonds.data").read_text()[:400]).group(1))
    nf = int(re.search(r"(\d+) bonds", (specs / "fix.data").read_text()[:400]).group(1))
    assert int(vec[3]) + int(vec[4]) == nb - nf > 0
    # energy: the ties' share is in ebond with bonds, in pe (not ebond) with the fix
    tb, tf = rb.thermo(), rf.thermo()
    assert tb["PotEng"][-1] == pytest.approx(tf["PotEng"][-1], rel=1e-12)
    assert tf["E_bond"][-1] < tb["E_bond"][-1] * (1 - 1e-6)


def test_no_long_special_lists(specs):
    rb = run_lmp(deck("bonds", body="run 0\n"), specs)
    rf = run_lmp(deck("fix", body="run 0\n"), specs)
    special = lambda r: int(re.search(r"(\d+) = max # of special neighbors", r.text).group(1))
    ties = json.loads((specs / "bonds.json").read_text())["loading_points"]["ties"]
    assert special(rb) == max(ties["left"], ties["right"]) > 3    # the loading points' ties
    assert special(rf) == 3                                       # a honeycomb node's walls


PULL = """group lattice type 1
fix gear all gear disc damp 10 10 lattice enforce2d
group left id ${lp_left}
group right id ${lp_right}
fix hold left setforce 0 0 0
fix pull right setforce 0 0 0
velocity right set 2.0 0 0
timestep 0.0008
run 400
write_dump all custom pull.{g}.dump id x y vx vy omegaz fx fy modify format float %.17g sort id
"""


def pull_deck(g, restart=None):
    body = PULL
    if restart == "write":
        body = body.replace("run 400", "run 200\nwrite_restart pull.restart\nrun 200")
    return deck(g, body=body)


def test_restart_continues_the_run(specs):
    # run 200 + run 200 (a run boundary restarts fix gear's start-up, with or without
    # the fix: the reference is the same two runs, not one run 400)
    run_lmp(pull_deck("fix", restart="write"), specs)
    cont = """read_restart pull.restart
comm_modify vel yes cutoff 40
include fix.vars
group tl molecule 2
group tr molecule 3
fix tl tl beam/grip ${lp_left} ${tie_lo}
fix tr tr beam/grip ${lp_right} ${tie_hi}
group lattice type 1
fix gear all gear disc damp 10 10 lattice enforce2d
group left id ${lp_left}
group right id ${lp_right}
fix hold left setforce 0 0 0
fix pull right setforce 0 0 0
timestep 0.0008
run 200
write_dump all custom pull.restart.dump id x y vx vy omegaz fx fy modify format float %.17g sort id
"""
    head = HEAD.split("atom_style")[0]
    run_lmp(head + cont, specs)
    a, b = forces(specs / "pull.fix.dump"), forces(specs / "pull.restart.dump")
    scale = np.abs(a).max(axis=0)
    np.testing.assert_array_less(np.abs(a - b).max(axis=0), 1e-12 * scale + 1e-300)


@pytest.mark.parametrize("np_", [1, 2])
def test_hold_is_setforce_on_the_loading_point(specs, np_):
    """hold yes zeroes the loading point's force after the ties' load as fix setforce 0 0 0
    does after the fix: the same pull, bit for bit (positions, velocities, rotations,
    forces of every atom), and the fix's vector is setforce's load (exactly)."""
    load = ('print "LOADS $(f_{a}[1]:%.17g) $(f_{a}[2]:%.17g) $(f_{b}[1]:%.17g) $(f_{b}[2]:%.17g)"\n'
            "run 0 post no\n")
    held = (pull_deck("fix").replace("fix hold left setforce 0 0 0\nfix pull right setforce 0 0 0\n", "")
            .replace(GRIPS, GRIPS.replace("${tie_lo}", "${tie_lo} hold yes").replace("${tie_hi}", "${tie_hi} hold yes")))
    assert "setforce" not in held and held.count("hold yes") == 2
    out = {}
    for name, script, a, b in (("setforce", pull_deck("fix"), "hold", "pull"), ("hold", held, "tl", "tr")):
        script = script.replace("pull.fix.dump id x y vx vy omegaz fx fy", f"pull.{name}.dump id x y vx vy omegaz fx fy tqz")
        r = run_lmp(script + load.format(a=a, b=b), specs, np=np_)
        out[name] = (forces(specs / f"pull.{name}.dump"),
                     [l.split()[1:] for l in r.text.splitlines() if l.startswith("LOADS")][-1])
    assert np.abs(out["setforce"][0][:, 1]).max() > 0.5      # the pulled point moved
    np.testing.assert_array_equal(out["hold"][0], out["setforce"][0])
    assert out["hold"][1] == out["setforce"][1] and float(out["hold"][1][2]) != 0.0


def test_pull_to_failure_same_curve_and_broken_walls(tmp_path):
    """The notched RT deck on the small specimen to final failure, both grips side by side."""
    for g in ("bonds", "fix"):
        (tmp_path / g).mkdir()
    runs = {g: start_rt(LMP, tmp_path / g, small=True, var={"grips": g}) for g in ("bonds", "fix")}
    res = {g: finish_rt(r, timeout=600) for g, r in runs.items()}
    curves = {g: np.genfromtxt(next((d / "out").glob("*_load_displacement.csv")), delimiter=",", names=True)
              for g, (_, d) in runs.items()}
    a, b = curves["bonds"], curves["fix"]
    assert len(a) == len(b) > 10
    np.testing.assert_allclose(b["load_nN"], a["load_nN"], rtol=0, atol=1e-9 * res["bonds"]["peak"])
    np.testing.assert_allclose(b["load_left_nN"], a["load_left_nN"], rtol=0, atol=1e-9 * res["bonds"]["peak"])
    diff = differences(res["bonds"], res["fix"])
    assert len(res["bonds"]["broken"]) > 20
    assert diff["only_a"] == [] and diff["only_b"] == [] and diff["step_max"] == 0
    assert "fix tie_left ties_left beam/grip" in (runs["fix"][1] / "log.lammps").read_text()


BAD = {
    "missing loading point": ("fix tl tl beam/grip 99999 ${tie_lo}", "loading point atom ID 99999 does not exist"),
    "loading point in group": ("fix tl all beam/grip ${lp_left} ${tie_lo}", "is in the fix group all"),
    "not a bond type": ("fix tl tl beam/grip ${lp_left} 999", "tie bond type 999 is not a bond type"),
    "arguments": ("fix tl tl beam/grip ${lp_left}", "Illegal fix beam/grip command"),
    "hold without value": ("fix tl tl beam/grip ${lp_left} ${tie_lo} hold", "Illegal fix beam/grip command"),
    "hold value": ("fix tl tl beam/grip ${lp_left} ${tie_lo} hold maybe", "hold must be 'yes' or 'no', got 'maybe'"),
    "keyword": ("fix tl tl beam/grip ${lp_left} ${tie_lo} grab yes", "Unknown fix beam/grip keyword 'grab'"),
    "empty group": ("group none empty\nfix tl none beam/grip ${lp_left} ${tie_lo}", "group none has no atoms"),
    "after setforce": ("group left id ${lp_left}\nfix hold left setforce 0 0 0\n"
                       "fix tl tl beam/grip ${lp_left} ${tie_lo}", "must be defined before fix setforce hold"),
}
TINY = """units micro
dimension {dim}
atom_style {style}
region b block 0 10 0 10 -0.5 0.5
create_box 1 b {box}
create_atoms 1 single 1 1 0
fix g all beam/grip 1 1
run 0
"""


@pytest.mark.parametrize("case", list(BAD))
def test_bad_input_is_an_error(specs, case):
    line, msg = BAD[case]
    script = deck("fix", body="").replace(GRIPS, "group tl molecule 2\n") + line + "\nrun 0\n"
    r = run_lmp(script, specs, check=False, timeout=60)
    assert r.returncode == 1 and any(msg in e for e in r.errors()), r.text[-2000:]


@pytest.mark.parametrize("dim, style, box, msg", [
    (3, "bpm/sphere", "bond/types 1 extra/bond/per/atom 1", "requires a 2d simulation (dimension 2), this one is 3d"),
    (2, "atomic", "", "requires atom style bpm/sphere"),
])
def test_bad_simulation_is_an_error(tmp_path, dim, style, box, msg):
    r = run_lmp(TINY.format(dim=dim, style=style, box=box), tmp_path, check=False, timeout=60)
    assert r.returncode == 1 and any(msg in e for e in r.errors()), r.text[-2000:]


@pytest.mark.parametrize("grips, msg", [
    ("fix", "rt_small.data was written for the other grips"),
    ("ties", "-var grips must be fix or bonds, not ties"),
])
def test_deck_refuses_the_other_grips(tmp_path, specs, grips, msg):
    """The deck on a specimen with tie bonds (-var spec) and -var grips fix stops before
    read_data, as does an unknown -var grips."""
    d = copy_examples(tmp_path, ["rt_tension"]) / "rt_tension"
    for ext in ("data", "json", "vars"):
        (d / f"rt_small.{ext}").write_bytes((specs / f"bonds.{ext}").read_bytes())
    r = run_lmp("include in.rt_tension\n", d, check=False, timeout=120, var={"spec": "rt_small", "grips": grips})
    assert r.returncode == 1 and msg in r.text and "Reading data file" not in r.text, r.text[-2000:]
