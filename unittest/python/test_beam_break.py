"""fix beam/break: thresholds, rupture, peeling, output, restart, bad input.

Reference values are computed here independently: the Weibull threshold of a
beam is re-derived from its two atom IDs and the seed with a Python copy of
the hash (so a change of the C++ hash or of the inverse CDF fails the test),
and the loading is a prescribed ramp, so the step of failure is known exactly.
"""
import math

import pytest

from woodspec.events import COL
from woodspec.lammps_io import read_events

M64 = (1 << 64) - 1
E, W, D, L = 1000.0, 1.0, 1.0, 10.0
M_WB, EPS0, SEED = 6.0, 0.0055, 12345


def mix64(z):
    z = (z + 0x9E3779B97F4A7C15) & M64
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M64
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M64
    return z ^ (z >> 31)


def threshold(a, b, seed=SEED, m=M_WB, eps0=EPS0):
    lo, hi = min(a, b), max(a, b)
    h = mix64(mix64(mix64(seed) ^ lo) ^ ((hi * 0xD6E8FEB86659FD93) & M64))
    u = ((h >> 11) + 0.5) * 2.0 ** -53
    return eps0 * (-math.log1p(-u)) ** (1.0 / m)


TWO_ATOMS = """two beams test

3 atoms
2 bonds
1 atom types
2 bond types
-10 40 xlo xhi
-20 20 ylo yhi
-0.5 0.5 zlo zhi

Atoms # bpm/sphere

1 1 1 1.0 1.0 0 0 0
2 1 1 1.0 1.0 {x2} {y2} 0
3 1 1 1.0 1.0 30 0 0

Bonds

1 1 1 2
2 2 1 3
"""

HEAD = """units micro
dimension 2
boundary f f p
atom_style bpm/sphere
read_data two.data
bond_style timoshenko
bond_coeff 1 {E} {W} {D}
bond_coeff 2 {E} {W} {D}
comm_modify vel yes
timestep 0.001
group a2 id 2
group pair id 1 2
"""


def write_two(d, x2=L, y2=0.0):
    (d / "two.data").write_text(TWO_ATOMS.format(x2=x2, y2=y2))


def events(res):
    """(n, 14) rows of the last snapshot of the (cumulative) event dump written below."""
    return read_events(res.cwd / "dump.events")


def head(**kw):
    return HEAD.format(E=E, W=W, D=D, **kw)


def test_tension_breaks_in_the_step_strain_crosses_threshold(lmp):
    write_two(lmp.dir)
    rate = 1.0  # um/us, dt = 1e-3 -> strain step 1e-4 per step
    script = head() + f"""
fix mv a2 move linear {rate} 0.0 0.0
fix br pair beam/break weibull {M_WB} {EPS0} {SEED} p2 1e6
dump d all local 1 dump.events f_br[*]
dump_modify d format float %.17g
thermo_style custom step f_br[1] f_br[2] f_br[3] f_br[4]
run 100
"""
    res = lmp(script)
    ev = events(res)
    assert len(ev) == 1, ev
    step, id1, id2, mech = (ev[0][COL[k]] for k in ("step", "atom1", "atom2", "mechanism"))
    eps_d = threshold(1, 2)
    # strain at step s is s*rate*dt/L; the first s with strain >= eps_d
    expected = math.ceil(eps_d * L / (rate * 1e-3) - 1e-9)
    assert (id1, id2, mech) == (1, 2, 1)
    assert step == expected
    assert ev[0][COL["eps_d"]] == pytest.approx(eps_d, rel=1e-12)
    assert ev[0][COL["strain"]] >= eps_d and (step - 1) * rate * 1e-3 / L < eps_d
    # released energy = 1/2 EA/L u^2 at the breaking step
    u = step * rate * 1e-3
    assert ev[0][COL["energy"]] == pytest.approx(0.5 * E * W * D / L * u * u, rel=1e-9)
    th = res.thermo()
    assert th["f_br[1]"][-1] == 1 and th["f_br[2]"][-1] == 0 and th["f_br[3]"][-1] == 1


def test_pure_end_rotation_breaks_at_bending_threshold(lmp):
    write_two(lmp.dir)
    p2 = 2.0
    period = 20.0  # us per turn -> rotation per step 2 pi dt / period
    script = head() + f"""
fix rot a2 move rotate {L} 0 0 0 0 1 {period}
fix br pair beam/break weibull {M_WB} {EPS0} {SEED} p2 {p2}
dump d all local 1 dump.events f_br[*]
dump_modify d format float %.17g
run 100
"""
    res = lmp(script)
    ev = events(res)
    assert len(ev) == 1
    dphi = 2 * math.pi * 1e-3 / period
    eps_d = threshold(1, 2)
    expected = math.ceil(p2 * eps_d / dphi - 1e-9)
    assert ev[0][COL["step"]] == expected
    assert abs(ev[0][COL["phi_j"]]) == pytest.approx(expected * dphi, rel=1e-9)
    assert ev[0][COL["measure"]] >= 1.0 and (expected - 1) * dphi / (p2 * eps_d) < 1.0


@pytest.mark.parametrize("crush", ["no", "yes"])
def test_bending_under_compression_breaks_only_with_crush(lmp, crush):
    """The beam is compressed (strain -1e-3) and node 2 turned in place as above: by
    default a wall under axial compression does not rupture by bending (cell collapse
    is not a rupture); with crush yes it breaks at the pure-bending threshold."""
    write_two(lmp.dir)
    p2, period = 2.0, 20.0
    script = head() + f"""
fix br pair beam/break weibull {M_WB} {EPS0} {SEED} p2 {p2} crush {crush}
run 0
set atom 1 x 0.01
fix rot a2 move rotate {L} 0 0 0 0 1 {period}
dump d all local 1 dump.events f_br[*]
dump_modify d format float %.17g
thermo_style custom step f_br[1]
run 100
"""
    res = lmp(script)
    ev = events(res)
    dphi = 2 * math.pi * 1e-3 / period
    eps_d = threshold(1, 2)
    assert 100 * dphi > 2.5 * p2 * eps_d    # the rotation goes well past the threshold
    if crush == "no":
        assert len(ev) == 0
        assert res.thermo()["f_br[1]"][-1] == 0
    else:
        assert len(ev) == 1 and ev[0][COL["step"]] == math.ceil(p2 * eps_d / dphi - 1e-9)
        assert ev[0][COL["strain"]] == pytest.approx(-1e-3, rel=1e-9)


@pytest.mark.parametrize("gamma_deg", [15.0, 45.0, 75.0])
def test_combined_loading_follows_interaction_curve(lmp, gamma_deg):
    """Pull node 2 at an angle gamma with both nodes' rotations held: the beam
    stretches and its ends rotate against the chord; failure in the first step
    where (e/ed)^2 + |phi|/(p2 ed) >= 1, evaluated here from the exact kinematics."""
    write_two(lmp.dir)
    p2, dt, vel = 2.0, 1e-3, 1.0
    g = math.radians(gamma_deg)
    eps_d = threshold(1, 2)

    def measure(step):
        d = vel * dt * step
        x, y = L + d * math.cos(g), d * math.sin(g)
        strain = math.hypot(x, y) / L - 1
        phi = math.atan2(y, x)
        return (max(strain, 0) / eps_d) ** 2 + phi / (p2 * eps_d)

    expected = next(s for s in range(1, 10000) if measure(s) >= 1.0)
    script = head() + f"""
fix hold all move linear 0 0 0
unfix hold
group rest subtract all a2
fix zero rest move linear 0 0 0
fix mv a2 move linear {vel * math.cos(g)} {vel * math.sin(g)} 0.0
fix br pair beam/break weibull {M_WB} {EPS0} {SEED} p2 {p2}
dump d all local 1 dump.events f_br[*]
dump_modify d format float %.17g
run {expected + 20}
"""
    ev = events(lmp(script))
    assert len(ev) == 1
    assert ev[0][COL["step"]] == expected
    assert ev[0][COL["measure"]] == pytest.approx(measure(expected), rel=1e-9)
    # both terms contribute: this is a point inside the interaction curve's span
    frac_t = (ev[0][COL["strain"]] / eps_d) ** 2
    assert 0.0 < frac_t < 1.0


def test_peeling_triggers_exactly_at_p1_times_area(lmp):
    """A beam along the ring tangent peels when its pull passes p1 A ed/e0."""
    write_two(lmp.dir)
    eps_d = threshold(1, 2)
    p1, area = 0.5, 1.0  # peel force 0.5 * ed/e0, well below rupture (E A ed = 1000 ed)
    fpeel = p1 * area * eps_d / EPS0
    script = head() + f"""
fix mv a2 move linear 1.0 0.0 0.0
fix br pair beam/break weibull {M_WB} {EPS0} {SEED} p2 1e6 peel {p1} {area} 0.0
dump d all local 1 dump.events f_br[*]
dump_modify d format float %.17g
run 100
"""
    ev = events(lmp(script))
    assert len(ev) == 1 and ev[0][COL["mechanism"]] == 2
    ka = E * W * D / L
    expected = math.ceil(fpeel / (ka * 1e-3) - 1e-9)
    assert ev[0][COL["step"]] == expected
    assert ev[0][COL["measure"]] == pytest.approx(ka * expected * 1e-3, rel=1e-9)
    assert ev[0][COL["measure"]] >= fpeel and ka * (expected - 1) * 1e-3 < fpeel


def test_no_peeling_across_the_ring_tangent(lmp):
    """Same pull, ring tangent perpendicular to the beam: only rupture occurs."""
    write_two(lmp.dir)
    script = head() + f"""
fix mv a2 move linear 1.0 0.0 0.0
fix br pair beam/break weibull {M_WB} {EPS0} {SEED} p2 1e6 peel 0.5 1.0 90.0
dump d all local 1 dump.events f_br[*]
dump_modify d format float %.17g
run 100
"""
    ev = events(lmp(script))
    assert len(ev) == 1 and ev[0][COL["mechanism"]] == 1


@pytest.mark.parametrize("axis", [1, -1])
def test_shear_force_does_not_peel(lmp, axis):
    """A wall perpendicular to the ring tangent, bent by turning node 2: its shear force
    V = (Mi + Mj)/L points along t and grows past the peel threshold, but the peel load is
    the axial pull N |e.t| = 0 (bending is the rupture criterion's load, here switched off
    by p2 = 1e6): nothing breaks, for either sense of the shear force."""
    write_two(lmp.dir)
    p1, area = 0.1, 1.0
    script = head() + f"""
fix rot a2 move rotate {L} 0 0 0 0 {axis} 20.0
fix br pair beam/break weibull {M_WB} {EPS0} {SEED} p2 1e6 peel {p1} {area} 90.0
dump d all local 1 dump.events f_br[*]
thermo_style custom step f_br[1] f_br[2]
run 200
write_dump pair beam final.beams atom1 atom2 V
"""
    res = lmp(script)
    assert len(events(res)) == 0 and res.thermo()["f_br[2]"][-1] == 0
    V = float((res.cwd / "final.beams").read_text().splitlines()[-1].split()[2])
    assert abs(V) > 3.0 * p1 * area * threshold(1, 2) / EPS0


def test_damage_per_atom_and_broken_state_survive_restart(lmp):
    write_two(lmp.dir)
    script = head() + f"""
fix mv a2 move linear 1.0 0.0 0.0
fix br all beam/break weibull {M_WB} {EPS0} {SEED} p2 1e6
run 60
write_dump all custom d1.atoms id f_br modify sort id format float %.6g
write_restart r.restart
clear
units micro
read_restart r.restart
comm_modify vel yes
fix br all beam/break weibull {M_WB} {EPS0} {SEED} p2 1e6
group a2 id 2
fix mv a2 move linear 1.0 0.0 0.0
thermo_style custom step f_br[1] f_br[3] ebond
run 20
write_dump all custom d2.atoms id f_br modify sort id format float %.6g
"""
    res = lmp(script)
    d1 = (res.cwd / "d1.atoms").read_text().splitlines()[-3:]
    d2 = (res.cwd / "d2.atoms").read_text().splitlines()[-3:]
    # atom 1 lost one of its two beams, atom 2 its only one, atom 3 none
    assert d1 == ["1 0.5", "2 1", "3 0"], d1
    assert d2 == d1
    th = res.thermo()
    assert th["f_br[1]"][-1] == 1 and th["f_br[3]"][-1] == 1
    # the broken beam stays broken: pulling on further stores no energy
    assert max(th["E_bond"]) == 0.0


@pytest.mark.parametrize("args,msg", [
    ("weibull 0 0.0055 1", "Weibull modulus m must be > 0"),
    ("weibull 6 -1 1", "Weibull scale eps0 must be > 0"),
    ("weibull 6 0.0055", "Illegal fix beam/break weibull"),
    ("p2 2", "requires the keyword 'weibull m eps0 seed'"),
    ("weibull 6 0.0055 1 p2 0", "p2 must be > 0"),
    ("weibull 6 0.0055 1 peel -1 1 0", "peel stress p1 must be > 0"),
    ("weibull 6 0.0055 1 bogus 1", "Unknown fix beam/break keyword: bogus"),
    ("weibull 6 0.0055 1 crush maybe", "Expected boolean parameter instead of 'maybe'"),
    ("weibull 6 0.0055 1 crush", "Illegal fix beam/break crush command: missing argument"),
    ("weibull 6 0.0055 1 criticality sometimes", "criticality must be 'every' or 'end', got sometimes"),
])
def test_bad_arguments(lmp, args, msg):
    write_two(lmp.dir)
    res = lmp(head() + f"fix br pair beam/break {args}\nrun 0\n", check=False)
    assert res.returncode != 0
    assert any(msg in e for e in res.errors()), res.text[-2000:]


def test_group_without_beams_is_an_error(lmp):
    write_two(lmp.dir)
    res = lmp(head() + "group lone id 3\nfix br lone beam/break weibull 6 0.0055 1\nrun 0\n",
              check=False)
    assert any("contains no beams" in e for e in res.errors()), res.text[-2000:]


def test_requires_timoshenko(lmp):
    write_two(lmp.dir)
    script = head().replace("bond_style timoshenko", "bond_style harmonic").replace(
        f"bond_coeff 1 {E} {W} {D}", "bond_coeff 1 1 10").replace(
        f"bond_coeff 2 {E} {W} {D}", "bond_coeff 2 1 30")
    res = lmp(script + "fix br pair beam/break weibull 6 0.0055 1\nrun 0\n", check=False)
    assert any("requires bond_style timoshenko" in e for e in res.errors()), res.text[-2000:]


def test_write_data_of_a_damaged_specimen(lmp):
    """A broken beam leaves the atoms' bond lists: write_data lists the intact beams
    only (delete_bonds ... remove, once the recipe, changes nothing)."""
    write_two(lmp.dir)
    script = head() + f"""
fix mv a2 move linear 1.0 0.0 0.0
fix br all beam/break weibull {M_WB} {EPS0} {SEED} p2 1e6
run 60
write_data plain.data
delete_bonds all stats remove
write_data damaged.data
"""
    lmp(script)
    def nbonds(name):
        line = next(l for l in (lmp.dir / name).read_text().splitlines() if l.strip().endswith(" bonds"))
        return int(line.split()[0])
    assert nbonds("plain.data") == 1     # beam 1-2 broke, beam 1-3 is intact
    assert nbonds("damaged.data") == 1


# --- beams within round-off of a threshold -----------------------------------------
# Independent beams of length L at 30 degrees (atoms 2k+1, 2k+2), stretched along the
# chord after the reference is stored so that each sits at the last (or first) position
# step, one ulp of its x coordinate, below (at or above) its own rupture threshold, as
# evaluated here in plain double arithmetic. The force loop evaluates the chord with other rounding (FMA,
# another formula), so for some beams it decides the other way. Whatever it decides,
# the recorded mechanism must be its decision: with peeling off, a broken beam is a
# rupture and its recorded measure (from the deciding evaluation) is >= 1.
NEAR = 60
ANGLE = math.radians(30.0)


def near_threshold_deck(d, peel=""):
    ex, ey = math.cos(ANGLE), math.sin(ANGLE)
    a = [(0.0, 5.0 * k) for k in range(NEAR)]
    b = [(ax + L * ex, ay + L * ey) for ax, ay in a]
    lines = ["near-threshold beams", "", f"{2 * NEAR} atoms", f"{NEAR} bonds", "1 atom types",
             "1 bond types", "-5 20 xlo xhi", f"-5 {5.0 * NEAR + 10} ylo yhi", "-0.5 0.5 zlo zhi", "",
             "Atoms # bpm/sphere", ""]
    for k in range(NEAR):
        lines.append(f"{2 * k + 1} 1 1 1.0 1.0 {a[k][0]!r} {a[k][1]!r} 0")
        lines.append(f"{2 * k + 2} 1 1 1.0 1.0 {b[k][0]!r} {b[k][1]!r} 0")
    lines += ["", "Bonds", ""] + [f"{k + 1} 1 {2 * k + 1} {2 * k + 2}" for k in range(NEAR)]
    (d / "near.data").write_text("\n".join(lines) + "\n")
    moves = []
    for k in range(NEAR):
        (xa, ya), (xb, yb) = a[k], b[k]
        L0 = math.sqrt((xb - xa) ** 2 + (yb - ya) ** 2)
        ie = 1.0 / threshold(2 * k + 1, 2 * k + 2)
        # node b moved along the chord to the threshold strain (the chord keeps its
        # direction: no bending), then in ulp steps of x to the first position that
        # meets the threshold here; even beams one step below
        y = ya + L0 * (1.0 + 1.0 / ie) * ey

        def meets(x):
            u = math.sqrt((x - xa) ** 2 + (y - ya) ** 2) - L0
            return (u / L0 * ie) ** 2 >= 1.0
        x = xa + L0 * (1.0 + 1.0 / ie) * ex
        while meets(x):
            x = math.nextafter(x, -math.inf)
        while not meets(x):
            x = math.nextafter(x, math.inf)
        if k % 2 == 0:
            x = math.nextafter(x, -math.inf)
        moves.append(f"set atom {2 * k + 2} x {x!r} y {y!r}")
    return f"""units micro
dimension 2
boundary f f p
atom_style bpm/sphere
read_data near.data
bond_style timoshenko
bond_coeff 1 {E} {W} {D}
comm_modify vel yes
timestep 0.001
run 0
{chr(10).join(moves)}
fix br all beam/break weibull {M_WB} {EPS0} {SEED} p2 1e6 {peel}
dump d all local 1 dump.events f_br[*]
dump_modify d format float %.17g
thermo_style custom step f_br[1] f_br[2]
run 0
"""


def test_beams_at_the_rupture_threshold_are_recorded_as_the_loop_decided(lmp):
    res = lmp(near_threshold_deck(lmp.dir))
    ev = events(res)
    assert [e[4] for e in ev] == [1.0] * len(ev), "a beam recorded as peeled with peeling off"
    assert all(e[11] >= 1.0 for e in ev), [e[11] for e in ev if e[11] < 1.0]
    th = res.thermo()
    assert th["f_br[1]"][-1] == len(ev) and th["f_br[2]"][-1] == 0
    # both sides of the threshold are in the scene: beams that broke and beams that did not
    broken = {int(e[3]) // 2 - 1 for e in ev}
    assert 0 < len(broken) < NEAR
    above = sum(1 for k in range(1, NEAR, 2) if k in broken)
    assert above >= NEAR // 4    # the loop agrees with plain double arithmetic for most


def test_beams_at_the_rupture_threshold_with_peeling_met(lmp):
    """The same beams, and a peel threshold far below: every beam breaks; a rupture
    (rupture wins) is recorded with its measure >= 1, a peel with the pull that reached
    p1 A eps_d / eps0 in the loop's own comparison."""
    p1, area = 0.05, 1.0
    res = lmp(near_threshold_deck(lmp.dir, peel=f"peel {p1} {area} 30.0"))
    ev = events(res)
    assert len(ev) == NEAR
    coef = p1 * area / EPS0
    for e in ev:
        eps_d, measure = e[10], e[11]
        assert e[4] in (1.0, 2.0)
        if e[4] == 1.0:
            assert measure >= 1.0
        else:
            assert measure * (1.0 / eps_d) >= coef and e[7] < eps_d * (1 + 1e-12)
    mech = [e[4] for e in ev]
    assert mech.count(1.0) > 0 and mech.count(2.0) > 0
    th = res.thermo()
    assert th["f_br[1]"][-1] == mech.count(1.0) and th["f_br[2]"][-1] == mech.count(2.0)
