"""WOODBEAM the way LAMMPS users add a package to their own tree (issue "Today's LAMMPS
too"): cmake/install_in_lammps.sh copies src/WOODBEAM and cmake/Modules/Packages/WOODBEAM.cmake
into a clean copy of the LAMMPS source this build uses and lists the package; LAMMPS is
configured with -D PKG_WOODBEAM=on -D PKG_PLUGIN=on and nothing else (cmake/build_in_tree.sh,
cached in the build's cache, redone when the WOODBEAM sources change). A plain LAMMPS (BPM,
PLUGIN) from the same copy loads build/woodbeamplugin.so.
The deck of doc/howto_own_specimen.md (fix beam/load's static pre-load through PETSc) runs
verbatim in the in-tree build and through the plugin, with the project build's pre-load.
Asserted: `lmp -h` of the in-tree build lists the package, BPM (WOODBEAM pulls it in) and
every WOODBEAM style; the small RT specimen breaks the same walls with the same peak load
(relative 1e-12) as with this project's build; the plain `lmp` has none of the styles,
and with the plugin runs a beam lattice with fix gear exactly like the built-in styles.
"""
import os
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

import beamlib as bl
from conftest import LMP, MPI_ENV, REPO, lmp_help
from rt_runs import differences, finish_rt, start_rt

STYLES = {"bond": ["timoshenko"], "fix": ["gear", "beam/break", "beam/load"], "dump": ["beam", "custom/fast"]}
PLUGIN = Path(os.environ.get("WOODBEAM_PLUGIN", ""))


@pytest.fixture(scope="module")
def builds():
    src = os.environ["WOODBEAM_LAMMPS_SOURCE"]
    work = Path(os.environ["WOODBEAM_CACHE_DIR"]) / f"in-tree-{os.environ['WOODBEAM_LAMMPS_VERSION']}"
    p = subprocess.run(["bash", str(REPO / "cmake" / "build_in_tree.sh"), src, str(work)],
                       capture_output=True, text=True, timeout=5400)
    assert p.returncode == 0, p.stderr[-3000:]
    in_tree, plain = p.stdout.split()
    return Path(in_tree), Path(plain)


def test_in_tree_lmp_lists_the_package_and_its_styles(builds):
    listed = lmp_help(builds[0])
    assert "WOODBEAM" in listed["packages"] and "BPM" in listed["packages"], listed["packages"]
    for style, names in STYLES.items():
        for n in names:
            assert n in listed[style], (style, n)


def test_in_tree_rt_breaks_like_the_project_build(builds, tmp_path):
    runs = []
    for name, lmp in (("in_tree", builds[0]), ("project", LMP)):
        (tmp_path / name).mkdir()
        runs.append(start_rt(lmp, tmp_path / name, small=True))
    a, b = (finish_rt(r) for r in runs)
    assert len(a["broken"]) > 10, "the specimen must break"
    d = differences(a, b)
    assert not d["only_a"] and not d["only_b"], d
    assert d["peak_rel"] <= 1e-12, d


def _thermo_of_a_gear_run(lmp, cwd, first_lines=""):
    """A honeycomb with one node displaced, integrated 300 steps by fix gear (dt well
    below the critical estimate it prints, 0.067): the
    thermo table (step, bond energy, pressure components) at full precision."""
    cwd.mkdir()
    lat = bl.honeycomb(4, 3, 10.0, h=15.0, theta_deg=20.0)
    p = lat["pos"]
    box = (p[:, 0].min() - 20, p[:, 0].max() + 20, p[:, 1].min() - 20, p[:, 1].max() + 20)
    bl.write_data(cwd / "data.lat", p, lat["bonds"], box, diameter=2.5)
    (cwd / "in.gear").write_text(first_lines + bl.header(cwd / "data.lat", "1 1000.0 2.0 1.5", boundary="s s p") +
                                 "timestep 0.01\ngroup one id 1\ndisplace_atoms one move 0.4 -0.3 0.0\n"
                                 "fix 1 all gear\nthermo 50\nrun 300\n")
    out = subprocess.run([str(lmp), "-in", "in.gear", "-log", "none"], cwd=cwd, capture_output=True, text=True,
                         timeout=300, stdin=subprocess.DEVNULL)
    assert out.returncode == 0, (out.stdout + out.stderr)[-3000:]
    table = out.stdout.split("Step ")[1].split("Loop time")[0].splitlines()[1:]
    return out.stdout, np.array([[float(v) for v in l.split()] for l in table])


def test_plugin_runs_in_plain_lmp_like_the_built_in_styles(builds, tmp_path):
    assert PLUGIN.is_file(), PLUGIN
    listed = lmp_help(builds[1])
    assert "WOODBEAM" not in listed["packages"] and "PLUGIN" in listed["packages"]
    for style, names in STYLES.items():
        assert not set(names) & set(listed[style]), (style, listed[style])
    text, plugged = _thermo_of_a_gear_run(builds[1], tmp_path / "plain", f"plugin load {PLUGIN}\nplugin list\n")
    listed = set(re.findall(r"(\w+) style plugin (\S+)", text))
    assert {("bond", "timoshenko"), ("fix", "gear"), ("fix", "beam/break"), ("fix", "beam/load")} <= listed, listed
    _, built_in = _thermo_of_a_gear_run(LMP, tmp_path / "built_in")
    assert len(plugged) == 7 and np.abs(plugged[:, 1]).max() > 0
    np.testing.assert_allclose(plugged, built_in, rtol=1e-12, atol=0)


def test_rt_deck_runs_through_the_plugin(builds, tmp_path):
    """The RT deck, unchanged, in a LAMMPS without WOODBEAM that loads the plugin: the same
    broken walls and peak as the project build, and the same frames (the deck writes the
    nodes with dump custom and the beams with dump local under dump beam's header when the
    package's dump styles are absent): the same files, headers and rows, the numbers to
    the round-off of two LAMMPS builds."""
    assert PLUGIN.is_file(), PLUGIN
    runs = []
    for name, lmp, head in (("plugin", builds[1], f"plugin load {PLUGIN}\n"), ("project", LMP, "")):
        (tmp_path / name).mkdir()
        runs.append(start_rt(lmp, tmp_path / name, small=True, head=head))
    a, b = (finish_rt(r) for r in runs)
    # (the plain LAMMPS has neither dump custom/fast nor dump beam: test_plugin_runs_in_plain_lmp)
    assert len(a["broken"]) > 10
    d = differences(a, b)
    assert not d["only_a"] and not d["only_b"], d
    assert d["peak_rel"] <= 1e-12, d
    outs = [r[1] / "out" for r in runs]
    names = sorted(p.name for p in outs[1].glob("*.dump"))
    assert names == sorted(p.name for p in outs[0].glob("*.dump")) and any(n.startswith("beams.") for n in names)
    for n in names:
        la, lb = ((o / n).read_text().splitlines() for o in outs)
        assert len(la) == len(lb), n
        for x, y in zip(la, lb):
            if x != y:
                assert not x.startswith("ITEM") and len(x.split()) == len(y.split()), (n, x, y)
                np.testing.assert_allclose([float(v) for v in x.split()], [float(v) for v in y.split()],
                                           rtol=1e-4, atol=1e-12, err_msg=n)


@pytest.mark.parametrize("way", ["in_tree", "plugin"])
def test_howto_deck_runs_in_tree_and_through_the_plugin(builds, tmp_path, way):
    from test_howto_own_specimen import deck, write_grid
    runs = {}
    for name, lmp, head in (("project", LMP, ""), (way, builds[0] if way == "in_tree" else builds[1],
                                                  f"plugin load {PLUGIN}\n" if way == "plugin" else "")):
        d = tmp_path / name
        d.mkdir()
        write_grid(d / "grid.data")
        (d / "in.howto").write_text(head + deck())
        p = subprocess.run([str(lmp), "-in", "in.howto", "-log", "none"], cwd=d, capture_output=True, text=True,
                           timeout=600, stdin=subprocess.DEVNULL, env={**os.environ, **MPI_ENV})
        assert p.returncode == 0, (p.stdout + p.stderr)[-3000:]
        m = re.search(r"static pre-load to (\S+) \(criticality (\S+), target 0.9\), load (\S+);", p.stdout)
        assert m and "separated at step" in p.stdout, p.stdout[-2000:]
        runs[name] = np.array([float(v) for v in m.groups()])
    np.testing.assert_allclose(runs[way], runs["project"], rtol=1e-12)
