"""examples/common/crack_path.py on synthetic cracks whose answer is known (issue 30, item 1).

The cracks are broken-wall sets on the real lattice (synthetic_cracks.py; doc/crack_path.md):
- straight radial, along the rings, and diagonal (RT45's load-perpendicular direction);
- radial, then along the rings;
- the zig-zag radial / along the rings / radial, with legs of 6, 5 and 7 cells: its along
  part at the early/latewood transition, at the ring border, or at neither; the last leg
  breaking 5 times faster (sudden) or not;
- random walks;
- two cracks, and a small second crack;
- the same zig-zag with legs of 4 cells (the resolution limit).
Each is measured
- on four ring orientations: RT45, RT (rings along y), TR (rings along x) and RT45 with
  the rings turned (beta 225), and on RT45 of the spruce lattice (graded cells);
- as a line of crossed walls and as rupture bands 2 and 3 cells wide;
- with the break order in time and shuffled within every leg.

THIS TEST IS THE FREEZE of the measure (crack_path.Rules and the rules of its docstring).
It pins the measure's answers on the synthetic set. Change a rule only together with this
test, and before any model run is judged with the new rule.

Tolerances, besides the exact answers (verdict, class sequence, transition named, sudden
flag):
- segment length within 3 cells of its leg's: the path runs between the centres of its
  first and last one-cell bins, and it cuts the corners;
- direction within 25 degrees of the leg's;
- along-ring segment's mean ring position within half a cell of the transition it was put
  at, and more than 10 cells from both transitions when it was put off them;
- last segment's rate / the middle ones': 3 to 12 for the sudden cracks (5 as built; the
  bands and the shuffles move walls across the segment ends), below 2.3 otherwise.

No LAMMPS: the specimens are built in-process by woodspec. Run it alone with
    /usr/bin/python3 -m pytest -q --noconftest unittest/python/test_crack_path.py
"""
import functools
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
for _p in (REPO / "tools", REPO / "examples" / "common", HERE):
    if str(_p) not in sys.path:
        sys.path.insert(0, str(_p))
import crack_path as CP  # noqa: E402
import synthetic_cracks as S  # noqa: E402
import woodspec as ws  # noqa: E402
from woodspec import events as E  # noqa: E402

CELL = 30.0
RINGS = {"rt45": {"preset": "rt45"}, "rt": {"preset": "rt"}, "tr": {"preset": "tr"},
         "rt45 inward": {"preset": "rt45", "beta_deg": 225.0},
         "rt45 spruce": {"preset": "rt45", "named": "spruce"}}
WIDTHS = {"line": None, "band 2 cells": 1.0, "band 3 cells": 1.5}
ZIGZAG = [("R", 6), ("T", 5), ("R", 7)]
SUDDEN = (1.0, 1.0, 0.2)                 # us per wall on each leg: the last leg 5x faster
EVEN = (1.0,)
ANGLE = {"R": 90.0, "T": 0.0, "D": 45.0}  # of each leg to the rings

# name: (legs, us per wall on each leg, where the rings put a ring position (cells along R
# from the tip, "early/late" | "ring border" | x) or None (the default phase 0.25), expected)
CASES = {
    "radial": ([("R", 20)], EVEN, None, dict(verdict="radial", sequence="R", sudden=False)),
    "radial, sudden end": ([("R", 13), ("R", 7)], (1.0, 0.2), None, dict(verdict="radial", sequence="R", sudden=True)),
    "along rings": ([("T", 18)], EVEN, None, dict(verdict="along rings", sequence="T", sudden=False)),
    "diagonal": ([("D", 18)], EVEN, None, dict(verdict="diagonal", sequence="D", sudden=False)),
    "radial, then along rings": ([("R", 8), ("T", 10)], EVEN, None,
                                 dict(verdict="mixed R-T", sequence="R-T", sudden=False)),
    "zigzag at the early/late transition": (ZIGZAG, SUDDEN, (6, "early/late"),
                                            dict(verdict="zigzag", sequence="R-T-R", sudden=True,
                                                 transition="early/late")),
    "zigzag, no sudden end": (ZIGZAG, EVEN, (6, "early/late"),
                              dict(verdict="zigzag", sequence="R-T-R", sudden=False, transition="early/late")),
    "zigzag at the ring border": (ZIGZAG, SUDDEN, (6, "ring border"),
                                  dict(verdict="zigzag", sequence="R-T-R", sudden=True, transition="ring border")),
    "zigzag off the transitions": (ZIGZAG, SUDDEN, (6, 0.4),
                                   dict(verdict="zigzag off transition", sequence="R-T-R", sudden=True,
                                        transition=None)),
}
# the zig-zag with legs of 4 cells (the resolution limit): (rings, width, shuffled) not
# read as a sudden zigzag -> (verdict, sudden)
SHORT_ZIGZAG = [("R", 4), ("T", 4), ("R", 4)]
SHORT_NOT_RESOLVED = {("rt", "line", True): ("zigzag", False),
                      ("rt", "band 2 cells", False): ("mixed D-R", True),
                      ("rt", "band 2 cells", True): ("mixed D-R", True),
                      ("rt", "band 3 cells", False): ("random", True),
                      ("rt", "band 3 cells", True): ("random", True)}
# random walks (synthetic_cracks.random_walk: 10 legs of 4 cells, turns of 45-150 degrees)
# that the measure does not call random, of the seeds 1-10 on every rings x width
NOT_RANDOM = {("rt", "band 3 cells", 6): "mixed D-R-T"}


@functools.lru_cache(maxsize=None)
def lattice(rings, at=None):
    kw = dict(RINGS[rings])
    preset = kw.pop("preset")
    phase = 0.25 if at is None else S.phase_for(preset, at[0], at[1], **kw)
    return S.lattice(preset, ring_phase=phase, **kw)


@functools.lru_cache(maxsize=None)
def measured(rings, case, width, shuffle=False):
    legs, dt, at, _ = CASES[case]
    lat = lattice(rings, at)
    cr = S.crack(lat, S.polyline(lat, legs), dt, WIDTHS[width], shuffle=shuffle)
    return CP.analyse(cr, lat.meta)


def merged_legs(legs):
    """The legs as the measure should see them: consecutive legs of one class as one."""
    out = []
    for kind, n in legs:
        if out and out[-1][0] == kind:
            out[-1] = (kind, out[-1][1] + n)
        else:
            out.append((kind, n))
    return out


@pytest.mark.parametrize("width", WIDTHS)
@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("rings", RINGS)
def test_synthetic_crack_is_classified(rings, case, width):
    """Each synthetic crack gets its class, its segments (class, length, direction), the
    along-ring segment's place in the ring and the sudden flag (tolerances: module doc);
    the same after the break order is shuffled within every leg."""
    legs, _, at, want = CASES[case]
    for shuffle in (False, True):
        m = measured(rings, case, width, shuffle)
        assert (m["verdict"], m["path_class"], m["sequence"], m["sudden"]) == (
            want["verdict"], want["verdict"], want["sequence"], want["sudden"]), (shuffle, m["segments"])
        assert m["n_second"] == 0 and m["n_branch"] == 0
        for g, (kind, n) in zip(m["segments"], merged_legs(legs)):
            assert abs(g["length_cells"] - n) <= 3.0, (kind, n, g["length_cells"])
            assert abs(g["angle_to_rings_deg"] - ANGLE[kind]) <= 25.0, (kind, g["angle_to_rings_deg"])
        r = m["last_rate_ratio"]
        assert (3.0 <= r <= 12.0) if want["sudden"] else (r < 2.3), (shuffle, r)
        if "transition" in want:
            along = [g for g in m["segments"] if g["class"] == "T"]
            assert len(along) == 1
            g = along[0]
            assert g["transition"] == want["transition"] and g["at_transition"] == (want["transition"] is not None)
            if want["transition"] is None:
                assert min(g["to_border_um"], g["to_early_late_um"]) > 10 * CELL
            else:
                key = "to_border_um" if want["transition"] == "ring border" else "to_early_late_um"
                assert g[key] <= 0.5 * CELL
    # the geometry does not see the break order
    a, b = measured(rings, case, width), measured(rings, case, width, True)
    assert [(g["class"], g["length_um"], g["ring_x"]) for g in a["segments"]] == \
           [(g["class"], g["length_um"], g["ring_x"]) for g in b["segments"]]
    assert a["growth_order"] > 0.95


@pytest.mark.parametrize("rings", RINGS)
def test_short_zigzag(rings):
    """The zig-zag with legs of 4 cells, at the early/late transition, last leg 5x faster:
    a sudden zigzag, but for the pinned exceptions (the resolution limit, doc/crack_path.md)."""
    lat = lattice(rings, (4, "early/late"))
    for width, hw in WIDTHS.items():
        for shuffle in (False, True):
            m = CP.analyse(S.crack(lat, S.polyline(lat, SHORT_ZIGZAG), SUDDEN, hw, shuffle=shuffle), lat.meta)
            assert (m["verdict"], m["sudden"]) == SHORT_NOT_RESOLVED.get((rings, width, shuffle), ("zigzag", True)), \
                (width, shuffle, m["sequence"], m["last_rate_ratio"])


@pytest.mark.parametrize("width", WIDTHS)
@pytest.mark.parametrize("rings", RINGS)
def test_random_walks_are_random(rings, width):
    """Random walks of 10 legs of 4 cells from the notch tip, seeds 1-10: "random", all but
    the pinned exceptions, which are "mixed" (never a class with a direction)."""
    lat = lattice(rings)
    for seed in range(1, 11):
        cr = S.crack(lat, S.random_walk(lat, seed=seed), EVEN, WIDTHS[width], seed=seed)
        assert CP.analyse(cr, lat.meta)["verdict"] == NOT_RANDOM.get((rings, width, seed), "random"), seed


@pytest.mark.parametrize("width", WIDTHS)
@pytest.mark.parametrize("rings", RINGS)
def test_two_cracks(rings, width):
    """A radial crack of 15 cells from the notch and another of 15 cells 400 um beside it:
    "two cracks", the notch path radial; a second crack of 4 cells does not count; without
    the notch crack there is no notch crack."""
    lat = lattice(rings)
    hw = WIDTHS[width]
    notch = S.crack(lat, S.polyline(lat, [("R", 15)]), EVEN, hw)
    beside = lat.tip + 400.0 * lat.direction("T")
    far = S.crack(lat, S.polyline(lat, [("R", 15)], start=beside), EVEN, hw, seed=5)
    small = S.crack(lat, S.polyline(lat, [("R", 4)], start=beside), EVEN, hw, seed=5)
    m = CP.analyse(np.vstack([notch, far]), lat.meta)
    assert (m["verdict"], m["path_class"], m["n_notch"]) == ("two cracks", "radial", len(notch))
    assert m["n_second"] == len(far)
    m = CP.analyse(np.vstack([notch, small]), lat.meta)
    assert (m["verdict"], m["n_second"]) == ("radial", len(small))
    assert CP.analyse(far, lat.meta)["verdict"] == "no notch crack"


def test_no_and_short_cracks_and_steps():
    """No wall: no notch crack; one wall or a crack of 2 cells: too short; without times the
    rates are per step, and the answers the same."""
    lat = lattice("rt45")
    assert CP.analyse(np.zeros((0, len(E.EVENT_COLUMNS))), lat.meta)["verdict"] == "no notch crack"
    short = S.crack(lat, S.polyline(lat, [("R", 2)]), EVEN)
    assert CP.analyse(short, lat.meta)["verdict"] == CP.analyse(short[:1], lat.meta)["verdict"] == "too short"
    zz = lattice("rt45", (6, "early/late"))
    cr = S.crack(zz, S.polyline(zz, ZIGZAG), SUDDEN)
    a = CP.analyse(cr, zz.meta)
    cr[:, E.TIME] = 0.0
    b = CP.analyse(cr, zz.meta)
    assert (a["rate_unit"], b["rate_unit"]) == ("walls/us", "walls/step")
    assert (b["verdict"], b["sudden"]) == (a["verdict"], a["sudden"]) == ("zigzag", True)
    assert b["last_rate_ratio"] == pytest.approx(a["last_rate_ratio"], rel=1e-3)


def test_direction_classes():
    """T within 30 degrees of the ring tangent, R within 30 of the radial direction, D (its
    own class) between: RT45's load-perpendicular direction (45 from both) is D."""
    got = [CP.ring_class(a) for a in (0, 30, 30.01, 45, 59.99, 60, 90, 150, 180, -20)]
    assert got == ["T", "T", "D", "D", "D", "R", "R", "T", "T", "T"]
    meta = lattice("rt45").meta
    assert CP.ring_class(90.0 - meta["ring_tangent_angle_deg"]) == "D"


@pytest.mark.parametrize("rings", RINGS)
def test_ring_position_is_woodspecs(rings):
    """Rings.position of the walls' midpoints is the specimen's own wall ring position, and
    the early/latewood transition is at eq. 5's mid-value, x = 0.763 (doc/specimen_tool.md)."""
    lat = lattice(rings)
    rg = CP.Rings.from_meta(lat.meta)
    x = rg.position(lat.mid)
    d = np.abs(x - lat.spec.wall_x)
    assert np.minimum(d, 1 - d).max() < 1e-9
    assert rg.x_mid == pytest.approx(0.763, abs=5e-4)
    f = ws.RingFunction(300.0, 0.611, 2.0, 0.6469)
    assert float(f.density(rg.x_mid)) == pytest.approx(0.5 * sum(f.extremes()), rel=1e-4)


def test_cli_on_files(tmp_path):
    """crack_path.py CRACKS.dump SPEC.json SPEC.data prints the summary as strict JSON, with the
    in-process answers; the radial segments broke t walls (along T), the along-ring one r walls."""
    lat = lattice("rt45", (6, "early/late"))
    ws.write_outputs(lat.spec, str(tmp_path / "s.data"), str(tmp_path / "s.json"))
    cr = S.crack(lat, S.polyline(lat, ZIGZAG), SUDDEN)
    S.write_dump(tmp_path / "cracks.final.dump", cr)
    p = subprocess.run([sys.executable, str(REPO / "examples" / "common" / "crack_path.py"),
                        str(tmp_path / "cracks.final.dump"), str(tmp_path / "s.json"), str(tmp_path / "s.data")],
                       capture_output=True, text=True, check=True)
    out = json.loads(p.stdout)
    m = CP.analyse(cr, json.loads((tmp_path / "s.json").read_text()))
    assert (out["verdict"], out["sequence"], out["sudden"]) == (m["verdict"], m["sequence"], m["sudden"]) == (
        "zigzag", "R-T-R", True)
    assert out["rate_unit"] == "walls/us" and out["rules"] == json.loads(json.dumps(m["rules"]))
    for g in out["segments"]:
        t, r = g["t_rupture"] + g["t_peel"], g["r_rupture"] + g["r_peel"]
        assert t + r == g["n_walls"]
        assert (t if g["class"] == "R" else r) >= 0.8 * g["n_walls"], g
