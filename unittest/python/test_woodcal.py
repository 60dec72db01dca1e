"""Tests of the calibration tool (tools/woodcal, tools/woodcal_cli.py) and the named
lattices (tools/woodspec/lattices.py, woodspec --lattice), issue 19 items 2-3.

Run:  /usr/bin/python3 -m pytest -q unittest/python/test_woodcal.py
"""
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools"))

import woodspec as ws  # noqa: E402
from woodcal import SPRUCE, calibrate, ring_moduli  # noqa: E402
from woodcal.fit import TABLE_RADIAL_UM, feasible_columns, ratio_bounds  # noqa: E402
from woodcal.model import sizes_for_columns  # noqa: E402
from woodspec.graded import graded_lattice_of  # noqa: E402
from woodspec.lattices import LATTICES  # noqa: E402

CAL = str(REPO / "tools" / "woodcal_cli.py")
SPEC = str(REPO / "tools" / "woodspec_cli.py")


def graded(**kw):
    return ws.Params(preset="block", cell_shape="graded", **kw)


def test_ratio_bounds_are_the_table():
    """At a column count the size ratio's interval ends where a radial size meets the
    table (40 um earlywood, 12 um latewood, or equal sizes); outside it, no count."""
    base = graded()
    lo, hi = ratio_bounds(base, 68)
    assert sizes_for_columns(base, lo, 68)[0] == pytest.approx(TABLE_RADIAL_UM[1], rel=1e-8)
    assert hi == pytest.approx(1.0, rel=1e-8)
    lo, _ = ratio_bounds(base, 100)
    assert sizes_for_columns(base, lo, 100)[1] == pytest.approx(TABLE_RADIAL_UM[0], rel=1e-8)
    N = feasible_columns(base)
    assert N[0] == 52 and N[-1] == 166          # 1 mm ring: 2 x 1000/40 = 50 gaps too few, 2 x 1000/12 = 166.7
    assert ratio_bounds(base, 50) is None and ratio_bounds(base, 168) is None


def test_calibration_recovers_known_lattice():
    """woodcal recovers a graded lattice inside the table (theta, Ec, both radial sizes and
    the column count) from its own moduli, from the paper's start values."""
    true = graded(theta_deg=16.0, Ec=9.0e6, Gc=4.5e6, radial_size_um=(36.0, 14.0))
    g, scale = graded_lattice_of(true)
    target = ring_moduli(true)[0]
    start = graded(theta_deg=12.0, Ec=1.1e7, radial_size_um=(40.0, 12.0))
    p, m, res = calibrate(start, target, columns=[g.N - 2, g.N, g.N + 2])
    assert res.n_columns == g.N
    for k in target:
        assert m[k] == pytest.approx(target[k], rel=1e-6), k
    assert p.theta_deg == pytest.approx(16.0, rel=1e-5)
    assert p.Ec == pytest.approx(9.0e6, rel=1e-5)
    assert p.Gc == pytest.approx(0.5 * p.Ec, rel=1e-12)
    assert p.radial_size_um[0] == pytest.approx(36.0 * scale, rel=1e-5)
    assert p.radial_size_um[1] == pytest.approx(14.0 * scale, rel=1e-5)


def test_calibration_recovers_regular_lattice():
    """The regular cell: h/l, theta and Ec recovered from the moduli of a known lattice."""
    true = ws.Params(preset="block", h_over_l=1.2, theta_deg=20.0, Ec=1.3e7)
    target = ring_moduli(true)[0]
    p, m, _ = calibrate(ws.Params(preset="block"), target)
    assert (p.h_over_l, p.theta_deg, p.Ec) == pytest.approx((1.2, 20.0, 1.3e7), rel=1e-5)


def test_spruce_lattice_is_the_fit():
    """LATTICES['spruce'] holds woodcal's spruce fit (equal weights, Gc = Ec/2) to the
    digits written, at its column count (the best of it and both neighbours)."""
    sp = LATTICES["spruce"]
    p, m, res = calibrate(graded(), SPRUCE, columns=[72, 74, 76])
    assert res.n_columns == 74 == graded_lattice_of(graded(theta_deg=sp["theta"], radial_size_um=tuple(
        sp["radial_size"])))[0].N
    assert p.theta_deg == pytest.approx(sp["theta"], rel=1e-5)
    assert p.Ec == pytest.approx(sp["Ec"], rel=1e-5)
    assert p.radial_size_um == pytest.approx(tuple(sp["radial_size"]), rel=1e-5)
    # the latewood size sits at the table's lower bound (the reason the goal is missed)
    assert p.radial_size_um[1] == pytest.approx(TABLE_RADIAL_UM[0], rel=1e-8)


def test_cli_output(tmp_path):
    """woodcal_cli.py: the four moduli of target, start and fit with their deviations, the
    bound reached, the lattice against the table, sensitivities, woodspec options that
    rebuild the fitted lattice."""
    r = subprocess.run(["/usr/bin/python3", CAL, "--columns", "74"], cwd=tmp_path, capture_output=True,
                       text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    out = r.stdout
    fit = re.search(r"^fit\s+(.*)$", out, re.M).group(1)
    vals = [float(v) for v in re.findall(r"([-+\d.e]+) \(\s*[-+\d.]+ %\)", fit)]
    devs = [float(v) for v in re.findall(r"\(\s*([-+\d.]+) %\)", fit)]
    assert len(vals) == 4 and len(devs) == 4
    for v, d, k in zip(vals, devs, ("E_R", "E_T", "G_RT", "nu_RT")):
        assert d == pytest.approx(100 * (v / SPRUCE[k] - 1), abs=0.06 + 100 * 5e-4 * v / SPRUCE[k])
    assert "d_late = 12 at its lower bound" in out
    assert re.search(r"radial cell size [\d.]+-[\d.]+ um \(table 12-40\), tangential 30 um", out)
    assert "wall thickness" in out and "(table 1.6-5 um" in out
    assert re.search(r"^nu_RT\s+[-\d.]+\s+-?0\.000\s+[-\d.]+$", out, re.M)   # nu does not depend on Ec (sign: round-off)
    opts = re.search(r"^woodspec options: (.*)$", out, re.M).group(1).split()
    s = subprocess.run(["/usr/bin/python3", SPEC, "block", "--periodic", *opts, "-o", "fit.data"], cwd=tmp_path,
                       capture_output=True, text=True)
    assert s.returncode == 0, s.stderr
    meta = json.load(open(tmp_path / "fit.json"))
    assert meta["lattice"]["columns_per_ring"] == 74
    assert meta["parameters"]["theta_deg"] == pytest.approx(LATTICES["spruce"]["theta"], rel=1e-5)


def test_cli_errors(tmp_path):
    r = subprocess.run(["/usr/bin/python3", CAL, "--columns", "40"], cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 2 and "within the table" in r.stderr
    r = subprocess.run(["/usr/bin/python3", CAL, "--target", "1", "2"], cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 2


def test_named_lattices(tmp_path):
    """woodspec --lattice: paper = the defaults (byte-identical files), spruce = the
    calibrated graded lattice, explicit options override the named lattice's values."""
    def run(*args):
        subprocess.run(["/usr/bin/python3", SPEC, "block", "--periodic", *args], cwd=tmp_path, check=True,
                       capture_output=True)
    run("-o", "a.data")
    run("--lattice", "paper", "-o", "b.data")
    assert (tmp_path / "a.data").read_bytes() == (tmp_path / "b.data").read_bytes()
    assert (tmp_path / "a.json").read_text() == (tmp_path / "b.json").read_text().replace("b.data", "a.data")
    run("--lattice", "spruce", "-o", "s.data")
    p = json.load(open(tmp_path / "s.json"))["parameters"]
    sp = LATTICES["spruce"]
    assert (p["cell_shape"], p["theta_deg"], p["Ec"], p["radial_size_um"], p["Gc"]) == (
        "graded", sp["theta"], sp["Ec"], sp["radial_size"], 0.5 * sp["Ec"])
    run("--lattice", "spruce", "--theta", "15", "-o", "t.data")
    assert json.load(open(tmp_path / "t.json"))["parameters"]["theta_deg"] == 15.0
    r = subprocess.run(["/usr/bin/python3", SPEC, "block", "--lattice", "pine"], cwd=tmp_path,
                       capture_output=True, text=True)
    assert r.returncode == 2 and "invalid choice: 'pine'" in r.stderr
