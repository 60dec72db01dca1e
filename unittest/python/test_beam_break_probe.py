"""fix_modify ID break no|yes of fix beam/break: a run 0 probes a state without breaking.

A small notched RT specimen is stretched homogeneously (displace_atoms, strain 0.003:
beyond the thresholds of the weakest walls) and evaluated by run 0 with breaking off:
the criticality reports > 1, no wall is broken or counted, every beam is still in the bond
list (compute nbond/atom). The measure of every beam, computed here independently from
dump beam (test_beam_break_criticality.reference), has its maximum at the reported
criticality. With breaking on again, a run 0 of the same state breaks exactly the beams
whose independent measure is >= 1. A bad value is an ERROR.
"""
import os
import subprocess

import numpy as np
import pytest

from conftest import LMP, MPI_ENV
from test_beam_break_criticality import EPS0, M_WB, P1, P2, SEED, SETUP, make_spec, reference, spec_vars
from woodspec.lammps_io import read_dump, read_events

DECK = SETUP + """fix nve all nve/bpm/sphere disc
fix brk breakable beam/break weibull {m} {eps0} {seed} p2 {p2} peel {p1} ${{peel_area}} ${{ring_angle}}
compute nb all nbond/atom
compute nbsum all reduce sum c_nb
thermo_style custom step f_brk[3] f_brk[5] c_nbsum
run 0 post no
variable nb0 equal $(c_nbsum)
variable dx atom 0.003*x
displace_atoms all move v_dx 0.0 0.0 units box
fix_modify brk break no
run 0 post no
print "PROBE $(f_brk[5]:%.17g) $(f_brk[3]) $(c_nbsum) ${{nb0}}"
write_dump all local probe.dump f_brk[*]
write_dump breakable beam beams.dump atom1 atom2 strain phi_i phi_j N modify format float %.17g
write_dump all custom nodes.dump id x y modify format float %.17g sort id
run 0 post no
print "PROBE2 $(f_brk[5]:%.17g) $(f_brk[3]) $(c_nbsum)"
fix_modify brk break yes
run 0 post no
print "BREAK $(f_brk[5]:%.17g) $(f_brk[3]) $(c_nbsum)"
write_dump all local events.dump f_brk[*]
"""


def measures(beams, xy, ring_angle, area):
    """Per beam of a dump beam snapshot: the larger of its rupture measure and its pull over
    the peel threshold (the criticality of that one beam)."""
    return np.array([reference(b[None, :], xy, ring_angle, area) for b in beams])


def lmp(d, deck):
    (d / "in.probe").write_text(deck)
    return subprocess.run([LMP, "-in", "in.probe", "-log", "log.lammps"], cwd=d, capture_output=True, text=True,
                          env=dict(os.environ, **MPI_ENV), timeout=600, stdin=subprocess.DEVNULL)


@pytest.fixture(scope="module")
def spec(tmp_path_factory):
    d = tmp_path_factory.mktemp("probe")
    make_spec(d)
    return d


def printed(out, tag):
    return [float(x) for x in next(ln for ln in out.splitlines() if ln.startswith(tag + " ")).split()[1:]]


def test_break_no_probes_and_break_yes_breaks_the_same_beams(spec):
    p = lmp(spec, DECK.format(m=M_WB, eps0=EPS0, seed=SEED, p2=P2, p1=P1))
    assert p.returncode == 0, (p.stdout + p.stderr)[-3000:]
    c, nbroken, nbonds, nbonds0 = printed(p.stdout, "PROBE")
    assert c > 1.0 and nbroken == 0 and nbonds == nbonds0
    # a second probe of the same state: the same value, still nothing broken
    c2, nbroken2, nbonds2 = printed(p.stdout, "PROBE2")
    assert c2 == c and nbroken2 == 0 and nbonds2 == nbonds0
    v = spec_vars(spec)
    snap = read_dump(spec / "nodes.dump")[0].data
    xy = np.zeros((int(snap[:, 0].max()) + 1, 2))
    xy[snap[:, 0].astype(int)] = snap[:, 1:3]
    beams = read_dump(spec / "beams.dump")[0].data
    m = measures(beams, xy, v["ring_angle"], v["peel_area"])
    assert c == pytest.approx(m.max(), rel=1e-9)
    over = {tuple(sorted((int(a), int(b)))) for (a, b), x in zip(beams[:, :2], m) if x >= 1.0}
    assert 0 < len(over) < len(beams)    # some beams, not all: the test can tell them apart
    # the probe list: the beams that would break, none broken
    assert {tuple(sorted(map(int, r))) for r in read_events(spec / "probe.dump")[:, 2:4]} == over
    cb, nb, nbonds_after = printed(p.stdout, "BREAK")
    assert cb == c and nb == len(over)
    assert nbonds_after == nbonds0 - 2 * len(over)    # nbond/atom counts a beam at both atoms
    ev = read_events(spec / "events.dump")
    assert {tuple(sorted(map(int, r))) for r in ev[:, 2:4]} == {tuple(sorted(k)) for k in over}


def test_break_bad_value_is_an_error(spec):
    deck = DECK.format(m=M_WB, eps0=EPS0, seed=SEED, p2=P2, p1=P1).replace("break no", "break maybe")
    p = lmp(spec, deck)
    assert p.returncode != 0
    assert "ERROR: Fix beam/break: fix_modify break must be 'yes' or 'no', got maybe" in p.stdout + p.stderr
