"""bond_style timoshenko: np 1, 2, 4 and newton_bond on/off give the same loads.

Periodic honeycomb of 4 x 4 periods (64 nodes; beams cross sub-domain and periodic
boundaries), random reference rotations; the reference is stored in a first run 0,
then positions and rotations are set to a random deformed state (set atom ...),
forces/torques are dumped with %.17g and sorted by id. Then the lattice moves with
a drift velocity plus random velocities for 300 steps of fix nve/bpm/sphere with
reneighboring every step (atoms and their beam histories migrate between ranks and
across the periodic boundary) and is dumped again.

Asserted: static forces, torques, ebond and the pressure tensor agree to 1e-12 relative between
np = 1, 2, 4 and newton_bond on/off; after the dynamics to 1e-10.
"""
import math

import numpy as np
import pytest

import beamlib as bl
from woodspec.lammps_io import read_dump as read_lammps_dump

E, W, DEPTH, L0 = 1000.0, 2.0, 1.0, 10.0


def make_inputs(d):
    lat = bl.honeycomb(4, 4, L0, h=1.5 * L0, theta_deg=12.0, periodic=True)
    m, r = 1.0, 2.0
    bl.write_data(d / "data.lat", lat["pos"], lat["bonds"], lat["box"], diameter=2 * r,
                  density=m / (4.0 / 3.0 * math.pi * r ** 3))
    rng = np.random.default_rng(11)
    n = len(lat["pos"])
    th0 = rng.uniform(-180, 180, n)
    (d / "ref.in").write_text("".join(f"set atom {i + 1} quat 0 0 1 {th0[i]!r}\n" for i in range(n)))
    p = lat["pos"] + rng.normal(0, 0.05 * L0, (n, 2))
    th = th0 + np.degrees(rng.normal(0, 0.2, n))
    (d / "deform.in").write_text("".join(
        f"set atom {i + 1} x {p[i, 0]!r} y {p[i, 1]!r} quat 0 0 1 {th[i]!r}\n" for i in range(n)))
    v = rng.normal(0, 1.0, (n, 2)) + (20.0, 7.0)
    om = rng.normal(0, 0.1, n)
    (d / "vel.in").write_text("".join(
        f"set atom {i + 1} vx {v[i, 0]!r} vy {v[i, 1]!r} omega 0 0 {om[i]!r}\n" for i in range(n)))


SCRIPT = """
units micro
dimension 2
boundary p p p
atom_style bpm/sphere
atom_modify map array
newton on ${nb}
comm_modify vel yes
read_data data.lat
bond_style timoshenko reference minimum_image    # the periodic honeycomb wraps around the box
bond_coeff 1 1000.0 2.0 1.0
include ref.in
thermo_style custom step ebond pxx pyy pxy
thermo_modify format float %.17g norm no
run 0
include deform.in
dump 1 all custom 1 static.dump id fx fy tqz x y proc
dump_modify 1 format float %.17g sort id
run 0
undump 1
include vel.in
neigh_modify every 1 delay 0 check no
fix integ all nve/bpm/sphere disc
timestep 0.002
run 300
dump 2 all custom 1 dyn.dump id x y fx fy tqz proc
dump_modify 2 format float %.17g sort id
run 0
"""


def read_dump(path):
    a = read_lammps_dump(path, last=True).data
    return a[np.argsort(a[:, 0])]


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    from conftest import run_lmp
    out = {}
    for nb in ("on", "off"):
        for np_ in (1, 2, 4):
            d = tmp_path_factory.mktemp(f"np{np_}{nb}")
            make_inputs(d)
            res = run_lmp(SCRIPT, d, np=np_, var={"nb": nb}, timeout=120)
            ebond = [[float(x) for x in l.split()[1:]] for l in res.stdout.splitlines()
                     if l.strip().startswith("0 ") and len(l.split()) == 5]
            out[(np_, nb)] = dict(static=read_dump(d / "static.dump"), dyn=read_dump(d / "dyn.dump"),
                                  ebond=ebond, text=res.text)
    return out


def rel_diff(a, b, cols):
    return max(np.abs(a[:, c] - b[:, c]).max() / np.abs(b[:, c]).max() for c in cols)


@pytest.mark.parametrize("key", [(2, "on"), (4, "on"), (1, "off"), (2, "off"), (4, "off")])
def test_same_loads(runs, key):
    ref, got = runs[(1, "on")], runs[key]
    assert f"on {key[0]} procs" in got["text"]
    assert len(ref["static"]) == 64 and np.all(ref["static"][:, 0] == got["static"][:, 0])
    assert np.abs(ref["static"][:, 1:3]).max() > 0.1        # deformed: loaded
    assert rel_diff(got["static"], ref["static"], [1, 2]) < 1e-12
    assert rel_diff(got["static"], ref["static"], [3]) < 1e-12
    # ebond, pxx, pyy, pxy of the deformed state
    g, r = np.array(got["ebond"][-1]), np.array(ref["ebond"][-1])
    assert g[0] == pytest.approx(r[0], rel=1e-12)
    assert np.abs(g[1:] - r[1:]).max() < 1e-12 * np.abs(r[1:]).max()
    assert r[0] > 0 and abs(r[3]) > 0
    assert rel_diff(got["dyn"], ref["dyn"], [3, 4]) < 1e-10
    assert rel_diff(got["dyn"], ref["dyn"], [5]) < 1e-10
    assert rel_diff(got["dyn"], ref["dyn"], [1, 2]) < 1e-12


def test_atoms_migrated(runs):
    """The drift carried atoms (and the beam histories) to other ranks and across the
    periodic boundary while the loads stayed right (test_same_loads)."""
    a = runs[(4, "on")]["dyn"]          # id x y fx fy tqz proc
    b = runs[(4, "on")]["static"]       # id fx fy tqz x y proc
    assert np.all(a[:, 0] == b[:, 0])
    moved_proc = np.sum(a[:, 6] != b[:, 6])
    crossed = np.sum(a[:, 1] < b[:, 4])     # x decreased: wrapped around the box
    assert moved_proc >= 16, moved_proc
    assert crossed >= 4, crossed


GEAR_SCRIPT = """
units micro
dimension 2
boundary p p p
atom_style bpm/sphere
newton on ${nb}
comm_modify vel yes
read_data data.chain
bond_style timoshenko reference minimum_image    # the periodic chain wraps around the box
bond_coeff 1 1000.0 2.0 1.0
fix 1 all gear
timestep 1e-4
run 0
"""


def test_gershgorin_bound_with_ghost_ends(tmp_path_factory):
    """omega_max_sq() (used by fix gear) bounds the true largest frequency, whatever the
    decomposition: a periodic chain whose light atom 1 has its beam 4-1 stored on atom 4,
    so that with newton_bond on that beam reaches atom 1 only as a ghost end (bug before:
    the ghost rows were dropped and the 'bound' was sqrt(2) too low)."""
    import re
    from conftest import run_lmp, LMP
    import subprocess
    if "gear" not in subprocess.run([LMP, "-h"], capture_output=True, text=True).stdout:
        pytest.skip("fix gear not built")
    import beamref as br
    masses = np.array([0.002, 1.0, 1.0, 1.0]) * 4.0 / 3.0 * math.pi
    pos = np.array([[5.0, 0], [15.0, 0], [25.0, 0], [35.0, 0]])
    bonds = np.array([[0, 1], [1, 2], [2, 3], [3, 0]])
    # exact largest frequency of the periodic chain (disc inertia m r^2 / 2, r = 1)
    A, I = br.section(2.0, 1.0)
    K = np.zeros((12, 12))
    for i, j in bonds:
        xj = pos[i] + (((pos[j] - pos[i]) + 20.0) % 40.0 - 20.0)
        dofs = [3 * i, 3 * i + 1, 3 * i + 2, 3 * j, 3 * j + 1, 3 * j + 2]
        K[np.ix_(dofs, dofs)] += br.global_stiffness(1000.0, 500.0, A, I, pos[i], xj)
    s = np.repeat(masses, 3) * np.tile([1.0, 1.0, 0.5], 4)
    wtrue = math.sqrt(np.linalg.eigvalsh(K / np.sqrt(np.outer(s, s)))[-1])
    bounds = {}
    for nb in ("on", "off"):
        for np_ in (1, 2):
            d = tmp_path_factory.mktemp(f"gear{np_}{nb}")
            bl.write_data(d / "data.chain", pos, bonds, (0.0, 40.0, -20.0, 20.0), diameter=2.0,
                          density=masses / (4.0 / 3.0 * math.pi))
            res = run_lmp(GEAR_SCRIPT.replace("data.lat", "data.chain"), d, np=np_, var={"nb": nb},
                          timeout=60)
            m = re.search(r"omega_max <= ([0-9.eE+-]+) \(Gershgorin", res.text)
            assert m, res.text[-2000:]
            bounds[(np_, nb)] = float(m.group(1))
    for k, b in bounds.items():
        assert b == pytest.approx(bounds[(1, "off")], rel=1e-5), bounds
        assert b >= wtrue, (k, b, wtrue)
