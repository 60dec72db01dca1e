"""The decision rules of examples/validate.py on synthetic run results with known answers:
the p1 calibration rule (on the seed means), the RT45 zig-zag verdict, the table of
reproduction rules (RULES) and the report rows and texts that use it, and the table of runs."""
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
    assert "| C | 1 | 0.20 | n/a | 0.00 |" in "\n".join(validate.latewood_text(groups))


# --------------------------------------------------------------------------- the rules table

NAN = float("nan")


@pytest.mark.parametrize("name, holds, fails", [
    # the paper's observations with the thresholds restated here (doc/validation.md's summary)
    ("rt_along_rings", {"rt": [dict(angle_ring_deg=14.9)]}, {"rt": [dict(angle_ring_deg=15.0)]}),
    ("rt_ruptures", {"rt": [dict(peel_share=0.29)]}, {"rt": [dict(peel_share=0.31)]}),
    ("tr_radial", {"tr": [dict(angle_load_deg=70.5)]}, {"tr": [dict(angle_load_deg=70.0)]}),
    ("tr_peels", {"tr": [dict(peel_share=0.51)]}, {"tr": [dict(peel_share=0.5)]}),
    ("rt45_mix", {"rt45": [dict(peel_share=0.11)]}, {"rt45": [dict(peel_share=0.1)]}),
    ("rt45_mix", {"rt45": [dict(peel_share=0.89)]}, {"rt45": [dict(peel_share=0.91)]}),
    ("nail_tangential", {"nail": [dict(t_share=0.61)]}, {"nail": [dict(t_share=0.6)]}),
    ("nail_leaves_contact", {"nail": [dict(n_outside=21)]}, {"nail": [dict(n_outside=20)]}),
    # relative to RT: smoother than RT's crack
    ("tr_smooth", {"tr": [dict(tortuosity=1.19)], "rt": [dict(tortuosity=1.2)]},
     {"tr": [dict(tortuosity=1.2)], "rt": [dict(tortuosity=1.2)]}),
])
def test_rule_decides_both_ways(name, holds, fails):
    rule = validate.RULE[name]
    assert rule.holds(holds) and rule.verdict(holds) == rule.yes
    assert not rule.holds(fails) and rule.verdict(fails) == rule.no


@pytest.mark.filterwarnings("ignore:Mean of empty slice")
def test_rule_statistics_over_the_seeds():
    mean, low = validate.RULE["tr_peels"], validate.RULE["nail_leaves_contact"]
    # the seed mean, NaN (a run without the measure) left out: (0.4 + 0.7) / 2 > 0.5
    assert mean.holds({"tr": [dict(peel_share=0.4), dict(peel_share=0.7), dict(peel_share=NAN), dict()]})
    assert not mean.holds({"tr": [dict(peel_share=0.4), dict(peel_share=0.55)]})     # mean 0.475
    assert not mean.holds({"tr": [dict()]})                                          # no data: no
    # the smallest seed value; a seed without the measure counts as 0 walls
    assert low.holds({"nail": [dict(n_outside=300), dict(n_outside=21)]})
    assert not low.holds({"nail": [dict(n_outside=300), dict(n_outside=5)]})
    assert not low.holds({"nail": [dict(n_outside=300), dict()]})


def test_rule_names_unique_and_calibration_rules_in_the_table():
    assert len(validate.RULE) == len(validate.RULES)
    assert set(validate.CALIBRATION_RULES) <= set(validate.RULE)
    assert [validate.RULE[n].bound() for n in ("tr_peels", "rt_ruptures", "rt_along_rings", "rt45_mix", "tr_smooth")] \
        == ["> 0.5", "< 0.3", "< 15", "in (0.1, 0.9)", "< RT"]


def _tension(angle_ring=5.0, peel=0.1, angle_load=80.0, tort=1.2):
    """A tension_result with the measures the summary reads (phases: radial/along/radial)."""
    ph = [dict(radial=0.8, along_rings=0.1), dict(radial=0.2, along_rings=0.7), dict(radial=0.9, along_rings=0.0)]
    return dict(angle_ring_deg=angle_ring, peel_share=peel, angle_load_deg=angle_load, tortuosity=tort,
                peak_MPa=0.2, balance=1.0, disp_peak_um=3.0, n_rupture=10, n_peel=5,
                phases_notch=ph, init_notch=0.5)


def _measured(rt, tr, rt45, nail=None):
    res = {"rt": {1: rt, 2: rt}, "tr": {1: tr, 2: tr}, "rt45": {1: rt45, 2: rt45}}
    return validate.Measured(seeds=[1, 2], results=res, large={}, inward={1: rt45, 2: rt45}, inward_large={},
                             p45={}, sweep=None, moduli=None, nail=nail)


def _summary(m):
    return validate.summary_section(m, validate.seed_means(m.results))


def test_summary_verdicts_come_from_the_rules():
    good = _measured(_tension(5.0, 0.1, tort=1.5), _tension(80.0, 0.7, 85.0, 1.1), _tension(30.0, 0.4))
    rows = _summary(good)
    assert "| RT: crack parallel to the rings | main crack 5° from the ring tangent | yes |" in rows
    assert "| RT: wall rupture dominates | peel share 0.10 | yes |" in rows
    assert any(r.startswith("| TR: straight radial crack | 85° to the load") and r.endswith("| direction yes; smoother than RT |")
               for r in rows)
    assert "| TR: fibre debonding (peeling) dominates | peel share 0.70 (7.0x RT) | yes |" in rows
    assert "| RT45: mix of rupture and peeling | peel share 0.40 | yes |" in rows
    assert rows[-1].endswith("| yes (the whole sequence in 2 of the 2 seeds alone) |")
    bad = _measured(_tension(20.0, 0.35, tort=1.1), _tension(80.0, 0.45, 60.0, 1.5), _tension(30.0, 0.95))
    rows = _summary(bad)
    assert rows[4].endswith("| no |") and rows[5].endswith("| no |") and rows[8].endswith("| no |")
    assert rows[6].endswith("| no; not smoother than RT by this measure |")
    assert rows[7].endswith("| no: more peeling than RT, but not dominant |")


def test_paper_size_summary_and_count_come_from_the_rules():
    """The paper-size table (summary_large_section) applies the same rules to the paper-size
    runs alone, and reproduced_large counts them; neither appears without RT, TR and RT45 there."""
    default = _measured(_tension(5.0, 0.1, tort=1.5), _tension(80.0, 0.7, 85.0, 1.1), _tension(30.0, 0.4))
    assert default.results_large == {} and validate.summary_large_section(default) == []
    assert validate.reproduced_large(default) is None
    bad_rt, rt45 = _tension(20.0, 0.35, tort=1.5), _tension(30.0, 0.95)
    m = validate.replace(default, tension_large={"rt": {1: bad_rt, 2: bad_rt}}, large={1: rt45, 2: rt45})
    assert m.results_large == {}                                   # TR not run at the paper size
    tr = _tension(80.0, 0.7, 85.0, 1.1)
    m = validate.replace(m, tension_large={"rt": {1: bad_rt, 2: bad_rt}, "tr": {1: tr, 2: tr}})
    rows = validate.summary_large_section(m)[5:]
    assert "| RT: crack parallel to the rings | main crack 20° from the ring tangent | no |" in rows
    assert "| RT: wall rupture dominates | peel share 0.35 | no |" in rows
    assert "| RT45: mix of rupture and peeling | peel share 0.95 | no |" in rows
    assert "| TR: fibre debonding (peeling) dominates | peel share 0.70 (2.0x RT) | yes |" in rows
    # the default-size rows of the notched tests are unchanged by the paper-size runs
    assert _summary(m)[4:9] == _summary(default)[4:9]
    held, n = validate.reproduced_large(m)
    assert n == 7 and held == ["tr_radial", "tr_smooth", "tr_peels", "rt45_sequence"]
    count = "\n".join(validate.reproduction_count([default, validate.replace(m, lattice="spruce")]))
    assert "- spruce: 4 of 7 (tr_radial, tr_smooth, tr_peels, rt45_sequence)" in count.split("At the paper size")[1]


def test_nail_row_and_discussion_follow_the_nail_rules():
    crush = dict(n_broken=100, n_outside=10, t_share=0.5, anisotropy=1.0)
    tangential = [dict(t_share=0.7, n_outside=50, anisotropy=2.0), dict(t_share=0.8, n_outside=40, anisotropy=2.0)]
    row = validate.nail_row(tangential)
    assert row.startswith("| nail: cracks mainly tangential | 75 ± 7 % ") and row.endswith("| yes |")
    assert validate.nail_discussion(tangential[0], crush, tangential)[0].startswith("The damage leaves the contact zone and grows mainly")
    crushed = [dict(t_share=0.7, n_outside=50), dict(t_share=0.9, n_outside=20)]     # one seed stays in the contact zone
    assert validate.nail_row(crushed).endswith("| no |")
    assert validate.nail_discussion(crushed[0], crush, crushed)[0].startswith("The walls fail where the disc")
    isotropic = [dict(t_share=0.5, n_outside=50), dict(t_share=0.62, n_outside=40)]
    assert validate.nail_row(isotropic).endswith("| no |")
    assert "grows about as much along R as along T (56 %" in validate.nail_discussion(isotropic[0], crush, isotropic)[0]


def test_one_table_for_the_calibration_and_the_summary(monkeypatch):
    # moving one threshold of the table moves both the p1 pick and the summary's verdict
    tr = {p[0]: [0.6, 0.6, 0.6] for p in validate.CAL_ALL_SEEDS}
    rt = {p[0]: [0.1, 0.1, 0.1] for p in validate.CAL_ALL_SEEDS}
    ang = {p[0]: [20.0, 20.0, 20.0] for p in validate.CAL_ALL_SEEDS}
    ang[4e3] = [10.0, 10.0, 10.0]
    m = _measured(_tension(20.0), _tension(80.0, 0.7, 85.0), _tension(30.0, 0.4))
    assert validate.calibration_pick(_res(tr, rt, ang)) == 4e3
    assert _summary(m)[4].endswith("| no |")
    rule = validate.RULE["rt_along_rings"]
    monkeypatch.setitem(validate.RULE, "rt_along_rings", validate.replace(rule, hi=25.0))
    assert validate.calibration_pick(_res(tr, rt, ang)) == max(tr)
    assert _summary(m)[4].endswith("| yes |")
    assert "along the rings (< 25°)" in "\n".join(validate.calibration_section(None, 3))


def test_calibration_section_states_the_rules():
    text = "\n".join(validate.calibration_section(None, 3))
    assert ("than it ruptures (peel share > 0.5) while RT stays rupture-dominated (< 0.3) with its crack\n"
            "along the rings (< 15°), on the means over the seeds.") in text
    assert text.endswith("(Sweep left out: --skip-calibration.)\n")


def test_plan_runs_table():
    ex = REPO / "nowhere"
    full = validate.plan_runs(validate.parse_args(["--seeds", "1", "2", "3"]), ex)
    groups = [g for _, g, *_ in full]
    # the long runs first: the paper size (TR before RT: TR is the longer)
    assert groups[:12] == ["tension_large"] * 6 + ["large"] * 3 + ["inward_large"] * 3
    assert [k for _, g, k, *_ in full if g == "tension_large"] == [("tr", 1), ("tr", 2), ("tr", 3),
                                                                  ("rt", 1), ("rt", 2), ("rt", 3)]
    count = {g: groups.count(g) for g in validate.GROUPS}
    assert count == dict(tension_large=6, large=3, inward_large=3, inward=3, rt45_p1=6, tension=9, other=5,
                         sweep=28, sweep_p2=12)
    assert len({(g, k) for _, g, k, *_ in full}) == len(full)
    # every run has its own arguments, so its own directory
    assert len({args[1:] for *_, args in full}) == len(full)
    short = validate.plan_runs(validate.parse_args(["--seeds", "1", "2", "3", "--skip-calibration", "--skip-large",
                                                    "--skip-moduli", "--skip-nail"]), ex)
    assert len(full) - len(short) == 46 + 12 + 5                         # --skip-calibration's help: 46 runs
    assert {g for _, g, *_ in short} == {"inward", "tension"}


# ---------------------------------------------------------------------------
# the runs' records (examples/run_record.py) and the report comparison
# (examples/validation_compare.py)

import json  # noqa: E402

import numpy as np  # noqa: E402

import run_record  # noqa: E402  (examples/, on the path with validate)
import validation_compare  # noqa: E402

BUSY = "import time\nt = time.process_time()\nwhile time.process_time() - t < 0.3:\n    pass\n"


def test_timed_call_counts_the_cpu_of_the_processes_the_run_waited_for(tmp_path):
    # the CPU is spent by a grandchild (as LAMMPS' shell commands are); exit code kept
    (tmp_path / "busy.py").write_text(BUSY)
    with open(tmp_path / "out.txt", "w") as out:
        rc, wall, cpu = run_record.timed_call(["sh", "-c", f"{sys.executable} busy.py; exit 3"], tmp_path, out)
    assert rc == 3
    assert cpu >= 0.3 and wall >= 0.3


def test_run_writes_its_record_also_when_it_fails(tmp_path, monkeypatch):
    lmp = tmp_path / "lmp"
    lmp.write_text('#!/bin/sh\n[ "$2" = in.good ]\n')
    lmp.chmod(0o755)
    monkeypatch.setattr(validate, "LMP", str(lmp))
    validate.run(tmp_path, "in.good", ["-var", "seed", "7"])
    info = run_record.read(tmp_path)
    assert info["command"] == [str(lmp), "-in", "in.good", "-log", "log.lammps", "-var", "seed", "7"]
    assert info["exit_code"] == 0 and info["commit"] == validate.commit() and info["cpu_s"] >= 0
    with pytest.raises(RuntimeError):
        validate.run(tmp_path, "in.bad")
    assert run_record.read(tmp_path)["exit_code"] == 1


def test_cost_sums_the_records_once_per_run_and_names_the_commits(tmp_path):
    dirs = [tmp_path / n for n in "abcd"]
    for d, (commit, wall, cpu) in zip(dirs, [("c1", 3600.0, 1800.0), ("c1", 1800.0, 1800.0), ("c2", 360.0, 36.0)]):
        d.mkdir()
        (d / run_record.INFO).write_text(json.dumps(dict(commit=commit, wall_s=wall, cpu_s=cpu)))
    dirs[3].mkdir()                                  # a run made before the records
    c = run_record.cost([*dirs, dirs[0]])
    assert (c["n"], c["unrecorded"], c["wall_s"], c["cpu_s"]) == (4, 1, 5760.0, 3636.0)
    text = run_record.cost_text(c)
    assert "The 4 runs behind this report took 1.01 h CPU and 1.60 h wall" in text
    assert "commits: 2 at c1, 1 at c2" in text and "1 runs have no record" in text
    assert "Generated by" in validate.intro_section([1], c)[2] and text in validate.intro_section([1], c)


def test_decks_commit_is_the_last_change_of_what_decides_the_runs(tmp_path):
    import subprocess
    def git(*args):
        return subprocess.run(["git", "-C", str(tmp_path), *args], capture_output=True, text=True, check=True).stdout.strip()
    git("init", "-q")
    git("config", "user.email", "t@t")
    git("config", "user.name", "t")
    (tmp_path / "examples" / "rt").mkdir(parents=True)
    commits = []
    for path in ("examples/rt/in.rt", "examples/validate.py", "doc/x.md"):
        (tmp_path / path).parent.mkdir(exist_ok=True)
        (tmp_path / path).write_text(path)
        git("add", path)
        git("commit", "-qm", path)
        commits.append(git("rev-parse", "--short", "HEAD"))
    assert [run_record.decks_commit(tmp_path, c) for c in commits] == [commits[0]] * 3
    assert run_record.checkout_commit(tmp_path) == commits[2]
    (tmp_path / "examples" / "validate.py").write_text("changed")
    assert run_record.checkout_commit(tmp_path) == commits[2]          # a report script: not dirty
    (tmp_path / "examples" / "rt" / "in.rt").write_text("changed")
    assert run_record.checkout_commit(tmp_path) == commits[2] + "+dirty"
    assert run_record.decks_commit(tmp_path, commits[2] + "+dirty") == commits[2] + "+dirty"


def test_fmt_of_a_measure_without_samples():
    assert validate.fmt([np.nan, np.nan]) == "n/a" and validate.fmt([np.nan]) == "n/a"
    assert validate.fmt([1.0, 3.0], "{:.1f}") == "2.0 ± 1.4 (2)"
    assert validate.fmt([np.nan, 0.99, np.nan], "{:.2f}") == "0.99 (1 of 3)"
    assert validate.fmt([1.0, np.nan, 3.0], "{:.1f}") == "2.0 ± 1.4 (2 of 3)"


def test_scratch_keeps_identical_common_files(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    for d in (a, b):
        d.mkdir()
        (d / "x.lmp").write_text("run 1\n")
    assert validate.same_files(a, b)
    (b / "x.lmp").write_text("run 2\n")
    assert not validate.same_files(a, b)
    (b / "x.lmp").write_text("run 1\n")
    (b / "y.lmp").write_text("\n")
    assert not validate.same_files(a, b) and not validate.same_files(a, tmp_path / "none")


def _seed_result(peak, n_rup, n_peel, phases, balance=0.97):
    return dict(peak_MPa=peak, balance=balance, n_rupture=n_rup, n_peel=n_peel, angle_load_deg=80.0,
                angle_ring_deg=10.0, tortuosity=1.2, final_ratio=0.1, phases=None, n_notch=50, init_notch=0.9,
                phases_notch=[dict(radial=r, along_rings=t) for r, t in phases])


def _report(results):
    """The per-seed lines of a report as validate writes them: {heading: {seed: result}}."""
    return "\n".join(f"### {head}\n\nPer seed: " + "; ".join(validate.seed_line(s, r) for s, r in rs.items()) + ".\n"
                     for head, rs in results.items())


def test_compare_reads_the_seed_lines_and_judges_the_shift_by_the_spread():
    zig, radial = [(0.6, 0.1), (0.1, 0.6), (0.6, 0.1)], [(0.6, 0.1)] * 3
    old = {"RT": {1: _seed_result(0.40, 100, 10, radial), 2: _seed_result(0.44, 120, 30, radial)},
           "RT45": {1: _seed_result(0.15, 50, 50, zig), 2: _seed_result(0.16, 60, 40, [])}}
    new = {"RT": {1: _seed_result(0.41, 150, 10, radial, balance=float("nan")), 2: _seed_result(0.45, 160, 30, radial)},
           "RT45": {1: _seed_result(0.15, 50, 50, radial), 2: _seed_result(0.16, 60, 40, zig)}}
    o, n = (validation_compare.read_report(_report(x))["specimens"] for x in (old, new))
    assert o["RT"][2]["peak_MPa"] == 0.44 and o["RT"][2]["peel_share"] == 0.2
    assert "on the rise n/a), 150 ruptures" in _report(new) and np.isnan(n["RT"][1]["balance"])
    assert n["RT"][1]["n_rupture"] == 150
    assert o["RT45"][1]["phases_notch"] == old["RT45"][1]["phases_notch"] and o["RT45"][2]["phases_notch"] == []
    rows = {tuple(validate.row_cells(r)[:2]): validate.row_cells(r) for r in validation_compare.means_table(o, n, ("a", "b"))[2:]}
    assert rows[("RT", "peak stress (MPa)")][-1] == "yes"             # +0.01 against sd 0.028
    assert rows[("RT", "peels")][-1] == "yes (the same)"
    assert validation_compare.shift_verdict(1.0, 2.0, [np.nan, np.nan]) == "one seed: no spread"
    assert rows[("RT", "ruptures")][-1] == "no (3.2 sd)"                # +45 against sd 14.1 (old), 7.1 (new)
    seq = {tuple(validate.row_cells(r)[:2]): validate.row_cells(r) for r in validation_compare.sequence_table(o, n, ("a", "b"))[2:]}
    assert seq[("RT45", "1")][3] == "yes" and seq[("RT45", "1")][5] != "yes"
    assert seq[("RT45", "2")][2] == "too few walls" and seq[("RT45", "2")][5] == "yes"


def test_calibration_only_plans_rt_tr_and_the_sweep():
    ex = REPO / "nowhere"
    a = validate.parse_args(["--seeds", "1", "2", "3", "--calibration-only", "--lattice", "paper", "spruce"])
    plan = validate.plan_runs(a, ex)
    full = validate.plan_runs(validate.parse_args(["--seeds", "1", "2", "3", "--lattice", "paper", "spruce"]), ex)
    want = [r for r in full if r[1] in ("sweep", "sweep_p2") or (r[1] == "tension" and r[2][0] in ("rt", "tr"))]
    assert sorted((lat, g, k) for lat, g, k, *_ in plan) == sorted((lat, g, k) for lat, g, k, *_ in want)
    assert len(plan) == 2 * (6 + 28 + 12)
    with pytest.raises(SystemExit):
        validate.parse_args(["--calibration-only", "--skip-calibration"])


def test_reuse_only_starts_no_run_and_keeps_the_finished_ones(tmp_path, monkeypatch):
    ex = tmp_path / "examples"
    ex.mkdir()
    a = validate.parse_args(["--seeds", "1", "2", "--reuse-only", "--skip-calibration", "--skip-moduli", "--skip-nail"])
    assert a.reuse == validate.ONLY
    done = ex / validate.tension_run_name("rt45", 2, size="large")
    (done / "out").mkdir(parents=True)
    (done / "out" / "rt45_large_load_displacement.csv").write_text("")
    (done / "out" / "cracks.final.dump").write_text("")
    monkeypatch.setattr(validate, "run", lambda *args: pytest.fail("--reuse-only started a run"))
    dirs = validate.execute(validate.plan_runs(a, ex), 2)["paper"]
    assert dirs["large"] == {2: done} and dirs["tension"] == {} and dirs["inward_large"] == {}


def test_report_head_names_the_runs_it_lacks(tmp_path, monkeypatch):
    """--reuse-only with one finished run: the report's head counts the others
    by lattice and group; with every run present it says nothing."""
    ex = tmp_path / "examples"
    ex.mkdir()
    a = validate.parse_args(["--seeds", "1", "2", "--reuse-only", "--skip-calibration", "--skip-moduli",
                             "--skip-nail", "--lattice", "spruce"])
    done = ex / validate.tension_run_name("rt45", 2, size="large", lattice="spruce")
    (done / "out").mkdir(parents=True)
    (done / "out" / "rt45_large_spruce_load_displacement.csv").write_text("")
    (done / "out" / "cracks.final.dump").write_text("")
    monkeypatch.setattr(validate, "run", lambda *args: pytest.fail("--reuse-only started a run"))
    plan = validate.plan_runs(a, ex)
    missing = validate.missing_runs(plan, validate.execute(plan, 2))
    assert missing == {"spruce": {"tension_large": 4, "large": 1, "inward_large": 2, "inward": 2, "tension": 6}}
    text = validate.missing_text(missing)
    assert ("spruce: RT and TR at the paper size (4 runs), RT45 at the paper size (1 runs), "
            "RT45 at the paper size, rings turned (2 runs)") in text
    assert validate.missing_text({}) == ""
    assert text in validate.intro_section([1, 2], None, text)
    assert not any("Not finished" in line for line in validate.intro_section([1, 2], None, ""))
