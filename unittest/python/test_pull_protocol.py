"""The pull protocols of the tension decks (examples/common/pull_protocol.lmp), on a small
notched RT specimen with the examples' own deck.

constant: the velocity of every chunk is vel (1 - cos(pi t/t_ramp))/2 at the chunk's
midpoint, then vel (the formula re-derived here). adaptive: the velocity rises to
fast x vel, brakes once, by a raised cosine over t_brake (no step larger than the
cosine's steepest slope allows), to vel, before the first wall breaks (the criticality
said so in time), and stays at vel; an unknown protocol is an ERROR.
"""
import math
import os
import re
import subprocess

import numpy as np
import pytest

from conftest import LMP, MPI_ENV, MPIRUN, REPO

TOOL_ARGS = "--length 0.6 --width 0.3 --notch-depth 0.075 --notch-width 0.03"
CHUNK, DT, VEL = 250, 0.0008, 0.1


def run(root, name, files=None, np_=1, **var):
    """The deck in root/name with these -var settings on np_ MPI ranks; ``files``: {name: text}
    written there first."""
    d = root / name
    d.mkdir()
    for f, text in (files or {}).items():
        (d / f).write_text(text)
    args = dict(preset="rt", spec="small", tool_args=f'"{TOOL_ARGS}"', nsteps_max=60000, chunk=CHUNK,
                dump_every=10 ** 8, final="no", vel=VEL, dt=DT)
    args.update(var)
    cmd = ([MPIRUN, "--oversubscribe", "-np", str(np_)] if np_ > 1 else []) + [LMP, "-in", "../common/tension.lmp",
                                                                               "-log", "log.lammps"]
    for k, v in args.items():
        cmd += ["-var", k, str(v)]
    p = subprocess.run(cmd, cwd=d, capture_output=True, text=True, timeout=900, stdin=subprocess.DEVNULL,
                       env={**os.environ, **MPI_ENV})
    log = (d / "log.lammps").read_text() if (d / "log.lammps").exists() else ""
    return p, log, d


def velocities(log):
    return np.array([float(m) for m in re.findall(r"^velocity right set ([-+.eE0-9]+) 0\.0 0\.0$", log, re.M)])


@pytest.fixture(scope="module")
def root(tmp_path_factory):
    r = tmp_path_factory.mktemp("protocol")
    (r / "common").symlink_to(REPO / "examples" / "common")
    (r.parent / "tools").exists() or (r.parent / "tools").symlink_to(REPO / "tools")
    return r


def test_constant_follows_the_ramp(root):
    p, log, _ = run(root, "constant", protocol="constant", t_ramp=5.0, nsteps_max=20 * CHUNK)
    assert p.returncode == 0, (p.stdout + p.stderr)[-3000:]
    v = velocities(log)
    t = (np.arange(len(v)) + 0.5) * CHUNK * DT
    ref = VEL * np.where(t < 5.0, 0.5 * (1.0 - np.cos(np.pi * t / 5.0)), 1.0)
    assert len(v) == 20
    np.testing.assert_allclose(v, ref, rtol=1e-12, atol=1e-15)


def test_adaptive_brakes_smoothly_before_the_first_break(root):
    fast, t_ramp, t_brake, vel = 4.0, 2.0, 2.0, 0.05
    p, log, d = run(root, "adaptive", protocol="adaptive", fast=fast, t_ramp=t_ramp, t_brake=t_brake,
                    crit_slow=0.7, vel=vel)
    assert p.returncode == 0, (p.stdout + p.stderr)[-3000:]
    brakes = re.findall(r"^WOODBEAM: pull protocol adaptive: braking from (\S+) .* at step (\d+),", log, re.M)
    assert len(brakes) == 1, brakes
    v = velocities(log)
    k0 = int(brakes[0][1]) // CHUNK                   # the first chunk of the braking
    assert v.max() <= fast * vel * (1 + 1e-12) and v[:k0].max() > 2.0 * vel   # it did pull fast
    dv_max = 0.5 * math.pi * (v[k0 - 1] - vel) * CHUNK * DT / t_brake
    assert np.all(np.abs(np.diff(v[k0 - 1:])) <= dv_max * 1.01)             # smooth
    assert np.all(np.diff(v[k0 - 1:]) <= 1e-15)                              # monotone
    n_brake = math.ceil(t_brake / (CHUNK * DT))
    np.testing.assert_allclose(v[k0 + n_brake + 1:], vel, rtol=1e-12)        # then vel to the end
    ld = np.genfromtxt(d / "out" / "small_load_displacement.csv", delimiter=",", names=True)
    first = int(np.argmax(ld["ruptures"] + ld["peels"] > 0)) * 100           # step of the first break (CSV every 100)
    assert first > (k0 + n_brake) * CHUNK, (first, k0, n_brake)              # slow before damage starts


def test_unknown_protocol_is_an_error(root):
    p, log, _ = run(root, "bad", protocol="fastest", nsteps_max=CHUNK)
    assert p.returncode != 0
    assert "ERROR: -var protocol must be adaptive, constant, elastic or static, not fastest" in p.stdout + log
