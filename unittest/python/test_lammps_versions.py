"""The two LAMMPS versions WOODBEAM supports break the RT example alike (issue "Today's
LAMMPS too"): examples/rt_tension, unchanged (default size, seed 4711), run by this
build's lmp and by the build of the other version (WOODBEAM_REFERENCE_BUILD: scripts/run_tests.sh
configures the second version's build with -DWOODBEAM_REFERENCE_BUILD=<the first build>).
Asserted: the same walls break by the same mechanism, and the peak loads agree to 1e-12
relative (round-off); the break steps are compared in the message.
"""
import os
import re
from pathlib import Path

import pytest

from conftest import LMP
from rt_runs import differences, finish_rt, start_rt

REF = os.environ.get("WOODBEAM_REFERENCE_BUILD", "")


def reference():
    if not REF:
        pytest.skip("no build of the other LAMMPS version to compare with "
                    "(configure with -DWOODBEAM_REFERENCE_BUILD=<its build dir>; scripts/run_tests.sh does)")
    env = (Path(REF) / "woodbeam-env.sh").read_text()
    lmp = re.search(r"^export WOODBEAM_LMP=(.*)$", env, re.M).group(1)
    version = re.search(r"^export WOODBEAM_LAMMPS_VERSION=(.*)$", env, re.M).group(1)
    return Path(lmp), version


def test_rt_example_breaks_alike_on_both_lammps_versions(tmp_path):
    ref_lmp, ref_version = reference()
    assert ref_version != os.environ["WOODBEAM_LAMMPS_VERSION"], "the reference build must be the other version"
    runs = []
    for name, lmp in (("this", LMP), ("reference", ref_lmp)):
        (tmp_path / name).mkdir()
        runs.append(start_rt(lmp, tmp_path / name))
    a, b = (finish_rt(r) for r in runs)
    assert len(a["broken"]) > 50, "the specimen must break"
    d = differences(a, b)
    print(f"LAMMPS {os.environ['WOODBEAM_LAMMPS_VERSION']} vs {ref_version}: {len(a['broken'])} broken walls, "
          f"peak {a['peak']!r} vs {b['peak']!r} nN, relative difference {d['peak_rel']:.3g}, "
          f"largest break-step difference {d['step_max']}")
    assert not d["only_a"] and not d["only_b"], d
    assert d["peak_rel"] <= 1e-12, d
