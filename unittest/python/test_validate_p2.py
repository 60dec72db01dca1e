"""The p2 step of examples/validate.py's calibration rule on synthetic run results with known
answers: the largest p2 of the sweep at the rule's p1 at which the calibration rules still
hold (calibration_pick_p2), its bound, the report's text and table, and the p2 runs of the
plan (at each lattice's decks' p1, every seed; named as missing while not finished)."""
import sys

import pytest

from conftest import REPO

sys.path.insert(0, str(REPO / "examples"))
import validate  # noqa: E402

SEEDS = 3
OK = (0.6, 0.1, 5.0)         # TR peel share, RT peel share, RT angle to the rings: every rule holds
RT_PEELS = (0.7, 0.45, 5.0)  # RT peel-dominated: rt_ruptures fails
TR_RUPTURES = (0.3, 0.1, 5.0)


def _point(res, p, tr, rt, ang, seeds=SEEDS):
    res[("tr", p)] = [dict(peel_share=tr)] * seeds
    res[("rt", p)] = [dict(peel_share=rt, angle_ring_deg=ang)] * seeds


def _sweep(p1_pick, p2s, p2_at=None):
    """The multi-seed p1 sweep with the rules holding at p1 <= p1_pick, and the p2 points
    p2s = {p2: (tr, rt, ang)} at p1 = p2_at (default p1_pick), every seed."""
    res = {}
    for p in validate.CAL_ALL_SEEDS:
        _point(res, p, *(OK if p[0] <= p1_pick else TR_RUPTURES))
    for p2, vals in p2s.items():
        _point(res, (p2_at or p1_pick, p2), *vals)
    return res


def _text(res, dp=(5e3, 2.0)):
    return " ".join(validate.calibration_p2_text(res, validate.calibration_pick(res), SEEDS, dp))


def test_p2_pick_keeps_the_decks_2_when_3_fails():
    res = _sweep(5e3, {1.5: OK, 3.0: RT_PEELS})
    assert validate.calibration_pick(res) == 5e3
    assert validate.p2_swept(res, 5e3) == [1.5, 2.0, 3.0]
    assert validate.calibration_pick_p2(res, 5e3) == 2.0
    assert validate.p2_verdict(res, 5e3) == ("2", "between 2 and 3")
    text = _text(res)
    assert "the rule picks p2 = 2, the decks' value." in text
    assert "The next p2 of the sweep, 3, fails the rule (RT: wall rupture dominates (peel_share 0.45, needs < 0.3))" in text
    assert "lies between 2 and 3." in text and "not the decks'" not in text


def test_p2_pick_3_is_said_to_differ_from_the_decks():
    res = _sweep(5e3, {1.5: OK, 3.0: OK})
    assert validate.calibration_pick_p2(res, 5e3) == 3.0
    assert validate.p2_verdict(res, 5e3) == ("3", "3 or above")
    text = _text(res)
    assert "the rule picks p2 = 3." in text and "the rule's own p2 is 3 or above (larger p2 not run)" in text
    assert "**The rule's p2 = 3 is not the decks' p2 = 2**" in text
    # the rule's largest admissible p2 even when a smaller one fails
    res = _sweep(5e3, {1.5: TR_RUPTURES, 3.0: OK})
    assert validate.calibration_pick_p2(res, 5e3) == 3.0


def test_no_p2_without_p1_or_without_an_admissible_point():
    # no p1 meets the rule: no p2 either
    res = _sweep(0.0, {1.5: OK, 3.0: OK}, p2_at=5e3)
    assert validate.calibration_pick(res) is None
    assert validate.calibration_pick_p2(res, None) is None
    assert validate.p2_verdict(res, None) == ("none (no p1)", "")
    assert "No p1 meets the rule, so p2 is not calibrated" in _text(res)
    # at a p1 where nothing holds (not the rule's p1): none of the sweep
    res = _sweep(4e3, {1.5: TR_RUPTURES, 3.0: RT_PEELS}, p2_at=5e3)
    assert validate.calibration_pick_p2(res, 5e3) is None
    assert validate.p2_verdict(res, 5e3) == ("none of the sweep", "")


def test_p2_points_not_run_or_incomplete():
    # only the decks' p2 at the rule's p1 (the p2 runs not finished): not calibrated, said so
    res = _sweep(5e3, {})
    assert validate.calibration_pick_p2(res, 5e3) is None
    assert validate.p2_verdict(res, 5e3) == ("not run", "")
    assert "not calibrated; the p2 points (p2 = 1.5, 3): not run on every seed" in _text(res)
    # p2 = 3 on one seed of three: left out, the pick comes from the others
    res = _sweep(5e3, {1.5: OK})
    _point(res, (5e3, 3.0), *RT_PEELS, seeds=1)
    assert validate.p2_swept(res, 5e3) == [1.5, 2.0]
    assert validate.calibration_pick_p2(res, 5e3) == 2.0
    assert "p2 = 3 not run on every seed, left out" in _text(res)
    assert "It is the largest p2 of the sweep" in _text(res)


def test_p2_at_a_lattice_whose_p1_is_not_5_mpa():
    # the rule's p1 4 MPa, the p2 points there: the p2 step at 4 MPa
    res = _sweep(4e3, {1.5: OK, 3.0: OK}, p2_at=4e3)
    _point(res, (5e3, 3.0), *RT_PEELS)           # a p2 point at another p1 does not count
    assert validate.calibration_pick(res) == 4e3
    assert validate.calibration_pick_p2(res, 4e3) == 3.0
    text = _text(res, dp=(4e3, 2.0))
    assert "Then p2 at p1 = 4 MPa (p2 = 1.5, 2, 3 on the 3 seeds)" in text
    # the p2 points ran at the decks' p1 (5 MPa), the rule picks 4 MPa: not calibrated yet
    res = _sweep(4e3, {1.5: OK, 3.0: OK}, p2_at=5e3)
    assert validate.calibration_pick_p2(res, 4e3) is None
    assert "they run at the decks' p1 (5 MPa), so the decks' p1 moves to the rule's first" in _text(res)


def test_sweep_table_has_the_p2_rows_of_the_decks_p1():
    res = _sweep(5e3, {1.5: OK})
    rows = validate.calibration_table(res, (5e3, 2.0))
    cells = {tuple(validate.row_cells(r)[:2]): validate.row_cells(r)[2:] for r in rows[2:]}
    assert cells[("5", "1.5")][:2] == ["3", "0.10 ± 0.00"]
    assert cells[("5", "3")] == ["0"] + ["not run"] * 6
    rows = validate.calibration_table(res, (4e3, 2.0))
    assert {tuple(validate.row_cells(r)[:2]) for r in rows[2:]} >= {("4", "1.5"), ("4", "3")}
    assert ("5", "1.5") not in {tuple(validate.row_cells(r)[:2]) for r in rows[2:]}


def _lattice_lmp(tmp_path, monkeypatch, spruce_p1):
    lmp = tmp_path / "lattice.lmp"
    lmp.write_text('variable lattice index paper\nif "${lattice} == paper" then "variable p1 index 5.0e3"\n'
                   f'if "${{lattice}} == spruce" then "variable p1 index {spruce_p1}"\n')
    monkeypatch.setattr(validate, "LATTICE_LMP", lmp)


@pytest.mark.parametrize("spruce_p1", [4.0e3, 3.5e3])
def test_plan_runs_the_p2_points_at_each_lattices_p1(tmp_path, monkeypatch, spruce_p1):
    _lattice_lmp(tmp_path, monkeypatch, spruce_p1)
    a = validate.parse_args(["--lattice", "paper", "spruce", "--seeds", "1", "2", "3", "--calibration-only"])
    plan = validate.plan_runs(a, tmp_path)
    p2 = {lat: sorted(k for la, g, k, *_ in plan if g == "sweep_p2" and la == lat) for lat in ("paper", "spruce")}
    assert p2["paper"] == sorted((c, (5e3, v), s) for c in ("rt", "tr") for v in (1.5, 3.0) for s in (1, 2, 3))
    assert p2["spruce"] == sorted((c, (spruce_p1, v), s) for c in ("rt", "tr") for v in (1.5, 3.0) for s in (1, 2, 3))
    # spruce at 3.5 MPa: SWEEP's single-seed (3.5, 3) is the p2 point, run once per seed
    assert len({args for *_, args in plan}) == len(plan)
    swept = {k[1] for la, g, k, *_ in plan if g == "sweep" and la == "spruce"}
    assert (spruce_p1, 3.0) not in swept and (spruce_p1, 2.0) not in swept


def test_report_names_the_p2_pick_and_the_missing_p2_runs(tmp_path, monkeypatch):
    missing = {"paper": {"sweep_p2": 12}}
    assert "paper: the p2 sweep at the decks' p1 (12 runs)" in validate.missing_text(missing)
    res = _sweep(5e3, {1.5: OK, 3.0: OK})
    m = validate.Measured(seeds=[1, 2, 3], results={}, large={}, inward={}, inward_large={}, p45={},
                          sweep=res, moduli=None, nail=None, lattice="paper")
    lines = validate.calibration_side_by_side([m])
    assert lines[0] == "### The debonding stress p1 and the ratio p2 per lattice"
    row = next(validate.row_cells(r) for r in lines if r.startswith("| paper"))
    assert row == ["paper", "5", "5", "2", "3", "3 or above"]
    assert "**The rule's p2 is not the decks' p2 = 2 for: paper (3).**" in "\n".join(lines)
    res = _sweep(5e3, {1.5: OK, 3.0: RT_PEELS})
    lines = validate.calibration_side_by_side([validate.replace(m, sweep=res)])
    row = next(validate.row_cells(r) for r in lines if r.startswith("| paper"))
    assert row[4:] == ["2", "between 2 and 3"] and "is not the decks'" not in "\n".join(lines)
    section = "\n".join(validate.calibration_section(res, 3))
    assert "Then p2 at that p1: the largest p2 of the sweep (p2 = 1.5, 2, 3, every seed)" in section
    assert "the rule's own p2 lies between 2 and 3." in section
