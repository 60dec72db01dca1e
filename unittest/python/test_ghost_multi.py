"""Ghost shell of the notched tension decks: comm mode multi against one cutoff.

Tie bonds (-var grips bonds; fix beam/grip, the default, needs no long cutoff at all).
examples/common/tension.lmp (-var ghost multi, the default) gives the long comm cutoff
(> longest tie beam) only to the loading points (atom types 2, 3) and a lattice cutoff
(1.2 x longest wall + 10 um, from the specimen's .vars: woodspec's wall_length_max_um) to the nodes. This is only a change of
which atoms are ghosts: the tie beams are listed node first (tool), so with newton_bond
on the owner of the node computes each tie and needs just the loading point as a ghost.
Checks, on 1 and 2 ranks: the load-displacement CSV (every 100 steps, %.15g), the
thermo and the final positions and velocities (%.17g) of ghost multi are identical to
ghost single; multi holds far fewer ghosts on 2 ranks; newton_bond off falls back to
single with a message; a bad -var ghost stops with an error.
"""
import os
import re
import subprocess

import pytest

from conftest import LMP, MPI_ENV, MPIRUN, copy_examples, prepare

SMALL = "--length 0.8 --width 0.4 --notch-depth 0.1"
STEPS = 3000


def _setup(tmp):
    ex = copy_examples(tmp, ["rt_tension"])
    d = ex / "rt_tension"
    (d / "in.small").write_text(
        f'variable spec index rt_small\nvariable grips index bonds\nvariable protocol index constant\n'
        f'variable tool_args index "{SMALL}"\n'
        f"variable dump_every index 100000\nvariable nsteps_max index {STEPS}\n"
        "include in.rt_tension\n"
        "write_dump all custom out/final_${ghost}.dump id x y vx vy omegaz "
        "modify sort id format float %.17g\n"
        "run 0\n")                                # post yes: prints the Nghost statistics
    return d


@pytest.fixture(scope="module")
def deck(tmp_path_factory):
    return _setup(tmp_path_factory.mktemp("ghost"))


def _run(d, np, ghost, extra=(), check=True):
    cmd = [LMP, "-in", "in.small", "-log", f"log.{ghost}.{np}", "-var", "ghost", ghost, *extra]
    env = dict(os.environ)
    if np > 1:
        env.update(MPI_ENV)
        cmd = [MPIRUN, "-np", str(np), "--oversubscribe"] + cmd
    p = prepare.run(cmd, cwd=d, capture_output=True, text=True, timeout=300, env=env,
                       stdin=subprocess.DEVNULL)
    text = p.stdout + p.stderr
    log = d / f"log.{ghost}.{np}"
    if log.exists():
        text = log.read_text() + "\n" + p.stderr
    if check:
        assert p.returncode == 0, text[-3000:]
        assert not [l for l in text.splitlines() if l.startswith("ERROR")], text[-3000:]
        csv = (d / "out" / "rt_small_load_displacement.csv").read_text()
        final = (d / "out" / f"final_{ghost}.dump").read_text()
        return text, csv, final
    return text


def _thermo(text):
    """Thermo rows of the pulling runs (10 columns, step first; the 7th and 8th are counts)."""
    return [l.split() for l in text.splitlines()
            if re.match(r"^\s+\d+\s+\S+\s+\S+\s+\S+\s+\S+\s+\S+\s+\d+\s+\d+\s+\S+\s+\S+\s*$", l)]


def _nghost(text):
    return [float(m) for m in re.findall(r"^Nghost:\s+(\S+) ave", text, re.M)]


@pytest.mark.parametrize("np", [1, 2])
def test_multi_equals_single(deck, np):
    if np > 1 and not MPIRUN:
        pytest.skip("no mpirun")
    t_s, csv_s, fin_s = _run(deck, np, "single")
    t_m, csv_m, fin_m = _run(deck, np, "multi")
    multi = re.compile(r"^comm_modify vel yes mode multi cutoff/multi 1 [0-9.]+ cutoff/multi 2\*3 ", re.M)
    assert multi.search(t_m) and not multi.search(t_s)
    assert csv_s.count("\n") >= STEPS // 100
    assert csv_m == csv_s                      # load, displacement, stress every 100 steps
    th_s, th_m = _thermo(t_s), _thermo(t_m)
    assert len(th_s) >= STEPS // 1000 and th_m == th_s
    body = lambda f: f.split("ITEM: ATOMS", 1)[1]
    assert body(fin_m) == body(fin_s)          # positions, velocities, omega to 17 digits
    if np == 2:
        g_s, g_m = _nghost(t_s)[-1], _nghost(t_m)[-1]
        assert g_m < 0.25 * g_s, (g_s, g_m)


def test_newton_bond_off_falls_back_to_single(deck):
    text, csv, _ = _run(deck, 1, "multi", extra=("-var", "newton_bond", "off"))
    assert "WOODBEAM: newton_bond off" in text and "using one comm cutoff" in text
    assert not re.search(r"^comm_modify .*mode multi", text.split("newton_bond off", 1)[1], re.M)


def test_bad_ghost_value(deck):
    text = _run(deck, 1, "triple", check=False)
    assert "WOODBEAM: ERROR: -var ghost must be multi or single, not triple" in text
