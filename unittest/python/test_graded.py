"""Tests of the ring-graded cell shape (tools/woodspec/graded.py), the general periodic
frame (tools/beamref/frame.py), issue 19 item 1 (the calibration: test_woodcal.py).

Run:  /usr/bin/python3 -m pytest -q unittest/python/test_graded.py
"""
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools"))

import woodspec as ws  # noqa: E402
from woodspec.lattice import HexLattice, WALL_H, offset_polygon_fraction  # noqa: E402
from woodspec.graded import GradedLattice, cell_densities  # noqa: E402
from beamref.honeycomb import Honeycomb, periodic_stiffness  # noqa: E402
from beamref.frame import periodic_frame_stiffness, specimen_stiffness  # noqa: E402

RHO_C = 1500.0


def eq5(x, rho_min=300.0, a=0.6110, b=2.0, c=0.6469):
    return rho_min * (1.0 + 2.0 * a * x ** b * np.exp(c * x))


_cache = {}


def graded(name):
    kw = dict(block=dict(preset="block", periodic=True), rt=dict(preset="rt"), tr=dict(preset="tr"))[name]
    if name not in _cache:
        _cache[name] = ws.build(ws.Params(cell_shape="graded", **kw))
    return _cache[name]


@pytest.mark.parametrize("name", ["block", "rt", "tr"])
def test_wall_local_density_is_eq5(name):
    """Every wall's local cell (h, its run, rise) with the wall's thickness has eq. 5's
    density at the wall midpoint, to round-off; thicknesses within the reported range."""
    s = graded(name)
    g = s.graded
    h, l, th = g.cell_geometry(g.wall_local_run(s.wall_col, s.wall_kind))
    c, sn = np.cos(th), np.sin(th)          # the relative density written out independently
    rho = (s.wall_w * (h + 2 * l) - (2 - sn) / (2 * c) * s.wall_w ** 2) / (2 * l * c * (h + l * sn))
    np.testing.assert_allclose(rho * RHO_C, eq5(s.wall_x), rtol=1e-12)
    lo, hi = s.meta["thickness"]["range_um"]
    assert lo <= s.wall_w.min() + 1e-12 and s.wall_w.max() <= hi + 1e-12


def test_block_geometry_and_cells():
    """Periodic graded block: h walls along T, T period and tangential size fixed, the
    h walls sit on the columns at ring position X_K / W; every cell's exact area fraction
    (its walls' own thicknesses) is eq. 5 at its centre within 4e-4 (interface cells aside),
    the ring mean is 500 kg/m^3 (eq. 5) and 0.2 % from it for the cells; radial sizes
    span the profile 40 -> 12 um (x common scale), 30 um tangential."""
    s = graded("block")
    g = s.graded
    d = s.pos[s.bonds[:s.n_walls, 1]] - s.pos[s.bonds[:s.n_walls, 0]]
    (xlo, xhi), (ylo, yhi) = s.box
    d[:, 0] -= (xhi - xlo) * np.round(d[:, 0] / (xhi - xlo))
    d[:, 1] -= (yhi - ylo) * np.round(d[:, 1] / (yhi - ylo))
    hw = s.wall_kind == WALL_H
    assert np.allclose(d[hw, 0], 0, atol=1e-9) and np.allclose(np.abs(d[hw, 1]), g.h)
    assert np.allclose(np.abs(d[~hw, 1]), g.s) and np.allclose(np.hypot(*d.T), s.wall_length)
    np.testing.assert_allclose(s.wall_x[hw], g.X[s.wall_col[hw] % g.N] / g.W, atol=1e-12)
    assert g.h + 2 * g.s == pytest.approx(30.0, rel=1e-12)
    assert yhi - ylo == pytest.approx(round((yhi - ylo) / g.a2) * g.a2, rel=1e-12)
    frac, area, r5 = cell_densities(g, s.ring, RHO_C)
    inner = np.ones(g.N, bool)
    inner[[0, 1, g.N - 1]] = False
    assert np.max(np.abs(frac[inner] / r5[inner] - 1)) < 4e-4
    assert s.ring.mean() == pytest.approx(500.0, abs=0.05)
    assert (frac * area).sum() / area.sum() * RHO_C == pytest.approx(500.0, rel=2e-3)
    lat = s.meta["lattice"]
    sc = lat["size_scale"]
    assert abs(sc - 1) < 0.02
    assert lat["radial_size_first_um"] == pytest.approx(40.0 * sc, rel=0.02)
    assert lat["radial_size_last_um"] == pytest.approx(12.0 * sc, rel=0.06)
    assert lat["cells_per_ring"] == g.N // 2 and 30 <= g.N // 2 <= 40
    assert s.meta["counts"]["nodes_deg3"] == s.n_nodes


def test_polygon_fraction_regular():
    """offset_polygon_fraction with equal walls = the overlap-corrected cell formula."""
    lat = HexLattice.from_cell_size(30.0, 1.5, 12.0)
    g = GradedLattice(h=lat.h, s=lat.l * lat.s, X=np.arange(40) * lat.l * lat.c, W=40 * lat.l * lat.c)
    V = g.cell_vertices(np.arange(3))
    for t in (1.0, 4.0, 8.0):
        np.testing.assert_allclose(offset_polygon_fraction(V, np.full((3, 6), t / 2)),
                                   lat.relative_density(t), rtol=1e-13)


def test_frame_general_equals_honeycomb():
    """The general periodic frame solver reproduces beamref.honeycomb for its 2-node cell."""
    c = Honeycomb(l=15.0, h=21.0, theta=math.radians(17.0), t=2.5, E=3.0, G=1.1)
    C = periodic_frame_stiffness(c.nodes(), [(0, 1), (1, 0), (1, 0)], [np.zeros(2), c.a2, c.a2 - c.a1],
                                 2.5, c.cell_area, E=3.0, G=1.1)
    np.testing.assert_allclose(C, periodic_stiffness(c), rtol=1e-11, atol=1e-14 * abs(C).max())


def test_uniform_graded_is_regular():
    """A graded block with the regular cell's radial size everywhere and uniform density
    has the exact moduli of the regular honeycomb (beamref.honeycomb)."""
    lat = HexLattice.from_cell_size(30.0, 1.5, 12.0)
    d = 2 * lat.l * lat.c
    s = ws.build(ws.Params(preset="block", periodic=True, cell_shape="graded", radial_size_um=(d, d),
                           ring_a=0.0, rho_min=500.0, ring_width_mm=33 * d * 1e-3, length_mm=33 * d * 1e-3,
                           width_mm=0.2))
    assert s.graded.N == 66
    C = specimen_stiffness(s, "continuous")
    t = lat.thickness(500.0 / RHO_C)
    C0 = periodic_stiffness(Honeycomb(l=lat.l, h=lat.h, theta=lat.theta, t=float(t), E=1.1e7))
    np.testing.assert_allclose(C, C0, rtol=1e-9, atol=1e-10 * abs(C0).max())


def test_cli_graded_errors(tmp_path):
    cli = str(REPO / "tools" / "woodspec_cli.py")
    r = subprocess.run(["/usr/bin/python3", cli, "rt", "--cell-shape", "graded", "--ring-tilt", "5"],
                       cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 2 and "ring tilt 0" in r.stderr
    r = subprocess.run(["/usr/bin/python3", cli, "rt", "--cell-shape", "graded", "--radial-size", "40", "0"],
                       cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 2 and "positive" in r.stderr


def test_regular_sidecar_unchanged():
    """The default (regular) sidecar lists no graded parameters (its output is unchanged)."""
    s = ws.build(ws.Params(preset="block"))
    assert "cell_shape" not in s.meta["parameters"] and "radial_size_um" not in s.meta["parameters"]
