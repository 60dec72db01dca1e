"""The pull protocols of the tension decks (examples/common/tension.lmp: fix beam/load), on a
small notched RT specimen with the examples' own deck.

constant: the pulled loading point moves at vel (1 - cos(pi t/t_ramp))/2, then vel: its
displacement (the CSV) is the integral of that velocity, re-derived here, to the bound of
the steps' discretisation (vel dt); static: from the static pre-load's displacement on at
vel from the first step; an unknown protocol is an ERROR.
"""
import math
import os
import re
import subprocess

import numpy as np
import pytest

from conftest import LMP, MPI_ENV, MPIRUN, REPO, prepare

TOOL_ARGS = "--length 0.6 --width 0.3 --notch-depth 0.075 --notch-width 0.03"
CHUNK, DT, VEL = 250, 0.0008, 0.1


def run(root, name, files=None, np_=1, **var):
    """The deck in root/name with these -var settings on np_ MPI ranks; ``files``: {name: text}
    written there first."""
    d = root / name
    d.mkdir()
    for f, text in (files or {}).items():
        (d / f).write_text(text)
    args = dict(preset="rt", spec="small", nsteps_max=60000, halt_every=CHUNK,
                dump_every=10 ** 8, final="no", vel=VEL, dt=DT)
    args.update(var)
    # woodspec options start with "-": in a wrapper deck, not on the command line
    (d / "in.deck").write_text(f'variable tool_args index "{TOOL_ARGS}"\ninclude ../common/tension.lmp\n')
    cmd = ([MPIRUN, "--oversubscribe", "-np", str(np_)] if np_ > 1 else []) + [LMP, "-in", "in.deck",
                                                                               "-log", "log.lammps"]
    for k, v in args.items():
        cmd += ["-var", k, str(v)]
    p = prepare.run(cmd, cwd=d, capture_output=True, text=True, timeout=900, stdin=subprocess.DEVNULL,
                    env={**os.environ, **MPI_ENV})
    log = (d / "log.lammps").read_text() if (d / "log.lammps").exists() else ""
    return p, log, d


def csv(d):
    return np.genfromtxt(d / "out" / "small_load_displacement.csv", delimiter=",", names=True)


@pytest.fixture(scope="module")
def root(tmp_path_factory):
    r = tmp_path_factory.mktemp("protocol")
    (r / "common").symlink_to(REPO / "examples" / "common")
    (r.parent / "tools").exists() or (r.parent / "tools").symlink_to(REPO / "tools")
    return r


def test_constant_follows_the_ramp(root):
    t_ramp = 5.0
    p, log, d = run(root, "constant", protocol="constant", t_ramp=t_ramp, nsteps_max=20 * CHUNK)
    assert p.returncode == 0, (p.stdout + p.stderr)[-3000:]
    disp = csv(d)["disp_um"]
    t = np.arange(len(disp)) * 100 * DT                 # a CSV row every 100 steps
    ref = np.where(t < t_ramp, VEL * (0.5 * t - t_ramp / (2 * math.pi) * np.sin(math.pi * t / t_ramp)),
                   VEL * (t - 0.5 * t_ramp))
    assert len(disp) == 20 * CHUNK // 100 + 1
    np.testing.assert_allclose(disp, ref, rtol=0, atol=VEL * DT)


def test_static_pulls_on_from_the_preload(root):
    p, log, d = run(root, "static", protocol="static", es_target=0.5, nsteps_max=4 * CHUNK)
    assert p.returncode == 0, (p.stdout + p.stderr)[-3000:]
    m = re.search(r"static pre-load to (\S+) \(criticality (\S+), target 0.5\)", p.stdout)
    assert m, p.stdout[-3000:]
    s_pre, crit = float(m.group(1)), float(m.group(2))
    assert crit == pytest.approx(0.5, abs=0.01)         # fix beam/load's default ctol
    disp = csv(d)["disp_um"]
    t = np.arange(len(disp)) * 100 * DT
    np.testing.assert_allclose(disp, s_pre + VEL * t, rtol=0, atol=VEL * DT + 1e-9 * s_pre)


def test_unknown_protocol_is_an_error(root):
    p, log, _ = run(root, "bad", protocol="fastest", nsteps_max=CHUNK)
    assert p.returncode != 0
    assert "ERROR: -var protocol must be constant or static, not fastest" in p.stdout + log
