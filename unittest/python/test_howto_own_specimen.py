"""doc/howto_own_specimen.md: its deck, run verbatim on a data file that woodspec did not
write (a rectangular frame written here), in the project's build.

The frame: NX columns x NY rows of nodes 10 um apart, beams to the right and upper
neighbours, one section (E 1.1e7, w 2, depth 1, G 5.5e6). Held left column, pulled right
column (x; y held), rotations free: every row is a chain of NX - 1 axial beams and the
vertical beams move rigidly, so the corotational equilibrium is exactly linear and the
load per pull is NY E A / (L (NX - 1)) (to round-off: 1e-9). The pull then goes on to
separation, which stops the run.
"""
import os
import re
import subprocess

import numpy as np

from conftest import LMP, MPI_ENV, REPO

NX, NY, A = 30, 10, 10.0
E, W, DEPTH, G = 1.1e7, 2.0, 1.0, 5.5e6


def deck():
    text = (REPO / "doc" / "howto_own_specimen.md").read_text()
    blocks = re.findall(r"```LAMMPS\n(.*?)```", text, re.S)
    assert len(blocks) == 1
    return blocks[0]


def write_grid(path):
    ids = np.arange(NX * NY).reshape(NX, NY) + 1
    xy = [(i * A, j * A) for i in range(NX) for j in range(NY)]
    bonds = [(ids[i, j], ids[i + 1, j]) for i in range(NX - 1) for j in range(NY)] + \
            [(ids[i, j], ids[i, j + 1]) for i in range(NX) for j in range(NY - 1)]
    lines = ["frame for test_howto_own_specimen", "", f"{NX * NY} atoms", f"{len(bonds)} bonds", "1 atom types",
             "1 bond types", "", f"-5 {(NX - 1) * A + 5} xlo xhi", f"-5 {(NY - 1) * A + 5} ylo yhi",
             "-0.5 0.5 zlo zhi", "", "Bond Coeffs # timoshenko", "", f"1 {E} {W} {DEPTH} {G}", "",
             "Atoms # bpm/sphere", ""]
    lines += [f"{k + 1} 1 1 5.0 1.0 {x} {y} 0.0" for k, (x, y) in enumerate(xy)]
    lines += ["", "Bonds", ""] + [f"{k + 1} 1 {a} {b}" for k, (a, b) in enumerate(bonds)]
    path.write_text("\n".join(lines) + "\n")


def test_the_howto_deck_runs_verbatim(tmp_path):
    write_grid(tmp_path / "grid.data")
    (tmp_path / "in.howto").write_text(deck())
    p = subprocess.run([LMP, "-in", "in.howto", "-log", "log.lammps"], cwd=tmp_path, capture_output=True,
                       text=True, timeout=600, stdin=subprocess.DEVNULL, env={**os.environ, **MPI_ENV})
    out = p.stdout + p.stderr
    assert p.returncode == 0, out[-3000:]
    m = re.search(r"static pre-load to (\S+) \(criticality (\S+), target 0.9\), load (\S+);", out)
    assert m, out[-3000:]
    pull, crit, load = map(float, m.groups())
    assert abs(crit - 0.9) <= 0.009
    k = NY * E * W * DEPTH / (A * (NX - 1))
    np.testing.assert_allclose(load / pull, k, rtol=1e-9)
    assert re.search(r"separated at step \d+", out), out[-2000:]
