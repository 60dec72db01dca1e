"""The sequentially linear start of the tension decks (-var protocol static -var es_breaks N:
fix beam/load's static pre-load with isolated static breaks) on a small notched RT specimen
with the examples' own deck.

* The deck path (seed 1: a weak wall breaks early and is isolated; the next break would
  start the avalanche): the first break is static, the second is probed in the damaged
  lattice, found not isolated and not broken; the pre-load goes to es_target (0.9)
  between the two and the pull goes on dynamically to final failure.
* Independent check: a slow dynamic pull of the same specimen (static pre-load to
  criticality 0.9 with no static break, then 0.02 um/us) breaks the same wall first, at
  a pull within 1 % of the static one (the pre-load is the corotational beams'
  equilibrium, as the dynamic pull's), and its next break up to 5 % before the probed
  one's pull (measured -3.8 %): the dynamic lattice still rings from the first break.
"""
import re

import numpy as np
import pytest
from test_pull_protocol import root, run as deck_run  # noqa: F401  (the deck runner, its fixture)

from woodspec.lammps_io import read_events

SEED = 1
BREAK = re.compile(r"^WOODBEAM: fix beam/load load: break (\d+) at pull (\S+): (\d+) walls, criticality "
                   r"without them (\S+): (isolated, broken statically|not isolated)$", re.M)
PRELOADED = re.compile(r"^WOODBEAM: fix beam/load load: static pre-load to (\S+) \(criticality (\S+), target", re.M)


def run(root, name, **var):
    p, log, d = deck_run(root, name, seed=SEED, protocol="static", **var)
    assert p.returncode == 0, (p.stdout + p.stderr)[-3000:]
    return log, d


@pytest.fixture(scope="module")
def sla(root):  # noqa: F811
    return run(root, "sla", es_breaks=8, es_target=0.9, final="yes", nsteps_max=60000)


def test_isolated_break_static_avalanche_dynamic_to_failure(sla):
    log, d = sla
    br = [(int(k), float(s), int(n), float(c), what.startswith("isolated")) for k, s, n, c, what in BREAK.findall(log)]
    assert len(br) == 2, log[-3000:]
    assert br[0][4] and br[0][3] < 0.8 and br[0][2] >= 1     # isolated: broken statically
    assert not br[1][4] and br[1][1] > br[0][1]               # the next would start an avalanche
    s, c = map(float, PRELOADED.search(log).groups())
    assert abs(c - 0.9) <= 0.9 * 0.01 and br[0][1] <= s < br[1][1]
    ld = np.genfromtxt(d / "out" / "small_load_displacement.csv", delimiter=",", names=True)
    assert ld["disp_um"][0] == pytest.approx(s, abs=1e-9)    # the dynamic pull starts at the pre-load
    assert ld["load_nN"][-1] < 0.25 * ld["load_nN"].max()    # final failure
    ev = read_events(d / "out" / "cracks.final.dump")
    assert (ev[:, 0] == 0).sum() == br[0][2]                  # the static break: at step 0
    assert len(ev) > 20 * br[0][2]                            # the avalanche broke many more, dynamically


def test_static_breaks_match_a_slow_dynamic_pull(root, sla):  # noqa: F811
    log, d = sla
    br = [(float(s), int(n)) for _, s, n, _, _ in BREAK.findall(log)]
    static = read_events(d / "out" / "cracks.final.dump")
    static = static[static[:, 0] == 0]
    vel, dt = 0.02, 0.0008
    log2, d2 = run(root, "slow", es_target=0.9, es_breaks=0, vel=vel, dt=dt, final="yes", nsteps_max=60000)
    assert not BREAK.search(log2)
    s0 = float(PRELOADED.search(log2).group(1))
    ev2 = read_events(d2 / "out" / "cracks.final.dump")
    ev2 = ev2[np.argsort(ev2[:, 0], kind="stable")]
    assert ev2[0, 0] > 0 and ev2[0, 0] < ev2[1, 0]            # two separate dynamic events
    # the right loading point moves at vel from the pre-load on
    assert s0 + vel * dt * ev2[0, 0] == pytest.approx(br[0][0], rel=0.01)
    assert sorted(ev2[0, 2:4]) == sorted(static[0, 2:4])
    # the next break: the dynamic pull's comes earlier, by the ring-down of the first break
    # (the static probe sees the damaged lattice at rest): within 5 % before (measured -3.8 %)
    second = (s0 + vel * dt * ev2[1, 0]) / br[1][0] - 1.0
    assert -0.05 < second < 0.005, second
