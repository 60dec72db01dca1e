"""examples/common/crack_metrics.py on synthetic crack patterns with known answers:
direction, tortuosity and the growth phases of the main crack (the RT45 zig-zag measure)."""
import sys

import numpy as np
import pytest

from conftest import REPO

sys.path.insert(0, str(REPO / "examples" / "common"))
import crack_metrics as CM  # noqa: E402
from woodspec import events as E  # noqa: E402


def cracks(points, steps, mech=1):
    cr = np.zeros((len(points), len(E.EVENT_COLUMNS)))
    cr[:, E.STEP] = steps
    cr[:, E.MECH] = mech
    cr[:, E.XY] = points
    return cr


def test_straight_crack_direction_and_tortuosity():
    # a straight crack at 30 deg to x, midpoints 20 um apart, plus a far stray break
    s = np.arange(30) * 20.0
    pts = np.c_[s * np.cos(np.radians(30)), s * np.sin(np.radians(30))]
    cr = cracks(np.vstack([pts, [[2000.0, 2000.0]]]), np.arange(31))
    m = CM.metrics(cr, ring_angle=120.0)
    assert m["n_main"] == 30
    assert m["angle_load_deg"] == pytest.approx(30.0, abs=1e-6)
    assert m["angle_ring_deg"] == pytest.approx(90.0, abs=1e-6)
    assert m["tortuosity"] == pytest.approx(1.0, abs=1e-9)


@pytest.mark.parametrize("ring", [0.0, 45.0])
def test_growth_phases_of_a_zig_zag(ring):
    """Radial for 20 breaks, along the rings for 20, radial again for 20 (rings at `ring`
    degrees, R perpendicular): early radial, middle along the rings, late radial."""
    t = np.array([np.cos(np.radians(ring)), np.sin(np.radians(ring))])
    r = np.array([-t[1], t[0]])
    seg1 = np.outer(np.arange(20) * 25.0, r)
    seg2 = seg1[-1] + np.outer(np.arange(1, 21) * 25.0, t)
    seg3 = seg2[-1] + np.outer(np.arange(1, 21) * 25.0, r)
    cr = cracks(np.vstack([seg1, seg2, seg3]), np.arange(60) * 10)
    ph = CM.growth_phases(cr, ring)
    assert [p["n"] for p in ph] == [20, 20, 20]
    assert ph[0]["radial"] >= 0.8 and ph[0]["along_rings"] <= 0.2
    assert ph[1]["along_rings"] >= 0.8 and ph[1]["radial"] <= 0.2
    assert ph[2]["radial"] >= 0.8 and ph[2]["along_rings"] <= 0.2
    # the breaking order decides, not the position: reversed steps swap nothing here
    # (radial / along / radial is symmetric), but a ring-first order is seen as such
    cr2 = cracks(np.vstack([seg2, seg1, seg3]), np.arange(60) * 10)
    assert CM.growth_phases(cr2, ring)[0]["along_rings"] >= 0.8


def test_notch_crack_is_the_cluster_at_the_notch_not_the_largest():
    """A 10-wall crack from the notch tip and a 30-wall crack 1 mm away that broke first:
    the main crack is the far one, the notch crack the near one; the damage starts away
    from the notch (initiation share 0), and the notch crack's phases follow it alone."""
    tip = np.array([1200.0, 300.0])
    near = tip + np.outer(np.arange(10) * 25.0, [0.0, 1.0])          # radial if rings at 0 deg
    far = np.array([2200.0, 300.0]) + np.outer(np.arange(30) * 25.0, [1.0, 0.0])
    cr = cracks(np.vstack([near, far]), np.r_[np.arange(10) * 10 + 1000, np.arange(30) * 10])
    nc = CM.notch_crack(cr[:, E.XY], tip)
    assert nc.sum() == 10 and nc[:10].all()
    assert CM.main_crack(cr[:, E.XY]).sum() == 30
    assert CM.initiation_near(cr, tip, 300.0) == pytest.approx(0.0)
    ph = CM.growth_phases(cr, 0.0, crack=nc, nphase=3)
    assert [p["n"] for p in ph] == [4, 3, 3]
    assert all(p["radial"] == 1.0 for p in ph)
    # the notch breaks first: initiation share 1
    cr[:10, E.STEP] = np.arange(10)
    cr[10:, E.STEP] = 1000 + np.arange(30)
    assert CM.initiation_near(cr, tip, 300.0, frac=0.25) == pytest.approx(1.0)
    # nothing within reach of the notch tip: an empty notch crack
    assert CM.notch_crack(cr[10:, E.XY], tip).sum() == 0


def _small_rt(tmp_path):
    import woodspec as ws
    spec = ws.build(ws.Params(preset="rt", length_mm=0.8, width_mm=0.4, notch_depth_mm=0.1))
    ws.write_outputs(spec, str(tmp_path / "s.data"), str(tmp_path / "s.json"))
    import json
    from woodspec.lammps_io import read_data
    return spec, read_data(tmp_path / "s.data")["bonds"], json.loads((tmp_path / "s.json").read_text())


def test_bond_thickness_is_the_walls_thickness(tmp_path):
    """bond_thickness: every wall of the data file gets its quantised thickness (the
    specimen's wall_wq, in bond order), the tie beams NaN."""
    spec, bonds, meta = _small_rt(tmp_path)
    t = CM.bond_thickness(bonds, meta)
    np.testing.assert_allclose(t[:spec.n_walls], spec.wall_wq, rtol=1e-9)
    assert np.isnan(t[spec.n_walls:]).all() and len(t) > spec.n_walls


def test_crack_picture_shades_the_rings(tmp_path):
    """The crack picture's ring layer: the intact walls only, coloured by their thickness,
    darker and wider for thicker walls (latewood darker than earlywood)."""
    sys.path.insert(0, str(REPO / "examples" / "common"))
    import plot_tension as PT
    spec, bonds, meta = _small_rt(tmp_path)
    t = CM.bond_thickness(bonds, meta)
    seg = np.stack([spec.pos[bonds[:, 2] - 1], spec.pos[bonds[:, 3] - 1]], axis=1) * 1e-3
    intact = np.ones(len(bonds), bool)
    intact[:50] = False                                   # 50 broken walls
    lc = PT.ring_layer(seg, t, intact)
    sel = intact & ~np.isnan(t)
    np.testing.assert_array_equal(lc.get_array(), t[sel])
    assert len(lc.get_segments()) == sel.sum()
    grey = lc.to_rgba(lc.get_array())[:, 0]
    order = np.argsort(t[sel])
    assert np.all(np.diff(grey[order]) <= 1e-12) and grey[order[0]] - grey[order[-1]] > 0.5
    width = np.asarray(lc.get_linewidths())
    assert np.all(np.diff(width[order]) >= -1e-12) and width[order[-1]] > 2 * width[order[0]]
    late = t[sel] >= np.quantile(t[sel], 0.8)
    assert grey[late].mean() < grey[~late].mean() - 0.2
