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
from woodspec.graded import GradedLattice  # noqa: E402
from woodspec.graded_walls import cell_densities, cell_targets, local_rule, solve_ring_walls  # noqa: E402
from woodspec.errors import SpecimenError  # noqa: E402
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


def hexagon_mean_eq5(g, K, ring):
    """eq. 5 averaged over cell K's hexagon by adaptive quadrature of eq5(x) x width(x)
    (written out independently of cell_targets), kg/m^3."""
    from scipy.integrate import quad
    x0, x1, x2 = g.column_x(K - 1), g.column_x(K), g.column_x(K + 1)

    def rho(x):
        return float(eq5(np.mod(x / g.W, 1.0), ring.rho_min, ring.a, ring.b, ring.c))
    kw = dict(epsabs=0, epsrel=2e-14, limit=200)
    left = quad(lambda x: rho(x) * (g.h + 2 * g.s * (x - x0) / (x1 - x0)), x0, x1, **kw)[0]
    right = quad(lambda x: rho(x) * (g.h + 2 * g.s * (x2 - x) / (x2 - x1)), x1, x2, **kw)[0]
    return (left + right) / ((x2 - x0) * g.P)


@pytest.mark.parametrize("name", ["block", "rt", "tr"])
def test_every_cell_is_its_eq5_mean(name):
    """Every cell of the ring (interface cells included), with its walls' thicknesses as
    written to the specimen (continuous), has the mean of eq. 5 over its area to 1e-12
    (exact polygon-offset fraction against adaptive quadrature); the area mean of the cells
    is eq. 5's ring mean to 1e-12 (the cells tile the ring), and that is 500 kg/m^3 within
    the defaults' 4-digit rounding; thicknesses within the reported range."""
    s = graded(name)
    g = s.graded
    t_h, t_l = np.zeros(g.N), np.zeros(g.N)
    hw = s.wall_kind == WALL_H
    for sel, t in ((hw, t_h), (~hw, t_l)):
        col = s.wall_col[sel] % g.N
        t[col] = s.wall_w[sel]
        assert np.array_equal(t[col], s.wall_w[sel])          # one thickness per column and kind
        assert len(np.unique(col)) == g.N
    frac, area = cell_densities(g, t_h, t_l)
    ref = np.array([hexagon_mean_eq5(g, K, s.ring) for K in range(g.N)]) / RHO_C
    np.testing.assert_allclose(frac, ref, rtol=1e-12)
    mean = (frac * area).sum() / area.sum() * RHO_C
    assert mean == pytest.approx(s.ring.mean(), rel=1e-12)
    assert s.ring.mean() == pytest.approx(500.0, abs=0.05)
    assert s.meta["density"]["cells_mean_kgm3"] == pytest.approx(s.ring.mean(), rel=1e-12)
    assert s.meta["density"]["cells_max_rel_dev_target"] < 1e-12
    lo, hi = s.meta["thickness"]["range_um"]
    assert lo <= s.wall_w.min() + 1e-12 and s.wall_w.max() <= hi + 1e-12
    assert lo == pytest.approx(min(t_h.min(), t_l.min()), rel=1e-12)


def test_cell_targets_and_local_rule():
    """cell_targets = adaptive quadrature of eq. 5 over the hexagons (also for a
    non-integer exponent b: Gauss-Jacobi at the interface); the area-mean of the targets is
    the ring mean. The local rule alone (every wall the local cell's inversion at eq. 5 of
    its midpoint, the rule before) misses its cells by more than 1e-4 inside the ring and
    by more than 10 % beside the interface: the test above would fail with it."""
    s = graded("block")
    g = s.graded
    for ring in (s.ring, ws.RingFunction(300.0, 0.4, 1.7, 0.9)):
        tg = cell_targets(g, ring, RHO_C)
        ref = np.array([hexagon_mean_eq5(g, K, ring) for K in range(g.N)]) / RHO_C
        np.testing.assert_allclose(tg, ref, rtol=1e-13)
        area = (np.roll(g.gaps, 1) + g.gaps) * g.P
        assert (tg * area).sum() / area.sum() * RHO_C == pytest.approx(ring.mean(), rel=1e-13)
    frac0, _ = cell_densities(g, *local_rule(g, s.ring, RHO_C))
    dev0 = np.abs(frac0 / cell_targets(g, s.ring, RHO_C) - 1)
    assert 1e-4 < np.max(dev0[2:-1]) < 4e-4 and np.max(dev0) > 0.1


def test_wall_rule_is_local_correction():
    """The rule is the local rule times the factors exp(mu) of the two cells of each wall:
    the walls 12 columns or more from the interface move by less than 1 %, the Newton solve
    converges in a few steps; too dense a ring, or one whose small latewood cells cannot take
    the interface's correction (a void edge vanishes), is a SpecimenError."""
    s = graded("block")
    g = s.graded
    rw = solve_ring_walls(g, s.ring, RHO_C)
    t0_h, t0_l = local_rule(g, s.ring, RHO_C)
    K = np.arange(g.N)
    np.testing.assert_allclose(rw.t_h, t0_h * np.exp(rw.mu[K - 1] + rw.mu[(K + 1) % g.N]), rtol=1e-14)
    np.testing.assert_allclose(rw.t_l, t0_l * np.exp(rw.mu + rw.mu[(K + 1) % g.N]), rtol=1e-14)
    far = (K >= 12) & (K <= g.N - 12)
    assert np.max(np.abs(rw.t_h / t0_h - 1)[far]) < 0.01 and np.max(np.abs(rw.t_l / t0_l - 1)[far]) < 0.01
    assert rw.iterations <= 8 and rw.residual < 1e-13
    assert s.meta["density"]["walls_max_rel_change_local_rule"] == pytest.approx(rw.max_rel_change(), rel=1e-12)
    with pytest.raises(SpecimenError, match="local cell"):
        ws.build(ws.Params(cell_shape="graded", preset="block", periodic=True, rho_min=700.0))
    with pytest.raises(SpecimenError, match="void edge vanishes"):
        ws.build(ws.Params(cell_shape="graded", preset="block", periodic=True, radial_size_um=(16.0, 12.0)))


def test_block_geometry_and_cells():
    """Periodic graded block: h walls along T, T period and tangential size fixed, the
    h walls sit on the columns at ring position X_K / W; radial sizes span the profile
    40 -> 12 um (x common scale), 30 um tangential (the cells' densities: the tests above)."""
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
