"""A cracked specimen stays cracked in every file LAMMPS writes.

A honeycomb patch whose upper half is pulled off its fixed lower half (fix move)
cracks along the walls that join the halves (fix beam/break). The run is stopped
while part of those walls are broken, the specimen is written (write_data;
write_restart then ``lmp -restart2data``; write_restart) and read back, and the pull
goes on. Asserted for each route:
* the file lists exactly the intact beams (Bonds count = beams - broken events);
* no broken wall heals: the continued run's beam dump (intact beams, with their
  loads) contains no broken pair, the broken pairs after continuing contain those
  before, and the continued run's walls across the crack are the intact ones only;
* restart files keep each node's damage (write_restart / read_restart).
"""
import numpy as np
import pytest

from beamlib import honeycomb, write_data
from conftest import MPIRUN

M_WB, EPS0, SEED = 6.0, 0.02, 4711


def make_specimen(d):
    lat = honeycomb(6, 3, 10.0)
    pos, bonds = lat["pos"], lat["bonds"]
    write_data(d / "spec.data", pos, bonds, lat["box"])
    ymid = 0.5 * (pos[:, 1].min() + pos[:, 1].max())
    up = pos[:, 1] > ymid
    top = np.flatnonzero(up) + 1
    joining = {tuple(sorted((a + 1, b + 1))) for a, b in bonds if up[a] != up[b]}
    return top, len(bonds), joining


def body(top, read, nsteps):
    ids = " ".join(map(str, top))
    return f"""units micro
dimension 2
boundary f f p
atom_style bpm/sphere
atom_modify map array
comm_modify vel yes
bond_style timoshenko
{read}
bond_coeff 1 1000.0 0.2 1.0
timestep 0.001
group top id {ids}
fix mv top move linear 0.0 1.0 0.0
fix br all beam/break weibull {M_WB} {EPS0} {SEED}
dump ev all local 100 events.dump f_br[1] f_br[2] f_br[3] f_br[4]
dump_modify ev first yes
thermo_style custom step f_br[3] bonds ebond
run {nsteps}
write_dump all custom {{tag}}.atoms id f_br modify sort id format float %.8g
write_dump all beam {{tag}}.beams atom1 atom2 N
"""


def pairs(path):
    rows = [l.split() for l in path.read_text().splitlines()]
    start = next(k for k, r in enumerate(rows) if r[:2] == ["ITEM:", "BONDS"]) + 1
    return {tuple(sorted(map(int, r[:2]))) for r in rows[start:] if len(r) >= 2}


def broken_pairs(path):
    text = path.read_text().split("ITEM: TIMESTEP")[-1].splitlines()
    start = next(k for k, l in enumerate(text) if l.startswith("ITEM: ENTRIES")) + 1
    return {tuple(sorted((int(float(l.split()[2])), int(float(l.split()[3]))))) for l in text[start:] if l.strip()}


def damage(path):
    rows = path.read_text().splitlines()
    start = next(k for k, l in enumerate(rows) if l.startswith("ITEM: ATOMS")) + 1
    return {int(l.split()[0]): float(l.split()[1]) for l in rows[start:]}


def nbonds(path):
    return int(next(l for l in path.read_text().splitlines() if l.strip().endswith(" bonds")).split()[0])


STEPS1, STEPS2 = 200, 300
RESTART = ("restart", "restart_np2")    # read_restart continues (the others: read_data)


def crack(lmp, top, out, np=1):
    script = body(top, "read_data spec.data", STEPS1).format(tag="cut") + out
    return lmp(script, np=np)


@pytest.mark.parametrize("route", ["write_data", "restart2data", "restart", "restart_np2"])
def test_cracked_specimen_survives_files(lmp, route):
    top, nbeams, joining = make_specimen(lmp.dir)
    np_ = 2 if route == "restart_np2" else 1
    if np_ > 1 and not MPIRUN:
        pytest.skip("no mpirun")
    if route == "write_data":
        crack(lmp, top, "write_data cut.data\n", np=np_)
        read = "read_data cut.data"
    else:
        crack(lmp, top, "write_restart cut.restart\n", np=np_)
        if route == "restart2data":
            lmp("", args=("-restart2data", "cut.restart", "cut.data"))
            read = "read_data cut.data"
        else:
            read = "read_restart cut.restart"
    d = lmp.dir
    broken = broken_pairs(d / "events.dump")
    intact = pairs(d / "cut.beams")
    # the run stopped in the middle of the crack: some walls broke, others still hold
    assert 0 < len(broken) < 12, broken
    assert len(intact) + len(broken) == nbeams
    assert not (broken & intact)
    if route in ("write_data", "restart2data"):
        assert nbonds(d / "cut.data") == len(intact)
        # no history in a data file: the bond style may keep taking references
    dmg = damage(d / "cut.atoms")
    (d / "events.dump").rename(d / "events1.dump")
    script = body(top, read, STEPS2).format(tag="cont")
    if route in RESTART:
        script = script.replace("bond_style timoshenko\n", "").replace("bond_coeff 1 1000.0 0.2 1.0\n", "")
    res = lmp(script, np=np_)
    th = res.thermo()
    # the bond count LAMMPS reports at the start is that of the intact beams
    assert th["Bonds"][0] == len(intact), th["Bonds"][:3]
    cont = pairs(d / "cont.beams")
    assert not (broken & cont), sorted(broken & cont)
    assert cont <= intact
    later = broken_pairs(d / "events.dump")
    assert later >= broken if route in RESTART else True
    assert len(cont) + len(later | broken) == nbeams
    assert th["Bonds"][-1] == len(cont)
    # the pull went on until every wall joining the halves broke, and none else did:
    # the halves are apart, no force across the crack (the upper half moves rigidly)
    assert later | broken == joining
    assert th["E_bond"][-1] < 1e-20
    if route in RESTART:
        d2 = damage(d / "cont.atoms")
        # damage never drops, and is exact for nodes with no new break
        new = {a for p in later - broken for a in p}
        for a, v in dmg.items():
            assert d2[a] >= v
            if a not in new:
                assert d2[a] == v, (a, v, d2[a])
        assert max(dmg.values()) > 0
