"""Installing WOODBEAM into a LAMMPS tree (cmake/install_in_lammps.sh for cmake, and
src/WOODBEAM/Install.sh for LAMMPS' traditional make), on copies of the LAMMPS source
this build uses. The full in-tree cmake build is test_in_tree's."""
import os
import shutil
import subprocess
from pathlib import Path

import pytest

from conftest import REPO

INSTALL = REPO / "cmake" / "install_in_lammps.sh"
SOURCE = Path(os.environ.get("WOODBEAM_LAMMPS_SOURCE", "/nonexistent"))
MONTHS = "Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec".split()


def version_number():
    day, month, year = (SOURCE / "src" / "version.h").read_text().split('LAMMPS_VERSION "')[1].split('"')[0].split()
    return f"{year}{MONTHS.index(month) + 1:02d}{int(day):02d}"


@pytest.fixture
def source():
    if not (SOURCE / "src" / "version.h").exists():
        pytest.skip("no unpacked LAMMPS tree")
    return SOURCE


def test_cmake_lists_the_package_once(tmp_path, source):
    cm = tmp_path / "cmake"
    shutil.copytree(source / "cmake", cm)
    for _ in range(2):   # a second run changes nothing
        p = subprocess.run(["bash", str(INSTALL), "--cmake", str(cm)], capture_output=True, text=True)
        assert p.returncode == 0, p.stderr
    lists = (cm / "CMakeLists.txt").read_text().splitlines()
    assert lists.count("  WOODBEAM") == 1
    assert sum(l.startswith("foreach(PKG_WITH_INCL WOODBEAM ") for l in lists) == 1
    assert (cm / "Modules" / "Packages" / "WOODBEAM.cmake").read_text() == \
        (REPO / "cmake" / "Modules" / "Packages" / "WOODBEAM.cmake").read_text()


def test_unknown_cmake_lists_is_one_clear_message(tmp_path):
    (tmp_path / "CMakeLists.txt").write_text("set(STANDARD_PACKAGES\n  ASPHERE)\n")
    p = subprocess.run(["bash", str(INSTALL), "--cmake", str(tmp_path)], capture_output=True, text=True)
    assert p.returncode == 1
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("WOODBEAM: could not list WOODBEAM in"), p.stderr


def test_not_a_lammps_tree_is_one_clear_message(tmp_path):
    p = subprocess.run(["bash", str(INSTALL), str(tmp_path)], capture_output=True, text=True)
    assert p.returncode == 1 and "is not a LAMMPS source tree" in p.stderr


def test_make_yes_woodbeam(tmp_path, source):
    src = tmp_path / "src"
    shutil.copytree(source / "src", src, symlinks=True)
    shutil.copytree(REPO / "src" / "WOODBEAM", src / "WOODBEAM")
    make = lambda *t: subprocess.run(["make", *t], cwd=src, capture_output=True, text=True, timeout=300)
    p = make("yes-bpm", "yes-woodbeam")
    assert p.returncode == 0, p.stdout + p.stderr
    for f in (REPO / "src" / "WOODBEAM").glob("*.[ch]*"):
        assert (src / f.name).read_text() == f.read_text(), f.name
    flag = f"-DWOODBEAM_LAMMPS_VERSION_NUMBER={version_number()}"
    pkg_inc = next(l for l in (src / "Makefile.package").read_text().splitlines() if l.startswith("PKG_INC ="))
    assert pkg_inc.split().count(flag) == 1, pkg_inc
    # the files with version guards compile with make's flags (the full make build is not run)
    for f in ("bond_timoshenko.cpp", "dump_beam.cpp"):
        p = subprocess.run(["mpicxx", "-std=c++17", "-fsyntax-only", flag, "-I.", f], cwd=src,
                           capture_output=True, text=True, timeout=300)
        assert p.returncode == 0, p.stderr[-2000:]
    # the SIMD loops get the options of simd_flags.txt (the list cmake reads), only they
    (src / "flags.mk").write_text("CCFLAGS = -O2\ninclude Makefile.package\n"
                                  "beam_batch.o gear_batch.o fix_gear.o:\n\t@echo $@ $(CCFLAGS)\n")
    p = make("-f", "flags.mk", "beam_batch.o", "gear_batch.o", "fix_gear.o")
    got = {w[0]: w[1:] for w in (l.split() for l in p.stdout.splitlines())}
    want = {l.split()[0].replace(".cpp", ".o"): ["-O2"] + l.split()[1:]
            for l in (REPO / "src" / "WOODBEAM" / "simd_flags.txt").read_text().splitlines()
            if l and not l.startswith("#")}
    assert got == {**want, "fix_gear.o": ["-O2"]}, p.stdout + p.stderr
    assert "-ffp-contract=off" in got["gear_batch.o"] and "-fno-trapping-math" in got["beam_batch.o"]
    p = make("no-woodbeam")
    assert p.returncode == 0
    text = (src / "Makefile.package").read_text()
    assert not (src / "bond_timoshenko.cpp").exists() and flag not in text and "CCFLAGS" not in text
