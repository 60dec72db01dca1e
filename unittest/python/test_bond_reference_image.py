"""bond_style timoshenko: a beam's reference in a periodic box (keyword reference).

The intended beam vector is the data file's unwrapped one (x + image flags x box
length). By default (reference image) a beam whose unwrapped vector is longer than half
a periodic box length is an ERROR naming its two atoms and the box length: the minimum
image would silently make it another beam (a 70 um wall between x = 10 and x = 80 in a
100 um box a 30 um one). reference minimum_image takes the minimum image (periodic
networks whose walls wrap around the box). Cases, 100 x 80 um periodic box:

* 70 um beam, image flags 0: ERROR naming atoms 1 and 2, 100 and x (also in y: 50 um
  in the 80 um box), on 1 and 2 ranks, newton_bond on and off; of two such beams on
  different ranks the message names the one of the lower atom IDs;
* the same with reference minimum_image: runs, and the reference length is 30 (the strain
  after stretching the beam by 1 um is 1/30);
* the same atoms with the image flag -1 on the atom at x = 80 (unwrapped beam 30): runs
  under the default, reference 30;
* beams across the x, y and both boundaries with consistent image flags and a beam inside
  the box: no error, every reference equals the current length (strain 0), on 1 and 2 ranks;
* the same in a triclinic box (xy tilt), where the test is made in box fractions;
* a 70 um beam along a non-periodic x is not checked;
* the keyword goes through a restart file written before the first run (the reference is
  taken after read_restart).
"""
import numpy as np
import pytest

import beamlib as bl

BOX = (0.0, 100.0, 0.0, 80.0)
DECK = """units micro
dimension 2
boundary {boundary}
atom_style bpm/sphere
newton on {newton}
comm_modify vel yes cutoff 40.0    # ghosts: > the 30 um minimum image of the beams
{processors}
{read}
bond_style timoshenko {kw}
bond_coeff 1 1000.0 2.0 1.0
compute b all bond/local dist b1
compute r all reduce max c_b[1] c_b[2] inputs local
compute s all reduce min c_b[2] inputs local
thermo_style custom step c_r[1] c_r[2] c_s
thermo_modify format float %.15g
run 0 post no
group two id 2
displace_atoms two move {stretch} 0.0
run 0 post no
"""
LONG = dict(pos=[[10.0, 20.0], [80.0, 20.0]], image=[[0, 0], [0, 0]])    # beam 1-2 70 long


def deck(d, atoms, kw="", np_=1, newton="on", boundary="p p p", stretch=(-1.0, 0.0), read=None, tilt=None):
    if read is None:
        pos = np.array(atoms["pos"], float)
        bonds = atoms.get("bonds", np.array([[0, 1]]))
        bl.write_data(d / "data.lat", pos, bonds, BOX, diameter=1.0, image=atoms["image"], tilt=tilt)
        read = "read_data data.lat"
    return DECK.format(boundary=boundary, newton=newton, kw=kw, read=read,
                       processors="processors 2 1 1" if np_ == 2 else "",
                       stretch=f"{stretch[0]} {stretch[1]}")


def check_error(res, a, b, length, box, dim, would):
    assert res.returncode != 0
    errs = [e for e in res.errors() if "Bond style timoshenko: beam between" in e]
    assert errs, res.text[-3000:]
    for e in errs:    # every rank that prints says the same
        assert (f"beam between atoms {a} and {b} is {length:g} long in the data file" in e
                and f"periodic box length {box:g} in {dim}:" in e
                and f"(it would be {would:g} long)" in e
                and "reference minimum_image" in e), e
    for bad in ("Segmentation", "signal", "core dumped", "Backtrace"):
        assert bad not in res.text


def final(res):
    t = res.thermo()
    return t["c_r[1]"][-1], t["c_r[2]"][-1], t["c_s"][-1]


@pytest.mark.parametrize("np_,newton", [(1, "on"), (2, "on"), (2, "off")])
def test_long_beam_is_an_error(lmp, np_, newton):
    res = lmp(deck(lmp.dir, LONG, np_=np_, newton=newton), np=np_, check=False, timeout=60)
    check_error(res, 1, 2, 70, 100, "x", 30)


@pytest.mark.parametrize("np_", [1, 2])
def test_long_beam_in_y(lmp, np_):
    atoms = dict(pos=[[30.0, 10.0], [30.0, 60.0]], image=[[0, 0], [0, 0]])
    res = lmp(deck(lmp.dir, atoms, np_=np_), np=np_, check=False, timeout=60)
    check_error(res, 1, 2, 50, 80, "y", 30)


@pytest.mark.parametrize("np_", [1, 2])
def test_first_beam_is_named(lmp, np_):
    """Beam 3-4 (owned on the right with processors 2 1 1) and beam 5-6 (left) are both
    long; a short beam 1-2 has the lowest IDs: the message names 3 and 4."""
    atoms = dict(pos=[[40.0, 5.0], [50.0, 5.0], [95.0, 30.0], [25.0, 30.0], [5.0, 60.0], [65.0, 60.0]],
                 image=np.zeros((6, 2), int), bonds=np.array([[0, 1], [2, 3], [4, 5]]))
    res = lmp(deck(lmp.dir, atoms, np_=np_), np=np_, check=False, timeout=60)
    check_error(res, 3, 4, 70, 100, "x", 30)


@pytest.mark.parametrize("np_", [1, 2])
def test_minimum_image_keyword(lmp, np_):
    res = lmp(deck(lmp.dir, LONG, kw="reference minimum_image", np_=np_), np=np_, timeout=60)
    assert not res.errors()
    dist, strain, _ = final(res)
    assert dist == pytest.approx(31.0, rel=1e-12)
    assert strain == pytest.approx(1.0 / 30.0, rel=1e-12)


@pytest.mark.parametrize("np_", [1, 2])
@pytest.mark.parametrize("kw", ["", "reference image"])
def test_image_flags_make_the_beam_short(lmp, np_, kw):
    atoms = dict(pos=LONG["pos"], image=[[0, 0], [-1, 0]])
    res = lmp(deck(lmp.dir, atoms, kw=kw, np_=np_), np=np_, timeout=60)
    assert not res.errors()
    dist, strain, _ = final(res)
    assert dist == pytest.approx(31.0, rel=1e-12)
    assert strain == pytest.approx(1.0 / 30.0, rel=1e-12)


@pytest.mark.parametrize("np_", [1, 2])
def test_beams_across_the_boundaries(lmp, np_):
    """Unwrapped beams of 10 um across x, y and the corner (image flags +-1) and one inside:
    no error, every reference is the short beam (strain 0 before the stretch)."""
    unwrapped = np.array([[97.0, 40.0], [105.0, 46.0],       # across x
                          [20.0, -3.0], [26.0, 5.0],         # across y
                          [-2.0, 78.0], [6.0, 84.0],         # across the corner
                          [40.0, 30.0], [48.0, 36.0]])       # inside
    img = np.floor_divide(unwrapped, [BOX[1], BOX[3]]).astype(int)
    pos = unwrapped - img * [BOX[1], BOX[3]]
    atoms = dict(pos=pos, image=img, bonds=np.array([[0, 1], [2, 3], [4, 5], [6, 7]]))
    res = lmp(deck(lmp.dir, atoms, np_=np_, stretch=(0.0, 0.0)), np=np_, timeout=60)
    assert not res.errors()
    t = res.thermo()
    assert t["c_r[1]"][-1] == pytest.approx(10.0, rel=1e-12)
    assert abs(t["c_r[2]"][-1]) < 1e-13 and abs(t["c_s"][-1]) < 1e-13


@pytest.mark.parametrize("np_", [1, 2])
def test_triclinic_box(lmp, np_):
    """xy tilt 20: the 70 um beam along x is an error; a beam across y (image flag +1, the
    tilt shifts its unwrapped x by 20) and the 70 um beam made short by image -1 are not."""
    res = lmp(deck(lmp.dir, LONG, np_=np_, tilt=20.0), np=np_, check=False, timeout=60)
    check_error(res, 1, 2, 70, 100, "x", 30)
    atoms = dict(pos=[[10.0, 20.0], [80.0, 20.0], [30.0, 75.0], [15.0, 5.0]],
                 image=[[0, 0], [-1, 0], [0, 0], [0, 1]], bonds=np.array([[0, 1], [2, 3]]))
    res = lmp(deck(lmp.dir, atoms, np_=np_, tilt=20.0, stretch=(0.0, 0.0)), np=np_, timeout=60)
    assert not res.errors()
    t = res.thermo()
    assert t["c_r[1]"][-1] == pytest.approx(30.0, rel=1e-12)
    assert abs(t["c_r[2]"][-1]) < 1e-13 and abs(t["c_s"][-1]) < 1e-13


def test_non_periodic_dimension_is_not_checked(lmp):
    res = lmp(deck(lmp.dir, LONG, boundary="f p p", stretch=(1.0, 0.0)), timeout=60)
    assert not res.errors()
    dist, strain, _ = final(res)
    assert dist == pytest.approx(71.0, rel=1e-12)
    assert strain == pytest.approx(1.0 / 70.0, rel=1e-12)


@pytest.mark.parametrize("kw", ["", "reference minimum_image"])
def test_keyword_in_restart_file(lmp, kw):
    """write_restart before the first run: the reference is taken after read_restart,
    with the keyword of the restart file."""
    pre = deck(lmp.dir, LONG, kw=kw).split("compute b")[0]
    lmp(pre + "write_restart before.restart\n", timeout=60)
    res = lmp(deck(lmp.dir, LONG, read="read_restart before.restart").replace(
        "bond_style timoshenko \nbond_coeff 1 1000.0 2.0 1.0\n", ""), check=False, timeout=60)
    if kw:
        assert not res.errors(), res.text[-3000:]
        assert final(res)[1] == pytest.approx(1.0 / 30.0, rel=1e-12)
    else:
        check_error(res, 1, 2, 70, 100, "x", 30)
