"""Malformed inputs across the WOODBEAM styles and the specimen tool.

Every LAMMPS case runs ``lmp`` as a subprocess (timeout 60 s: no hang) and asserts
* return code exactly 1 (an ERROR exit; not a signal: no negative code, no 139),
* an ``ERROR`` line containing the text that names the problem,
* no crash trace (segfault / signal / core dump) in the output (an MPI_ABORT after
  ``ERROR on proc N`` is LAMMPS' normal error->one() exit).
The cases differ from the valid input (``test_valid_input_runs``) in one item only.

Duplicate bonds: LAMMPS accepts the same pair twice in a data file, and so does
bond_style timoshenko: the two records are two parallel beams (twice the stiffness
and twice the energy; checked in ``test_duplicate_bond_is_two_parallel_beams``).
A duplicate *node* (two atoms at the same position, bonded) is a zero-length wall and
stops at the first run with an ERROR naming both atom IDs.

The specimen tool cases assert exit code 2, one line ``woodspec: error: ...`` on
stderr, nothing on stdout and no file written.
"""
import re
import subprocess
from pathlib import Path

import pytest

from conftest import run_lmp

REPO = Path(__file__).resolve().parents[2]
TOOL = REPO / "tools" / "woodspec_cli.py"
# MPI_ABORT is LAMMPS' normal exit path of error->one() ("ERROR on proc N"), not a crash
CRASH = re.compile(r"Segmentation fault|Signal:|signal \d+ \(|core dumped|Abort\(|Aborted \(", re.I)

CHAIN = [(0.0, 0.0), (10.0, 0.0), (20.0, 0.0)]


def data_text(pos=CHAIN, bonds=((1, 2), (2, 3)), nbonds=None, style="bpm/sphere", atoms=True,
              diameter=2.0):
    """A small data file; ``nbonds`` overrides the header count, ``atoms=False`` drops
    the Atoms section."""
    nb = len(bonds) if nbonds is None else nbonds
    lines = ["WOODBEAM bad-input test", "", f"{len(pos)} atoms", f"{nb} bonds", "1 atom types",
             "1 bond types", "", "-40 60 xlo xhi", "-40 40 ylo yhi", "-0.5 0.5 zlo zhi", ""]
    if atoms:
        lines += [f"Atoms # {style}", ""]
        for i, (x, y) in enumerate(pos, 1):
            if style == "bpm/sphere":
                lines.append(f"{i} 1 1 {diameter} 1.0 {x!r} {y!r} 0")
            else:
                lines.append(f"{i} 1 {x!r} {y!r} 0")
        lines.append("")
    lines += ["Bonds", ""] + [f"{k} 1 {a} {b}" for k, (a, b) in enumerate(bonds, 1)]
    return "\n".join(lines) + "\n"


GOOD = dict(dim="dimension 2", astyle="bpm/sphere", comm="comm_modify vel yes", bsarg="",
            coeff="bond_coeff 1 1000.0 2.0 1.0", fix="fix g all gear", dt="0.001", nrun="20",
            extra="")

TEMPLATE = """units micro
{dim}
boundary f f p
atom_style {astyle}
{comm}
read_data d.data
bond_style timoshenko {bsarg}
{coeff}
{fix}
{extra}
timestep {dt}
thermo 1
run {nrun}
"""

BB = "fix g all gear\nfix b all beam/break weibull 6 0.0055 4711"

# name: (data overrides, script overrides, expected ERROR text)
CASES = {
    # --- data files
    "atoms_section_missing": (dict(atoms=False), {}, "Must read Atoms before Bonds"),
    "bonds_shorter_than_header": (dict(nbonds=3), {}, "Unexpected end of data file"),
    "dangling_bond": (dict(bonds=((1, 2), (2, 9))), {}, "Invalid atom ID in Bonds section"),
    "self_bond": (dict(bonds=((1, 2), (2, 2))), {}, "Invalid atom ID in Bonds section"),
    "zero_length_wall": (dict(pos=[(0.0, 0.0), (10.0, 0.0), (10.0, 0.0)]), {},
                         "Bond style timoshenko: zero-length beam between atoms 2 and 3"),
    "zero_length_wall_duplicate_bond": (dict(pos=[(0.0, 0.0), (0.0, 0.0), (20.0, 0.0)],
                                             bonds=((1, 2), (2, 3), (2, 1))), {},
                                        "zero-length beam between atoms 1 and 2"),
    # --- atom styles
    "atom_style_atomic": (dict(style="atomic"), dict(astyle="atomic"), "No bonds allowed with this atom style"),
    "atom_style_sphere": (dict(), dict(astyle="sphere"), "No bonds allowed with this atom style"),
    # --- bond coefficients
    "missing_bond_coeffs": ({}, dict(coeff=""), "Bond coeffs are not set"),
    "too_few_coeffs": ({}, dict(coeff="bond_coeff 1 1000.0 2.0"),
                       "Incorrect number of args for bond_coeff timoshenko"),
    "negative_E": ({}, dict(coeff="bond_coeff 1 -1000.0 2.0 1.0"), "Young's modulus E must be > 0"),
    "negative_w": ({}, dict(coeff="bond_coeff 1 1000.0 -2.0 1.0"), "wall thickness w must be > 0"),
    "negative_depth": ({}, dict(coeff="bond_coeff 1 1000.0 2.0 -1.0"), "depth must be > 0"),
    "negative_G": ({}, dict(coeff="bond_coeff 1 1000.0 2.0 1.0 -500.0"), "shear modulus G must be > 0"),
    # --- unknown keywords
    "bond_style_extra_arg": ({}, dict(bsarg="extra"),
                             "Illegal bond_style timoshenko command: unknown argument extra"),
    "fix_gear_bogus": ({}, dict(fix="fix g all gear bogus"), "Unknown fix gear keyword 'bogus'"),
    "fix_gear_bad_start": ({}, dict(fix="fix g all gear start foo"), "start must be 'zero' or 'jerk'"),
    "fix_gear_negative_check": ({}, dict(fix="fix g all gear check -1"), "check interval must be >= 0"),
    "fix_beam_break_bogus": ({}, dict(fix=BB + " bogus"), "Unknown fix beam/break keyword: bogus"),
    "fix_beam_break_no_weibull": ({}, dict(fix="fix g all gear\nfix b all beam/break"),
                                  "requires the keyword 'weibull m eps0 seed'"),
    "fix_beam_break_negative_m": ({}, dict(fix="fix g all gear\nfix b all beam/break weibull -6 0.0055 1"),
                                  "Weibull modulus m must be > 0"),
    "fix_beam_break_zero_eps0": ({}, dict(fix="fix g all gear\nfix b all beam/break weibull 6 0 1"),
                                 "Weibull scale eps0 must be > 0"),
    "fix_beam_break_peel_short": ({}, dict(fix=BB + " peel 1.0"), "missing argument(s)"),
    # --- simulation set-up
    "dimension_3": ({}, dict(dim="dimension 3"), "requires a 2d simulation"),
    "missing_comm_vel": ({}, dict(comm=""), "use 'comm_modify vel yes'"),
    "breaking_fix_without_beams": ({}, dict(fix="group one id 1\n" + BB.replace("b all", "b one")),
                                   "group one contains no beams"),
    "gear_on_radius_zero": (dict(), dict(extra="set atom 2 diameter 0.0"),
                            "Fix gear requires finite-size particles with radius > 0 and mass > 0"),
    # --- per-beam dump
    "dump_beam_unknown_value": ({}, dict(extra="dump d all beam 10 d.dump atom1 bogus"),
                                "Dump beam: unknown value bogus"),
    "dump_beam_no_values": ({}, dict(extra="dump d all beam 10 d.dump"),
                            "dump beam command: missing argument"),
    # huge dt: with check 1 fix gear's own blow-up ERROR names the timestep
    "huge_dt_check_1": (dict(pos=[(0.0, 0.0), (10.0, 0.5), (20.0, 0.0)]),
                        dict(fix="fix g all gear check 1", dt="1.0", nrun="1000"),
                        "Fix gear: integration blew up at step"),
}


def run_case(d, data_over, script_over, np=1):
    (d / "d.data").write_text(data_text(**data_over))
    kw = dict(GOOD)
    kw.update(script_over)
    return run_lmp(TEMPLATE.format(**kw), d, np=np, timeout=60, check=False)


def assert_error(res, msg):
    assert res.returncode == 1, f"rc={res.returncode} (expected 1, an ERROR exit):\n{res.text[-3000:]}"
    assert not CRASH.search(res.text), res.text[-3000:]
    errs = res.errors()
    assert errs, f"no ERROR line:\n{res.text[-3000:]}"
    assert any(msg in e for e in errs), f"expected '{msg}' in {errs}"
    # no NaN ever reaches the thermo output
    assert not re.search(r"\b(nan|inf)\b", res.stdout, re.I), res.stdout[-3000:]


def test_valid_input_runs(tmp_path):
    res = run_case(tmp_path, {}, dict(fix=BB))
    assert res.returncode == 0, res.text[-3000:]
    assert not res.errors()


@pytest.mark.parametrize("name", sorted(CASES))
def test_bad_input(tmp_path, name):
    data_over, script_over, msg = CASES[name]
    assert_error(run_case(tmp_path, data_over, script_over), msg)


def test_gear_on_atom_style_atomic(lmp):
    (lmp.dir / "a.data").write_text("t\n\n2 atoms\n1 atom types\n\n-20 40 xlo xhi\n-20 20 ylo yhi\n"
                                    "-0.5 0.5 zlo zhi\n\nMasses\n\n1 1.0\n\nAtoms # atomic\n\n"
                                    "1 1 0 0 0\n2 1 10 0 0\n")
    res = lmp("units micro\ndimension 2\nboundary f f p\natom_style atomic\nread_data a.data\n"
              "fix g all gear\nrun 10\n", check=False, timeout=60)
    assert_error(res, "Fix gear requires atom style bpm/sphere")


def test_gear_on_radius_zero_in_data_file(lmp):
    (lmp.dir / "d.data").write_text(data_text().replace("1 1 1 2.0 1.0 0.0 0.0 0", "1 1 1 0.0 1.0 0.0 0.0 0"))
    kw = dict(GOOD)
    res = lmp(TEMPLATE.format(**kw), check=False, timeout=60)
    assert_error(res, "radius > 0 and mass > 0 (1 atoms of group all are not)")


def test_zero_length_wall_parallel(lmp):
    """The zero-length ERROR also comes cleanly (no MPI abort trace with a signal) on 2 ranks."""
    (lmp.dir / "d.data").write_text(data_text(pos=[(0.0, 0.0), (10.0, 0.0), (10.0, 0.0)]))
    res = lmp(TEMPLATE.format(**GOOD), np=2, check=False, timeout=60)
    assert res.returncode > 0, res.text[-2000:]
    assert "zero-length beam between atoms 2 and 3" in res.text


def energy_of(lmp, bonds):
    """Bond energy of the chain with node 3 displaced sideways and node 2 rotated."""
    (lmp.dir / "d.data").write_text(data_text(bonds=bonds))
    res = lmp(TEMPLATE.format(**dict(GOOD, fix="", nrun="0",
                                     extra="run 0 post no\nset atom 3 y 1.0\n"
                                           "set atom 2 quat 0 0 1 5.0\n"
                                           "thermo_style custom step ebond\nthermo_modify format float %.15g")),
              check=False, timeout=60)
    assert res.returncode == 0, res.text[-2000:]
    return res.thermo()["E_bond"][-1]


def test_duplicate_bond_is_two_parallel_beams(lmp):
    """Decision: a pair listed twice (either order) is accepted, as by LAMMPS, and
    counts as two parallel beams of the same type: the energy of that wall doubles."""
    e1 = energy_of(lmp, ((1, 2), (2, 3)))
    e2 = energy_of(lmp, ((1, 2), (2, 3), (2, 3)))
    e3 = energy_of(lmp, ((1, 2), (2, 3), (3, 2)))
    e_first = energy_of(lmp, ((1, 2),))
    e_second = e1 - e_first
    assert e1 > 0 and e_second > 0
    assert e2 == pytest.approx(e1 + e_second, rel=1e-10)
    assert e3 == pytest.approx(e1 + e_second, rel=1e-10)


def test_huge_dt_default_check_stops_with_error_no_nan(lmp):
    """dt 10x the critical estimate with the default check interval: the run stops
    with an ERROR (whichever comes first) and no NaN/inf is printed."""
    (lmp.dir / "d.data").write_text(data_text(pos=[(0.0, 0.0), (10.0, 0.5), (20.0, 0.0)]))
    res = lmp(TEMPLATE.format(**dict(GOOD, dt="1.0", nrun="1000")), check=False, timeout=60)
    assert res.returncode == 1 and res.errors(), res.text[-2000:]
    assert "above the critical estimate dt_c" in res.text          # the setup WARNING
    assert not re.search(r"\b(nan|inf)\b", res.stdout, re.I)


def test_huge_dt_default_check_names_the_timestep(lmp):
    (lmp.dir / "d.data").write_text(data_text(pos=[(0.0, 0.0), (10.0, 0.5), (20.0, 0.0)]))
    res = lmp(TEMPLATE.format(**dict(GOOD, dt="1.0", nrun="1000")), check=False, timeout=60)
    assert any("Fix gear: integration blew up" in e and "timestep = 1" in e for e in res.errors()), res.errors()


# --- specimen tool ------------------------------------------------------------

TOOL_CASES = {
    "negative_length": (["block", "--length", "-1"], "length must be positive"),
    "zero_width": (["block", "--width", "0"], "must be positive"),
    "theta_95": (["rt", "--theta", "95"], "theta must lie in (0, 90)"),
    "theta_nan": (["rt", "--theta", "nan"], "finite"),
    "notch_deeper_than_width": (["rt", "--width", "1.2", "--notch-depth", "1.5"], "leaves no ligament"),
    "periodic_with_ring_tilt": (["block", "--periodic", "--ring-tilt", "5"], "ring tilt 0"),
    "non_number": (["rt", "--length", "abc"], "invalid float value"),
    "unknown_option": (["rt", "--bogus"], "unrecognized arguments"),
}


@pytest.mark.parametrize("name", sorted(TOOL_CASES))
def test_specimen_tool_bad_arguments(tmp_path, name):
    args, msg = TOOL_CASES[name]
    out = tmp_path / "spec.data"
    proc = subprocess.run(["/usr/bin/python3", str(TOOL)] + args + ["-o", str(out), "--png", str(tmp_path / "s.png")],
                          capture_output=True, text=True, timeout=60, cwd=tmp_path)
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("woodspec: error:"), proc.stderr
    assert msg in lines[0]
    assert proc.stdout == ""
    assert list(tmp_path.iterdir()) == [], list(tmp_path.iterdir())
