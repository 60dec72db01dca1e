"""bond_style timoshenko: bad input stops with an ERROR that names the problem.

Each case runs lmp as a subprocess (timeout 60 s: no hang) and asserts a non-zero
exit, an ``ERROR`` line containing the expected text, and no crash (signal / MPI
abort message / segfault). A valid input of the same form runs (the cases differ
only in the one bad item). Two cases also run on 2 ranks.
"""
import pytest

import beamlib as bl

GOOD = dict(dimension="dimension 2", atom_style="atom_style bpm/sphere", comm="comm_modify vel yes",
            bond_style="bond_style timoshenko", coeff="bond_coeff 1 1000.0 2.0 1.0")

TEMPLATE = """
units micro
{dimension}
boundary f f p
{atom_style}
{comm}
{read}
{bond_style}
{coeff}
run 0
"""

CASES = {
    "E_zero": (dict(coeff="bond_coeff 1 0.0 2.0 1.0"), "Young's modulus E must be > 0"),
    "E_negative": (dict(coeff="bond_coeff 1 -5.0 2.0 1.0"), "Young's modulus E must be > 0"),
    "w_zero": (dict(coeff="bond_coeff 1 1000.0 0.0 1.0"), "wall thickness w must be > 0"),
    "w_negative": (dict(coeff="bond_coeff 1 1000.0 -2.0 1.0"), "wall thickness w must be > 0"),
    "depth_zero": (dict(coeff="bond_coeff 1 1000.0 2.0 0.0"), "depth must be > 0"),
    "depth_negative": (dict(coeff="bond_coeff 1 1000.0 2.0 -1.0"), "depth must be > 0"),
    "G_zero": (dict(coeff="bond_coeff 1 1000.0 2.0 1.0 0.0"), "shear modulus G must be > 0"),
    "G_negative": (dict(coeff="bond_coeff 1 1000.0 2.0 1.0 -400.0"), "shear modulus G must be > 0"),
    "E_nan": (dict(coeff="bond_coeff 1 nan 2.0 1.0"), "Expected floating point"),
    "too_few": (dict(coeff="bond_coeff 1 1000.0 2.0"), "Incorrect number of args for bond_coeff timoshenko"),
    "too_many": (dict(coeff="bond_coeff 1 1000.0 2.0 1.0 400.0 7.0"),
                 "Incorrect number of args for bond_coeff timoshenko"),
    "bad_type": (dict(coeff="bond_coeff 3 1000.0 2.0 1.0"), "Numeric index 3 is out of bounds"),
    "style_arg": (dict(bond_style="bond_style timoshenko yes"),
                  "Illegal bond_style timoshenko command: unknown argument yes"),
    "reference_value": (dict(bond_style="bond_style timoshenko reference wrapped"),
                        "reference must be image or minimum_image, got wrapped"),
    "reference_missing": (dict(bond_style="bond_style timoshenko reference"),
                          "Illegal bond_style timoshenko reference command: missing argument"),
    "reference_then_unknown": (dict(bond_style="bond_style timoshenko reference image yes"),
                               "Illegal bond_style timoshenko command: unknown argument yes"),
    "no_coeff": (dict(coeff=""), "Bond coeffs are not set"),
    "dimension_3": (dict(dimension="dimension 3"), "requires a 2d simulation"),
    "no_comm_vel": (dict(comm=""), "use 'comm_modify vel yes'"),
    "atom_style_bond": (dict(atom_style="atom_style bond"), "requires atom style bpm/sphere"),
    "atom_style_atomic": (dict(atom_style="atom_style atomic"), "Bond_style command when no bonds allowed"),
}


def script(d, **over):
    kw = dict(GOOD)
    kw.update(over)
    lat = bl.chain(2, 10.0)
    style = kw["atom_style"].split()[1]
    if style == "bpm/sphere":
        bl.write_data(d / "data.lat", lat["pos"], lat["bonds"], (-20, 40, -20, 20))
        kw["read"] = "read_data data.lat"
    elif style == "bond":
        (d / "data.lat").write_text("\n3 atoms\n2 bonds\n1 atom types\n1 bond types\n\n"
                                    "-20 40 xlo xhi\n-20 20 ylo yhi\n-0.5 0.5 zlo zhi\n\n"
                                    "Masses\n\n1 1.0\n\nAtoms # bond\n\n1 1 1 0 0 0\n2 1 1 10 0 0\n"
                                    "3 1 1 20 0 0\n\nBonds\n\n1 1 1 2\n2 1 2 3\n")
        kw["read"] = "read_data data.lat"
    else:
        kw["read"] = ("region box block -20 40 -20 20 -0.5 0.5\ncreate_box 1 box\n"
                      "create_atoms 1 single 0 0 0\nmass 1 1.0")
    if kw["dimension"] == "dimension 3":
        kw["read"] = kw["read"].replace("boundary f f p", "")
    return TEMPLATE.format(**kw)


def check_error(res, text):
    assert res.returncode != 0
    errs = res.errors()
    assert errs, res.text[-2000:]
    assert any(text in e for e in errs), (text, errs)
    for bad in ("Segmentation", "signal", "core dumped", "Backtrace"):
        assert bad not in res.text


def test_valid_input_runs(lmp):
    res = lmp(script(lmp.dir), timeout=60)
    assert not res.errors() and "Loop time" in res.text


@pytest.mark.parametrize("case", list(CASES))
def test_bad_input(lmp, case):
    over, text = CASES[case]
    res = lmp(script(lmp.dir, **over), check=False, timeout=60)
    check_error(res, text)


@pytest.mark.parametrize("case", ["E_negative", "no_comm_vel"])
def test_bad_input_parallel(lmp, case):
    over, text = CASES[case]
    res = lmp(script(lmp.dir, **over), np=2, check=False, timeout=60)
    check_error(res, text)


def test_bond_style_before_read_data(lmp):
    """Valid the other way round: bond_style before read_data (history made in init)."""
    d = lmp.dir
    lat = bl.chain(2, 10.0)
    bl.write_data(d / "data.lat", lat["pos"], lat["bonds"], (-20, 40, -20, 20))
    res = lmp("units micro\ndimension 2\nboundary f f p\natom_style bpm/sphere\ncomm_modify vel yes\n"
              "bond_style timoshenko\nread_data data.lat\nbond_coeff 1 1000.0 2.0 1.0\nrun 0\n"
              "displace_atoms all move 0 0.5 0 units box\nrun 0\n", timeout=60)
    assert not res.errors()


def test_bond_created_after_first_run(lmp):
    """A beam without a reference state stops the run with an error (not a crash)."""
    d = lmp.dir
    lat = bl.chain(2, 10.0)
    bl.write_data(d / "data.lat", lat["pos"], lat["bonds"], (-20, 40, -20, 20))
    res = lmp("units micro\ndimension 2\nboundary f f p\natom_style bpm/sphere\ncomm_modify vel yes\n"
              "read_data data.lat extra/bond/per/atom 2 extra/special/per/atom 4\n"
              "bond_style timoshenko\nbond_coeff 1 1000.0 2.0 1.0\nrun 0\n"
              "create_bonds single/bond 1 1 3\nrun 0\n", check=False, timeout=60)
    check_error(res, "beam 1-3 has no reference state")


@pytest.mark.parametrize("level, text", [("no-such-level", "is not a level of this build ("),
                                         ("default", None)])
def test_forced_instruction_set_level(lmp, monkeypatch, level, text):
    """WOODBEAM_BEAM_ISA (benchmarks): an unknown level is an ERROR that lists the build's
    levels; a level the CPU runs is used and named in the log."""
    monkeypatch.setenv("WOODBEAM_BEAM_ISA", level)
    res = lmp(script(lmp.dir), check=text is None, timeout=60)
    if text:
        check_error(res, text)
    else:
        assert f"beam loop compiled for {level} (levels of this build:" in res.text
