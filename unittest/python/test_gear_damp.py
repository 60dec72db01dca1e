"""fix gear `damp gamma_t gamma_r [group-ID]` and `enforce2d`: the drag of fix viscous
(-gamma_t v) and fix viscous/sphere (-gamma_r omega) and the 2d constraint of fix
enforce2d, applied inside fix gear's corrector loop (after every post_force fix, on
the predicted velocities, as those fixes do in post_force) instead of three more
passes over the atoms.

Checks: the run with the keywords equals the run with the three fixes bitwise
(thermo at 17 digits, final positions, velocities, forces and torques), for the bench
scene on a vibrating periodic block and on a notched specimen pulled until beams
break, on 1 and 2 ranks; examples/common/tension.lmp (which uses the keywords) equals
its former version with the three fixes; bad keyword values stop with a clear ERROR.
"""
import re
import subprocess
import sys

import pytest

from conftest import LMP, MPIRUN, REPO, copy_examples, run_lmp, prepare

sys.path.insert(0, str(REPO / "bench"))
import common as C  # noqa: E402

SMALL = ["--length", "0.8", "--width", "0.4", "--notch-depth", "0.1"]


def _final(path):
    return path.read_text().split("ITEM: ATOMS", 1)[1]


def _thermo(text):
    return re.findall(r"^\s+\d+\s+\S.*$", text.split("Step")[-1].split("Loop time")[0], re.M)


@pytest.mark.parametrize("np", [1, 2])
@pytest.mark.parametrize("kind", ["block", "notched"])
def test_damp_keyword_equals_separate_fixes(tmp_path, kind, np):
    if np > 1 and not MPIRUN:
        pytest.skip("no mpirun")
    if kind == "block":
        data, js = C.specimen("block", "blk", ["--length", "0.6", "--width", "0.6", "--periodic"],
                              workdir=tmp_path)
    else:
        data, js = C.specimen("rt", "rt_s", SMALL, workdir=tmp_path)
    res = {}
    for fused in (False, True):
        # pulled fast, strong drag: beams break within the run, the drag matters
        deck = C.scene_deck(data, js, 1500, thermo=250, dump_every=0, damp_in_gear=fused,
                            extra_run="thermo_modify format float %.17g",
                            var=dict(vel=5.0, t_ramp=0.001, damp=50.0))
        deck += (f"write_dump all custom final_{int(fused)}.dump id x y z vx vy vz omegax omegay "
                 "omegaz fx fy fz tqx tqy tqz modify sort id format float %.17g\n")
        assert ("fix damp lattice viscous" in deck) != fused
        r = run_lmp(deck, tmp_path, np=np)
        res[fused] = (_thermo(r.text), _final(tmp_path / f"final_{int(fused)}.dump"), r.thermo())
    assert len(res[True][0]) >= 6
    assert res[True][0] == res[False][0]
    assert res[True][1] == res[False][1]
    if kind == "notched":
        nbroken = res[True][2]["f_brk[1]"][-1] + res[True][2]["f_brk[2]"][-1]
        assert nbroken > 0, "no beam broke: the fracture path is not exercised"


def test_tension_deck_equals_three_fixes(tmp_path):
    """examples/common/tension.lmp with the keyword against the same deck with fix viscous,
    viscous/sphere and enforce2d (its former lines)."""
    ex = copy_examples(tmp_path, ["rt_tension"])
    deck = (ex / "common" / "tension.lmp").read_text()
    new = "fix gear all gear disc damp ${damp} ${damp} lattice enforce2d\n"
    assert new in deck
    assert not re.search(r"^fix \S+ \S+ (viscous|enforce2d)", deck, re.M)
    # the three fixes after the grips' (post_force, as they were)
    old = deck.replace(new, "fix gear all gear disc\n").replace(
        "timestep ${dt}\n",
        "fix damp lattice viscous ${damp}\n"
        "fix rdamp lattice viscous/sphere ${damp}\nfix 2d all enforce2d\ntimestep ${dt}\n")
    assert old.count("fix damp lattice viscous") == 1
    (ex / "common" / "tension_old.lmp").write_text(old)
    d = ex / "rt_tension"
    out = {}
    for name, body in (("new", "tension.lmp"), ("old", "tension_old.lmp")):
        (d / f"in.{name}").write_text(
            'variable preset index rt\nvariable spec index rt_small\n'
            'variable tool_args index "--length 0.8 --width 0.4 --notch-depth 0.1"\n'
            "variable dump_every index 100000\nvariable nsteps_max index 3000\n"
            "variable vel index 2.0\nvariable t_ramp index 0.5\n"
            f"include ../common/{body}\n"
            f"write_dump all custom out/final_{name}.dump id x y vx vy omegaz fx fy tqz "
            "modify sort id format float %.17g\n")
        p = prepare.run([LMP, "-in", f"in.{name}", "-log", f"log.{name}"], cwd=d, capture_output=True,
                           text=True, timeout=300, stdin=subprocess.DEVNULL)
        assert p.returncode == 0, (p.stdout + p.stderr)[-3000:]
        log = (d / f"log.{name}").read_text()
        assert ("fix 2d all enforce2d" in log) == (name == "old")
        out[name] = ((d / "out" / "rt_small_load_displacement.csv").read_text(),
                     _final(d / "out" / f"final_{name}.dump"))
    assert out["new"][0].count("\n") >= 30
    assert int(out["new"][0].strip().splitlines()[-1].split(",")[3]) > 0, "no rupture in the run"
    assert out["new"] == out["old"]


BASE = """units micro
dimension 2
boundary p p p
atom_style bpm/sphere
atom_modify map array sort 0 0.0
special_bonds lj/coul 0.0 1.0 1.0
bond_style timoshenko reference minimum_image    # the periodic block's walls wrap around the box
read_data {data}
comm_modify vel yes cutoff 40
group lattice type 1
group half id <= 100
{fix}
timestep 0.0008
run 10
"""


@pytest.mark.parametrize("args,msg", [
    ("damp 50", "Illegal fix gear damp command: missing argument"),
    ("damp -1 50", "Fix gear damp gamma_t and gamma_r must be finite and >= 0, not -1 and 50"),
    ("damp 50 -0.5 lattice", "Fix gear damp gamma_t and gamma_r must be finite and >= 0, not 50 and -0.5"),
    ("damp 50 inf", "Expected floating point parameter instead of 'inf'"),
    ("damp abc 50", "Expected floating point parameter instead of 'abc'"),
    ("damp 50 50 nosuch", "Fix gear damp group 'nosuch' does not exist"),
    ("damp 50 50 lattice extra", "Unknown fix gear keyword 'extra'"),
    ("enforce2d yes", "Unknown fix gear keyword 'yes'"),
])
def test_bad_damp_keyword(tmp_path, args, msg):
    data, _ = C.specimen("block", "blk", ["--length", "0.3", "--width", "0.3", "--periodic"],
                         workdir=tmp_path)
    r = run_lmp(BASE.format(data=data, fix=f"fix gear all gear disc {args}"), tmp_path, check=False)
    assert r.returncode != 0
    errs = r.errors()
    assert errs and msg in errs[0], r.text[-2000:]


def test_damp_group_outside_fix_group(tmp_path):
    data, _ = C.specimen("block", "blk", ["--length", "0.3", "--width", "0.3", "--periodic"],
                         workdir=tmp_path)
    r = run_lmp(BASE.format(data=data, fix="fix gear half gear disc damp 50 50 lattice"), tmp_path,
                check=False)
    errs = r.errors()
    assert errs and "Fix gear damp group 'lattice' has" in errs[0] and \
        "atoms outside the fix group 'half'" in errs[0], r.text[-2000:]


def test_damp_zero_equals_no_damp_and_group_default(tmp_path):
    """damp 0 0 changes nothing; without a group-ID the fix group is damped."""
    data, _ = C.specimen("block", "blk", ["--length", "0.3", "--width", "0.3", "--periodic"],
                         workdir=tmp_path)
    fixes = {"plain": "fix gear all gear disc enforce2d",
             "zero": "fix gear all gear disc damp 0 0 enforce2d",
             "all": "fix gear all gear disc damp 50 20 enforce2d",
             "sep": "fix gear all gear disc\nfix d all viscous 50\nfix r all viscous/sphere 20\n"
                    "fix 2d all enforce2d"}
    th = {}
    for k, f in fixes.items():
        deck = BASE.format(data=data, fix="velocity all create 1.0 4711\n" + f).replace(
            "run 10", "thermo_style custom step pe ke\nthermo_modify format float %.17g\nthermo 100\nrun 500")
        th[k] = run_lmp(deck, tmp_path).thermo()
    assert th["zero"] == th["plain"]
    assert th["all"] == th["sep"]
    assert th["all"]["KinEng"][-1] < th["plain"]["KinEng"][-1]
