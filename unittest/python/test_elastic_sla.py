"""The sequentially linear pre-load of the elastic start (-var es_breaks N:
examples/common/elastic_start.lmp, elastic_break.lmp; fix_modify brk break no and its
probe list; tools/woodspec/elastic_start.py --broken) on a small notched RT specimen
with the examples' own deck.

* The re-solve of the damaged lattice: the unit field solved without the walls of crack
  dumps (--broken: the events so far and a probe list) is the field of the data file with
  those bonds deleted (written here as text), to round-off; a broken wall that is not a
  bond of the file is an error.
* The deck path (seed 1: a weak wall breaks at ~0.43 um and is isolated; the next break,
  at ~0.89 um, would start the avalanche): the first break is static, the second is
  probed in the damaged lattice, found not isolated and not broken; the pre-load goes
  back to es_target (0.9) between the two and the pull goes on dynamically to final
  failure. Independent check: a slow dynamic pull of the same specimen (elastic start
  to criticality 0.9, then 0.02 um/us, no static break) breaks the same wall first at a
  pull within 1 % of the static one (measured +0.2 %), and next the wall of the probe,
  within 3 % of the linear field's pull (measured -2.1 %: the corotational beams'
  equilibrium is not the linear one, why the avalanche is always pulled dynamically).
"""
import re
import subprocess

import numpy as np
import pytest
from conftest import REPO
from test_pull_protocol import root, run as deck_run  # noqa: F401  (the deck runner, its fixture)

from woodspec.elastic_start import without_walls
from woodspec.lammps_io import read_data, read_events

SEED = 1
PROBE = re.compile(r"^WOODBEAM: elastic start: break (\d+) at pre-load (\S+) um .* criticality (\S+), load", re.M)
STATIC = re.compile(r"^WOODBEAM: elastic start: static break (\d+): (\d+) walls at pre-load (\S+) um, isolated", re.M)
PRELOADED = re.compile(r"^WOODBEAM: elastic start: pre-loaded to (\S+) um \(criticality (\S+), target", re.M)


def run(root, name, **var):
    p, log, d = deck_run(root, name, seed=SEED, protocol="elastic", **var)
    assert p.returncode == 0, (p.stdout + p.stderr)[-3000:]
    return log, d


@pytest.fixture(scope="module")
def sla(root):  # noqa: F811
    return run(root, "sla", es_breaks=8, es_target=0.9, final="yes", nsteps_max=60000)


def test_isolated_break_static_avalanche_dynamic_to_failure(sla):
    log, d = sla
    probes = [(int(k), float(x), float(c)) for k, x, c in PROBE.findall(log)]
    static = [(int(k), int(n), float(x)) for k, n, x in STATIC.findall(log)]
    assert len(probes) == 2 and len(static) == 1, log[-3000:]
    assert probes[0][2] < 0.8 and static[0][1] >= 1     # isolated: broken statically
    assert probes[1][1] > probes[0][1] and probes[1][2] >= 0.8    # the next would start an avalanche
    assert re.search(r"^WOODBEAM: elastic start: break 2 is not isolated", log, re.M)
    s, c = map(float, PRELOADED.search(log).groups())
    assert abs(c - 0.9) <= 0.9 * 0.01 and probes[0][1] <= s < probes[1][1]
    ld = np.genfromtxt(d / "out" / "small_load_displacement.csv", delimiter=",", names=True)
    assert ld["disp_um"][0] >= s - 1e-3                 # the dynamic pull starts at the pre-load
    assert ld["load_nN"][-1] < 0.25 * ld["load_nN"].max()   # final failure
    ev = read_events(d / "out" / "cracks.final.dump")
    assert (ev[:, 0] == ev[:, 0].min()).sum() == static[0][1]   # the static break: at the pre-load's step
    assert len(ev) > 20 * static[0][1]                  # the avalanche broke many more, dynamically


def test_static_breaks_match_a_slow_dynamic_pull(root, sla):  # noqa: F811
    log, d = sla
    ev = read_events(d / "out" / "cracks.final.dump")
    static = ev[ev[:, 0] == ev[:, 0].min()]
    probe = read_events(d / "out" / "small_elastic_probe.dump")    # the walls of the last probe
    pulls = [float(x) for _, x, _ in PROBE.findall(log)]
    vel, dt = 0.02, 0.0008
    log2, d2 = run(root, "slow", es_target=0.9, vel=vel, dt=dt, final="yes", nsteps_max=60000)
    assert not PROBE.search(log2)
    s0 = float(PRELOADED.search(log2).group(1))
    ev2 = read_events(d2 / "out" / "cracks.final.dump")
    ev2 = ev2[np.argsort(ev2[:, 0], kind="stable")]
    assert ev2[0, 0] < ev2[1, 0]                       # two separate events in the slow pull
    # the right loading point moves at vel from the pre-load on
    assert s0 + vel * dt * ev2[0, 0] == pytest.approx(pulls[0], rel=0.01)
    assert sorted(ev2[0, 2:4]) == sorted(static[0, 2:4])
    assert s0 + vel * dt * ev2[1, 0] == pytest.approx(pulls[1], rel=0.03)
    assert len(probe) == 1 and sorted(ev2[1, 2:4]) == sorted(probe[0, 2:4])


def test_resolve_without_broken_walls_is_the_data_file_without_those_bonds(root, sla, tmp_path):  # noqa: F811
    _, d = sla
    dumps = [d / "out" / "small_elastic_broken.dump", d / "out" / "small_elastic_probe.dump"]
    tool = str(REPO / "tools" / "elastic_start_cli.py")
    subprocess.run(["/usr/bin/python3", tool, str(d / "small.data"), "-o", str(tmp_path / "a"), "--damp", "10", "10",
                    "--broken", *map(str, dumps)], check=True, capture_output=True)
    # the same walls deleted from the data file's text (Bonds section and count)
    gone = {tuple(sorted(map(int, p))) for f in dumps for p in read_events(f)[:, 2:4]}
    assert len(gone) == 2
    pairs = np.array(sorted(gone))
    lines = (d / "small.data").read_text().splitlines()
    start = lines.index("Bonds") + 2
    end = next((k for k in range(start, len(lines)) if not lines[k].strip()), len(lines))
    keep = [ln for ln in lines[start:end] if tuple(sorted(map(int, ln.split()[2:4]))) not in gone]
    assert len(keep) == end - start - len(gone)
    nb = next(k for k, ln in enumerate(lines) if ln.endswith(" bonds"))
    lines[nb] = f"{len(keep)} bonds"
    (tmp_path / "cut.data").write_text("\n".join(lines[:start] + keep + lines[end:]) + "\n")
    (tmp_path / "cut.json").symlink_to(d / "small.json")
    subprocess.run(["/usr/bin/python3", tool, str(tmp_path / "cut.data"), "-o", str(tmp_path / "b"), "--damp", "10",
                    "10"], check=True, capture_output=True)
    u0 = np.loadtxt(d / "out" / "small_elastic_ux.atom", skiprows=2)
    for name in ("ux", "uy", "th", "dx", "dy", "dth"):
        a = np.loadtxt(tmp_path / f"a_{name}.atom", skiprows=2)
        b = np.loadtxt(tmp_path / f"b_{name}.atom", skiprows=2)
        np.testing.assert_array_equal(a[:, 0], b[:, 0])
        np.testing.assert_allclose(a[:, 1], b[:, 1], rtol=1e-9, atol=1e-12 * np.abs(b[:, 1]).max())
    a = np.loadtxt(tmp_path / "a_ux.atom", skiprows=2)
    assert np.abs(a[:, 1] - u0[:, 1]).max() > 1e-3 * np.abs(u0[:, 1]).max()   # the walls matter
    data = read_data(d / "small.data")
    with pytest.raises(ValueError, match="not bonds of the data file"):
        without_walls(data, np.array([[pairs[0, 0], pairs[0, 0] + 100000]]))
