"""The specimen tool's outputs against those of a pinned commit, byte for byte: every
case below is built by this tree's woodspec (woodspec.cli.main, in-process) and by the
woodspec of BASE (git archive of tools/, in a subprocess, in the same environment), and
their .data, .json and .vars files must be identical.

BASE is 446fa6d, before the regular and graded cell shapes became one pipeline (issue 31
item 3): a refactor of tools/woodspec leaves every byte of the outputs as it was. An
intentional change of the outputs moves BASE to the commit that makes it (say why in the
commit). Both sides run on the same numpy and BLAS: the outputs' last digits follow them
(numpy's SIMD reductions and transcendentals differ between AVX2 and AVX-512, OpenBLAS'
kernels between CPUs, e.g. the mean wall section peel_area in the .vars file by one ulp),
so pinned hashes of one machine would not hold on another; this comparison does.

The cases cover every preset, both cell shapes (regular: --lattice paper; graded:
--lattice spruce or --cell-shape graded), both grip kinds, the periodic block at beta 0
and 90, rotated and tilted rings, the straight notch, the cell mass model, a uniform ring
(--ring-a 0: one bond type for the regular cell) and few bond types.
"""
import io
import subprocess
import sys
from contextlib import redirect_stdout, redirect_stderr

import pytest

from conftest import REPO  # noqa: F401  (puts tools/ on sys.path)
from woodspec.cli import main as woodspec_main

BASE = "446fa6d"
SUFFIXES = (".data", ".json", ".vars")
# name: CLI arguments
CASES = {
    "rt": ["rt"],
    "rt_fix": ["rt", "--grips", "fix"],
    "tr_fix": ["tr", "--grips", "fix"],
    "rt45": ["rt45"],
    "rt_beta30_tilt5_straight": ["rt", "--beta", "30", "--ring-tilt", "5", "--notch-shape", "straight"],
    "rt_uniform": ["rt", "--ring-a", "0"],
    "rt_cell_mass": ["rt", "--mass-model", "cell", "--length", "1.2", "--width", "0.6"],
    "nail_8types": ["nail", "--mass-model", "cell", "--ntypes", "8"],
    "block": ["block"],
    "block_periodic": ["block", "--periodic"],
    "block_periodic_90": ["block", "--periodic", "--beta", "90", "--length", "0.5", "--width", "0.6"],
    "spruce_rt": ["rt", "--lattice", "spruce"],
    "spruce_tr_fix": ["tr", "--lattice", "spruce", "--grips", "fix"],
    "graded_rt45_cell_fix": ["rt45", "--cell-shape", "graded", "--mass-model", "cell", "--grips", "fix"],
    "spruce_nail": ["nail", "--lattice", "spruce"],
    "spruce_block": ["block", "--lattice", "spruce"],
    "spruce_block_periodic": ["block", "--lattice", "spruce", "--periodic", "--length", "1.4"],
    "spruce_block_periodic_90": ["block", "--lattice", "spruce", "--periodic", "--beta", "90"],
    "graded_block_uniform": ["block", "--cell-shape", "graded", "--ring-a", "0", "--periodic"],
}

# run by BASE's woodspec: every case into OUT/<name>/spec.*
_OLD = """
import io, sys, json
from contextlib import redirect_stdout, redirect_stderr
from pathlib import Path
sys.path.insert(0, sys.argv[1])
from woodspec.cli import main
for name, args in json.loads(sys.argv[3]).items():
    d = Path(sys.argv[2]) / name
    d.mkdir(parents=True)
    with redirect_stdout(io.StringIO()), redirect_stderr(io.StringIO()):
        assert main(list(args) + ["-o", str(d / "spec.data")]) == 0, args
"""


@pytest.fixture(scope="module")
def base_outputs(tmp_path_factory):
    """BASE's outputs of every case (its tools/ from git)."""
    import json
    tmp = tmp_path_factory.mktemp("base")
    arch = subprocess.run(["git", "-C", str(REPO), "archive", BASE, "tools"], capture_output=True)
    if arch.returncode != 0:
        pytest.skip(f"no commit {BASE} in {REPO} (not a git clone with its history): {arch.stderr.decode()[:200]}")
    subprocess.run(["tar", "-x", "-C", str(tmp)], input=arch.stdout, check=True)
    p = subprocess.run([sys.executable, "-c", _OLD, str(tmp / "tools"), str(tmp / "out"), json.dumps(CASES)],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr[-3000:]
    return tmp / "out"


@pytest.mark.parametrize("name", list(CASES))
def test_outputs_are_the_base_ones(name, tmp_path, base_outputs):
    out = tmp_path / "spec.data"
    with redirect_stdout(io.StringIO()), redirect_stderr(io.StringIO()):
        assert woodspec_main(list(CASES[name]) + ["-o", str(out)]) == 0
    for suffix in SUFFIXES:
        new, old = out.with_suffix(suffix).read_bytes(), (base_outputs / name / "spec").with_suffix(suffix).read_bytes()
        assert new == old, f"{name}: the {suffix} file differs from {BASE}'s ({' '.join(CASES[name])})"
