"""Frames that follow the events (fix beam/frames in examples/common/output_frames.lmp), on the small RT
specimen of the example tests, the deck unchanged:

- the frames are the ones the documented rule gives, recomputed here from the
  load-displacement CSV (one row per decision step): the first step, every decision step
  at which p = pull/dd + broken walls/dn crossed an integer since the previous one (dd, dn
  as the deck prints them), and the final step;
- at most the budget (also a small one, where the cap has to act), first and final state
  always (the last frame is the state of nodes.final.dump), the same steps in the three
  families and on 1 and 2 ranks;
- denser while walls break (frames per um of pull);
- one trajectory per family for lammps_io.read_trajectory and MDAnalysis (ChainReader).
"""
import os
import re
import subprocess
import sys
import warnings

import numpy as np
import pytest

from conftest import LMP, MPI_ENV, MPIRUN, REPO, copy_examples, prepare

sys.path.insert(0, str(REPO / "tools"))
from woodspec.lammps_io import read_dump, read_trajectory, trajectory_files  # noqa: E402

SMALL = "--length 0.8 --width 0.4 --notch-depth 0.1"
FAMILIES = ("nodes", "beams", "cracks")


def _run(tmp, name, extra=(), np_=1):
    (tmp / name).mkdir()
    d = copy_examples(tmp / name, ["rt_tension"]) / "rt_tension"
    # the ramped constant pull (the rule below is recomputed from its CSV from step 0)
    (d / "in.small").write_text(f'variable spec index rt_small\nvariable protocol index constant\n'
                                f'variable tool_args index "{SMALL}"\ninclude in.rt_tension\n')
    cmd = ([MPIRUN, "--oversubscribe", "-np", str(np_)] if np_ > 1 else []) + [LMP, "-in", "in.small", *extra]
    p = prepare.run(cmd, cwd=d, capture_output=True, text=True, timeout=900, env={**os.environ, **MPI_ENV},
                       stdin=subprocess.DEVNULL)
    assert p.returncode == 0 and "ERROR" not in p.stdout, p.stdout[-3000:]
    m = re.search(r"^WOODBEAM: frames: at most (\d+) per family .*, one per (\S+) of v_disp or (\S+) of v_frame_broken, "
                  r"decided every (\d+) steps", p.stdout, re.M)
    assert m, p.stdout[-3000:]
    budget, dd, dn, every = int(m.group(1)), float(m.group(2)), float(m.group(3)), int(m.group(4))
    ld = np.genfromtxt(d / "out" / "rt_small_load_displacement.csv", delimiter=",", names=True)
    steps = {f: [int(p.name.split(".")[1]) for p in trajectory_files(d / "out", f)] for f in FAMILIES}
    return dict(dir=d, budget=budget, dd=dd, dn=dn, every=every, ld=ld, steps=steps, text=p.stdout)


def rule_frames(ld, dd, dn, every, final_step):
    """Frame steps of the documented rule without the cap: CSV row i = step 100 i."""
    assert every == 100        # the CSV has a row every 100 steps (fix ld print 100)
    p = ld["disp_um"] / dd + (ld["ruptures"] + ld["peels"]) / dn
    crossed = np.flatnonzero(np.floor(p[1:]) > np.floor(p[:-1])) + 1
    return sorted({0, final_step} | {int(100 * i) for i in crossed})


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("frames")
    return {"default": _run(tmp, "default"), "small": _run(tmp, "small", ["-var", "frames", "16", "-var", "frame_break_span", "20"])}


def test_frames_follow_the_rule(runs):
    r = runs["default"]
    final_step = r["steps"]["nodes"][-1]
    assert final_step == 100 * (len(r["ld"]) - 1)           # the last CSV row is the last step
    want = rule_frames(r["ld"], r["dd"], r["dn"], r["every"], final_step)
    assert len(want) < 0.75 * r["budget"]                   # the cap did not act: the rule alone
    assert r["steps"]["nodes"] == want
    for f in FAMILIES:
        assert r["steps"][f] == want, f


def test_budget_first_and_final(runs):
    for key, r in runs.items():
        s = r["steps"]["nodes"]
        assert 3 <= len(s) <= r["budget"], (key, len(s))
        assert s[0] == 0 and all(r["steps"][f] == s for f in FAMILIES), key
        last, final = read_dump(trajectory_files(r["dir"] / "out", "nodes")[-1]), read_dump(
            r["dir"] / "out" / "nodes.final.dump")
        assert last[0].step == final[0].step == s[-1]
        assert np.array_equal(last[0].data, final[0].data), key
    small = runs["small"]
    # the small budget with 5x fewer broken walls expected than the run has needs the cap:
    # the rule alone would give more frames than allowed
    assert len(rule_frames(small["ld"], small["dd"], small["dn"], 100, small["steps"]["nodes"][-1])) > small["budget"]


def test_denser_while_walls_break(runs):
    """Of the decision steps at which walls broke most are frames, of the others few; and
    more frames per um of pull after the first break than before it."""
    r = runs["default"]
    ld, s = r["ld"], np.array(r["steps"]["nodes"])
    broken = ld["ruptures"] + ld["peels"]
    is_frame = np.isin(100 * np.arange(len(ld)), s)[1:]
    new = np.diff(broken) > 0
    assert new.sum() >= 10
    share_breaking, share_quiet = is_frame[new].mean(), is_frame[~new].mean()
    assert share_breaking > 0.5 and share_breaking > 10 * share_quiet, (share_breaking, share_quiet)
    first = np.flatnonzero(broken > 0)[0]
    disp = ld["disp_um"]
    before = (s < 100 * first).sum() / disp[first]
    after = (s >= 100 * first).sum() / (disp[-1] - disp[first])
    assert after > 3 * before, (before, after)


@pytest.mark.skipif(MPIRUN is None, reason="no mpirun")
def test_frames_independent_of_ranks(runs, tmp_path):
    r2 = _run(tmp_path, "np2", np_=2)
    assert r2["steps"] == runs["default"]["steps"]


def test_one_trajectory_per_family(runs):
    r = runs["default"]
    out = r["dir"] / "out"
    for f in FAMILIES:
        snaps = read_trajectory(out, f)
        assert [x.step for x in snaps] == r["steps"][f]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        import MDAnalysis as mda
        u = mda.Universe(str(r["dir"] / "rt_small.data"), [str(p) for p in trajectory_files(out, "nodes")],
                         topology_format="DATA", format="LAMMPSDUMP", atom_style="id resid type diameter density x y z")
        steps = [ts.data["step"] for ts in u.trajectory]
    assert u.trajectory.n_frames == len(r["steps"]["nodes"])
    assert steps == r["steps"]["nodes"]


@pytest.mark.parametrize("var, text", [(("frames", "1"), "Fix beam/frames: the budget must be >= 2 (first and final frame), got 1"),
                                       (("frame_check", "0"), "Fix beam/frames: N must be >= 1, got 0")])
def test_bad_frame_settings(tmp_path, var, text):
    """A budget without room for the first and final state, or no decision interval, stop
    the deck with an error before the run."""
    d = copy_examples(tmp_path, ["rt_tension"]) / "rt_tension"
    (d / "in.small").write_text(f'variable spec index rt_small\nvariable tool_args index "{SMALL}"\n'
                                "include in.rt_tension\n")
    p = prepare.run([LMP, "-in", "in.small", "-var", *var], cwd=d, capture_output=True, text=True,
                       timeout=120, stdin=subprocess.DEVNULL)
    assert p.returncode != 0 and f"ERROR: {text}" in p.stdout, p.stdout[-2000:]
    assert not list((d / "out").glob("nodes.*.dump"))


def test_nail_frames(tmp_path):
    """The nail deck: within the budget, first and final state, the same steps in the three
    families; its run ends off a decision step (r_max 90.1: 27 531 steps), the final frame
    written there by the deck."""
    d = copy_examples(tmp_path, ["nail"]) / "nail"
    (d / "in.small").write_text('variable spec index nail_small\nvariable tool_args index "--length 0.5 --width 0.5"\n'
                                "variable r_max index 90.1\nvariable rate index 4\ninclude in.nail\n")
    (d / "nail_metrics.py").symlink_to(REPO / "examples" / "nail" / "nail_metrics.py")
    p = prepare.run([LMP, "-in", "in.small", "-var", "frames", "30"], cwd=d, capture_output=True, text=True,
                       timeout=300, stdin=subprocess.DEVNULL)
    assert p.returncode == 0 and "ERROR" not in p.stdout, p.stdout[-3000:]
    steps = {f: [int(x.name.split(".")[1]) for x in trajectory_files(d / "out", f)] for f in FAMILIES}
    s = steps["nodes"]
    assert 5 <= len(s) <= 30 and s[0] == 0 and s[-1] == 27531
    assert all(steps[f] == s for f in FAMILIES)
    final = read_dump(d / "out" / "nodes.final.dump")[0]
    assert np.array_equal(read_dump(d / "out" / "nodes.27531.dump")[0].data, final.data)


FRAMES_HEAD = """units lj
dimension 2
atom_style atomic
region box block 0 10 0 10 -0.5 0.5
create_box 1 box
create_atoms 1 random 4 12345 NULL overlap 1.0
mass 1 1.0
fix nve all nve
variable load equal (step*0.01)^2
variable broken equal 0.0
"""
FRAMES_FIX = "fix fr all beam/frames 10 budget 12 load v_load 1.0 broken v_broken 1.0\n" \
    "fix pr all print 10 \"$(step) $(f_fr) $(f_fr[1]) $(f_fr[2]) $(f_fr[3]:%.17g) $(f_fr[4])\" append frames.txt screen no\n"


def test_frames_survive_restart(tmp_path):
    """fix beam/frames' rule state (progress, spacing, frames used) is in the restart file:
    a run split by write_restart / read_restart (the same fix again) writes its frames at the
    same steps with the same outputs as the run in one piece, here across a doubling of the
    spacing (the load grows as step^2 past the budget's share)."""
    def lmp(d, text):
        d.mkdir()
        (d / "in.deck").write_text(text)
        p = subprocess.run([LMP, "-in", "in.deck", "-log", "none"], cwd=d, capture_output=True, text=True,
                           timeout=60, stdin=subprocess.DEVNULL)
        assert p.returncode == 0, (p.stdout + p.stderr)[-2000:]
        return np.loadtxt(d / "frames.txt")
    whole = lmp(tmp_path / "whole", FRAMES_HEAD + FRAMES_FIX + "run 1000\n")
    split = tmp_path / "split"
    lmp(split, FRAMES_HEAD + FRAMES_FIX + "run 500\nwrite_restart half.restart\n")
    (split / "in.rest").write_text("read_restart half.restart\nfix nve all nve\nvariable load equal (step*0.01)^2\n"
                                   "variable broken equal 0.0\n" + FRAMES_FIX + "run 500\n")
    p = subprocess.run([LMP, "-in", "in.rest", "-log", "none"], cwd=split, capture_output=True, text=True,
                       timeout=60, stdin=subprocess.DEVNULL)
    assert p.returncode == 0, (p.stdout + p.stderr)[-2000:]
    rows = np.loadtxt(split / "frames.txt")
    rows = rows[np.r_[True, np.diff(rows[:, 0]) > 0]]       # step 500 is printed by both runs
    assert whole[-1, 3] >= 2.0 and whole[:, 1].sum() >= 5    # the spacing doubled; frames written
    assert (whole[:, 5] == 1).all()     # output 4: this LAMMPS has the package's dump styles
    np.testing.assert_array_equal(rows, whole)
