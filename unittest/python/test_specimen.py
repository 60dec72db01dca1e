"""Tests of the specimen tool tools/woodspec (issue 6).

Run:  cd /work/main && /usr/bin/python3 -m pytest -q unittest/python/test_specimen.py

Geometry is checked against independent formulas written out here (not the
package's helpers) wherever that is possible.  Tolerances are given in place.
"""
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
TOOLS = REPO / "tools"
sys.path.insert(0, str(TOOLS))

import woodspec as ws  # noqa: E402
from woodspec.lattice import HexLattice, WALL_H, WALL_L  # noqa: E402

PY = "/usr/bin/python3"
CLI = str(TOOLS / "woodspec_cli.py")

# Defaults restated independently of the package (brief + doc/specimen_tool.md)
THETA = math.radians(12.0)
L_WALL = 30.0 / (1.5 + 2 * math.sin(THETA))     # cell size 30 um = h + 2 l sin(theta)
H_WALL = 1.5 * L_WALL
RHO_C = 1500.0
RING = dict(rho_min=300.0, a=0.6110, b=2.0, c=0.6469)


def eq5(x, rho_min=RING["rho_min"], a=RING["a"], b=RING["b"], c=RING["c"]):
    """Eq. 5 of Wittel et al., written out independently."""
    return rho_min * (1.0 + 2.0 * a * x ** b * np.exp(c * x))


def run_cli(args, cwd, module=False):
    cmd = [PY, "-m", "woodspec"] if module else [PY, CLI]
    env = dict(os.environ)
    if module:
        env["PYTHONPATH"] = str(TOOLS)
    return subprocess.run(cmd + list(args), cwd=cwd, capture_output=True, text=True, env=env, timeout=120)


# --------------------------------------------------------------------------- fixtures

SPECS = {
    "rt": dict(preset="rt"),
    "tr": dict(preset="tr"),
    "rt45": dict(preset="rt45"),
    "rt30_tilt": dict(preset="rt", beta_deg=30.0, ring_tilt_deg=15.0, notch_shape="straight"),
    "rt_narrow": dict(preset="rt", beta_deg=20.0, notch_width_mm=0.008, notch_shape="straight"),
    "nail": dict(preset="nail"),
    "block": dict(preset="block"),
    "block_p0": dict(preset="block", periodic=True, length_mm=0.6, width_mm=0.4),
    "block_p90": dict(preset="block", periodic=True, beta_deg=90.0, length_mm=0.6, width_mm=0.4),
}
_cache = {}


def spec_of(name):
    if name not in _cache:
        _cache[name] = ws.build(ws.Params(**SPECS[name]))
    return _cache[name]


def wall_vectors(spec):
    w = spec.bonds[:spec.n_walls]
    d = spec.pos[w[:, 1]] - spec.pos[w[:, 0]]
    if spec.periodic:
        (xlo, xhi), (ylo, yhi) = spec.box
        d[:, 0] -= (xhi - xlo) * np.round(d[:, 0] / (xhi - xlo))
        d[:, 1] -= (yhi - ylo) * np.round(d[:, 1] / (yhi - ylo))
    return d


def to_lattice_frame(v, beta_deg):
    b = math.radians(beta_deg)
    c, s = math.cos(b), math.sin(b)
    return np.stack([c * v[:, 0] + s * v[:, 1], -s * v[:, 0] + c * v[:, 1]], axis=1)


# --------------------------------------------------------------------------- topology

@pytest.mark.parametrize("name", list(SPECS))
def test_wall_lengths_and_angles_in_rotated_frame(name):
    spec = spec_of(name)
    p = spec.params
    assert spec.lattice.l == pytest.approx(L_WALL, rel=1e-12)
    assert spec.lattice.h == pytest.approx(H_WALL, rel=1e-12)
    d = to_lattice_frame(wall_vectors(spec), p.beta_deg)
    length = np.hypot(d[:, 0], d[:, 1])
    kind = spec.wall_kind
    assert length.min() > 1.0                                     # no zero-length walls
    np.testing.assert_allclose(length[kind == WALL_H], H_WALL, rtol=1e-9)
    np.testing.assert_allclose(length[kind == WALL_L], L_WALL, rtol=1e-9)
    # h walls along T = lattice x2, l walls at +-theta to R = lattice x1
    hd = d[kind == WALL_H]
    assert np.abs(hd[:, 0]).max() < 1e-9 * H_WALL
    ld = d[kind == WALL_L]
    ang = np.arctan2(np.abs(ld[:, 1]), np.abs(ld[:, 0]))
    np.testing.assert_allclose(ang, THETA, atol=1e-9)
    # roughly twice as many l walls as h walls (2:1 in the infinite lattice)
    assert 1.9 < (kind == WALL_L).sum() / (kind == WALL_H).sum() < 2.1


@pytest.mark.parametrize("name", list(SPECS))
def test_degrees_duplicates_connectivity(name):
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    spec = spec_of(name)
    n = spec.n_nodes
    w = spec.bonds[:spec.n_walls]
    assert (w[:, 0] != w[:, 1]).all()
    key = np.sort(w, axis=1)
    assert len(np.unique(key, axis=0)) == len(key), "duplicate walls"
    deg = np.bincount(w.ravel(), minlength=n)
    assert deg.min() >= 2 and deg.max() <= 3                      # no dangling nodes
    g = coo_matrix((np.ones(len(w)), (w[:, 0], w[:, 1])), shape=(n, n))
    assert connected_components(g, directed=False)[0] == 1
    if spec.periodic:
        assert (deg == 3).all()
        return
    # interior nodes: farther than one cell from the outline (edges and notch)
    o = spec.outline
    x, y = spec.pos[:n, 0], spec.pos[:n, 1]
    dist = np.minimum.reduce([x, o.L - x, y, o.W - y])
    if o.notch_depth > 0:
        r = 0.5 * o.notch_width
        dx = np.maximum(np.abs(x - 0.5 * o.L) - r, 0.0)
        dy = np.maximum(y - o.notch_depth, 0.0)
        dist = np.minimum(dist, np.hypot(dx, dy))
    cell = max(30.0, 2 * L_WALL * math.cos(THETA))
    interior = dist > cell
    assert interior.sum() > 0.8 * n
    assert (deg[interior] == 3).all()


@pytest.mark.parametrize("name", list(SPECS))
def test_bond_owners_at_most_two(name):
    # LAMMPS (newton_bond on) stores a bond with its first atom and sizes the per-atom bond
    # and bond-history arrays by the largest count: every atom is first of <= 2 bonds
    spec = spec_of(name)
    own = np.bincount(spec.bonds[:, 0], minlength=spec.n_atoms)
    assert own.max() <= 2
    # the ties are listed node first (comm mode multi, see examples/common/tension.lmp)
    ties = spec.bonds[spec.n_walls:]
    assert (ties[:, 0] < spec.n_nodes).all() and (ties[:, 1] >= spec.n_nodes).all()
    # the balancing only reorders: every wall is still there once
    assert len(np.unique(np.sort(spec.bonds[:spec.n_walls], axis=1), axis=0)) == spec.n_walls


@pytest.mark.parametrize("name", ["rt", "tr", "rt45", "rt30_tilt", "nail", "block", "block_p90"])
def test_nodes_on_rotated_lattice(name):
    """The cut follows beta: nodes rotated back by -beta sit on the four basis sites."""
    spec = spec_of(name)
    p = spec.params
    lc, ls = L_WALL * math.cos(THETA), L_WALL * math.sin(THETA)
    a1, a2 = 2 * lc, 2 * (H_WALL + ls)
    pos = spec.pos[:spec.n_nodes]
    if spec.periodic:  # beta 90: lattice x1 = y, x2 = Lx - x
        q = np.stack([pos[:, 1], spec.box[0][1] - pos[:, 0]], axis=1)
    else:
        q = to_lattice_frame(pos - spec.outline.center, p.beta_deg)
    f = np.stack([np.mod(q[:, 0], a1), np.mod(q[:, 1], a2)], axis=1)
    basis = np.array([[1.5 * lc, 0.5 * H_WALL], [0.5 * lc, 0.5 * H_WALL + ls],
                      [0.5 * lc, 1.5 * H_WALL + ls], [1.5 * lc, 1.5 * H_WALL + 2 * ls]])
    dmin = np.min(np.hypot(f[:, None, 0] - basis[None, :, 0], f[:, None, 1] - basis[None, :, 1]), axis=1)
    assert dmin.max() < 1e-6


@pytest.mark.parametrize("name", ["rt", "tr", "rt45", "rt30_tilt"])
def test_outline_and_notch(name):
    spec = spec_of(name)
    p = spec.params
    n = spec.n_nodes
    x, y = spec.pos[:n, 0], spec.pos[:n, 1]
    L, W = p.length_mm * 1e3, p.width_mm * 1e3
    assert (x >= 0).all() and (x <= L).all() and (y >= 0).all() and (y <= W).all()
    nd, nw = p.notch_depth_mm * 1e3, p.notch_width_mm * 1e3
    assert (nd, nw) == (300.0, 50.0)
    r = nw / 2
    if p.notch_shape == "round":
        yc = nd - r
        inside = ((np.abs(x - L / 2) < r) & (y < yc)) | (np.hypot(x - L / 2, y - yc) < r)
    else:
        inside = (np.abs(x - L / 2) < r) & (y < nd)
    assert not inside.any(), "node inside the notch slot"
    # no wall bridges the slot (midpoint in the slot)
    w = spec.bonds[:spec.n_walls]
    m = 0.5 * (spec.pos[w[:, 0]] + spec.pos[w[:, 1]])
    assert not ((np.abs(m[:, 0] - L / 2) < r) & (m[:, 1] < nd - r)).any()
    # ... but the cut is tight: material within 1.5 cells of the notch flanks and tip
    near_tip = np.hypot(x - L / 2, y - nd) < 1.5 * 30.0 + r
    assert near_tip.any()
    left_flank = (x < L / 2 - r) & (x > L / 2 - r - 45.0) & (y < nd / 2)
    right_flank = (x > L / 2 + r) & (x < L / 2 + r + 45.0) & (y < nd / 2)
    assert left_flank.any() and right_flank.any()
    # the material also fills the rectangle up to about one cell from its edges
    assert x.min() < 45.0 and x.max() > L - 45.0 and y.min() < 45.0 and y.max() > W - 45.0


def test_narrow_notch_not_bridged():
    """A slot narrower than a wall: no wall crosses it (dense sampling along each wall)."""
    spec = spec_of("rt_narrow")
    L = spec.params.length_mm * 1e3
    w = spec.bonds[:spec.n_walls]
    a, b = spec.pos[w[:, 0]], spec.pos[w[:, 1]]
    for t in np.linspace(0.0, 1.0, 101):
        q = a + t * (b - a)
        assert not ((np.abs(q[:, 0] - L / 2) < 4.0) & (q[:, 1] < 300.0)).any()
    # the slot still cuts the lattice: no wall end on the left of it connects to the right
    xa, xb = a[:, 0] - L / 2, b[:, 0] - L / 2
    low = (a[:, 1] < 290.0) & (b[:, 1] < 290.0)
    assert not (low & (np.sign(xa) != np.sign(xb))).any()


@pytest.mark.parametrize("name", ["rt", "tr", "rt45"])
def test_loading_points(name):
    spec = spec_of(name)
    p = spec.params
    n = spec.n_nodes
    L, W = p.length_mm * 1e3, p.width_mm * 1e3
    meta = spec.meta
    left, right = meta["loading_points"]["left_id"], meta["loading_points"]["right_id"]
    assert (left, right) == (n + 1, n + 2)
    assert list(spec.atype[n:]) == [2, 3] and (spec.atype[:n] == 1).all()
    np.testing.assert_allclose(spec.pos[n], [-0.1 * W, W / 2], atol=1e-9)
    np.testing.assert_allclose(spec.pos[n + 1], [L + 0.1 * W, W / 2], atol=1e-9)
    ties = spec.bonds[spec.n_walls:]
    tt = spec.btype[spec.n_walls:]
    nwt = meta["thickness"]["ntypes_walls"]
    cell = max(30.0, 2 * L_WALL * math.cos(THETA))
    x = spec.pos[:n, 0]
    for lp, typ, border in ((n, nwt + 1, np.nonzero(x <= cell)[0]), (n + 1, nwt + 2, np.nonzero(x >= L - cell)[0])):
        sel = ties[:, 1] == lp
        assert (tt[sel] == typ).all()
        assert set(ties[sel, 0]) == set(border.tolist())
        assert len(border) >= 20
        assert spec.mass[lp] == pytest.approx(spec.mass[border].sum(), rel=1e-12)
        assert spec.inertia[lp] == pytest.approx(spec.inertia[border].sum(), rel=1e-12)
    # tie types last, E_c and the maximum wall thickness
    assert meta["bond_types"]["ties"] == [nwt + 1, nwt + 2] and len(spec.type_w) == nwt + 2
    assert spec.type_w[nwt] == spec.type_w[nwt + 1] == spec.type_w[:nwt].max()


# --------------------------------------------------------------------------- grading

def test_density_thickness_inverse():
    lat = HexLattice.from_cell_size(30.0, 1.5, 12.0)
    r = np.linspace(1e-6, 0.95 * lat.rho_rel_valid_max, 2001)
    np.testing.assert_allclose(lat.relative_density(lat.thickness(r)), r, rtol=1e-12, atol=0)
    t = np.linspace(1e-4, 0.99 * lat.t_valid_max, 2001)
    np.testing.assert_allclose(lat.thickness(lat.relative_density(t)), t, rtol=1e-12, atol=0)


def test_relative_density_matches_gibson_ashby_and_polygon_offset():
    # regular hexagon (h = l, theta = 30): Gibson & Ashby's closed form
    reg = HexLattice(h=1.0, l=1.0, theta=math.radians(30.0))
    t = np.linspace(0.0, 0.5, 51)
    np.testing.assert_allclose(reg.relative_density(t),
                               2 / math.sqrt(3) * t * (1 - t / (2 * math.sqrt(3))), rtol=1e-12, atol=1e-15)
    # spruce lattice: 1 - (area of the hexagon offset inward by t/2) / cell area, by
    # intersecting the offset edge lines and the shoelace formula
    lat = HexLattice.from_cell_size(30.0, 1.5, 12.0)
    l, h, th = lat.l, lat.h, lat.theta
    lc, ls = l * math.cos(th), l * math.sin(th)
    V = np.array([[0, -h / 2 - ls], [lc, -h / 2], [lc, h / 2], [0, h / 2 + ls], [-lc, h / 2], [-lc, -h / 2]])

    def shoelace(P):
        return 0.5 * abs(np.dot(P[:, 0], np.roll(P[:, 1], -1)) - np.dot(P[:, 1], np.roll(P[:, 0], -1)))

    A_cell = shoelace(V)
    assert A_cell == pytest.approx(2 * lc * (h + ls), rel=1e-12)
    for tt in (1.0, 3.156, 7.0, 12.6):
        lines = []
        for k in range(6):
            a, b = V[k], V[(k + 1) % 6]
            e = (b - a) / np.linalg.norm(b - a)
            nrm = np.array([-e[1], e[0]])           # inward normal (counter-clockwise polygon)
            lines.append((a + nrm * tt / 2, e))
        P = []
        for k in range(6):
            (p1, e1), (p2, e2) = lines[k - 1], lines[k]
            s = np.linalg.solve(np.stack([e1, -e2], axis=1), p2 - p1)
            P.append(p1 + s[0] * e1)
        rho = 1 - shoelace(np.array(P)) / A_cell
        assert lat.relative_density(tt) == pytest.approx(rho, rel=1e-12)


def test_printed_eq6_deviates():
    """Record of the deviation documented in doc/specimen_tool.md: the printed eq. 6
    neither reproduces Gibson-Ashby for the regular hexagon nor the dilute limit."""
    reg = HexLattice(h=1.0, l=1.0, theta=math.radians(30.0))
    r = np.array([0.01, 0.3])
    t_print = reg.thickness_printed_eq6(r)
    t_ours = reg.thickness(r)
    assert np.all(np.abs(t_print / t_ours - 1) > 0.05)
    lat = HexLattice.from_cell_size(30.0, 1.5, 12.0)
    s = math.sin(lat.theta)
    dilute = lat.thickness_printed_eq6(1e-8) / lat.thickness(1e-8)
    assert dilute == pytest.approx((2 * lat.h + lat.l * s) / (2 * lat.h + 2 * lat.l * s), rel=1e-6)


def test_ring_calibration():
    rf = ws.calibrate(300.0, 1000.0, 500.0, b=2.0)
    assert rf.a == pytest.approx(RING["a"], abs=5e-5)
    assert rf.c == pytest.approx(RING["c"], abs=5e-5)
    # the rounded defaults still meet the targets
    d = ws.DEFAULT_RING
    assert (d.rho_min, d.a, d.b, d.c) == (RING["rho_min"], RING["a"], RING["b"], RING["c"])
    assert d.mean() == pytest.approx(500.0, rel=1e-4)
    xs = (np.arange(200000) + 0.5) / 200000
    assert eq5(xs).mean() == pytest.approx(500.0, rel=1e-4)
    assert eq5(0.0) == 300.0 and eq5(1.0) == pytest.approx(1000.0, rel=1e-4)
    early, late = eq5(xs[xs < 0.5]).mean(), eq5(xs[xs >= 0.8]).mean()
    assert 300 <= early <= 400 and 800 <= late <= 1000
    # another target set round-trips
    rf = ws.calibrate(350.0, 900.0, 520.0, b=3.0)
    assert rf.density(0.0) == pytest.approx(350.0, rel=1e-12)
    assert rf.density(1.0) == pytest.approx(900.0, rel=1e-10)
    assert rf.mean() == pytest.approx(520.0, rel=1e-10)


@pytest.mark.parametrize("name", ["rt", "tr", "rt45", "rt30_tilt", "block_p90"])
def test_wall_density_follows_eq5(name):
    """Walls sampled across the rings carry eq. 5 at their midpoint's ring position,
    with x measured along R (tilted by the ring tilt) from the ring origin."""
    spec = spec_of(name)
    p = spec.params
    w = spec.bonds[:spec.n_walls]
    mid = spec.pos[w[:, 0]] + 0.5 * wall_vectors(spec)
    ang = math.radians(p.beta_deg + p.ring_tilt_deg)
    if spec.periodic:
        origin = spec.outline.center
        d = spec.meta["rings"]["ring_width_effective_um"]
        Lr = spec.box[1][1] - spec.box[1][0]
        assert Lr / d == pytest.approx(round(Lr / d), abs=1e-9)  # ring-periodic box
    else:
        origin = np.array([p.length_mm * 500.0, p.notch_depth_mm * 1e3])  # notch tip
        d = p.ring_width_mm * 1e3
    u = (mid - origin) @ np.array([math.cos(ang), math.sin(ang)])
    x = np.mod(u / d + p.ring_phase, 1.0)
    ok = np.minimum(x, 1 - x) > 1e-8                           # away from the interfaces
    np.testing.assert_allclose(spec.wall_rho[ok], eq5(x[ok]), rtol=1e-9)
    assert ok.mean() > 0.95
    # walls on an interface (round-off) consistently start the next ring: rho_min
    assert (spec.wall_rho[np.minimum(x, 1 - x) < 1e-10] == 300.0).all()
    # the sampled profile spans the ring: earlywood and latewood both present
    assert spec.wall_rho.min() < 330 and spec.wall_rho.max() > 900
    # ring tangent angle in the JSON
    assert spec.meta["ring_tangent_angle_deg"] == pytest.approx(p.beta_deg + 90 + p.ring_tilt_deg)


def test_mean_density_target():
    """A block of whole rings has a mean (wall-length weighted) density of 500 kg/m^3 +- 2 %."""
    for kw in (dict(length_mm=2.0, width_mm=0.6, ring_width_mm=1.0),
               dict(length_mm=0.6, width_mm=1.5, ring_width_mm=1.5, beta_deg=90.0, periodic=True),
               dict(length_mm=2.0, width_mm=0.6, ring_width_mm=1.0, periodic=True)):
        spec = ws.build(ws.Params(preset="block", **kw))
        Lw = np.where(spec.wall_kind == WALL_H, H_WALL, L_WALL)
        mean = (spec.wall_rho * Lw).sum() / Lw.sum()
        assert mean == pytest.approx(500.0, rel=0.02), kw
        assert spec.meta["density"]["walls_mean_kgm3"] == pytest.approx(mean, rel=1e-12)
        # the same holds for the density carried by the quantised thicknesses
        rq = spec.lattice.relative_density(spec.wall_wq) * RHO_C
        assert (rq * Lw).sum() / Lw.sum() == pytest.approx(500.0, rel=0.02)


def test_mass_models():
    """wall (default, brief): node masses sum to rho_c sum(w L) depth, i.e. the naive wall
    area including junction overlaps; cell: overlap-corrected, so that a periodic
    block's lumped density equals its mean wall density exactly."""
    kw = dict(preset="block", periodic=True, length_mm=1.0, width_mm=0.4)
    sw = ws.build(ws.Params(**kw))
    sc = ws.build(ws.Params(mass_model="cell", **kw))
    Lw = np.where(sw.wall_kind == WALL_H, H_WALL, L_WALL)
    assert sw.mass.sum() == pytest.approx(1.5 * (sw.wall_wq * Lw).sum(), rel=1e-12)
    area = (sw.box[0][1] - sw.box[0][0]) * (sw.box[1][1] - sw.box[1][0])
    rq = sc.lattice.relative_density(sc.wall_wq) * RHO_C
    assert sc.mass.sum() / area / 1e-3 == pytest.approx((rq * Lw).sum() / Lw.sum(), rel=1e-12)
    assert sc.meta["density"]["lumped_mean_kgm3"] == pytest.approx(500.0, rel=0.02)
    # the naive wall mass overestimates the density by the junction overlap (~12 %)
    assert 1.08 < sw.mass.sum() / sc.mass.sum() < 1.16


@pytest.mark.parametrize("ntypes", [64, 8, 1])
def test_quantisation_bound(ntypes):
    spec = ws.build(ws.Params(preset="rt", ntypes=ntypes)) if ntypes != 64 else spec_of("rt")
    lat = spec.lattice
    w_lo, w_hi = lat.thickness(300.0 / RHO_C), lat.thickness(eq5(1.0) / RHO_C)
    bound = (w_hi / w_lo) ** (1 / (2 * ntypes)) - 1
    th = spec.meta["thickness"]
    assert th["max_rel_error_bound"] == pytest.approx(bound, rel=1e-6)
    err = np.abs(spec.wall_wq - spec.wall_w) / spec.wall_w
    assert err.max() <= bound * (1 + 1e-9)
    assert th["max_rel_error"] == pytest.approx(err.max(), rel=1e-12)
    assert err.max() > 0.8 * bound                              # the bound is tight
    if ntypes == 64:
        assert bound < 0.011                                    # stated: 1.09 % for the defaults
        assert th["range_um"][0] == pytest.approx(3.156, abs=1e-3)
        assert th["range_um"][1] == pytest.approx(12.634, abs=1e-3)
    types = np.unique(spec.btype[:spec.n_walls])
    assert types.min() >= 1 and types.max() <= ntypes
    # quantised walls reproduce eq. 5 within the bound (d ln rho / d ln w <= 1)
    rho_q = lat.relative_density(spec.wall_wq) * RHO_C
    assert np.max(np.abs(rho_q / spec.wall_rho - 1)) <= bound * 1.001


# --------------------------------------------------------------------------- files

@pytest.fixture(scope="module")
def rt_files(tmp_path_factory):
    d = tmp_path_factory.mktemp("rt")
    r = run_cli(["rt", "-o", "spec.data", "--png", "spec.png"], cwd=d)
    assert r.returncode == 0, r.stderr
    return d


def test_datafile_contents(rt_files):
    data = ws.read_data(rt_files / "spec.data")
    meta = json.loads((rt_files / "spec.json").read_text())
    spec = spec_of("rt")
    c = meta["counts"]
    assert data["natoms"] == c["atoms"] == spec.n_atoms and data["nbonds"] == c["bonds"] == len(spec.bonds)
    assert data["atom_types"] == 3 and data["bond_types"] == c["bond_types"] == 66
    assert data["atoms_header"] == "Atoms # bpm/sphere"
    assert data["bond_coeffs_header"] == "Bond Coeffs # timoshenko"
    assert data["zbox"] == (-0.5, 0.5)
    at, bd, bc = data["atoms"], data["bonds"], data["bond_coeffs"]
    assert at.shape == (c["atoms"], 8) and bd.shape == (c["bonds"], 4) and bc.shape == (66, 5)
    np.testing.assert_array_equal(at[:, 0], np.arange(1, c["atoms"] + 1))
    assert (at[:, 1] == 1).all() and (at[:, 7] == 0).all()
    np.testing.assert_array_equal(at[-2:, 2], [2, 3])
    assert meta["loading_points"]["left_id"] == c["atoms"] - 1
    # Bond Coeffs: type E w depth G; E = 1.1e7, G = E/2, depth = 1; ties last with w_max
    np.testing.assert_array_equal(bc[:, 0], np.arange(1, 67))
    assert (bc[:, 1] == 1.1e7).all() and (bc[:, 3] == 1.0).all() and (bc[:, 4] == 5.5e6).all()
    assert np.all(np.diff(bc[:64, 2]) > 0) and bc[64, 2] == bc[65, 2] == bc[:64, 2].max()
    np.testing.assert_allclose(bc[:, 2], spec.type_w, rtol=1e-9)
    # masses and inertias, recomputed independently from the walls in the file
    pos = at[:, 5:7]
    walls = bd[bd[:, 1] <= 64]
    Lw = np.hypot(*(pos[walls[:, 3] - 1] - pos[walls[:, 2] - 1]).T)
    wq = bc[walls[:, 1] - 1, 2]
    mw = RHO_C * 1e-3 * wq * Lw * 1.0
    n = c["atoms"]
    m = np.zeros(n)
    inertia = np.zeros(n)
    for col in (2, 3):
        np.add.at(m, walls[:, col] - 1, 0.5 * mw)
        np.add.at(inertia, walls[:, col] - 1, 0.5 * mw * (Lw / 2) ** 2 / 3)
    nn = n - 2
    for lp in (nn, nn + 1):
        held = bd[bd[:, 3] == lp + 1, 2] - 1
        m[lp], inertia[lp] = m[held].sum(), inertia[held].sum()
    r = at[:, 3] / 2
    m_lmp = at[:, 4] * 4 / 3 * math.pi * r ** 3           # what read_data makes of it
    np.testing.assert_allclose(m_lmp, spec.mass, rtol=1e-9)
    np.testing.assert_allclose(0.5 * m_lmp * r ** 2, spec.inertia, rtol=1e-9)  # disc inertia
    # (recomputed from 10/12-digit file values: looser)
    np.testing.assert_allclose(m_lmp, m, rtol=1e-8)
    np.testing.assert_allclose(0.5 * m_lmp * r ** 2, inertia, rtol=1e-8)
    # box: >= 2 cells around everything
    xb, yb = data["xbox"], data["ybox"]
    assert pos[:, 0].min() - xb[0] >= 60.0 and xb[1] - pos[:, 0].max() >= 60.0
    assert pos[:, 1].min() - yb[0] >= 60.0 and yb[1] - pos[:, 1].max() >= 60.0
    # JSON essentials
    for key in ("parameters", "counts", "loading_points", "bond_types", "thickness", "density", "rings",
                "ring_tangent_angle_deg", "lattice", "box", "notch", "mean_wall_area"):
        assert key in meta
    assert meta["lattice"]["h_um"] == pytest.approx(H_WALL) and meta["lattice"]["l_um"] == pytest.approx(L_WALL)
    assert meta["parameters"]["depth_um"] == 1.0
    assert meta["mean_wall_area"] == pytest.approx(wq.mean() * 1.0, rel=1e-8)
    assert meta["ring_tangent_angle_deg"] == 90.0
    assert c["walls_h"] + c["walls_l"] == c["walls"] and c["walls"] + c["tie_beams"] == c["bonds"]
    assert (rt_files / "spec.png").stat().st_size > 10000


def test_periodic_box(tmp_path):
    spec = spec_of("block_p0")
    (xlo, xhi), (ylo, yhi) = spec.box
    lc, ls = L_WALL * math.cos(THETA), L_WALL * math.sin(THETA)
    nx, ny = (xhi - xlo) / (2 * lc), (yhi - ylo) / (2 * (H_WALL + ls))
    assert nx == pytest.approx(round(nx), abs=1e-9) and ny == pytest.approx(round(ny), abs=1e-9)
    assert (xlo, ylo) == (0.0, 0.0)
    x, y = spec.pos[:, 0], spec.pos[:, 1]
    assert (x > xlo).all() and (x < xhi).all() and (y > ylo).all() and (y < yhi).all()
    # some walls cross the boundary (raw distance > wall length)
    w = spec.bonds
    raw = np.hypot(*(spec.pos[w[:, 1]] - spec.pos[w[:, 0]]).T)
    assert (raw > H_WALL + 1).sum() > 0
    assert spec.meta["counts"]["tie_beams"] == 0 and spec.meta["loading_points"] is None


def test_reproducible(tmp_path):
    args = ["rt45", "--ring-tilt", "10", "-o", "s.data"]
    outs = []
    for sub, module in (("a", False), ("b", False), ("c", True)):
        d = tmp_path / sub
        d.mkdir()
        r = run_cli(args, cwd=d, module=module)
        assert r.returncode == 0, r.stderr
        outs.append(((d / "s.data").read_bytes(), (d / "s.json").read_bytes()))
    assert outs[0] == outs[1] == outs[2]


# --------------------------------------------------------------------------- bad arguments

BAD = [
    ["rt", "--theta", "0"],
    ["rt", "--theta", "90"],
    ["rt", "--theta", "-10"],
    ["rt", "--ring-width", "0.02"],          # smaller than a cell
    ["rt", "--notch-depth", "1.5"],          # deeper than the 1.2 mm specimen
    ["rt", "--notch-width", "3"],            # wider than the specimen
    ["rt", "--notch-depth", "-0.1"],
    ["rt", "--length", "-2"],
    ["block", "--width", "0"],
    ["rt", "--cell-size", "-30"],
    ["rt", "--depth", "-1"],
    ["rt", "--ntypes", "0"],
    ["rt", "--periodic"],
    ["block", "--periodic", "--beta", "45"],
    ["block", "--notch-depth", "0.1"],
    ["rt", "--ring-phase", "1.5"],
    ["rt", "--length", "nan"],
    ["rt", "--theta", "abc"],
    ["rt", "--no-such-option"],
    ["cube"],
    ["rt", "--rho-min", "1400"],             # denser than any hexagonal cell
    ["rt", "-o", "missing_dir/spec.data"],
]


@pytest.mark.parametrize("args", BAD, ids=[" ".join(a) for a in BAD])
def test_bad_arguments(args, tmp_path):
    r = run_cli(args + ([] if "-o" in args else ["-o", "spec.data"]), cwd=tmp_path)
    assert r.returncode == 2, (r.stdout, r.stderr)
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("woodspec: error:"), r.stderr
    assert os.listdir(tmp_path) == [], "partial output written"


def test_good_arguments_module_entry(tmp_path):
    r = run_cli(["nail", "--ring-width", "0.5", "-o", "n.data", "--json", "meta.json"], cwd=tmp_path, module=True)
    assert r.returncode == 0, r.stderr
    assert sorted(os.listdir(tmp_path)) == ["meta.json", "n.data", "n.vars"]
    meta = json.loads((tmp_path / "meta.json").read_text())
    from woodspec.deck_vars import deck_vars      # the decks' include file, from the sidecar
    assert (tmp_path / "n.vars").read_text() == deck_vars(meta, "meta.json")
    assert "variable nail_cx equal 750.0\n" in (tmp_path / "n.vars").read_text()
    assert meta["nail"]["center_um"] == [750.0, 750.0] and meta["loading_points"] is None
    assert meta["parameters"]["ring_width_mm"] == 0.5


# --------------------------------------------------------------------------- readers

def _lmp_has_timoshenko():
    from conftest import LMP
    try:
        out = subprocess.run([LMP, "-h"], capture_output=True, text=True, timeout=60).stdout
    except OSError:
        return False
    sec = out.split("* Bond styles:")[-1].split("* Angle styles:")[0] if "* Bond styles:" in out else ""
    return "timoshenko" in sec.split()


def _lmp_available():
    from conftest import LMP
    import shutil
    return os.path.exists(LMP) or shutil.which(LMP) is not None


@pytest.mark.skipif(not _lmp_available(), reason="WOODBEAM lmp not built")
@pytest.mark.parametrize("name", ["rt", "rt45", "block_p0"])
def test_lammps_read_data(name, lmp):
    spec = spec_of(name)
    path = Path(lmp.dir) / "spec.data"
    with open(path, "w") as fh:
        ws.write_data(spec, fh)
    c = spec.meta["counts"]
    timo = _lmp_has_timoshenko()
    ref = " reference minimum_image" if spec.periodic else ""    # walls wrap around the box
    bond = f"bond_style timoshenko{ref}\nread_data spec.data" if timo else \
        "bond_style zero\nread_data spec.data nocoeff\nbond_coeff *"
    bnd = "p p p" if spec.periodic else "f f p"
    res = lmp(f"""units micro
dimension 2
boundary {bnd}
atom_style bpm/sphere
atom_modify map array
{bond}
variable mt equal mass(all)
print "TOTALMASS ${{mt}}"
""")
    assert not res.errors()
    warn = [ln for ln in res.text.splitlines() if "WARNING" in ln]
    assert warn == [], warn
    assert f"  {c['atoms']} atoms" in res.text and f"  {c['bonds']} bonds" in res.text
    mt = float(res.text.split("TOTALMASS ")[1].split()[0])
    assert mt == pytest.approx(spec.mass.sum(), rel=1e-8)


@pytest.mark.skipif(not _lmp_available(), reason="WOODBEAM lmp not built")
def test_lammps_periodic_bond_lengths(lmp):
    """Bonds across the periodic boundary are minimum-image walls of length h or l."""
    spec = spec_of("block_p90")
    with open(Path(lmp.dir) / "spec.data", "w") as fh:
        ws.write_data(spec, fh)
    res = lmp("""units micro
dimension 2
boundary p p p
atom_style bpm/sphere
atom_modify map array
bond_style zero
read_data spec.data nocoeff
bond_coeff *
compute bl all bond/local dist
compute bmax all reduce max c_bl inputs local
compute bmin all reduce min c_bl inputs local
thermo_style custom step atoms c_bmax c_bmin
thermo_modify format float %.10g
run 0
""")
    th = res.thermo()
    assert th["c_bmax"][0] == pytest.approx(H_WALL, rel=1e-8)
    assert th["c_bmin"][0] == pytest.approx(L_WALL, rel=1e-8)


def test_mdanalysis_reads_datafile(rt_files):
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        import MDAnalysis as mda
        u = mda.Universe(str(rt_files / "spec.data"), format="DATA",
                         atom_style="id resid type diameter density x y z")
    meta = json.loads((rt_files / "spec.json").read_text())
    assert u.atoms.n_atoms == meta["counts"]["atoms"]
    assert len(u.bonds) == meta["counts"]["bonds"]
    assert sorted(set(u.atoms.types)) == ["1", "2", "3"]
    lp = u.atoms[meta["loading_points"]["right_id"] - 1]
    np.testing.assert_allclose(lp.position[:2], meta["loading_points"]["right_pos_um"], atol=1e-3)
    # the right loading point carries one tie per right border node
    assert len(lp.bonds) == meta["loading_points"]["ties"]["right"]


@pytest.mark.skipif(not (_lmp_available() and _lmp_has_timoshenko()), reason="bond_style timoshenko not built")
@pytest.mark.parametrize("name", ["rt45", "block_p90"])
def test_lammps_timoshenko_stress_free(name, lmp):
    """With bond_style timoshenko the coefficients come from the file and the
    specimen as written is the stress-free reference (E_bond = 0 at step 0)."""
    spec = spec_of(name)
    with open(Path(lmp.dir) / "spec.data", "w") as fh:
        ws.write_data(spec, fh)
    cut = max(60.0, 1.1 * spec.meta["bond_length_max_um"])
    res = lmp(f"""units micro
dimension 2
boundary {"p p p" if spec.periodic else "f f p"}
atom_style bpm/sphere
atom_modify map array
comm_modify vel yes cutoff {cut}
bond_style timoshenko{" reference minimum_image" if spec.periodic else ""}
read_data spec.data
thermo_style custom step atoms ebond
thermo_modify format float %.10g
run 0
""")
    assert not res.errors()
    th = res.thermo()
    assert th["Atoms"][0] == spec.n_atoms
    # scale: energy of a 1e-6 strain in all walls ~ 0.5 E A L eps^2 * n_walls ~ 1e-4 pN um
    assert abs(th["E_bond"][0]) < 1e-12
