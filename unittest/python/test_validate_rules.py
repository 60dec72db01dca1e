"""The decision rules of examples/validate.py on synthetic run results with known answers:
the p1 calibration rule (on the seed means) and the RT45 zig-zag verdict."""
import sys

import pytest

from conftest import REPO

sys.path.insert(0, str(REPO / "examples"))
import validate  # noqa: E402


def _res(tr_peel, rt_peel, rt_angle):
    """res[(cfg, (p1, 2))] for every p1 of the multi-seed sweep: one list of seed results each."""
    res = {}
    for p in validate.CAL_ALL_SEEDS:
        p1 = p[0]
        res[("tr", p)] = [dict(peel_share=v) for v in tr_peel[p1]]
        res[("rt", p)] = [dict(peel_share=v, angle_ring_deg=a) for v, a in zip(rt_peel[p1], rt_angle[p1])]
    return res


def test_calibration_pick_uses_seed_means():
    # one seed fails at 4 MPa (0.44) but the mean passes; 5 MPa is the largest that passes
    # on the means; RT fails below 3.5 MPa
    tr = {5e3: [0.62, 0.57, 0.48], 4.5e3: [0.71, 0.70, 0.56], 4e3: [0.44, 0.61, 0.56],
          3.5e3: [0.56, 0.88, 0.75], 3e3: [0.70, 0.80, 0.80]}
    rt = {5e3: [0.06, 0.06, 0.30], 4.5e3: [0.09, 0.08, 0.31], 4e3: [0.10, 0.10, 0.46],
          3.5e3: [0.16, 0.22, 0.43], 3e3: [0.27, 0.35, 0.40]}
    ang = {p1: [5.0, 5.0, 5.0] for p1 in tr}
    assert validate.calibration_pick(_res(tr, rt, ang)) == 5e3
    # TR's mean at 5 MPa below 0.5: the next value down
    tr[5e3] = [0.50, 0.45, 0.48]
    assert validate.calibration_pick(_res(tr, rt, ang)) == 4.5e3
    # the RT crack leaves the rings at 4.5 MPa (mean angle 20 deg): 4 MPa
    ang[4.5e3] = [20.0, 20.0, 20.0]
    assert validate.calibration_pick(_res(tr, rt, ang)) == 4e3
    # nothing qualifies
    assert validate.calibration_pick(_res({p: [0.1] * 3 for p in tr}, rt, ang)) is None


@pytest.mark.parametrize("phases, verdict", [
    ([(0.8, 0.1), (0.2, 0.7), (0.9, 0.0)], "yes"),
    ([(0.6, 0.1), (0.6, 0.2), (0.5, 0.1)], "partly: radial start, radial end yes; deflection along the rings no"),
    ([(0.2, 0.6), (0.2, 0.5), (0.2, 0.4)], "partly: deflection along the rings yes; radial start, radial end no"),
    ([(0.2, 0.6), (0.7, 0.1), (0.2, 0.4)], "no"),
])
def test_zigzag_verdict(phases, verdict):
    rs = {s: dict(phases_notch=[dict(radial=r, along_rings=t) for r, t in phases]) for s in (1, 2)}
    assert validate.zigzag_verdict(rs) == verdict


def test_zigzag_count_per_seed():
    # the seed mean can pass while no single seed does, and the other way round
    zz = [(0.8, 0.1), (0.2, 0.7), (0.9, 0.0)]
    flat = [(0.6, 0.1), (0.6, 0.2), (0.5, 0.1)]
    rs = {1: dict(phases_notch=[dict(radial=r, along_rings=t) for r, t in zz]),
          2: dict(phases_notch=[dict(radial=r, along_rings=t) for r, t in flat]),
          3: dict(phases_notch=[])}
    assert validate.zigzag_count(rs) == "the whole sequence in 1 of the 3 seeds alone"
    assert validate.zigzag_verdict({3: rs[3]}) == "no data"


def test_calibration_text_says_the_pick_is_bounded_by_the_sweep():
    tr = {p[0]: [0.6, 0.6, 0.6] for p in validate.CAL_ALL_SEEDS}
    rt = {p[0]: [0.1, 0.1, 0.1] for p in validate.CAL_ALL_SEEDS}
    ang = {p[0]: [5.0, 5.0, 5.0] for p in validate.CAL_ALL_SEEDS}
    res = _res(tr, rt, ang)
    top = max(p[0] for p in validate.CAL_ALL_SEEDS)
    pick = validate.calibration_pick(res)
    assert pick == top
    # without a run above the multi-seed sweep nothing is said about the bound
    assert not any("lies between" in line for line in validate.calibration_text(res, pick, 3))
    res[("tr", (10e3, 2.0))] = [dict(peel_share=0.27)]
    res[("rt", (10e3, 2.0))] = [dict(peel_share=0.0, angle_ring_deg=4.0)]
    text = " ".join(validate.calibration_text(res, pick, 3))
    assert f"lies between {top / 1e3:g} and 10 MPa" in text and "TR peel share 0.27" in text


def _lw(walls, peel, rup, n_peel, n_rup):
    return dict(thick_um=7.9, thick_walls=walls, thick_peel=peel, thick_rupture=rup, n_peel=n_peel, n_rupture=n_rup)


def test_latewood_text_pools_by_event_counts_and_reads_the_numbers():
    # pooled peel share (0.6*100 + 0.2*300) / 400 = 0.30, rupture (0*50 + 0.1*150) / 200 = 0.075
    groups = [("A", [_lw(0.2, 0.6, 0.0, 100, 50)]), ("B", [_lw(0.2, 0.2, 0.1, 300, 150)])]
    text = "\n".join(validate.latewood_text(groups))
    assert "holds 30 % of the peeled and 8 % of the ruptured walls, against 20 % of all walls" in text
    assert "Peeling does not concentrate" in text          # 0.30 < 1.5 * 0.20
    groups[1] = ("B", [_lw(0.2, 0.55, 0.0, 300, 150)])     # (60 + 165) / 400 = 0.5625
    text = "\n".join(validate.latewood_text(groups))
    assert "holds 56 % of the peeled" in text and "resists peeling" in text
    # a run without peels (NaN share, zero count) is left out of the pooled share
    groups.append(("C", [_lw(0.2, float("nan"), 0.0, 0, 10)]))
    assert "holds 56 % of the peeled" in "\n".join(validate.latewood_text(groups))
    assert "| C | 1 | 0.20 | nan | 0.00 |" in "\n".join(validate.latewood_text(groups))
