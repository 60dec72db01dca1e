"""examples/validate.py with two lattices (--lattice paper spruce), without LAMMPS: the table
of runs passes each lattice's -var lattice to every deck in a run directory of its own
(the jobs run with a recording stand-in for LAMMPS), the decks' p1 of each lattice comes
from examples/common/lattice.lmp, and the report puts synthetic measurements of the two
lattices side by side, each in its own columns, with the verdicts of validate.RULES."""
import math
import sys

import pytest

from conftest import REPO

sys.path.insert(0, str(REPO / "examples"))
import validate  # noqa: E402

BOTH = ["--lattice", "paper", "spruce", "--seeds", "1", "2"]


@pytest.fixture
def recorded(monkeypatch, tmp_path):
    """Run a plan with validate.run replaced: [(run directory, deck, arguments)] per job."""
    calls = []
    monkeypatch.setattr(validate, "run", lambda cwd, deck, args=(), log="run.txt": calls.append((cwd, deck, list(args))) or cwd)
    ex = tmp_path / "examples"
    ex.mkdir()

    def go(argv):
        calls.clear()
        dirs = validate.execute(validate.plan_runs(validate.parse_args(argv), ex), 1)
        return dirs, list(calls)
    return go


def _var(args, name):
    i = [k for k in range(len(args) - 1) if args[k] == "-var" and args[k + 1] == name]
    assert len(i) == 1, (name, args)
    return args[i[0] + 2]


def test_both_lattices_plan_every_run_with_their_own_var_lattice_and_directory(recorded, monkeypatch):
    # one (p1, p2) for both lattices here, so that their plans must agree run for run (the
    # decks' own p1 per lattice moves the sweep's points: test_validate_p2)
    monkeypatch.setattr(validate, "deck_p", lambda lattice="paper": (5.0e3, validate.DECK_P2))
    dirs, calls = recorded(BOTH)
    single = validate.plan_runs(validate.parse_args(BOTH[3:]), REPO / "nowhere")
    assert len(calls) == 2 * len(single)                    # every run of the paper plan, for each lattice
    assert set(dirs) == {"paper", "spruce"}
    for lat in ("paper", "spruce"):
        mine = [(d, deck, args) for d, deck, args in calls if _var(args, "lattice") == lat]
        assert len(mine) == len(single)
        # the same groups and keys for both lattices, recorded under the lattice
        assert {g: set(k) for g, k in dirs[lat].items()} == {g: set(k) for g, k in dirs["paper"].items()}
        # spruce runs are named with the decks' lattice_tag, paper runs as before
        assert all(d.name.endswith("_spruce") == (lat == "spruce") for d, *_ in mine)
    assert len({d for d, *_ in calls}) == len(calls)         # a directory of its own for every run
    decks = {deck for *_, deck, _ in calls}
    assert decks == {"in.rt_tension", "in.tr_tension", "in.rt45_tension", "in.moduli", "in.nail"}
    # the arguments other than the lattice are those of the paper run
    by_dir = {d.name: args for d, _, args in calls}
    for name, args in by_dir.items():
        if name.endswith("_spruce"):
            paper = by_dir[name[:-len("_spruce")]]
            assert [("paper" if a == "spruce" else a) for a in args] == paper


def test_default_is_the_paper_lattice_alone(recorded):
    dirs, calls = recorded(["--seeds", "1", "--skip-calibration", "--skip-nail"])
    assert set(dirs) == {"paper"}
    assert {_var(args, "lattice") for *_, args in calls} == {"paper"}
    assert sorted(d.name for d, *_ in calls) == sorted(
        ["moduli", "rt45_inward_s1", "rt45_inward_s1_large", "rt45_s1_large", "rt45_s1", "rt_s1", "tr_s1",
         "rt_s1_large", "tr_s1_large"])


def test_the_decks_p1_of_each_lattice_is_read_from_lattice_lmp(tmp_path, monkeypatch):
    lmp = tmp_path / "lattice.lmp"
    lmp.write_text('variable lattice index paper\nif "${lattice} == paper" then "variable p1 index 5.0e3"\n'
                   'if "${lattice} == spruce" then "variable p1 index 3.5e3"\n')
    monkeypatch.setattr(validate, "LATTICE_LMP", lmp)
    assert validate.deck_p("paper") == (5e3, 2.0) and validate.deck_p("spruce") == (3.5e3, 2.0)
    assert validate.deck_lattice() == "paper"
    # the deck default of spruce is not swept again: it is the default run
    plan = validate.plan_runs(validate.parse_args(["--lattice", "spruce", "--seeds", "1", "--skip-large"]), tmp_path)
    swept = {k[1] for lat, g, k, *_ in plan if g == "sweep"}
    assert (3.5e3, 2.0) not in swept and (5e3, 2.0) in swept
    lmp.write_text('if "${lattice} == paper" then "variable p1 index 5.0e3"\n')
    with pytest.raises(KeyError, match="no p1 for lattice 'spruce'"):
        validate.deck_p("spruce")
    # the checkout's file has a p1 for every lattice of --lattice
    monkeypatch.undo()
    assert all(validate.deck_p(lat)[0] > 0 for lat in validate.LATTICES)


# --------------------------------------------------------------------------- the report

PHASES = {"zigzag": [(0.8, 0.1), (0.2, 0.7), (0.9, 0.0)], "radial": [(0.8, 0.1), (0.7, 0.2), (0.9, 0.0)]}


def _tension(angle_ring, peel, angle_load=80.0, tort=1.2, peak=0.2, phases="zigzag"):
    """A tension_result with every measure the report reads."""
    ph = [dict(radial=r, along_rings=t) for r, t in PHASES[phases]]
    return dict(angle_ring_deg=angle_ring, peel_share=peel, angle_load_deg=angle_load, tortuosity=tort,
                peak_MPa=peak, balance=0.97, disp_peak_um=3.0, n_rupture=10, n_peel=5, final_ratio=0.1,
                phases=ph, phases_notch=ph, n_notch=30, init_notch=0.5, peel_share_main=peel,
                t_rupture=4, t_peel=5, r_rupture=6, r_peel=0,
                thick_um=7.0, thick_walls=0.2, thick_peel=0.1, thick_rupture=0.1,
                ld=dict(disp_um=[0.0, 1.0], stress_MPa=[0.0, peak]))


def _moduli_dir(tmp_path, lattice, E_R, E_T, G_RT, nu_RT):
    """examples/moduli's out/moduli.csv and moduli.md of one block and the spruce table."""
    d = tmp_path / f"moduli_{lattice}"
    (d / "out").mkdir(parents=True)
    name = "graded" if lattice == "paper" else lattice
    (d / "out" / "moduli.csv").write_text(
        "lattice,method,E_R,E_T,G_RT,nu_RT,rel_dev_from_ref,note\n"
        f"{name},LAMMPS energy 2 e_pot/(V eps^2),{E_R},{E_T},{G_RT},{nu_RT},0.01,\n"
        f"{name},LAMMPS virial stress,1,1,1,1,0.01,\n"
        "spruce wood,measured (Wittel et al. / brief),1200.0,800.0,50.0,0.38,,\n")
    (d / "out" / "moduli.md").write_text(f"| {name} | table of the block |\n")
    return d


def _measured(lattice, rt, tr, rt45, moduli, sweep=None):
    res = {"rt": {1: rt, 2: rt}, "tr": {1: tr, 2: tr}, "rt45": {1: rt45, 2: rt45}}
    return validate.Measured(seeds=[1, 2], results=res, large={}, inward={1: rt45, 2: rt45}, inward_large={},
                             p45={}, sweep=sweep, moduli=moduli, nail=None, lattice=lattice)


def _sweep(pick):
    """A sweep in which the calibration rule holds at p1 <= pick only (TR peels there)."""
    out = {}
    for p in validate.SWEEP:
        tr_peel = 0.7 if p[0] <= pick else 0.3
        out[("rt", p)] = [_tension(5.0, 0.1)] * 2
        out[("tr", p)] = [_tension(80.0, tr_peel)] * 2
    return out


@pytest.fixture
def two(tmp_path):
    """paper: RT along the rings, TR peels, RT45 zig-zag; spruce: RT crack off the rings,
    RT45 radial all along; distinct moduli and p1 picks."""
    paper = _measured("paper", _tension(5.0, 0.10, tort=1.5), _tension(80.0, 0.70, 85.0, 1.1), _tension(30.0, 0.40),
                      _moduli_dir(tmp_path, "paper", 1415.2, 620.7, 38.79, 0.591), _sweep(4.5e3))
    spruce = _measured("spruce", _tension(25.0, 0.20, tort=1.5), _tension(80.0, 0.60, 75.0, 1.1),
                       _tension(30.0, 0.95, phases="radial"),
                       _moduli_dir(tmp_path, "spruce", 1180.8, 930.4, 43.7, 0.4723), _sweep(3.5e3))
    return paper, spruce


def _table(lines, heading):
    """The rows of the first table after a heading, as lists of cells."""
    i = lines.index(heading)
    rows = []
    for line in lines[i + 1:]:
        if line.startswith("|"):
            rows.append(validate.row_cells(line))
        elif rows:
            break
    return rows[2:]


def test_report_puts_each_lattices_numbers_in_its_own_columns(two):
    lines = validate.report(list(two))
    mod = {r[0]: r[1:] for r in _table(lines, "### Moduli against the spruce table")}
    assert mod["E_R"] == ["1200.0", "1415.2", "+17.9 %", "1180.8", "-1.6 %"]
    assert mod["E_T"] == ["800.0", "620.7", "-22.4 %", "930.4", "+16.3 %"]
    assert mod["nu_RT"] == ["0.380", "0.591", "+55.5 %", "0.472", "+24.3 %"]
    obs = {r[0]: r[1:] for r in _table(lines, "### The paper's observations per lattice")}
    assert obs["RT: crack parallel to the rings"] == ["main crack 5° from the ring tangent", "yes",
                                                      "main crack 25° from the ring tangent", "no"]
    assert obs["RT: wall rupture dominates"] == ["peel share 0.10", "yes", "peel share 0.20", "yes"]
    assert obs["RT45: mix of rupture and peeling"] == ["peel share 0.40", "yes", "peel share 0.95", "no"]
    assert obs["TR: straight radial crack"][1] == "direction yes; smoother than RT"
    assert obs["TR: straight radial crack"][3] == "direction yes; smoother than RT"
    assert obs["TR: straight radial crack"][2].startswith("75° to the load")
    seq = _table(lines, "### The RT45 sequence per seed")
    assert [(r[0], r[1], r[2], r[-1]) for r in seq] == [
        (lat, spec, s, v) for lat, v in (("paper", "yes"), ("spruce", "partly: radial start, radial end yes; "
                                                                      "deflection along the rings no"))
        for spec in ("default size", "rings turned") for s in ("1", "2")]
    assert seq[0][3:6] == ["0.80 / 0.10", "0.20 / 0.70", "0.90 / 0.00"]
    p1 = _table(lines, "### The debonding stress p1 and the ratio p2 per lattice")
    deck = {lat: f"{validate.deck_p(lat)[0] / 1e3:g}" for lat in ("paper", "spruce")}
    # the rule's p1 is not the decks' p1, at which the p2 points run: paper has no p2 point at
    # its pick; spruce's pick 3.5 MPa has SWEEP's (3.5, 3), here on both seeds, where the rules hold
    assert p1 == [["paper", deck["paper"], "4.5", "2", "not run", ""],
                  ["spruce", deck["spruce"], "3.5", "2", "3", "3 or above"]]
    text = "\n".join(lines)
    # paper: the 7 table rules without the nail, and the sequence; spruce fails three of them
    assert "- paper: 7 of 7 (" in text and "- spruce: 4 of 7 (" in text
    assert "The paper lattice reproduces more (7)." in text
    # each lattice's own sections follow, one heading level down, with its own pictures
    assert "## The spruce lattice (`-var lattice spruce`), section by section" in lines
    assert "### Summary: the paper's observations and the measured numbers" in lines
    assert "![rt cracks](validation/rt_cracks_spruce.png)" in lines and "![rt cracks](validation/rt_cracks.png)" in lines
    assert "| spruce | table of the block |" in lines


def test_side_by_side_verdicts_come_from_the_rules(two, monkeypatch):
    rule = validate.RULE["rt_along_rings"]
    monkeypatch.setitem(validate.RULE, "rt_along_rings", validate.replace(rule, hi=30.0))
    lines = validate.report(list(two))
    obs = {r[0]: r[1:] for r in _table(lines, "### The paper's observations per lattice")}
    assert obs["RT: crack parallel to the rings"][1::2] == ["yes", "yes"]
    assert "- spruce: 5 of 7 (" in "\n".join(lines)


def test_paper_alone_keeps_the_single_lattice_report(two):
    paper = two[0]
    lines = validate.report(paper)
    assert lines == validate.report([paper])
    assert not any("side by side" in line or "section by section" in line for line in lines)
    assert "## Summary: the paper's observations and the measured numbers" in lines
    assert "![rt cracks](validation/rt_cracks.png)" in lines
    assert not math.isnan(validate.seed_means(paper.results)["rt"]["peak_MPa"])


def test_lattice_texts_follow_the_lattice(two):
    paper, spruce = two
    # the history of the paper decks' p1 is said of the paper lattice only
    for lat in ("paper", "spruce"):
        p1 = validate.deck_p(lat)[0]
        res = _sweep(p1)
        assert validate.calibration_pick(res) == p1
        text = " ".join(validate.calibration_text(res, p1, 2, lat))
        assert "the rule picks p1 = " + f"{p1 / 1e3:g} MPa, the decks' value." in text
        assert ("former 3.5 MPa" in text) == (lat == "paper")
    # the r-wall angle from the specimens' metadata: one theta, or the graded cell's range
    for m, ang in ((paper, [12.0, 12.0]), (spruce, [13.9, 35.3])):
        for rs in m.results.values():
            for r in rs.values():
                r["r_wall_deg"] = ang
    assert "r walls: the l walls, 12° from R" in " ".join(validate.wall_family_section(paper.results))
    assert "r walls: the l walls, 14-35° from R" in " ".join(validate.wall_family_section(spruce.results))
